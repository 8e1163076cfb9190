/* commands.h — the subcommands of bin/prv and their table.
 *
 * Each command is one row of cli_commands[] (commands.c): its name, its
 * function, its synopsis, a one-line summary for `prv --help`, its help
 * text for `prv NAME --help` / `prv help NAME` (what it reads and writes,
 * its options with units, its exit codes) and what the shell completion
 * offers for its arguments. main.c answers --help and -h for every command
 * before the command runs. A command returns an exit code of
 * util/exitcode.h; main.c then checks that standard output was written. */
#ifndef PRV_COMMANDS_H
#define PRV_COMMANDS_H

#include <stdio.h>

#include "analysis/transient.h"
#include "util/error.h"
#include "util/exitcode.h"
#include "util/outset.h"
#include "util/version.h"

struct cli_command {
    const char *name;
    int (*run)(int argc, char **argv);   /* argv[0] is the command's name */
    const char *synopsis;   /* what follows "prv NAME" */
    const char *summary;    /* one line, lower case, no full stop */
    const char *help;       /* the rest of the help, ending in a newline */
    /* For the bash completion: the kind of the operands, then each option
     * with the kind of its value, e.g. "ini -o=dir --pdf --set=param".
     * Kinds: ini, md, file, dir, param (a parameter name, KEY=), number, word (free text, nothing to complete). */
    const char *complete;
};

extern const struct cli_command cli_commands[];
extern const size_t cli_n_commands;

/* The row of NAME, or NULL. */
const struct cli_command *cli_find(const char *name);

/* `prv --help`: the commands, the options and the exit codes. */
void cli_print_usage(FILE *out);
/* `prv NAME --help`. */
void cli_print_help(const struct cli_command *c, FILE *out);

/* "prv NAME: MESSAGE", the synopsis and where the help is, on stderr.
 * Returns PRV_EXIT_USAGE. */
int cli_usage_error(const char *name, const char *fmt, ...) PRV_PRINTF(2, 3);

/* A command's outputs (run, study, datasheet): the set of its results
 * folder and, when it was given a figure folder, that folder's. Both are
 * opened before the work, so that nothing runs when one cannot be, and
 * committed together after it: every file appears, or none. */
struct cli_outsets {
    struct outset data;
    struct outset figures;
    struct outset *fig;   /* &figures, or NULL without a figure folder */
};

/* Opens DIR's set, then FIG_DIR's when FIG_DIR is not NULL. Returns 0, or
 * PRV_EXIT_IO with err and neither set open. */
int cli_outsets_open(struct cli_outsets *o, const char *dir, const char *fig_dir, char *err,
                     size_t errlen);

/* Ends the sets: commits them together when rc is 0, else aborts each.
 * Returns rc, or PRV_EXIT_IO with err when the commit failed. */
int cli_outsets_finish(struct cli_outsets *o, int rc, char *err, size_t errlen);

/* The --set words a command takes (run, study, datasheet), at most. */
#define CLI_MAX_SETS 64

/* Adds the --set word to sets[], which holds *n. Returns 0, or -1 after
 * command NAME's usage error when sets[] holds CLI_MAX_SETS already. */
int cli_add_set(const char *name, const char *sets[], int *n, const char *word);

/* The exit code of a computation's status: bad input 1, solver failure 2. */
int cli_exit_status(enum transient_status st);

int cmd_run(int argc, char **argv);
int cmd_params(int argc, char **argv);
int cmd_calibrate(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_datasheet(int argc, char **argv);
int cmd_study(int argc, char **argv);

#endif
