/* test_datasheet.c — the datasheet of the paper valve: its p–Q points
 * against the settled pressures of transients, settings as set pressures at
 * Q_ref (and as cracking pressures), the vented and tank curves, the source
 * of each value (the paper's, a variant's file, --set, a case file), the
 * footer's date and commit, the defaults of a valve file without
 * [datasheet], settings out of range as clear errors (and exit 1 from the
 * command), a case file (one with a byte order mark too) and --set on the
 * command, and the PDF's page count. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <utime.h>

#include <gsl/gsl_errno.h>

#include "analysis/datasheet.h"
#include "harness.h"
#include "load.h"
#include "util/atomic.h"
#include "util/outset.h"
#include "render/datasheet_doc.h"
#include "render/datasheet_source.h"
#include "render/datasheet_stamp.h"
#include "shell.h"

#define PAPER "cases/valves/paper.ini"
#define LARGE "cases/variants/large-20mm.ini"

int cmd_datasheet(int argc, char **argv);

/* LeakSanitizer hook (read only in ASan builds): fontconfig keeps one
 * allocation per process that it never frees; not ours (as test_plot.c). */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}


/* A scratch folder of this run: /tmp/prv-test-datasheet-PID. */
static void scratch(char *buf, size_t len, const char *leaf)
{
    snprintf(buf, len, "/tmp/prv-test-datasheet-%ld%s%s", (long)getpid(), leaf ? "/" : "",
             leaf ? leaf : "");
}

/* The paper valve file up to its [datasheet] section, then extra. */
static int write_valve_variant(const char *path, const char *extra)
{
    FILE *in = fopen(PAPER, "r"), *out = fopen(path, "w");
    char line[1024];
    int ok = in && out;
    while (ok && fgets(line, sizeof line, in) && strncmp(line, "[datasheet]", 11) != 0)
        fputs(line, out);
    if (ok)
        fputs(extra, out);
    if (in)
        fclose(in);
    if (out && fclose(out) != 0)
        ok = 0;
    return ok ? 0 : -1;
}

static void test_defaults(struct tally *t, const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/no-datasheet.ini", dir);
    CHECK(t, write_valve_variant(path, "") == 0, "writing %s", path);
    struct case_def *cd = load_valve(t, path);
    if (!cd)
        return;
    double settings[DATASHEET_MAX_SETTINGS];
    int n = datasheet_settings(&cd->params.datasheet, settings);
    CHECK(t, n == 5, "five default settings, got %d", n);
    for (int i = 0; i < n && i < 5; i++)
        CHECK_NEAR(t, settings[i] * 1e-5, 63.0 * (i + 1), 1e-9, "default setting [bar]");
    CHECK_NEAR(t, cd->params.datasheet.Q_rated * 6e4, 60.0, 1e-9, "default Q_rated [L/min]");
    CHECK_NEAR(t, cd->params.datasheet.p_max * 1e-5, 315.0, 1e-9, "default p_max [bar]");
    CHECK(t, cd->params.datasheet.setting == DS_SETTING_P_SET, "default: set pressures");
    CHECK_NEAR(t, cd->params.datasheet.Q_ref * 6e4, 9.24, 1e-9, "default Q_ref [L/min]");
    CHECK(t, cd->params.datasheet.sources == DS_SOURCES_FILE, "default: the file's own values");
    unload(cd);
}

/* Points of the 100 bar curve against the settled p1 of a step to their
 * flow; every setting's step to Q_rated settles on its curve's last point. */
static void test_pq_against_transients(struct tally *t, const struct case_def *cd,
                                       const struct datasheet *ds)
{
    int i100 = -1;
    for (int i = 0; i < ds->n_settings; i++)
        if (fabs(ds->set[i].p_setting - 100e5) < 1.0)
            i100 = i;
    CHECK(t, i100 >= 0, "the paper valve file has a 100 bar setting");
    if (i100 < 0)
        return;
    const struct static_curve *c = &ds->set[i100].curve;
    size_t picks[3] = {c->n / 4 + 1, c->n / 2, c->n - 2};
    for (int k = 0; k < 3; k++) {
        const struct steady_point *pt = &c->pts[picks[k]];
        struct case_params *step = malloc(sizeof *step);
        struct transient tr;
        char err[1024];
        datasheet_step_params_x0(&cd->params, ds->set[i100].x0, pt->Q, step);
        CHECK(t, transient_run(step, cd->name, NULL, &tr, err, sizeof err) == TRANSIENT_OK,
              "%s", err);
        CHECK(t, fabs(tr.metrics.p_settled - pt->p1) < 1e5,
              "at %.4g L/min: curve %.3f bar, transient settles at %.3f bar", pt->Q * 6e4,
              pt->p1 * 1e-5, tr.metrics.p_settled * 1e-5);
        transient_free(&tr);
        free(step);
    }
    for (int i = 0; i < ds->n_settings; i++)
        CHECK(t, fabs(ds->set[i].step.metrics.p_settled - ds->set[i].curve.p_rated) < 1e5,
              "setting %.0f bar: step settles at %.3f bar, curve %.3f bar",
              ds->set[i].p_setting * 1e-5, ds->set[i].step.metrics.p_settled * 1e-5,
              ds->set[i].curve.p_rated * 1e-5);
}

/* The issue: "'Setting 50 bar' is the pilot's cracking pressure while p1 is
 * already 57 bar". A set pressure is p1 at Q_ref; the pilot cracks below it,
 * at k_p x0 / A_p. */
static void test_paper_values(struct tally *t, const struct datasheet *ds)
{
    CHECK(t, ds->n_settings == 5, "paper.ini lists five settings: %d", ds->n_settings);
    CHECK(t, ds->setting_kind == DS_SETTING_P_SET, "paper.ini states set pressures");
    CHECK_NEAR(t, ds->Q_ref * 6e4, 9.24, 1e-9, "at the paper's test flow [L/min]");
    for (int i = 0; i < ds->n_settings; i++) {
        const struct static_curve *c = &ds->set[i].curve;
        CHECK_NEAR(t, ds->set[i].p_ref, ds->set[i].p_setting, 1.0,
                   "p1 at Q_ref is the setting [Pa]");
        /* A_p = π (5 mm)² / 4 = 19.635 mm², k_p = 62100 N/m */
        CHECK_NEAR(t, c->p_crack_pilot, 62100 * ds->set[i].x0 / 1.9634954084936207e-05, 1.0,
                   "pilot cracks at k_p x0 / A_p [Pa]");
        CHECK(t, c->p_crack_pilot < ds->set[i].p_setting - 1e5,
              "setting %.0f bar: pilot cracks below it, at %.2f bar",
              ds->set[i].p_setting * 1e-5, c->p_crack_pilot * 1e-5);
        CHECK(t, c->p_crack_main > c->p_crack_pilot, "main after pilot");
        /* docs/model.md §What the paper reports: the override over the flow range
         * is a few bar (paper: 4–9 bar at its 9 L/min); at 60 L/min it must stay
         * well below the setting. */
        CHECK(t, c->p_override > 0 && c->p_override < 0.5 * ds->set[i].p_setting + 10e5,
              "override %.2f bar", c->p_override * 1e-5);
        for (int k = 0; k < DATASHEET_N_FLOWS; k++)
            CHECK(t, !ds->set[i].stab[k].chatter, "paper valve stable at %.0f bar, %.3g L/min",
                  ds->set[i].p_setting * 1e-5, ds->flows[k] * 6e4);
    }
    for (size_t i = 1; i < ds->minimum.n; i++)
        CHECK(t, ds->minimum.pts[i].p1 >= ds->minimum.pts[i - 1].p1,
              "minimum pressure rises with flow");
}

/* Port X vented: from the tank's pressure at zero flow, rising, the lowest
 * curve of all; and the back pressure curves p_T above the p_T = 0 one. */
static void test_vented_and_tank(struct tally *t, const struct datasheet *ds)
{
    CHECK(t, ds->has_vented, "a two-stage valve can be vented");
    CHECK(t, ds->vented[0].Q == 0.0 && ds->vented[0].p1 == 0.0, "vented: 0 bar at no flow");
    for (int i = 1; i < DATASHEET_N_CURVE; i++)
        CHECK(t, ds->vented[i].p1 > ds->vented[i - 1].p1 && ds->vented[i].Q > ds->vented[i - 1].Q,
              "vented p1 rises with the flow");
    const struct steady_point *last = &ds->vented[DATASHEET_N_CURVE - 1];
    CHECK_REL(t, last->Q, ds->Q_rated, 1e-12, "vented curve to Q_rated");
    CHECK(t, last->p1 < ds->minimum.p_rated, "vented %.2f bar below the lowest setting %.2f bar",
          last->p1 * 1e-5, ds->minimum.p_rated * 1e-5);
    CHECK(t, ds->tank_setting == 2 && ds->tank_p_T[1] == 5e5 && ds->tank_p_T[2] == 10e5,
          "the middle setting at 0, 5 and 10 bar");
    for (int j = 1; j < DATASHEET_N_TANK; j++) {
        CHECK_NEAR(t, ds->tank[j].p_rated - ds->tank[0].p_rated, ds->tank_p_T[j], 1.0,
                   "p1 at Q_rated rises by p_T [Pa]");
        CHECK_NEAR(t, ds->tank[j].p_crack_pilot - ds->tank[0].p_crack_pilot, ds->tank_p_T[j],
                   1e-6, "pilot cracks p_T higher [Pa]");
    }
    CHECK_NEAR(t, ds->tank[0].p_rated, ds->set[ds->tank_setting].curve.p_rated, 1e-6,
               "p_T = 0 is the setting's own curve [Pa]");
}

/* The other convention: a setting as the pilot cracking pressure gives
 * x0 = p A_p / k_p (100 bar: 3.1618 mm). */
static void test_crack_convention(struct tally *t, const struct case_def *paper)
{
    struct case_params cp = paper->params;
    cp.datasheet.setting = DS_SETTING_P_CRACK;
    double x0;
    char err[512];
    CHECK(t, datasheet_setting_x0(&cp, 100e5, &x0, err, sizeof err) == 0, "%s", err);
    CHECK_REL(t, x0, 100e5 * 1.9634954084936207e-05 / 62100, 1e-12, "x0 of p_crack 100 bar");
    cp.datasheet.setting = DS_SETTING_P_SET;
    CHECK(t, datasheet_setting_x0(&cp, 2e5, &x0, err, sizeof err) != 0 &&
                 strstr(err, "setting 2 bar") && strstr(err, "below the lowest pressure"),
          "p_set below what the valve holds at Q_ref: %s", err);
}

/* "/Type /Page" objects, not the "/Type /Pages" tree. */
static int count_pages(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return -1;
    static const char key[] = "/Type /Page";
    size_t k = sizeof key - 1, matched = 0;
    int pages = 0, c, pending = 0;
    while ((c = fgetc(fp)) != EOF) {
        if (pending) {
            pages += c != 's';
            pending = 0;
        }
        matched = (c == key[matched]) ? matched + 1 : (c == key[0]);
        if (matched == k) {
            pending = 1;
            matched = 0;
        }
    }
    fclose(fp);
    return pages;
}

/* pdfinfo's "Pages:" line, or -1 when pdfinfo is not installed. */
static int pdfinfo_pages(const char *path)
{
    char cmd[1400], line[256];
    snprintf(cmd, sizeof cmd, "pdfinfo '%s' 2>/dev/null", path);
    FILE *p = popen(cmd, "r");
    int pages = -1;
    while (p && fgets(line, sizeof line, p))
        if (strncmp(line, "Pages:", 6) == 0)
            pages = atoi(line + 6);
    if (p)
        pclose(p);
    return pages;
}

static void test_documents(struct tally *t, const struct case_def *cd,
                           const struct datasheet *ds, const char *dir)
{
    char err[1024], path[1200];
    struct outset set;
    CHECK(t, outset_open(&set, dir, err, sizeof err) == 0 &&
             dsdoc_write(&set, cd, ds, err, sizeof err) == 0 &&
             outset_commit(&set, err, sizeof err) == 0, "%s", err);
    snprintf(path, sizeof path, "%s/datasheet.pdf", dir);
    int n_pages = 0;
    char again[1200];
    snprintf(again, sizeof again, "%s/again.pdf", dir);
    CHECK(t, dsdoc_write_pdf(again, cd, ds, &n_pages, err, sizeof err) == 0, "%s", err);
    CHECK(t, n_pages == 6, "six pages: %d", n_pages);
    CHECK(t, count_pages(path) == n_pages, "/Type /Page objects: %d", count_pages(path));
    char bad[1200];
    snprintf(bad, sizeof bad, "%s/bad-epoch", dir);
    const char *env = getenv("SOURCE_DATE_EPOCH");
    char saved[64] = "";
    if (env)
        snprintf(saved, sizeof saved, "%s", env);
    setenv("SOURCE_DATE_EPOCH", "12 May", 1);
    struct outset bad_set;
    int bad_rc = outset_open(&bad_set, bad, err, sizeof err) == 0 ? 0 : -2;
    if (bad_rc == 0) {
        bad_rc = dsdoc_write(&bad_set, cd, ds, err, sizeof err);
        outset_abort(&bad_set);
    }
    CHECK(t, bad_rc == -1 && strstr(err, "SOURCE_DATE_EPOCH='12 May'"),
          "bad SOURCE_DATE_EPOCH: %s", err);
    CHECK(t, access(bad, F_OK) != 0, "nothing written for a bad SOURCE_DATE_EPOCH");
    if (env)
        setenv("SOURCE_DATE_EPOCH", saved, 1);
    else
        unsetenv("SOURCE_DATE_EPOCH");
    int info = pdfinfo_pages(path);
    CHECK(t, info < 0 || info == n_pages, "pdfinfo says %d pages", info);
    for (int c = 0; c < DSDOC_N_CHARTS; c++) {
        const char *ext[] = {"png", "svg", "csv"};
        for (int e = 0; e < 3; e++) {
            snprintf(path, sizeof path, "%s/datasheet-%s.%s", dir,
                     dsdoc_chart_name((enum dsdoc_chart)c), ext[e]);
            CHECK(t, access(path, R_OK) == 0, "%s written", path);
        }
    }
}


/* ---- Sources ------------------------------------------------------------- */

static void check_source(struct tally *t, const struct case_def *cd, const char *name,
                         const char *want)
{
    char got[256];
    dsdoc_source(cd, param_find(name), got, sizeof got);
    CHECK(t, strcmp(got, want) == 0, "%s: source of %s is '%s', want '%s'", cd->path, name, got,
          want);
}

/* The issue: "A variant's own values (d_m = 20 mm, k_p = 90 N/mm) are
 * labelled 'T1', the paper's Table 1." */
static void test_sources(struct tally *t, const char *dir)
{
    struct case_def *paper = load_valve(t, PAPER), *large = load_valve(t, LARGE);
    if (paper) {
        check_source(t, paper, "d_m", "T1");
        check_source(t, paper, "d_a", "A, calibrated");
        check_source(t, paper, "p_T", "S"); /* not set: the table's default */
        /* A valve file that extends paper.ini, as origin[] will say once
         * `base =` lands: what it sets is its own, the rest the paper's. */
        struct case_def *ext = malloc(sizeof *ext);
        *ext = *paper;
        snprintf(ext->path, sizeof ext->path, "cases/variants/ext.ini");
        snprintf(ext->valve_path, sizeof ext->valve_path, "cases/variants/ext.ini");
        ext->origin[param_find("d_m") - param_table(&(size_t){0})] =
            (struct param_origin){ext->valve_path, 3};
        ext->origin[param_find("d_a") - param_table(&(size_t){0})] =
            (struct param_origin){ext->valve_path, 4};
        check_source(t, ext, "d_m", "valve file ext.ini");
        check_source(t, ext, "d_a", "valve file ext.ini"); /* not the paper's calibration */
        check_source(t, ext, "k_m", "T1");
        check_source(t, ext, "d_b", "A, calibrated");
        free(ext);
    }
    if (large) { /* it extends paper.ini: what it sets is its own, the rest the paper's */
        check_source(t, large, "d_m", "valve file large-20mm.ini");
        check_source(t, large, "Q_ref", "valve file large-20mm.ini");
        check_source(t, large, "k_p", "T1");
        check_source(t, large, "Cd", "T1");
        check_source(t, large, "d_a", "A, calibrated");
        check_source(t, large, "x0_max", "A");
    }
    /* A case file over the variant, and the command line. --set cannot make
     * a file the paper's. */
    char case_path[1024], cwd[512];
    snprintf(case_path, sizeof case_path, "%s/over-large.ini", dir);
    FILE *fp = fopen(case_path, "w");
    if (fp && getcwd(cwd, sizeof cwd)) {
        fprintf(fp, "[case]\nvalve = %s/%s\n[main]\nb_m = 1400 N.s/m\n", cwd, LARGE);
        fclose(fp);
        const char *sets[] = {"h=0.04mm", "sources=paper"};
        struct case_def *cd = load_case(t, case_path, sets, 2);
        if (cd) {
            check_source(t, cd, "b_m", "case file over-large.ini");
            check_source(t, cd, "h", "--set");
            check_source(t, cd, "d_m", "valve file large-20mm.ini");
            unload(cd);
        }
    }
    unload(paper);
    unload(large);
}

/* ---- The footer: date and commit ------------------------------------------ */

static void check_date(struct tally *t, const struct case_def *cd, const char *epoch,
                       const char *want)
{
    struct dsdoc_stamp st;
    char err[512];
    setenv("SOURCE_DATE_EPOCH", epoch, 1);
    CHECK(t, dsdoc_stamp_make(cd, &st, err, sizeof err) == 0, "%s", err);
    CHECK(t, strcmp(st.date, want) == 0, "SOURCE_DATE_EPOCH=%s: %s, want %s", epoch, st.date,
          want);
}

/* The issue: "The footer's date is 1970-01-01." */
static void test_stamp(struct tally *t, const char *dir)
{
    const char *env = getenv("SOURCE_DATE_EPOCH");
    char saved[64] = "", path[1024], err[512];
    int had_env = env != NULL;
    if (env)
        snprintf(saved, sizeof saved, "%s", env);
    snprintf(path, sizeof path, "%s/stamped.ini", dir);
    CHECK(t, write_valve_variant(path, "") == 0, "writing %s", path);
    struct utimbuf when = {1000000000, 1000000000}; /* 2001-09-09T01:46:40Z */
    CHECK(t, utime(path, &when) == 0, "utime %s", path);
    struct case_def *cd = load_valve(t, path), *paper = load_valve(t, PAPER);
    struct dsdoc_stamp st;
    if (cd && paper) {
        unsetenv("SOURCE_DATE_EPOCH");
        CHECK(t, dsdoc_stamp_make(cd, &st, err, sizeof err) == 0, "%s", err);
        CHECK(t, strcmp(st.date, "2001-09-09") == 0 && strstr(st.basis, "change"),
              "a file git does not know: its modification date, got %s (%s)", st.date, st.basis);
        CHECK(t, dsdoc_stamp_make(paper, &st, err, sizeof err) == 0, "%s", err);
        CHECK(t, strcmp(st.date, "2020-01-01") > 0, "paper.ini: %s (%s), not the epoch",
              st.date, st.basis);
        check_date(t, cd, "0", "1970-01-01");
        check_date(t, cd, "31536000", "1971-01-01");
        setenv("SOURCE_DATE_EPOCH", "yesterday", 1);
        CHECK(t, dsdoc_stamp_make(cd, &st, err, sizeof err) != 0 &&
                     strstr(err, "SOURCE_DATE_EPOCH='yesterday'"), "bad epoch: %s", err);
        /* The commit of the checkout the test program runs from. */
        struct run_out git;
        run_sh("git rev-parse HEAD", &git);
        const char *head = git.exit_code == 0 ? git.text : "";
        unsetenv("SOURCE_DATE_EPOCH");
        CHECK(t, dsdoc_stamp_make(cd, &st, err, sizeof err) == 0, "%s", err);
        if (strlen(head) >= 12)
            CHECK(t, strncmp(st.commit, head, 12) == 0 &&
                         (st.commit[12] == '\0' || strcmp(st.commit + 12, " + changes") == 0),
                  "commit %s, git says %.12s", st.commit, head);
        else
            CHECK(t, strcmp(st.commit, "unknown") == 0, "outside a checkout: %s", st.commit);
    }
    if (had_env)
        setenv("SOURCE_DATE_EPOCH", saved, 1);
    else
        unsetenv("SOURCE_DATE_EPOCH");
    unload(cd);
    unload(paper);
}

/* ---- Input checks ---------------------------------------------------------- */

/* The line of PATH that starts with KEY, or 0. */
static int line_of(const char *path, const char *key)
{
    FILE *fp = fopen(path, "r");
    char line[1024];
    int n = 0, found = 0;
    while (fp && !found && fgets(line, sizeof line, fp)) {
        n++;
        found = strncmp(line, key, strlen(key)) == 0;
    }
    if (fp)
        fclose(fp);
    return found ? n : 0;
}

/* Q_ref above Q_rated is BAD_INPUT, and the computation names the key;
 * prv datasheet then puts the line that set it in front, as it does for a
 * case that sweeps a key (a datasheet is of one valve). */
static void test_input_errors(struct tally *t, const struct case_def *paper, const char *dir)
{
    struct datasheet *ds = malloc(sizeof *ds);
    const struct param_def *key;
    char err[1024], want[1400], valve[1024], args[2400];
    struct case_params cp = paper->params;
    cp.datasheet.Q_ref = 100.0 / 6e4;
    CHECK(t, datasheet_compute(&cp, paper->name, ds, &key, err, sizeof err) ==
                 TRANSIENT_BAD_INPUT, "Q_ref > Q_rated");
    CHECK(t, key == param_find("Q_ref") && strstr(err, "100 L/min is above the rated flow") == err,
          "key %s, message: %s", key ? key->name : "none", err);
    free(ds);

    struct run_out out;
    snprintf(valve, sizeof valve, "%s/q-ref.ini", dir);
    CHECK(t, write_valve_variant(valve, "[datasheet]\nQ_ref = 100 L/min\n") == 0, "%s", valve);
    snprintf(args, sizeof args, "datasheet %s -o %s/q-ref-out", valve, dir);
    run_prv(args, &out);
    snprintf(want, sizeof want, "%s:%d: [datasheet] Q_ref: 100 L/min is above the rated flow",
             valve, line_of(valve, "Q_ref"));
    CHECK(t, out.exit_code == 1 && strstr(out.text, want), "exit %d: %s", out.exit_code,
          out.text);
    snprintf(args, sizeof args, "datasheet cases/clearance-100bar.ini -o %s/sweep-out", dir);
    run_prv(args, &out);
    snprintf(want, sizeof want, "cases/clearance-100bar.ini:%d: [spool] h: a datasheet is "
             "of one valve", line_of("cases/clearance-100bar.ini", "h "));
    CHECK(t, out.exit_code == 1 && strstr(out.text, want), "exit %d: %s", out.exit_code,
          out.text);
}

/* A setting past the spring's range or past p_max: BAD_INPUT, and the
 * message names the setting and the limit. */
static void test_setting_errors(struct tally *t, const struct case_def *paper)
{
    struct case_params cp = paper->params;
    struct datasheet *ds = malloc(sizeof *ds);
    const struct param_def *key;
    char err[1024];
    cp.datasheet.n_settings = 1;
    cp.datasheet.settings[0] = 400e5;
    cp.datasheet.p_max = 450e5;
    CHECK(t, datasheet_compute(&cp, paper->name, ds, &key, err, sizeof err) ==
                 TRANSIENT_BAD_INPUT, "x0 > x0_max");
    CHECK(t, strstr(err, "400 bar") && strstr(err, "x0_max = 12 mm"), "message: %s", err);
    CHECK(t, key == param_find("settings"), "the key at fault: settings");
    cp.datasheet.settings[0] = 330e5;
    cp.datasheet.p_max = 315e5;
    CHECK(t, datasheet_compute(&cp, paper->name, ds, &key, err, sizeof err) ==
                 TRANSIENT_BAD_INPUT, "above p_max");
    CHECK(t, strstr(err, "330 bar") && strstr(err, "p_max = 315 bar"), "message: %s", err);
    free(ds);
}

static void test_command_exit(struct tally *t, const char *dir)
{
    char valve[1024], out[1024], pdf[1200];
    snprintf(valve, sizeof valve, "%s/too-high.ini", dir);
    snprintf(out, sizeof out, "%s/too-high-out", dir);
    snprintf(pdf, sizeof pdf, "%s/datasheet.pdf", out);
    CHECK(t, write_valve_variant(valve, "[datasheet]\nsettings = 100 bar, 400 bar\n"
                                        "p_max = 450 bar\n") == 0, "writing %s", valve);
    char *argv[] = {"datasheet", valve, "-o", out, NULL};
    fprintf(stderr, "  (an error message is expected next)\n");
    CHECK(t, cmd_datasheet(4, argv) == 1, "exit 1 for a setting beyond the spring");
    CHECK(t, access(pdf, F_OK) != 0, "nothing written");
    char *missing[] = {"datasheet", "no/such/valve.ini", NULL};
    CHECK(t, cmd_datasheet(2, missing) == 1, "exit 1 for a missing file");
}


/* p1 at zero flow (the first row) of a pq chart's CSV, bar; NAN if none. */
static double first_p1(const char *csv)
{
    FILE *fp = fopen(csv, "r");
    char line[512];
    double q = NAN, p = NAN;
    if (fp && fgets(line, sizeof line, fp) && fgets(line, sizeof line, fp)) {
        const char *comma = strrchr(line, ',');
        char *end;
        q = strtod(strchr(line, '"') ? strrchr(line, '"') + 2 : line, &end);
        p = comma ? strtod(comma + 1, NULL) : NAN;
    }
    if (fp)
        fclose(fp);
    return fabs(q) < 1e-9 ? p : NAN; /* the curve's zero-flow point, to rounding */
}

/* prv datasheet takes --set, and a case file: the tank pressure from
 * either raises the pilot cracking of the 100 bar setting (the paper's
 * spring, set at 0 bar tank) by exactly 5 bar. */
static void test_command_options(struct tally *t, const char *dir, const struct datasheet *ds)
{
    int i100 = -1;
    for (int i = 0; i < ds->n_settings; i++)
        if (fabs(ds->set[i].p_setting - 100e5) < 1.0)
            i100 = i;
    if (i100 < 0)
        return;
    double want = (ds->set[i100].curve.p_crack_pilot + 5e5) * 1e-5;
    char valve[1024], case_path[1024], out[1024], figs[1024], csv[1200];
    snprintf(valve, sizeof valve, "%s/opts.ini", dir);
    snprintf(case_path, sizeof case_path, "%s/tank5.ini", dir);
    snprintf(out, sizeof out, "%s/opts-out", dir);
    snprintf(figs, sizeof figs, "%s/opts-figs", dir);
    CHECK(t, write_valve_variant(valve, "[datasheet]\nsettings = 100 bar\n") == 0, "%s", valve);
    FILE *fp = fopen(case_path, "w");
    CHECK(t, fp && fprintf(fp, "[case]\nvalve = opts.ini\n[valve]\np_T = 5 bar\n") > 0 &&
                 fclose(fp) == 0, "writing %s", case_path);

    char *with_set[] = {"datasheet", valve, "--set", "p_T=5bar", "-o", out, "--figures", figs,
                        NULL};
    CHECK(t, cmd_datasheet(8, with_set) == 0, "a valve file with --set");
    snprintf(csv, sizeof csv, "%s/datasheet-opts-pq.csv", figs);
    CHECK_NEAR(t, first_p1(csv), want, 1e-6, "--set p_T=5bar: pilot cracks 5 bar higher [bar]");

    char *with_case[] = {"datasheet", case_path, "-o", out, "--figures", figs, NULL};
    CHECK(t, cmd_datasheet(6, with_case) == 0, "a case file");
    snprintf(csv, sizeof csv, "%s/datasheet-tank5-pq.csv", figs);
    CHECK_NEAR(t, first_p1(csv), want, 1e-6, "the case's p_T = 5 bar [bar]");

    /* A byte order mark before [case] (as some Windows editors save) leaves
     * it a case file, not a valve file with a [case] section. */
    snprintf(case_path, sizeof case_path, "%s/tank5-bom.ini", dir);
    fp = fopen(case_path, "w");
    CHECK(t, fp && fprintf(fp, "\xEF\xBB\xBF[case]\nvalve = opts.ini\n[valve]\n"
                               "p_T = 5 bar\n") > 0 && fclose(fp) == 0, "writing %s", case_path);
    char *with_bom[] = {"datasheet", case_path, "-o", out, "--figures", figs, NULL};
    CHECK(t, cmd_datasheet(6, with_bom) == 0, "a case file that starts with a byte order mark");
    snprintf(csv, sizeof csv, "%s/datasheet-tank5-bom-pq.csv", figs);
    CHECK_NEAR(t, first_p1(csv), want, 1e-6, "the BOM case's p_T = 5 bar [bar]");

    char bad_out[1100], pdf[1200];
    snprintf(bad_out, sizeof bad_out, "%s/bad-out", dir);
    snprintf(pdf, sizeof pdf, "%s/datasheet.pdf", bad_out);
    char *bad_set[] = {"datasheet", valve, "--set", "Q_ref=80L/min", "-o", bad_out, NULL};
    fprintf(stderr, "  (an error message is expected next)\n");
    CHECK(t, cmd_datasheet(6, bad_set) == 1, "exit 1: --set Q_ref above Q_rated");
    CHECK(t, access(pdf, F_OK) != 0, "nothing written");
}

int main(void)
{
    struct tally t = {0};
    gsl_set_error_handler_off();
    char dir[256], cmd[600];
    scratch(dir, sizeof dir, NULL);
    CHECK(&t, atomic_mkdirs(dir) == 0, "scratch folder %s", dir);
    test_defaults(&t, dir);
    test_sources(&t, dir);
    test_stamp(&t, dir);
    struct case_def *cd = load_valve(&t, PAPER);
    struct datasheet *ds = malloc(sizeof *ds);
    char err[1024];
    if (cd && ds) {
        const struct param_def *key;
        int st = datasheet_compute(&cd->params, cd->name, ds, &key, err, sizeof err);
        CHECK(&t, st == TRANSIENT_OK, "%s", err);
        if (st == TRANSIENT_OK) {
            test_paper_values(&t, ds);
            test_vented_and_tank(&t, ds);
            test_pq_against_transients(&t, cd, ds);
            test_documents(&t, cd, ds, dir);
            test_command_options(&t, dir, ds);
            datasheet_free(ds);
        }
        test_crack_convention(&t, cd);
        test_setting_errors(&t, cd);
        test_input_errors(&t, cd, dir);
    }
    test_command_exit(&t, dir);
    free(ds);
    unload(cd);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return tally_report(&t, "datasheet");
}
