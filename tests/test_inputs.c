/* test_inputs.c — what case and valve files hold once loaded (io/case.h):
 * lines of any length, tables and sweeps of any size over many lines,
 * tables from CSV files, sweep run names that are file names, and valve
 * files that extend another ([valve] base), with each value's origin. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "harness.h"
#include "io/case.h"
#include "load.h"
#include "shell.h"

#define PAPER "cases/valves/paper.ini"

struct fixture {
    char dir[64];
    char pwd[1024];
};

static void write_in(const struct fixture *fx, const char *name, const char *text)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", fx->dir, name);
    write_file(path, text);
}

/* Loads the case NAME written with TEXT after a [case] section naming the
 * paper valve; NULL (with err) when it does not load. */
static struct case_def *load_text(const struct fixture *fx, const char *name, const char *text,
                                  const char *const *sets, int n_sets, char *err, size_t errlen)
{
    size_t size = strlen(text) + 2048;
    char *full = malloc(size), path[256];
    struct case_def *cd = malloc(sizeof *cd);
    if (!full || !cd) {
        free(full);
        free(cd);
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    snprintf(full, size, "[case]\nvalve = %s/" PAPER "\n%s", fx->pwd, text);
    write_in(fx, name, full);
    free(full);
    snprintf(path, sizeof path, "%s/%s", fx->dir, name);
    if (case_load(path, sets, n_sets, cd, err, errlen) != 0) {
        free(cd);
        return NULL;
    }
    return cd;
}

static size_t index_of(const char *name)
{
    size_t n;
    return (size_t)(param_find(name) - param_table(&n));
}

/* ---- Long lines ------------------------------------------------------------- */

static void test_long_lines(struct tally *t, const struct fixture *fx)
{
    char text[2048], err[1024], pad[400];
    memset(pad, 'x', 300);
    pad[300] = '\0';
    /* The tail of a long comment used to be read as a key and set h. */
    snprintf(text, sizeof text, "[spool]\n; %s h = 0.09 mm\n[solver]\nt_end = 5 ms\n", pad);
    struct case_def *cd = load_text(fx, "comment.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, cd != NULL, "a long comment: %s", err);
    if (cd)
        CHECK_NEAR(t, cd->params.valve.h, 0.05e-3, 1e-15, "h is the valve file's");
    unload(cd);
    /* A valid long line used to be a syntax error at the next line. */
    memset(pad, '0', 300);
    snprintf(text, sizeof text, "[spool]\nh = 0.04%s mm\n[solver]\nt_end = 5 ms\n", pad);
    cd = load_text(fx, "long.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, cd != NULL, "a 310-character value: %s", err);
    if (cd) {
        CHECK_NEAR(t, cd->params.valve.h, 0.04e-3, 1e-15, "h from the long line");
        CHECK_NEAR(t, cd->params.solver.t_end, 5e-3, 1e-15, "the key after it");
        CHECK(t, cd->origin[index_of("t_end")].line == 6, "t_end on line 6, got %d",
              cd->origin[index_of("t_end")].line);
    }
    unload(cd);
    /* An indented key used to continue the value above it. */
    cd = load_text(fx, "indent.ini", "[spool]\nd_s = 4 mm\n   h = 0.04 mm\n", NULL, 0, err,
                   sizeof err);
    CHECK(t, cd != NULL, "an indented key: %s", err);
    if (cd) {
        CHECK_NEAR(t, cd->params.valve.h, 0.04e-3, 1e-15, "the indented key is a key");
        CHECK(t, cd->origin[index_of("h")].line == 5, "on its own line");
    }
    unload(cd);
}

/* ---- Tables ------------------------------------------------------------------- */

static void test_tables(struct tally *t, const struct fixture *fx)
{
    size_t size = 8192;
    char *text = malloc(size), err[1024];
    if (!text)
        return;
    /* 100 points on one line (the limit was 64, and about 10 fitted a line). */
    size_t used = (size_t)snprintf(text, size, "[input]\nprofile = table\ntable = ");
    for (int i = 0; i < 100; i++)
        used += (size_t)snprintf(text + used, size - used, "%d ms %d L/min%s", i, i % 10,
                                 i < 99 ? "; " : "\n");
    snprintf(text + used, size - used, "[solver]\nt_end = 100 ms\n");
    struct case_def *cd = load_text(fx, "table100.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, cd != NULL, "100 points: %s", err);
    if (cd) {
        const struct input_params *in = &cd->params.input;
        CHECK(t, in->n_table == 100, "100 points, got %d", in->n_table);
        if (in->n_table == 100) {
            CHECK_NEAR(t, in->table_t[99], 99e-3, 1e-15, "t of point 100");
            CHECK_NEAR(t, in->table_Q[57], 7.0 / 6e4, 1e-15, "Q of point 58");
        }
    }
    unload(cd);
    /* One point a line, each with its comment; a bad point names its line. */
    used = (size_t)snprintf(text, size, "[input]\nprofile = table\ntable =");
    for (int i = 0; i < 12; i++)
        used += (size_t)snprintf(text + used, size - used, "  %d ms %s L/min%s ; point %d\n",
                                 10 * i, i == 6 ? "-1" : "5", i < 11 ? ";" : "", i + 1);
    snprintf(text + used, size - used, "[solver]\nt_end = 200 ms\n");
    cd = load_text(fx, "table12.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, !cd && strstr(err, "table12.ini:11: [input] table: point 7: flow -1 L/min is out "
                               "of range"), "point 7 on line 11: %s", err);
    unload(cd);
    char *good = strstr(text, "-1 L/min");
    if (good)
        memcpy(good, " 5", 2);
    cd = load_text(fx, "table12.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, cd && cd->params.input.n_table == 12, "12 points over 12 lines: %s", err);
    unload(cd);
    /* The example of README.md, "Case, valve and calibration files". */
    cd = load_text(fx, "readme.ini", "[input]\nprofile = table\n"
                   "table = 0 ms 0 L/min;      ; pump off\n"
                   "        20 ms 9.24 L/min;  ; up in 20 ms\n"
                   "        400 ms 9.24 L/min\n", NULL, 0, err, sizeof err);
    CHECK(t, cd && cd->params.input.n_table == 3 && cd->params.input.table_t[2] == 0.4,
          "the README's table: %s", err);
    unload(cd);
    free(text);
}

static void test_table_file(struct tally *t, const struct fixture *fx)
{
    char err[1024];
    write_in(fx, "flow.csv", "t [ms],Q1 [L/min]\n0,0\n\n20, 9.24\n400,9.24\n");
    struct case_def *cd = load_text(fx, "csv.ini", "[input]\nprofile = table\n"
                                    "table_file = flow.csv\n", NULL, 0, err, sizeof err);
    CHECK(t, cd != NULL, "table_file: %s", err);
    if (cd) {
        const struct input_params *in = &cd->params.input;
        CHECK(t, in->n_table == 3, "three rows, got %d", in->n_table);
        if (in->n_table == 3) {
            CHECK_NEAR(t, in->table_t[1], 0.02, 1e-15, "20 ms");
            CHECK_NEAR(t, in->table_Q[1], 9.24 / 6e4, 1e-15, "9.24 L/min");
        }
        const struct param_origin *o = &cd->origin[index_of("table")];
        CHECK(t, o->file && strstr(o->file, "csv.ini") && o->line == 5,
              "the table's origin is the table_file key");
    }
    unload(cd);
    /* A byte order mark before the header, as a spreadsheet may save it. */
    write_in(fx, "bom.csv", "\xEF\xBB\xBFt [ms],Q1 [L/min]\n0,0\n20,9.24\n");
    cd = load_text(fx, "bom.ini", "[input]\nprofile = table\ntable_file = bom.csv\n", NULL, 0,
                   err, sizeof err);
    CHECK(t, cd && cd->params.input.n_table == 2, "a CSV with a byte order mark: %s", err);
    unload(cd);
    /* The trace CSV's own header, in s and m3/s. */
    write_in(fx, "si.csv", "t [s],Q1 [m3/s]\n0,0.0001\n0.01,0.0002\n");
    cd = load_text(fx, "si.ini", "[input]\nprofile = table\ntable_file = si.csv\n", NULL, 0, err,
                   sizeof err);
    CHECK(t, cd && cd->params.input.n_table == 2 && cd->params.input.table_Q[1] == 2e-4,
          "s and m3/s: %s", err);
    unload(cd);
    /* A row beyond the flow's range names the CSV file's line. */
    write_in(fx, "big.csv", "t [s],Q1 [L/min]\n0,0\n0.01,1e9\n");
    cd = load_text(fx, "big.ini", "[input]\nprofile = table\ntable_file = big.csv\n", NULL, 0,
                   err, sizeof err);
    CHECK(t, !cd && strstr(err, "big.ini:5: [input] table_file:") &&
                 strstr(err, "big.csv:3: flow 1e+09 L/min is out of range"), "%s", err);
    unload(cd);
    write_in(fx, "head.csv", "time,flow\n0,0\n");
    cd = load_text(fx, "head.ini", "[input]\nprofile = table\ntable_file = head.csv\n", NULL, 0,
                   err, sizeof err);
    CHECK(t, !cd && strstr(err, "head.csv:1: expected the header 't [UNIT],Q1 [UNIT]'"), "%s",
          err);
    unload(cd);
    /* --set table_file names a file as the command line does: from here. */
    char set[300];
    snprintf(set, sizeof set, "table_file=%s/flow.csv", fx->dir);
    const char *sets2[] = {"profile=table", set};
    cd = load_text(fx, "plain.ini", "", sets2, 2, err, sizeof err);
    CHECK(t, cd && cd->params.input.n_table == 3, "--set table_file: %s", err);
    unload(cd);
    cd = load_text(fx, "plain.ini", "", (const char *const[]){"table_file=."}, 1, err,
                   sizeof err);
    CHECK(t, !cd && strstr(err, "--set: [input] table_file: .: not a regular file"), "%s", err);
    unload(cd);
}

/* ---- Sweeps --------------------------------------------------------------------- */

static void member(const struct case_def *cd, int i, char *out, size_t outlen)
{
    case_member_name(cd, i, out, outlen);
}

static void test_sweeps(struct tally *t, const struct fixture *fx)
{
    char err[1024], name[320];
    /* Over three lines; a flow in L/min names its runs without a '/'. */
    struct case_def *cd = load_text(fx, "flows.ini", "[input]\nQ1 = 5 L/min,\n     9.24 L/min,\n"
                                    "     12 L/min\n", NULL, 0, err, sizeof err);
    CHECK(t, cd && cd->sweep.n == 3, "three flows: %s", err);
    if (cd && cd->sweep.n == 3) {
        member(cd, 1, name, sizeof name);
        CHECK(t, !strcmp(name, "flows-Q1-9.24Lpmin"), "run name %s", name);
        CHECK(t, !strcmp(cd->sweep.labels[1], "9.24 L/min"), "label %s", cd->sweep.labels[1]);
        CHECK_NEAR(t, cd->sweep.values[2], 12.0 / 6e4, 1e-15, "the third flow");
    }
    unload(cd);
    cd = load_text(fx, "spring.ini", "[pilot]\nk_p = 62.1 N/mm, 70 N/mm\n[main]\n", NULL, 0, err,
                   sizeof err);
    if (cd)
        member(cd, 0, name, sizeof name);
    CHECK(t, cd && !strcmp(name, "spring-k_p-62.1Npmm"), "k_p in N/mm: %s", cd ? name : err);
    unload(cd);
    /* More than 16 values, and labels longer than 31 characters that used
     * to be cut to one name. */
    char text[4096];
    size_t used = (size_t)snprintf(text, sizeof text, "[volumes]\nV1 = ");
    for (int i = 0; i < 20; i++)
        used += (size_t)snprintf(text + used, sizeof text - used,
                                 "%s1.00000000000000000000000000%02d L",
                                 i ? ", " : "", i);
    snprintf(text + used, sizeof text - used, "\n");
    cd = load_text(fx, "many.ini", text, NULL, 0, err, sizeof err);
    CHECK(t, cd && cd->sweep.n == 20, "20 values: %s", err);
    if (cd && cd->sweep.n == 20) {
        char last[320];
        member(cd, 0, name, sizeof name);
        member(cd, 19, last, sizeof last);
        CHECK(t, strcmp(name, last) != 0 &&
                     !strcmp(last, "many-V1-1.0000000000000000000000000019L"),
              "distinct run names: %s, %s", name, last);
    }
    unload(cd);
    /* Every run of a sweep meets the rules: h < d_s/2 fails for h = 0.9 mm. */
    cd = load_text(fx, "wide.ini", "[spool]\nd_s = 1.6 mm\nh = 0.04 mm, 0.9 mm\n", NULL, 0, err,
                   sizeof err);
    CHECK(t, !cd && strstr(err, "wide.ini:5: [spool] h:") && strstr(err, "less than d_s/2") &&
                 strstr(err, "(in the run with h = 0.9 mm)"), "sweep run checked: %s", err);
    unload(cd);
}

/* ---- Valve files that extend another ---------------------------------------------- */

static void test_base(struct tally *t, const struct fixture *fx)
{
    char text[2048], err[1024], path[256];
    snprintf(text, sizeof text, "; a bigger spool\n[valve]\nbase = %s/" PAPER "\n"
             "[spool]\nd_s = 4.5 mm  ; its own\n", fx->pwd);
    write_in(fx, "mid.ini", text);
    write_in(fx, "top.ini", "[valve]\nbase = mid.ini\nCd = 0.7\n[setting]\nx0 = 2 mm\n");
    snprintf(path, sizeof path, "%s/top.ini", fx->dir);
    struct case_def *cd = malloc(sizeof *cd);
    int rc = case_load_valve(path, cd, err, sizeof err);
    CHECK(t, rc == 0, "a chain of three: %s", err);
    if (rc == 0) {
        const struct valve_params *v = &cd->params.valve;
        CHECK_NEAR(t, v->d_s, 4.5e-3, 1e-15, "d_s from mid.ini");
        CHECK_NEAR(t, v->Cd, 0.7, 1e-15, "Cd from top.ini");
        struct case_def *paper = malloc(sizeof *paper);
        char paper_path[1100];
        snprintf(paper_path, sizeof paper_path, "%s/cases/valves/paper.ini", fx->pwd);
        CHECK(t, paper && case_load_valve(paper_path, paper, err, sizeof err) == 0, "%s", err);
        if (paper) {
            CHECK(t, v->d_a == paper->params.valve.d_a, "d_a from paper.ini: %g mm",
                  v->d_a * 1e3);
            case_free(paper);
            free(paper);
        }
        CHECK(t, v->setting == SETTING_X0 && v->x0 == 2e-3, "top.ini's setting in force");
        const struct param_origin *o = cd->origin;
        CHECK(t, strstr(o[index_of("d_s")].file, "mid.ini") && o[index_of("d_s")].line == 5,
              "d_s set in mid.ini:5");
        CHECK(t, strstr(o[index_of("Cd")].file, "top.ini") && o[index_of("Cd")].line == 3,
              "Cd set in top.ini:3");
        CHECK(t, strstr(o[index_of("d_a")].file, "paper.ini") && o[index_of("d_a")].line > 0,
              "d_a set in paper.ini");
        CHECK(t, cd->calibrated[index_of("d_a")] && !cd->calibrated[index_of("Cd")],
              "d_a stays calibrated, as paper.ini lists it");
    }
    case_free(cd);
    /* A value a derived file sets is no longer the calibrated one. */
    snprintf(text, sizeof text, "[valve]\nbase = %s/" PAPER "\n[orifices]\nd_a = 0.7 mm\n",
             fx->pwd);
    write_in(fx, "refit.ini", text);
    snprintf(path, sizeof path, "%s/refit.ini", fx->dir);
    rc = case_load_valve(path, cd, err, sizeof err);
    CHECK(t, rc == 0 && !cd->calibrated[index_of("d_a")] && cd->calibrated[index_of("d_b")],
          "d_a refitted here is not calibrated, d_b still is: %s", err);
    case_free(cd);
    /* Errors name the files. */
    static const struct {
        const char *what, *file, *text;
        const char *expect[4]; /* substrings of the message */
    } bad[] = {
        {"a cycle", "a.ini", "[valve]\nbase = b.ini\n", /* b.ini is written below */
         {"b.ini:3: [valve] base:", "a.ini -> ", "b.ini -> ", "is a cycle"}},
        {"a file that extends itself", "self.ini", "[valve]\nbase = ./self.ini\n",
         {"is a cycle"}},
        {"a missing base", "lost.ini", "[valve]\n\nbase = nowhere.ini\n",
         {"lost.ini:3: [valve] base:", "nowhere.ini: cannot open"}},
        {"a folder as base", "dirbase.ini", "[valve]\nbase = .\n",
         {"dirbase.ini:2: [valve] base:", "(a directory)"}},
        {"a base outside [valve]", "top-base.ini", "base = mid.ini\n",
         {"top-base.ini:1: base: belongs in section [valve]"}},
        {"calibrated names a value the file does not set", "unset.ini",
         "[valve]\ncalibrated = d_a Cd\nCd = 0.6\n",
         {"unset.ini:2: [valve] calibrated: 'd_a' is not set in this file"}},
    };
    write_in(fx, "b.ini", "[valve]\nvariant = no-spool\nbase = a.ini\n");
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        write_in(fx, bad[i].file, bad[i].text);
        snprintf(path, sizeof path, "%s/%s", fx->dir, bad[i].file);
        int refused = case_load_valve(path, cd, err, sizeof err) != 0;
        for (int k = 0; refused && k < 4 && bad[i].expect[k]; k++)
            refused = strstr(err, bad[i].expect[k]) != NULL;
        CHECK(t, refused, "%s: %s", bad[i].what, err);
    }
    free(cd);
}

/* The shipped variants give only what differs from the paper valve. */
static void test_variants(struct tally *t)
{
    static const struct {
        const char *file;
        const char *differs[24]; /* the keys whose value differs from paper.ini's */
    } variants[] = {
        {"cases/variants/no-spool.ini", {"variant"}},
        {"cases/variants/large-20mm.ini",
         {"d_m", "m_m", "k_m", "b_m", "y_max", "d_sc", "V2", "Vsc", "settings", "Q_rated",
          "Q_ref"}},
    };
    char err[1024];
    struct case_def *paper = malloc(sizeof *paper), *cd = malloc(sizeof *cd);
    if (!paper || !cd || case_load_valve(PAPER, paper, err, sizeof err) != 0) {
        CHECK(t, 0, "paper.ini: %s", err);
        free(paper);
        free(cd);
        return;
    }
    size_t n;
    const struct param_def *tab = param_table(&n);
    for (size_t v = 0; v < sizeof variants / sizeof variants[0]; v++) {
        if (case_load_valve(variants[v].file, cd, err, sizeof err) != 0) {
            CHECK(t, 0, "%s: %s", variants[v].file, err);
            continue;
        }
        for (size_t i = 0; i < n; i++) {
            int listed = 0;
            for (int k = 0; variants[v].differs[k]; k++)
                listed |= !strcmp(variants[v].differs[k], tab[i].name);
            int same = tab[i].kind == UK_PRESSURE_LIST
                           ? !memcmp(&paper->params.datasheet.settings,
                                     &cd->params.datasheet.settings,
                                     sizeof cd->params.datasheet.settings)
                           : tab[i].kind == UK_TABLE ||
                                 param_get(&paper->params, &tab[i]) ==
                                     param_get(&cd->params, &tab[i]);
            CHECK(t, same != listed, "%s: %s %s paper.ini's", variants[v].file, tab[i].name,
                  listed ? "equals" : "differs from");
            const char *from = cd->origin[i].file;
            CHECK(t, !from || strstr(from, listed ? variants[v].file : "paper.ini"),
                  "%s: %s comes from %s", variants[v].file, tab[i].name, from);
        }
        case_free(cd);
    }
    case_free(paper);
    free(paper);
    free(cd);
}

int main(void)
{
    struct tally t = {0};
    struct fixture fx;
    snprintf(fx.dir, sizeof fx.dir, "/tmp/prv-test-inputs-XXXXXX");
    const char *pwd = getenv("PWD");
    snprintf(fx.pwd, sizeof fx.pwd, "%s", pwd ? pwd : ".");
    if (!mkdtemp(fx.dir))
        return 1;
    test_long_lines(&t, &fx);
    test_tables(&t, &fx);
    test_table_file(&t, &fx);
    test_sweeps(&t, &fx);
    test_base(&t, &fx);
    test_variants(&t);
    remove_scratch(fx.dir, "/tmp/prv-test-inputs-");
    return tally_report(&t, "inputs");
}
