/* test_case.c — case files through bin/prv, as a user meets them: every kind
 * of bad input gives its message (file, line, key, what was expected) and
 * exit code 1, and leaves no output behind. Many of the bad inputs are the
 * defects a fuzzing campaign found (issue 13): files that are not regular
 * files, unchecked table points, dt_out too small to end, messages without
 * a line. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "shell.h"
#include "io/case.h"
#include "load.h"

static void write_in(const char *dir, const char *name, const char *text)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    write_file(path, text);
}

static const char valve_text[] =
    "[main]\n"
    "d_m = 14 mm\n"
    "[spool]\n"
    "h = 0.05 mm\n"
    "[setting]\n"
    "p_set = 100 bar\n";

struct bad_case {
    const char *what;
    const char *body;      /* after "[case]\nvalve = valve.ini\n", or a whole file
                              when it starts with "[case]" */
    const char *expect[3]; /* substrings of the message */
};

#define TABLE_CASE "[input]\nprofile = table\n" /* lines 3 and 4 */

static const struct bad_case bad_cases[] = {
    {"no unit", "[spool]\nh = 0.05\n", {"bad.ini:4:", "[spool] h", "has no unit"}},
    {"wrong unit", "[spool]\nh = 0.05 bar\n", {"bad.ini:4:", "wrong kind of unit", "a length"}},
    {"unknown key", "[main]\nd_mm = 14 mm\n", {"bad.ini:4:", "d_mm", "unknown key"}},
    {"duplicate", "[main]\nm_m = 30 g\nm_m = 31 g\n",
     {"bad.ini:5:", "m_m", "duplicate key (first set on line 4)"}},
    {"negative mass", "[main]\nm_m = -3 g\n", {"bad.ini:4:", "m_m", "out of range"}},
    {"zero volume", "[volumes]\nV1 = 0 L\n", {"bad.ini:4:", "V1", "expected > 0"}},
    {"clearance too wide", "[spool]\nd_s = 1.6 mm\nh = 0.9 mm\n",
     {"bad.ini:5:", "[spool] h", "less than d_s/2 = 0.8 mm"}},
    {"wrong section", "[pilot]\nh = 0.04 mm\n", {"bad.ini:4:", "h", "belongs in section [spool]"}},
    {"two settings", "[setting]\nx0 = 2 mm\np_set = 120 bar\n",
     {"bad.ini:5:", "p_set", "one of x0, p_crack, p_set"}},
    {"bad choice", "[valve]\nvariant = three-stage\n",
     {"bad.ini:4:", "variant", "two-stage/no-spool/direct-acting"}},
    {"syntax", "[main]\nthis line has no equals sign\n", {"bad.ini:4:", "syntax error", ""}},
    {"p_set out of reach", "[setting]\np_set = 1 bar\n",
     {"bad.ini:4: [setting] p_set:", "p_set = 1 bar", "below the lowest pressure"}},
    {"static sweep", "run = static\n[spool]\nh = 0.04 mm, 0.06 mm\n",
     {"bad.ini:5:", "[spool] h", "does not sweep"}},
    {"beyond the spring", "[setting]\np_crack = 500 bar\n",
     {"bad.ini:4: [setting] p_crack:", "x0 = 15.81 mm",
      "beyond the spring's range x0_max = 12 mm"}},
    /* Input files are regular files, named with the line that names them. */
    {"valve is a directory", "[case]\nvalve = sub\n",
     {"bad.ini:2: [case] valve:", "sub", "not a regular file (a directory)"}},
    {"valve is empty", "[case]\nvalve =\n", {"bad.ini:2: [case] valve:", "empty", ""}},
    {"valve is a device", "[case]\nvalve = /dev/null\n",
     {"bad.ini:2: [case] valve:", "/dev/null", "not a regular file (a character device)"}},
    /* Every table point is checked, on its own line. */
    {"negative table flow", TABLE_CASE "table = 0 ms 0 L/min; 0.1 ms -5 L/min\n",
     {"bad.ini:5: [input] table:", "point 2", "-5 L/min is out of range"}},
    {"table flow of 1e9 L/min", TABLE_CASE "table = 0 ms 0 L/min;\n 0.1 ms 1e9 L/min\n",
     {"bad.ini:6: [input] table:", "point 2", "1e+09 L/min is out of range"}},
    {"words after a table point", TABLE_CASE "table = 0 ms 0 L/min; 0.1 ms 5 L/min extra\n",
     {"bad.ini:5: [input] table:", "'extra' after the flow", "TIME UNIT FLOW UNIT"}},
    {"table beyond t_end", TABLE_CASE "table = 0 ms 0 L/min;\n  20 ms 5 L/min;\n  60 ms 5 L/min\n"
     "[solver]\nt_end = 50 ms\n",
     {"bad.ini:7: [input] table:", "60 ms is after t_end = 50 ms", "[0, t_end]"}},
    {"table points split by commas", TABLE_CASE "table = 0 ms 0 L/min,\n  10 ms 5 L/min\n",
     {"bad.ini:5: [input] table:", "unknown unit 'L/min,'", "points are separated by ';'"}},
    {"table times fall", TABLE_CASE "table = 0 ms 0 L/min; 0.3 ms 5 L/min; 0.2 ms 5 L/min\n",
     {"bad.ini:5: [input] table:", "point 3", "times must increase"}},
    {"a value continues into a key",
     TABLE_CASE "table = 0 ms 0 L/min; 0.3 ms 5 L/min;\nt_end = 5 ms\n",
     {"bad.ini:6: [input] table:", "line 5 ends with ';'", "starts a key"}},
    {"a value continues to the end", TABLE_CASE "table = 0 ms 0 L/min; 0.3 ms 5 L/min;\n",
     {"bad.ini:5: [input] table:", "ends with ';'", "the file ends"}},
    /* dt_out so small that the run never ends */
    {"dt_out too small", "[solver]\nt_end = 500 ms\ndt_out = 1e-6 ms\n",
     {"bad.ini:5: [solver] dt_out:", "shorter than t_end/1e7 = 5e-05 ms", ""}},
    {"dt_out too small in a sweep run", "[solver]\nt_end = 1 ms, 1000 ms\ndt_out = 1e-6 ms\n",
     {"bad.ini:5: [solver] dt_out:", "t_end/1e7", "(in the run with t_end = 1000 ms)"}},
    /* Numbers */
    {"a fraction of a count", "[static]\nn_points = 61.5\n",
     {"bad.ini:4: [static] n_points:", "'61.5' is not a whole number", ""}},
    {"a number beyond double", "[main]\nm_m = 1e999 g\n",
     {"bad.ini:4: [main] m_m:", "too large or too small", ""}},
    {"not a number", "[main]\nm_m = nan g\n", {"bad.ini:4: [main] m_m:", "expected a mass", ""}},
    /* Lines */
    {"text after a section", "[spool] h = 0.04 mm\n",
     {"bad.ini:3:", "'h = 0.04 mm' after '[spool]'", "only '[NAME]'"}},
    {"an indented line is not a continuation", "[spool]\nh = 0.04 mm\n   0.05 mm\n",
     {"bad.ini:5: syntax error", "an indented line does not continue", ""}},
    {"a key twice in a valve file", "[case]\nvalve = dupvalve.ini\n",
     {"dupvalve.ini:4: [main] d_m:", "duplicate key (first set on line 2)", ""}},
    /* Sweeps name their runs; no two may share a name. */
    {"two sweep values, one name", "[input]\nQ1 = 9 L/min, 5 L/min,\n     9 L/min\n",
     {"bad.ini:5: [input] Q1:", "'9 L/min' and '9 L/min'", "bad-Q1-9Lpmin"}},
    {"a sweep in a valve file", "[case]\nvalve = sweepvalve.ini\n",
     {"sweepvalve.ini:2: [spool] h:", "only a case file holds", ""}},
    /* Valve files extend valve files, not case files. */
    {"base in a case file", "[valve]\nbase = valve.ini\n",
     {"bad.ini:4: [valve] base:", "only a valve file extends another", ""}},
    {"table_file that is not there", TABLE_CASE "table_file = nope.csv\n",
     {"bad.ini:5: [input] table_file:", "nope.csv: cannot open", "No such file"}},
    {"table and table_file",
     TABLE_CASE "table = 0 ms 0 L/min; 0.1 ms 5 L/min\ntable_file = flow.csv\n",
     {"bad.ini:6: [input] table_file:", "given on line 5 already", "table or table_file"}},
    {"a bad row of a table_file", TABLE_CASE "table_file = badflow.csv\n",
     {"bad.ini:5: [input] table_file:", "badflow.csv:3:", "expected two numbers"}},
};

static void test_bad_cases(struct tally *t, const char *dir)
{
    char valve[512], bad[512], args[1536], out_dir[512], csv[600];
    snprintf(valve, sizeof valve, "%s/valve.ini", dir);
    snprintf(bad, sizeof bad, "%s/bad.ini", dir);
    snprintf(out_dir, sizeof out_dir, "%s/out", dir);
    snprintf(csv, sizeof csv, "%s/bad.csv", out_dir);
    write_file(valve, valve_text);
    write_in(dir, "sweepvalve.ini", "[spool]\nh = 0.04 mm, 0.05 mm\n");
    write_in(dir, "dupvalve.ini", "[main]\nd_m = 14 mm\n; again\nd_m = 15 mm\n");
    write_in(dir, "flow.csv", "t [ms],Q1 [L/min]\n0,0\n0.1,5\n");
    write_in(dir, "badflow.csv", "t [ms],Q1 [L/min]\n0,0\n0.1,five\n");
    char sub[600];
    snprintf(sub, sizeof sub, "%s/sub", dir);
    mkdir(sub, 0755);
    for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
        const struct bad_case *bc = &bad_cases[i];
        char text[1024];
        int whole = !strncmp(bc->body, "[case]", 6);
        snprintf(text, sizeof text, "%s%s", whole ? "" : "[case]\nvalve = valve.ini\n",
                 bc->body);
        write_file(bad, text);
        snprintf(args, sizeof args, "run %s -o %s", bad, out_dir);
        struct run_out out;
        run_prv(args, &out);
        CHECK(t, out.exit_code == 1, "%s: exit %d: %s", bc->what, out.exit_code, out.text);
        for (int k = 0; k < 3; k++)
            CHECK(t, strstr(out.text, bc->expect[k]) != NULL, "%s: '%s' not in: %s", bc->what,
                  bc->expect[k], out.text);
        CHECK(t, !file_exists(csv), "%s: output written despite the error", bc->what);
    }
}

static void test_missing_valve(struct tally *t, const char *dir)
{
    char path[512], args[1200];
    snprintf(path, sizeof path, "%s/novalve.ini", dir);
    write_file(path, "; a case\n[case]\nvalve = nowhere.ini\n");
    snprintf(args, sizeof args, "run %s -o %s/out", path, dir);
    struct run_out out;
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1, "missing valve: exit %d", out.exit_code);
    CHECK(t, strstr(out.text, "novalve.ini:3: [case] valve:") != NULL, "missing valve: %s",
          out.text);
    CHECK(t, strstr(out.text, "nowhere.ini: cannot open: No such file or directory") != NULL,
          "names the file: %s", out.text);
}

static void test_set_option(struct tally *t, const char *dir)
{
    char good[512], args[1200];
    snprintf(good, sizeof good, "%s/good.ini", dir);
    write_file(good, "[case]\nvalve = valve.ini\n[solver]\nt_end = 5 ms\n");
    struct run_out out;
    snprintf(args, sizeof args, "run %s -o %s/out --set h=0.04mm --set spool.h=0.06mm", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "--set: [spool] h: given twice on the "
                                              "command line"), "--set twice: %s", out.text);
    snprintf(args, sizeof args, "run %s -o %s/out --set nosuch=1", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "--set: nosuch: unknown key") &&
                 !strstr(out.text, "(null)"), "--set nosuch=1: %s", out.text);
    snprintf(args, sizeof args, "run %s -o %s/out --set spool.nosuch=1", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "--set: [spool] nosuch: unknown key"),
          "--set spool.nosuch=1: %s", out.text);
    snprintf(args, sizeof args, "run %s -o %s/out --set h=0.04mm,0.05mm", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "only a case file holds"),
          "--set with a list: %s", out.text);
    snprintf(args, sizeof args, "run %s -o %s/out --set h=0.04", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "--set: [spool] h: '0.04' has no unit"),
          "--set without unit: %s", out.text);
    snprintf(args, sizeof args, "run %s -o %s/out --set h=0.04mm", good, dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 0, "--set h=0.04mm: exit %d: %s", out.exit_code, out.text);

    /* The override reaches the model: parse with and without it. */
    struct case_def *cd = malloc(sizeof *cd);
    char err[512];
    const char *sets[] = {"h=0.04mm", "V1=2L"};
    CHECK(t, case_load(good, sets, 2, cd, err, sizeof err) == 0, "%s", err);
    CHECK_NEAR(t, cd->params.valve.h, 0.04e-3, 1e-15, "h from --set");
    CHECK_NEAR(t, cd->params.valve.V1, 2e-3, 1e-15, "V1 from --set");
    CHECK_NEAR(t, cd->params.solver.t_end, 5e-3, 1e-15, "t_end from the case");
    CHECK_NEAR(t, cd->params.valve.p_set, 100e5, 1e-6, "p_set from the valve file");
    CHECK(t, strcmp(cd->name, "good") == 0, "case name %s", cd->name);
    unload(cd);
}

static void test_cli_basics(struct tally *t)
{
    struct run_out out;
    run_prv("--version", &out);
    CHECK(t, out.exit_code == 0 && strncmp(out.text, "prv ", 4) == 0, "--version: %s", out.text);
    run_prv("--help", &out);
    CHECK(t, out.exit_code == 0 && strstr(out.text, "Usage: prv COMMAND") &&
                 strstr(out.text, "  run "), "--help: %s", out.text);
    run_prv("frobnicate", &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "unknown command"), "unknown: %s", out.text);
    run_prv("params", &out);
    CHECK(t, out.exit_code == 0 && strstr(out.text, "d_m") && strstr(out.text, "14 mm") &&
                 strstr(out.text, "T1"), "params: %.200s", out.text);
    const char *dt_out = strstr(out.text, "\nsolver    dt_out");
    const char *eol = dt_out ? strchr(dt_out + 1, '\n') : NULL;
    const char *rule = dt_out ? strstr(dt_out, "(0 .. 1000] ms, >= t_end/1e7") : NULL;
    CHECK(t, rule && eol && rule < eol, "prv params states dt_out's lower limit: %.300s",
          dt_out ? dt_out : out.text);
}

/* `prv datasheet DIR` is an error, not a datasheet of the defaults. */
static void test_datasheet_of_a_folder(struct tally *t, const char *dir)
{
    char args[1200];
    snprintf(args, sizeof args, "datasheet %s -o %s/sheet", dir, dir);
    struct run_out out;
    run_prv(args, &out);
    CHECK(t, out.exit_code == 1 && strstr(out.text, "not a regular file (a directory)"),
          "datasheet of a folder: exit %d: %s", out.exit_code, out.text);
}

/* CVODE allowed too few steps fails: exit 2, a message with the case and
 * the time, and nothing written. */
static void test_solver_failure(struct tally *t, const char *dir)
{
    char path[512], args[1200], csv[600];
    snprintf(path, sizeof path, "%s/steps.ini", dir);
    write_file(path, "[case]\nvalve = valve.ini\n[solver]\nmax_steps = 5\n");
    snprintf(args, sizeof args, "run %s -o %s/zout", path, dir);
    snprintf(csv, sizeof csv, "%s/zout/steps.csv", dir);
    struct run_out out;
    run_prv(args, &out);
    CHECK(t, out.exit_code == 2, "solver failure: exit %d: %s", out.exit_code, out.text);
    CHECK(t, strstr(out.text, "case steps:") && strstr(out.text, "t = ") &&
                 strstr(out.text, "max_steps = 5"),
          "names the case and time: %s", out.text);
    CHECK(t, !file_exists(csv), "no output after a solver failure");
}

int main(void)
{
    struct tally t = {0};
    char dir[] = "/tmp/prv-test-case-XXXXXX";
    if (!mkdtemp(dir))
        return fprintf(stderr, "mkdtemp failed\n"), 1;
    test_cli_basics(&t);
    test_bad_cases(&t, dir);
    test_missing_valve(&t, dir);
    test_set_option(&t, dir);
    test_solver_failure(&t, dir);
    test_datasheet_of_a_folder(&t, dir);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return tally_report(&t, "case");
}
