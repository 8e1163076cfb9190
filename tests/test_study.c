/* test_study.c — `prv study` as a user meets it: every kind of bad study
 * file answered with FILE:LINE: [section] key and exit 1, nothing written; a
 * failing run kept in the table with its reason and exit 2; the table
 * byte-identical for -j 1, -j 2 and two MPI ranks; runs in their order; the
 * yield in the summary what the table says; traces when asked for, and a
 * trace that cannot be written named in its run's status. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "analysis/summary.h"
#include "harness.h"
#include "shell.h"

static char dir[] = "/tmp/prv-study-XXXXXX";

static const char head[] =
    "[study]\n"
    "case = %s/cases/transient-100bar.ini\n";

/* Writes the study NAME.ini: the [study] head, then BODY. */
static void write_study(const char *name, const char *body)
{
    char path[512], text[4096], cwd[1024];
    snprintf(path, sizeof path, "%s/%s.ini", dir, name);
    snprintf(text, sizeof text, head, getcwd(cwd, sizeof cwd) ? cwd : ".");
    size_t n = strlen(text);
    snprintf(text + n, sizeof text - n, "%s", body);
    write_file(path, text);
}

/* Writes the study NAME.ini with BODY and runs it to NAME-out with t_end =
 * 150 ms (what prv said in OUT); returns its table, NAME-out/NAME.study.csv,
 * or NULL when there is none. The table's path goes to PATH. */
static char *run_study(const char *name, const char *body, struct run_out *out, char *path,
                       size_t pathlen)
{
    char args[1200];
    write_study(name, body);
    snprintf(args, sizeof args, "study %s/%s.ini -o %s/%s-out --set t_end=150ms", dir, name, dir,
             name);
    run_prv(args, out);
    snprintf(path, pathlen, "%s/%s-out/%s.study.csv", dir, name, name);
    return slurp_file(path, NULL);
}

struct bad_study {
    const char *what, *body;
    const char *expect[3];
};

static const struct bad_study bad[] = {
    {"unknown key", "design = monte-carlo\nruns = 4\n[vary]\nnosuch = uniform 1 mm 2 mm\n",
     {":6: [vary] nosuch", "unknown key"}},
    {"no unit", "design = monte-carlo\nruns = 4\n[vary]\nh = normal 0.05 sd 0.004\n",
     {":6: [vary] h", "has no unit"}},
    {"sd 0", "design = monte-carlo\nruns = 4\n[vary]\nh = normal 0.05 mm sd 0 mm\n",
     {":6: [vary] h", "sd"}},
    {"lo >= hi", "design = monte-carlo\nruns = 4\n[vary]\nh = uniform 0.06 mm 0.04 mm\n",
     {":6: [vary] h"}},
    {"runs 0", "design = monte-carlo\nruns = 0\n[vary]\nh = uniform 0.04 mm 0.06 mm\n",
     {":4: [study] runs"}},
    {"ignored key", "design = monte-carlo\nruns = 4\n[vary]\nQ_max = uniform 5 L/min 9 L/min\n",
     {":6: [vary] Q_max", "not used by a transient"}},
    {"no mass", "design = monte-carlo\nruns = 4\n[vary]\nh = normal 5 mm sd 0.001 mm\n",
     {":6: [vary] h", "probability"}},
    {"unknown study key", "design = grid\nsamples = 4\n[vary]\nh = 0.04 mm, 0.05 mm\n",
     {":4: [study] samples", "unknown key"}},
    {"grid with a distribution", "design = grid\n[vary]\nh = uniform 0.04 mm 0.06 mm\n",
     {":5: [vary] h"}},
    {"spec on no measure", "design = grid\n[vary]\nh = 0.04 mm, 0.05 mm\n[spec]\nnope <= 3\n",
     {":7: [spec] nope", "not a measure"}},
    {"twice", "design = grid\n[vary]\nh = 0.04 mm, 0.05 mm\n[grid]\nh = 0.05 mm\n",
     {":7: [grid] h", "already"}},
    {"a setting the case does not use", "design = grid\n[vary]\np_crack = 90 bar, 95 bar\n",
     {":5: [vary] p_crack", "is not how the case sets the pilot"}},
};

static void test_bad_studies(struct tally *t)
{
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char args[1200], out_dir[600];
        write_study("bad", bad[i].body);
        snprintf(out_dir, sizeof out_dir, "%s/bad-out", dir);
        snprintf(args, sizeof args, "study %s/bad.ini -o %s", dir, out_dir);
        struct run_out out;
        run_prv(args, &out);
        CHECK(t, out.exit_code == 1, "%s: exit %d: %s", bad[i].what, out.exit_code, out.text);
        for (int k = 0; k < 3 && bad[i].expect[k]; k++)
            CHECK(t, strstr(out.text, bad[i].expect[k]) != NULL, "%s: '%s' in: %s",
                  bad[i].what, bad[i].expect[k], out.text);
        CHECK(t, !file_exists(out_dir), "%s: nothing written", bad[i].what);
    }
}

/* A p_set the spring cannot reach fails its runs, which keep their rows. */
static void test_failing_run(struct tally *t)
{
    struct run_out out;
    char path[700];
    char *table = run_study("fails", "design = grid\n[vary]\nh = 0.04 mm, 0.06 mm\n[grid]\n"
                                     "p_set = 100 bar, 2000 bar\n",
                            &out, path, sizeof path);
    CHECK(t, out.exit_code == 2, "some runs failed: exit %d: %s", out.exit_code, out.text);
    CHECK(t, table != NULL, "the table is written: %s", path);
    if (!table)
        return;
    int rows = 0, ok = 0, failed = 0;
    for (char *line = strtok(strchr(table, '\n'), "\n"); line; line = strtok(NULL, "\n")) {
        rows++;
        size_t n = strlen(line);
        ok += n > 3 && !strcmp(line + n - 3, ",ok");
        failed += strstr(line, "x0_max") != NULL && strstr(line, ",2000,") != NULL;
    }
    CHECK(t, ok == 2, "the two runs at 100 bar are ok: %d", ok);
    CHECK(t, rows == 4, "4 rows: %d", rows);
    CHECK(t, failed == 2, "the two runs at 2000 bar say why: %d", failed);
    free(table);
}

/* A run whose drawn values break a rule between parameters fails alone,
 * with the rule as its status: h = 0.05 mm does not fit a 0.08 mm spool. */
static void test_rule_per_run(struct tally *t)
{
    struct run_out out;
    char path[700];
    char *table = run_study("rule", "design = grid\n[vary]\nd_s = 0.08 mm, 4 mm\n", &out, path,
                            sizeof path);
    CHECK(t, out.exit_code == 2, "the run that breaks the rule failed: exit %d: %s",
          out.exit_code, out.text);
    CHECK(t, table && strstr(table, "\"h: 0.05 mm must be less than d_s/2 = 0.04 mm\"\n") &&
                 strstr(table, ",ok\n"),
          "its status names the rule, the other run is ok: %s", table ? table : "(none)");
    free(table);
}

/* A trace that cannot be written fails its run, whose status names the
 * run's files: their name outlives the hook that opened them (under make
 * asan a name read after that hook returned is a stack-use-after-return).
 * A file limit of 200 KiB holds the table and summary, not a run's trace. */
static void test_trace_write_error(struct tally *t)
{
    write_study("full", "design = grid\ntraces = yes\n[vary]\nh = 0.04 mm, 0.05 mm\n");
    char cmd[2048], path[700];
    snprintf(cmd, sizeof cmd, "trap '' XFSZ; ulimit -f 200; ASAN_OPTIONS=detect_stack_use_after_"
             "return=1 %s study %s/full.ini -o %s/full-out -j 1", prv_bin(), dir, dir);
    struct run_out out;
    run_sh(cmd, &out);
    CHECK(t, out.exit_code == 2, "traces too large to write: exit %d: %s", out.exit_code,
          out.text);
    snprintf(path, sizeof path, "%s/full-out/full.study.csv", dir);
    char *table = slurp_file(path, NULL);
    for (int k = 1; k <= 2; k++) {
        char status[128];
        snprintf(status, sizeof status, ",\"case full-%06d: full-%06d: File too large\"\n", k, k);
        CHECK(t, table && strstr(table, status), "run %d's status names its files: %s", k,
              table ? table : "(none)");
    }
    free(table);
}

/* Runs r = outer point major, design run minor; the last key fastest. */
static void test_grid_order(struct tally *t)
{
    struct run_out out;
    char path[700];
    char *table = run_study("order", "design = grid\n[vary]\nh = range 0.04 mm 0.06 mm 3\n"
                                     "V1 = 1.5 L, 2 L\n[grid]\np_set = 100 bar, 192 bar\n",
                            &out, path, sizeof path);
    CHECK(t, out.exit_code == 0, "grid study: exit %d: %s", out.exit_code, out.text);
    if (!table)
        return;
    static const char *const starts[] = {"1,0.04,1.5,100,", "2,0.04,2,100,", "3,0.05,1.5,100,",
                                         "6,0.06,2,100,", "7,0.04,1.5,192,", "12,0.06,2,192,"};
    for (size_t i = 0; i < sizeof starts / sizeof starts[0]; i++) {
        char needle[64];
        snprintf(needle, sizeof needle, "\n%s", starts[i]);
        CHECK(t, strstr(table, needle) != NULL, "row %s", starts[i]);
    }
    CHECK(t, strncmp(table, "run,h [mm],V1 [L],p_set [bar],x0_mm,", 36) == 0,
          "header: keys with units, then the measures: %.60s", table);
    free(table);
}

static int same_file(const char *a, const char *b)
{
    char *x = slurp_file(a, NULL), *y = slurp_file(b, NULL);
    int same = x && y && strcmp(x, y) == 0;
    free(x), free(y);
    return same;
}

static const char mc_body[] =
    "design = monte-carlo\nruns = 12\nseed = 3\ntraces = yes\n"
    "[vary]\nh = normal 0.05 mm sd 0.004 mm\nd_a = uniform 0.59 mm 0.61 mm\n"
    "[grid]\np_set = 100 bar, 150 bar\n[spec]\novershoot_bar <= 2.76\nt_settle_ms <= 200\n";

static void run_mc(struct tally *t, const char *launcher, const char *jobs, const char *out_dir)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s %s study %s/mc.ini -o %s/%s %s", launcher, prv_bin(), dir, dir,
             out_dir, jobs);
    struct run_out out;
    run_sh(cmd, &out);
    CHECK(t, out.exit_code == 0, "%s: exit %d: %s", cmd, out.exit_code, out.text);
}

/* The yield in the summary counts the rows meeting the spec. */
static void check_yield(struct tally *t, const char *out_dir)
{
    char path[700];
    snprintf(path, sizeof path, "%s/%s/mc.summary.json", dir, out_dir);
    json_error_t je;
    json_t *js = json_load_file(path, 0, &je);
    CHECK(t, js != NULL, "%s: %s", path, je.text);
    json_t *g = js ? json_array_get(json_object_get(js, "groups"), 0) : NULL;
    json_t *y = g ? json_object_get(g, "yield") : NULL;
    CHECK(t, y != NULL, "the summary has a yield");
    if (y) {
        size_t k = (size_t)json_integer_value(json_object_get(y, "met"));
        size_t n = (size_t)json_integer_value(json_object_get(y, "of"));
        struct summary_yield w = summary_wilson(k, n);
        json_t *iv = json_object_get(y, "wilson95");
        CHECK(t, n == 12 && fabs(json_real_value(json_array_get(iv, 0)) - w.lo) < 1e-8 &&
                     fabs(json_real_value(json_array_get(iv, 1)) - w.hi) < 1e-8,
              "yield %zu of %zu with its Wilson interval", k, n);
    }
    json_decref(js);
}

static void test_same_table(struct tally *t)
{
    write_study("mc", mc_body);
    run_mc(t, "", "-j 1", "j1");
    run_mc(t, "", "-j 2", "j2");
    char a[700], b[700];
    static const char *const files[] = {"mc.study.csv", "mc.summary.json",
                                        "mc.runs/mc-000005.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(a, sizeof a, "%s/j1/%s", dir, files[i]);
        snprintf(b, sizeof b, "%s/j2/%s", dir, files[i]);
        CHECK(t, same_file(a, b), "%s: -j 1 and -j 2 byte-identical", files[i]);
    }
    check_yield(t, "j1");
    /* Two MPI ranks, as root if need be; OpenMPI's own allocations are not ours. */
    const char *root = geteuid() == 0 ? "--allow-run-as-root" : "";
    char launcher[256];
    snprintf(launcher, sizeof launcher, "ASAN_OPTIONS=detect_leaks=0 mpirun %s --oversubscribe "
             "-np 2", root);
    run_mc(t, launcher, "-j 1", "mpi");
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(a, sizeof a, "%s/j2/%s", dir, files[i]);
        snprintf(b, sizeof b, "%s/mpi/%s", dir, files[i]);
        CHECK(t, same_file(a, b), "%s: two MPI ranks and -j 2 byte-identical", files[i]);
    }
}

int main(void)
{
    struct tally t = {0};
    if (!mkdtemp(dir))
        return 1;
    test_bad_studies(&t);
    test_failing_run(&t);
    test_rule_per_run(&t);
    test_grid_order(&t);
    test_trace_write_error(&t);
    test_same_table(&t);
    remove_scratch(dir, "/tmp/prv-study-");
    return tally_report(&t, "study");
}
