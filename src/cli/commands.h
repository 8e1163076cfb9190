/* commands.h — the subcommands of bin/prv. Each returns the exit code:
 * 0 ok, 1 bad input, 2 solver failure. */
#ifndef PRV_COMMANDS_H
#define PRV_COMMANDS_H

#define PRV_VERSION "0.1.0"

int cmd_run(int argc, char **argv);
int cmd_params(int argc, char **argv);
int cmd_calibrate(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_datasheet(int argc, char **argv);

#endif
