/* test_cli.c — bin/prv as a user meets it: the help of every command in its
 * three spellings, the options the help lists against the ones the shell
 * completion offers, the version, write errors on standard output, and the
 * exit-code table (util/exitcode.h): each command is given inputs that
 * provoke each code it can give. 130 (SIGINT) is provoked by
 * tests/test_outputs.c, during a long `prv calibrate`. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "shell.h"
#include "util/exitcode.h"

/* The command names, from `prv help --commands`, one per line. */
static int command_names(char names[][32], int max)
{
    struct run_out out;
    run_prv("help --commands", &out);
    int n = 0;
    for (char *line = strtok(out.text, "\n"); line && n < max; line = strtok(NULL, "\n"))
        snprintf(names[n++], sizeof names[0], "%s", line);
    return n;
}

static void test_help(struct tally *t, char names[][32], int n)
{
    static const char *const expected[] = {"run", "params", "datasheet", "calibrate",
                                           "figdiff", "report"};
    for (size_t k = 0; k < sizeof expected / sizeof expected[0]; k++) {
        int found = 0;
        for (int i = 0; i < n; i++)
            found |= !strcmp(names[i], expected[k]);
        CHECK(t, found, "'%s' is a command", expected[k]);
    }
    for (int i = 0; i < n; i++) {
        char args[256], usage[64];
        struct run_out help, dash_h, help_cmd;
        snprintf(args, sizeof args, "%s --help", names[i]);
        run_prv(args, &help);
        snprintf(args, sizeof args, "%s -h", names[i]);
        run_prv(args, &dash_h);
        snprintf(args, sizeof args, "help %s", names[i]);
        run_prv(args, &help_cmd);
        snprintf(usage, sizeof usage, "Usage: prv %s", names[i]);
        CHECK(t, help.exit_code == 0 && strncmp(help.text, usage, strlen(usage)) == 0,
              "prv %s --help: exit %d: %.200s", names[i], help.exit_code, help.text);
        CHECK(t, strstr(help.text, "Exit status:") != NULL, "prv %s --help gives the exit codes",
              names[i]);
        CHECK(t, dash_h.exit_code == 0 && !strcmp(dash_h.text, help.text),
              "prv %s -h is --help: %.200s", names[i], dash_h.text);
        CHECK(t, help_cmd.exit_code == 0 && !strcmp(help_cmd.text, help.text),
              "prv help %s is --help: %.200s", names[i], help_cmd.text);
    }
    struct run_out out;
    run_prv("calibrate --help", &out);
    CHECK(t, out.exit_code == 0 && !strstr(out.text, "cannot open"),
          "calibrate --help opens no file: %.200s", out.text);
    run_prv("run cases/transient-100bar.ini --help", &out);
    CHECK(t, out.exit_code == 0 && strstr(out.text, "--set KEY=VALUE"),
          "--help after an operand: %.200s", out.text);
    run_prv("help nosuch", &out);
    CHECK(t, out.exit_code == PRV_EXIT_USAGE && strstr(out.text, "no command 'nosuch'"),
          "help nosuch: exit %d: %.200s", out.exit_code, out.text);
    run_prv("figdiff -- -h nosuch.png", &out);
    CHECK(t, out.exit_code == PRV_EXIT_USAGE && strstr(out.text, "cannot access reference -h"),
          "after --, -h is a file: exit %d: %.200s", out.exit_code, out.text);
    run_prv("--help", &out);
    CHECK(t, out.exit_code == 0 && strstr(out.text, "Usage: prv COMMAND") &&
                 strstr(out.text, "  figdiff ") && strstr(out.text, "Exit status:"),
          "prv --help: %.300s", out.text);
    run_prv("", &out);
    CHECK(t, out.exit_code == PRV_EXIT_USAGE && strstr(out.text, "Usage: prv COMMAND"),
          "no command: exit %d", out.exit_code);
}

/* Whether the completion spec WORDS (" ini -o=dir --pdf ...") offers OPTION. */
static int offers(const char *words, const char *option)
{
    size_t n = strlen(option);
    for (const char *hit = strstr(words, option); hit; hit = strstr(hit + 1, option))
        if (hit[-1] == ' ' && (hit[n] == ' ' || hit[n] == '=' || hit[n] == '\0'))
            return 1;
    return 0;
}

/* Every option the completion offers is in the help, and every option the
 * help lists (a line "  -o, --out DIR ..." or "      --pdf ...") is offered. */
static void test_help_lists_completion_options(struct tally *t, char names[][32], int n)
{
    for (int i = 0; i < n; i++) {
        char args[256];
        struct run_out spec, help;
        snprintf(args, sizeof args, "help --complete %s", names[i]);
        run_prv(args, &spec);
        snprintf(args, sizeof args, "help %s", names[i]);
        run_prv(args, &help);
        CHECK(t, spec.exit_code == 0, "help --complete %s: %s", names[i], spec.text);
        char words[4096];
        snprintf(words, sizeof words, " %.4000s", spec.text);
        char *nl = strchr(words, '\n');
        if (nl)
            *nl = '\0';
        for (char *w = strtok(spec.text, " \n"); w; w = strtok(NULL, " \n")) {
            if (w[0] != '-')
                continue;
            char *eq = strchr(w, '=');
            if (eq)
                *eq = '\0';
            char needle[96];
            snprintf(needle, sizeof needle, "%s%s", w, strcmp(w, "--") ? "" : " ");
            CHECK(t, strstr(help.text, needle) != NULL, "%s: '%s' is offered but not in the help",
                  names[i], w);
        }
        for (char *line = strtok(help.text, "\n"); line; line = strtok(NULL, "\n")) {
            if (strncmp(line, "  ", 2) != 0)
                continue;
            char *opt = line + strspn(line, " ");
            while (opt[0] == '-') {
                char name[64];
                size_t len = strcspn(opt, " ,");
                snprintf(name, sizeof name, "%.*s", (int)len, opt);
                CHECK(t, offers(words, name),
                      "%s: the help lists '%s', the completion does not offer it", names[i], name);
                opt += len;
                if (strncmp(opt, ", ", 2) != 0)
                    break;
                opt += 2;
            }
        }
    }
}

static void test_version(struct tally *t)
{
    struct run_out out, git;
    run_sh("git describe --always --dirty 2>/dev/null || echo unknown", &git);
    git.text[strcspn(git.text, "\n")] = '\0';
    run_prv("--version", &out);
    char commit[256];
    snprintf(commit, sizeof commit, "\ncommit %.200s\n", git.text);
    CHECK(t, out.exit_code == 0 && strncmp(out.text, "prv 0.", 6) == 0, "--version: %s", out.text);
    CHECK(t, strstr(out.text, commit) != NULL, "--version names the commit '%s': %s", git.text,
          out.text);
    static const char *const libs[] = {"\nSUNDIALS 6.", "\nGSL 2.", "\ncairo 1.", "\npango 1.",
                                       "\ncmark-gfm 0.", "\njansson 2.", "\ninih "};
    for (size_t i = 0; i < sizeof libs / sizeof libs[0]; i++)
        CHECK(t, strstr(out.text, libs[i]) != NULL, "--version lists%s: %s", libs[i], out.text);
}

/* A full disk behind standard output is an error, as in GNU tools. */
static void test_write_errors(struct tally *t)
{
    if (!file_exists("/dev/full")) {
        printf("cli: no /dev/full, write errors not tested\n");
        return;
    }
    static const char *const args[] = {"params", "--help", "run --help", "--version",
                                       "help --commands", "params --names"};
    for (size_t i = 0; i < sizeof args / sizeof args[0]; i++) {
        char cmd[512];
        struct run_out out;
        snprintf(cmd, sizeof cmd, "(%s %s >/dev/full)", prv_bin(), args[i]);
        run_sh(cmd, &out);
        CHECK(t, out.exit_code == PRV_EXIT_USAGE &&
                     strstr(out.text, "prv: write error: No space left on device"),
              "prv %s > /dev/full: exit %d: %s", args[i], out.exit_code, out.text);
    }
}

struct code_case {
    const char *what;
    const char *args;   /* %1$s: the test folder */
    int code;
};

/* FILE is a regular file, so FILE/x cannot be created even by root: the
 * I/O failure of each command. */
static const struct code_case code_cases[] = {
    {"run: a case", "run cases/transient-100bar.ini -o %1$s/out --set t_end=5ms", 0},
    {"run: no such case", "run %1$s/nosuch.ini -o %1$s/out", 1},
    {"run: unknown option", "run cases/transient-100bar.ini --bogus", 1},
    {"run: a bad --set", "run cases/transient-100bar.ini -o %1$s/out --set h=0.04", 1},
    {"run: CVODE fails", "run cases/transient-100bar.ini -o %1$s/out --set max_steps=1", 2},
    {"run: results not writable",
     "run cases/transient-100bar.ini -o %1$s/file/out --set t_end=5ms", 4},
    {"run: figures not writable",
     "run cases/transient-100bar.ini -o %1$s/out --figures %1$s/file/fig --set t_end=5ms", 4},
    {"params", "params", 0},
    {"params: an argument", "params extra", 1},
    {"datasheet: a valve", "datasheet cases/valves/paper.ini -o %1$s/sheet", 0},
    {"datasheet: no such valve", "datasheet %1$s/nosuch.ini", 1},
    {"datasheet: two valves", "datasheet cases/valves/paper.ini cases/valves/paper.ini", 1},
    {"datasheet: CVODE fails", "datasheet %1$s/steps.ini -o %1$s/sheet", 2},
    {"datasheet: not writable", "datasheet cases/valves/paper.ini -o %1$s/file/sheet", 4},
    {"calibrate: a fit", "calibrate %1$s/cal.ini", 0},
    {"calibrate: no such file", "calibrate %1$s/nosuch.ini", 1},
    {"calibrate: no file", "calibrate", 1},
    {"calibrate: every run fails", "calibrate %1$s/cal-steps.ini", 2},
    {"calibrate: record not writable", "calibrate %1$s/cal-file.ini", 4},
    {"figdiff: the same", "figdiff %1$s/ref %1$s/ref", 0},
    {"figdiff: no such folder", "figdiff %1$s/ref %1$s/nosuch", 1},
    {"figdiff: a bad option", "figdiff %1$s/ref %1$s/new --rms x", 1},
    {"figdiff: a difference", "figdiff %1$s/ref %1$s/new", 3},
    {"figdiff: diff folder not writable",
     "figdiff %1$s/ref %1$s/new --diff-dir %1$s/file/diff", 4},
    {"report: a report", "report %1$s/r.md --data %1$s/out --figures %1$s/ref -o %1$s/r.html", 0},
    {"report: no --data", "report %1$s/r.md --figures %1$s/ref -o %1$s/r.html", 1},
    {"report: no such source", "report %1$s/nosuch.md --data %1$s --figures %1$s -o %1$s/r.html",
     1},
    {"report: not writable",
     "report %1$s/r.md --data %1$s/out --figures %1$s/ref -o %1$s/file/r.html", 4},
    {"unknown command", "frobnicate", 1},
};

static void make_inputs(const char *dir)
{
    char path[600], text[5000];
    snprintf(path, sizeof path, "%s/file", dir);
    write_file(path, "a regular file, not a folder\n");
    snprintf(path, sizeof path, "%s/steps.ini", dir);
    write_file(path, "[valve]\n[solver]\nmax_steps = 1\n");
    /* A calibration small enough to take milliseconds: one parameter, one
     * 20 ms run, two Sobol points and three simplex steps. */
    static const char cal[] =
        "[calibration]\nbase = %s\nrecord = %s\nsobol_points = 2\nmax_evals = 3\n"
        "[parameters]\nd_b = 0.4 mm .. 2.5 mm @ 2 mm\n[runs]\nr1 = t_end=20ms%s\n"
        "[targets]\nover = r1.overshoot_bar ~ 3 +- 1\n[reasons]\nd_b = a drilling\n";
    char cwd[4096], base[4200];
    snprintf(base, sizeof base, "%s/cases/transient-100bar.ini",
             getcwd(cwd, sizeof cwd) ? cwd : ".");
    snprintf(path, sizeof path, "%s/cal.ini", dir);
    snprintf(text, sizeof text, cal, base, "cal.md", "");
    write_file(path, text);
    snprintf(path, sizeof path, "%s/cal-steps.ini", dir);
    snprintf(text, sizeof text, cal, base, "cal-steps.md", " max_steps=1");
    write_file(path, text);
    snprintf(path, sizeof path, "%s/cal-file.ini", dir);
    snprintf(text, sizeof text, cal, base, "file/cal.md", "");
    write_file(path, text);
    /* Two figure folders whose one CSV differs. */
    snprintf(path, sizeof path, "mkdir -p %s/ref %s/new", dir, dir);
    if (system(path) != 0)
        fprintf(stderr, "cannot create %s/ref\n", dir);
    snprintf(path, sizeof path, "%s/ref/a.csv", dir);
    write_file(path, "t [s],p1 [bar]\n0,1\n1,2\n");
    snprintf(path, sizeof path, "%s/new/a.csv", dir);
    write_file(path, "t [s],p1 [bar]\n0,1\n1,2.5\n");
    snprintf(path, sizeof path, "%s/r.md", dir);
    write_file(path, "# A report\n\nNothing but text.\n");
}

static void test_exit_codes(struct tally *t, const char *dir)
{
    make_inputs(dir);
    for (size_t i = 0; i < sizeof code_cases / sizeof code_cases[0]; i++) {
        const struct code_case *c = &code_cases[i];
        char args[2048];
        snprintf(args, sizeof args, c->args, dir);
        struct run_out out;
        run_prv(args, &out);
        CHECK(t, out.exit_code == c->code, "%s (prv %s): exit %d, want %d: %.300s", c->what, args,
              out.exit_code, c->code, out.text);
    }
    char path[600];
    snprintf(path, sizeof path, "%s/cal-steps.md", dir);
    CHECK(t, !file_exists(path), "a failed calibration writes no record");
    /* The run's own message, not a hint to run it again to see why. */
    snprintf(path, sizeof path, "calibrate %s/cal-steps.ini", dir);
    struct run_out out;
    run_prv(path, &out);
    CHECK(t, strstr(out.text, "run r1 (the base case") &&
                 strstr(out.text, "fails with the calibrated values: ") &&
                 strstr(out.text, "CVODE took max_steps = 1 steps"),
          "why a run fails: %.600s", out.text);
}

/* run, study and datasheet take 64 --set options, and refuse a 65th with a
 * usage error (cli_add_set). The words are only read: the 64 stop at the
 * case's load, which is no matter here. */
static void test_set_limit(struct tally *t)
{
    static const char *const commands[] = {"run", "study", "datasheet"};
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        for (int n = 64; n <= 65; n++) {
            char args[2048], want[64];
            int len = snprintf(args, sizeof args, "%s cases/transient-100bar.ini", commands[i]);
            for (int k = 0; k < n; k++)
                len += snprintf(args + len, sizeof args - len, " --set h=0.05mm");
            struct run_out out;
            run_prv(args, &out);
            snprintf(want, sizeof want, "prv %s: more than 64 --set options\n", commands[i]);
            if (n == 64)
                CHECK(t, !strstr(out.text, "--set options"), "%s takes 64 --set: %.300s",
                      commands[i], out.text);
            else
                CHECK(t, out.exit_code == 1 && strncmp(out.text, want, strlen(want)) == 0,
                      "%s refuses a 65th --set: exit %d: %.300s", commands[i], out.exit_code,
                      out.text);
        }
}

/* README's table of exit codes says what `prv --help` says. */
static void test_readme_table(struct tally *t)
{
    struct run_out help;
    run_prv("--help", &help);
    char *readme = slurp_file("README.md", NULL);
    char *table = strstr(help.text, "Exit status:\n");
    CHECK(t, table != NULL, "--help has an exit status table");
    int rows = 0;
    for (char *line = table ? strtok(table + 13, "\n") : NULL; line; line = strtok(NULL, "\n")) {
        int code, skip;
        if (sscanf(line, " %d %n", &code, &skip) != 1)
            break;
        char row[256];
        snprintf(row, sizeof row, "| %d | %s |", code, line + skip);
        CHECK(t, readme && strstr(readme, row) != NULL, "README has the row '%s'", row);
        rows++;
    }
    CHECK(t, rows == 7, "seven exit codes, 0 to 4, 130 and 143: %d", rows);
    free(readme);
}

int main(void)
{
    struct tally t = {0, 0};
    char dir[] = "/tmp/prv-test-cli-XXXXXX";
    if (!mkdtemp(dir))
        return fprintf(stderr, "mkdtemp failed\n"), 1;
    char names[32][32];
    int n = command_names(names, 32);
    test_help(&t, names, n);
    test_help_lists_completion_options(&t, names, n);
    test_version(&t);
    test_write_errors(&t);
    test_exit_codes(&t, dir);
    test_set_limit(&t);
    test_readme_table(&t);
    remove_scratch(dir, "/tmp/prv-test-cli-");
    return tally_report(&t, "cli");
}
