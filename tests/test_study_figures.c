/* test_study_figures.c — the figures of a study (render/study_figures.h)
 * from studies built by hand: their files, and their CSVs against counts,
 * correlations and points worked out here.
 *
 * Files go to a fresh temporary folder that is removed afterwards, or to
 * $PRV_STUDYFIG_DIR when set (kept, for looking at the figures). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "harness.h"
#include "render/study_figures.h"
#include "shell.h"
#include "util/outset.h"

/* fontconfig keeps one allocation per process (see test_plot.c). */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}

/* ---- A study by hand ----------------------------------------------------------- */

enum { MAX_KEYS = 3 };

struct fake_study {
    struct study_def sd;
    struct design_key keys[MAX_KEYS], outer[MAX_KEYS];
    struct summary_cond cond;
    struct study_result res;
};

static void fake_init(struct fake_study *fs, const char *name, enum design_kind kind,
                      const char *const *keys, size_t n_keys, const char *outer,
                      size_t n_design_runs, size_t n_outer_points)
{
    memset(fs, 0, sizeof *fs);
    snprintf(fs->sd.name, sizeof fs->sd.name, "%s", name);
    fs->sd.spec.kind = kind;
    for (size_t j = 0; j < n_keys; j++)
        fs->keys[j].param = param_find(keys[j]);
    fs->sd.spec.keys = fs->keys;
    fs->sd.spec.n_keys = n_keys;
    if (outer) {
        fs->outer[0].param = param_find(outer);
        fs->sd.spec.outer = fs->outer;
        fs->sd.spec.n_outer = 1;
    }
    struct design *d = &fs->res.design;
    d->n_design_runs = n_design_runs;
    d->n_outer_points = n_outer_points;
    d->n_runs = n_design_runs * n_outer_points;
    d->n_cols = n_keys + (outer ? 1 : 0);
    d->x = calloc(d->n_runs * d->n_cols, sizeof *d->x);
    d->outer = calloc(d->n_runs, sizeof *d->outer);
    fs->res.outcomes = calloc(d->n_runs, sizeof *fs->res.outcomes);
    size_t n_measures;
    const struct measure_def *table = measure_table(&n_measures);
    for (size_t k = 0; k < d->n_runs; k++) {
        d->outer[k] = k / n_design_runs;
        for (size_t i = 0; i < n_measures; i++) /* every measure absent */
            *(double *)(void *)((char *)&fs->res.outcomes[k].metrics + table[i].offset) = NAN;
    }
}

static void fake_free(struct fake_study *fs)
{
    free(fs->res.design.x);
    free(fs->res.design.outer);
    free(fs->res.outcomes);
}

static double *cell(struct fake_study *fs, size_t k, size_t j)
{
    return &fs->res.design.x[k * fs->res.design.n_cols + j];
}

static void fail_run(struct fake_study *fs, size_t k)
{
    fs->res.outcomes[k].status = TRANSIENT_SOLVER;
    snprintf(fs->res.outcomes[k].message, sizeof fs->res.outcomes[k].message,
             "CVODE failed (made up)");
    fs->res.n_failed++;
}

/* ---- Files ------------------------------------------------------------------- */

struct folder {
    char dir[256];
    int keep;
};

static void folder_clear(const struct folder *f)
{
    if (!f->keep)
        remove_scratch(f->dir, "/tmp/prv_test_studyfig_");
}

static int exists(const struct folder *f, const char *name)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", f->dir, name);
    return access(path, F_OK) == 0;
}

/* Renders the study's figures for the measures named, into f->dir. */
static int render(struct tally *t, const struct folder *f, const struct fake_study *fs,
                  const char *const *keys, size_t n)
{
    const struct measure_def *measures[8];
    for (size_t i = 0; i < n; i++)
        measures[i] = measure_find(keys[i]);
    char err[1024] = "";
    struct outset set;
    int rc = outset_open(&set, f->dir, err, sizeof err);
    struct casefig_out out = {&set, 0, 0};
    if (rc == 0) {
        rc = studyfig_write(&out, &fs->sd, &fs->res, measures, n, err, sizeof err);
        if (rc == 0)
            rc = outset_commit(&set, err, sizeof err);
        else
            outset_abort(&set);
    }
    CHECK(t, rc == 0, "%s: %s", fs->sd.name, err);
    return rc;
}

/* ---- The CSV of a figure: "panel","series",x,y ------------------------------------- */

enum { MAX_ROWS = 512 };

struct csv_rows {
    int n;
    int panel[MAX_ROWS];
    char series[MAX_ROWS][160];
    double x[MAX_ROWS], y[MAX_ROWS]; /* y NAN for an empty cell */
};

/* One quoted field at *p, quotes doubled inside; *p moves past it. */
static void quoted_field(const char **p, char *out, size_t outlen)
{
    size_t used = 0;
    const char *c = *p + 1;
    for (; *c && !(c[0] == '"' && c[1] != '"'); c++) {
        if (c[0] == '"')
            c++;
        if (used + 1 < outlen)
            out[used++] = *c;
    }
    out[used] = '\0';
    *p = *c ? c + 1 : c;
}

static double number_field(const char **p)
{
    if (**p == ',')
        (*p)++;
    char *end;
    double v = strtod(*p, &end);
    if (end == *p)
        v = NAN;
    *p = end;
    return v;
}

static int read_csv(struct tally *t, const struct folder *f, const char *name,
                    struct csv_rows *rows)
{
    char path[600], line[1024];
    snprintf(path, sizeof path, "%s/%s", f->dir, name);
    FILE *fp = fopen(path, "r");
    CHECK(t, fp != NULL, "%s missing", path);
    rows->n = 0;
    if (!fp)
        return -1;
    int header = 1;
    while (fgets(line, sizeof line, fp) && rows->n < MAX_ROWS) {
        if (header) {
            header = 0;
            continue;
        }
        const char *p = strchr(line, ',');
        if (!p)
            continue;
        rows->panel[rows->n] = atoi(line);
        p++;
        quoted_field(&p, rows->series[rows->n], sizeof rows->series[0]);
        rows->x[rows->n] = number_field(&p);
        rows->y[rows->n] = number_field(&p);
        rows->n++;
    }
    fclose(fp);
    return 0;
}

/* ---- Monte Carlo: histograms and scatter plots ------------------------------------ */

enum { MC_RUNS = 12, MC_POINTS = 2, MC_FAILED = 5, MC_ABSENT = MC_RUNS + 3 };

static double mc_h_mm(size_t i) { return 0.04 + 0.002 * (double)i; }
static double mc_v1_l(size_t i) { return 1.0 + 0.1 * (double)((i * 7) % MC_RUNS); }
static double mc_ts_ms(size_t i, size_t o)
{
    return 20 + 300 * (mc_h_mm(i) - 0.04) + 0.5 * mc_v1_l(i) + 5.0 * (double)o +
           0.3 * (double)((i * i) % 5);
}

/* Two keys, an outer key at two points; run MC_FAILED failed (with a
 * settling time it must not show) and run MC_ABSENT never settled. */
static void mc_study(struct fake_study *fs)
{
    const char *keys[2] = {"h", "V1"};
    fake_init(fs, "mc", DESIGN_MONTE_CARLO, keys, 2, "p_set", MC_RUNS, MC_POINTS);
    for (size_t k = 0; k < fs->res.design.n_runs; k++) {
        size_t i = k % MC_RUNS, o = k / MC_RUNS;
        *cell(fs, k, 0) = mc_h_mm(i) * 1e-3;
        *cell(fs, k, 1) = mc_v1_l(i) * 1e-3;
        *cell(fs, k, 2) = (100.0 + 50.0 * (double)o) * 1e5;
        struct metrics *m = &fs->res.outcomes[k].metrics;
        m->t_settle = mc_ts_ms(i, o) * 1e-3;
        m->p_settled = (100.0 + 50.0 * (double)o + 0.01 * (double)i) * 1e5;
    }
    fail_run(fs, MC_FAILED);
    fs->res.outcomes[MC_FAILED].metrics.t_settle = 0.999;
    fs->res.outcomes[MC_ABSENT].metrics.t_settle = NAN;
    char err[256];
    summary_cond_set(&fs->cond, "t_settle_ms", SUMMARY_LE, 30, err, sizeof err);
    fs->sd.conds = &fs->cond;
    fs->sd.n_conds = 1;
}

/* Is run k of the MC study in its figures of T_s? */
static int mc_kept(size_t k)
{
    return k != MC_FAILED && k != MC_ABSENT;
}

static void test_mc_files(struct tally *t, const struct folder *f)
{
    const char *names[] = {"mc-hist-t_settle_ms", "mc-scatter-t_settle_ms-h",
                           "mc-scatter-t_settle_ms-V1", "mc-hist-p_settled_bar",
                           "mc-scatter-p_settled_bar-h", "mc-hist-zeta", "mc-scatter-zeta-V1"};
    const char *ext[] = {"png", "svg", "csv"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        for (int e = 0; e < 3; e++) {
            char file[128];
            snprintf(file, sizeof file, "%s.%s", names[i], ext[e]);
            CHECK(t, exists(f, file), "%s not written", file);
        }
    CHECK(t, !exists(f, "mc-hist-t_settle_ms.pdf"), "a PDF without asking for one");
    CHECK(t, !exists(f, "mc-scatter-t_settle_ms-p_set.png"), "the outer key scattered");
    CHECK(t, !exists(f, "mc-t_settle_ms.png"), "a grid figure for a Monte Carlo study");
}

/* Each outline's counts add up to its outer point's runs with T_s, and
 * each bin holds the values between its edges. */
static void test_mc_histogram(struct tally *t, const struct folder *f)
{
    struct csv_rows rows;
    if (read_csv(t, f, "mc-hist-t_settle_ms.csv", &rows) != 0)
        return;
    const char *series[MC_POINTS] = {"pset = 100 bar: 11 runs", "pset = 150 bar: 11 runs"};
    for (size_t o = 0; o < MC_POINTS; o++) {
        double sum = 0, prev_x = NAN;
        int n = 0, first = -1;
        for (int r = 0; r < rows.n; r++) {
            if (strcmp(rows.series[r], series[o]) != 0)
                continue;
            if (first < 0)
                first = r;
            sum += rows.y[r];
            n++;
            /* row r + 1 holds the right edge of bin r (rows 1..n−2 are bins) */
            if (r > first && r + 1 < rows.n && !strcmp(rows.series[r + 1], series[o])) {
                size_t inside = 0;
                for (size_t i = 0; i < MC_RUNS; i++) {
                    double v = mc_ts_ms(i, o);
                    inside += mc_kept(o * MC_RUNS + i) && v >= rows.x[r] && v < rows.x[r + 1];
                }
                CHECK(t, (double)inside == rows.y[r], "%s: bin [%g, %g): %g, want %zu",
                      series[o], rows.x[r], rows.x[r + 1], rows.y[r], inside);
            }
            CHECK(t, !(rows.x[r] < prev_x), "%s: edges not rising at row %d", series[o], r);
            prev_x = rows.x[r];
        }
        CHECK(t, n >= 3, "%s: %d rows", series[o], n);
        CHECK(t, sum == 11.0, "%s: counts add up to %g, want 11", series[o], sum);
        CHECK(t, first >= 0 && rows.y[first] == 0 && rows.y[first + n - 1] == 0,
              "%s: outline not closed at 0", series[o]);
    }
    /* the same edges for both outer points */
    int same = rows.n % 2 == 0;
    for (int r = 0; same && r < rows.n / 2; r++)
        same = rows.x[r] == rows.x[r + rows.n / 2];
    CHECK(t, same, "outer points on different edges");
}

/* Pearson's r by its definition. */
static double pearson(const double *x, const double *y, size_t n)
{
    double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < n; i++)
        mx += x[i] / (double)n, my += y[i] / (double)n;
    for (size_t i = 0; i < n; i++) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxy / sqrt(sxx * syy);
}

/* The scatter of T_s against V1: the runs kept, with r in each label. */
static void test_mc_scatter(struct tally *t, const struct folder *f)
{
    struct csv_rows rows;
    if (read_csv(t, f, "mc-scatter-t_settle_ms-V1.csv", &rows) != 0)
        return;
    for (size_t o = 0; o < MC_POINTS; o++) {
        double x[MC_RUNS], y[MC_RUNS];
        size_t n = 0;
        for (size_t i = 0; i < MC_RUNS; i++)
            if (mc_kept(o * MC_RUNS + i)) {
                x[n] = mc_v1_l(i);
                y[n++] = mc_ts_ms(i, o);
            }
        char want[160];
        snprintf(want, sizeof want, "pset = %d bar: r = %.2f, n = %zu", 100 + 50 * (int)o,
                 pearson(x, y, n), n);
        size_t found = 0, matched = 0;
        for (int r = 0; r < rows.n; r++) {
            if (strcmp(rows.series[r], want) != 0)
                continue;
            found++;
            for (size_t i = 0; i < n; i++)
                matched += fabs(rows.x[r] - x[i]) < 1e-9 && fabs(rows.y[r] - y[i]) < 1e-9;
        }
        CHECK(t, found == n && matched == n, "series \"%s\": %zu rows, %zu matched, want %zu",
              want, found, matched, n);
    }
    /* the failed run's made-up 999 ms is nowhere */
    int garbage = 0;
    for (int r = 0; r < rows.n; r++)
        garbage += rows.y[r] > 900;
    CHECK(t, garbage == 0 && rows.n == 2 * (MC_RUNS - 1), "%d rows, %d from the failed run",
          rows.n, garbage);
}

/* No run has ζ: the figures are still written, empty. */
static void test_mc_absent(struct tally *t, const struct folder *f)
{
    struct csv_rows rows;
    if (read_csv(t, f, "mc-hist-zeta.csv", &rows) == 0)
        CHECK(t, rows.n == 0, "%d rows of ζ", rows.n);
    if (read_csv(t, f, "mc-scatter-zeta-h.csv", &rows) == 0)
        CHECK(t, rows.n == 0, "%d rows of ζ against h", rows.n);
}

/* The same study rendered again gives the same bytes. */
static void test_mc_again(struct tally *t, const struct folder *f, const struct fake_study *fs,
                          const char *const *measures, size_t n)
{
    struct folder again = {.keep = f->keep};
    snprintf(again.dir, sizeof again.dir, "%.200s-again", f->dir);
    if (render(t, &again, fs, measures, n) != 0)
        return;
    const char *names[] = {"mc-hist-t_settle_ms.csv", "mc-hist-t_settle_ms.svg",
                           "mc-scatter-t_settle_ms-h.svg", "mc-hist-t_settle_ms.png"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char pa[600], pb[600];
        snprintf(pa, sizeof pa, "%s/%s", f->dir, names[i]);
        snprintf(pb, sizeof pb, "%s/%s", again.dir, names[i]);
        size_t na = 0, nb = 0;
        char *a = slurp_file(pa, &na), *b = slurp_file(pb, &nb);
        CHECK(t, a && b && na > 0 && na == nb && memcmp(a, b, na) == 0,
              "%s differs between two renders", names[i]);
        free(a);
        free(b);
    }
    folder_clear(&again);
}

static void test_mc(struct tally *t, const struct folder *f)
{
    struct fake_study fs;
    mc_study(&fs);
    const char *measures[] = {"t_settle_ms", "p_settled_bar", "zeta"};
    if (render(t, f, &fs, measures, 3) == 0) {
        test_mc_files(t, f);
        test_mc_histogram(t, f);
        test_mc_scatter(t, f);
        test_mc_absent(t, f);
        test_mc_again(t, f, &fs, measures, 3);
    }
    fake_free(&fs);
}

/* Without outer keys the labels are the counts and r alone; a measure that
 * is the same in every run has no correlation. */
static void test_sobol_plain(struct tally *t, const struct folder *f)
{
    struct fake_study fs;
    const char *keys[1] = {"h"};
    enum { RUNS = 10 };
    fake_init(&fs, "sobol", DESIGN_SOBOL, keys, 1, NULL, RUNS, 1);
    for (size_t k = 0; k < RUNS; k++) {
        *cell(&fs, k, 0) = (0.04 + 0.002 * (double)k) * 1e-3;
        fs.res.outcomes[k].metrics.t_settle = (20.0 - 0.5 * (double)k) * 1e-3; /* falls with h */
        fs.res.outcomes[k].metrics.p_settled = 100e5;
    }
    const char *measures[] = {"t_settle_ms", "p_settled_bar"};
    struct csv_rows rows;
    if (render(t, f, &fs, measures, 2) != 0) {
        fake_free(&fs);
        return;
    }
    if (read_csv(t, f, "sobol-hist-t_settle_ms.csv", &rows) == 0)
        CHECK(t, rows.n > 2 && !strcmp(rows.series[0], "10 runs"), "hist series \"%s\"",
              rows.series[0]);
    if (read_csv(t, f, "sobol-scatter-t_settle_ms-h.csv", &rows) == 0)
        CHECK(t, rows.n == RUNS && !strcmp(rows.series[0], "r = \xE2\x88\x92" "1.00"),
              "scatter series \"%s\"", rows.series[0]);
    if (read_csv(t, f, "sobol-scatter-p_settled_bar-h.csv", &rows) == 0)
        CHECK(t, rows.n == RUNS && !strcmp(rows.series[0], "r undefined"),
              "constant: series \"%s\"", rows.series[0]);
    if (read_csv(t, f, "sobol-hist-p_settled_bar.csv", &rows) == 0)
        CHECK(t, rows.n == 3 && rows.y[1] == RUNS, "constant: %d rows, %g in the bin", rows.n,
              rows.y[1]);
    fake_free(&fs);
}

/* ---- Bins --------------------------------------------------------------------- */

static void bins_of(const double *v, const size_t *g, size_t n, size_t groups, double res,
                    struct studyfig_bins *b)
{
    char err[256];
    studyfig_bins(v, g, n, groups, res, b, err, sizeof err);
}

static void test_bins(struct tally *t)
{
    enum { N = 100 };
    double v[2 * N];
    size_t g[2 * N] = {0};
    struct studyfig_bins b;
    /* 0 .. 99: IQR 74.25 − 24.75 = 49.5, 2 · 49.5 / 100^(1/3) = 21.3 → 25 */
    for (int i = 0; i < N; i++)
        v[i] = i;
    bins_of(v, g, N, 1, 0.01, &b);
    CHECK(t, b.width == 25 && b.rule == 25 && b.lo == 0 && b.n == 4,
          "0..99: width %g from %g, %zu bins", b.width, b.lo, b.n);
    /* a second outer point twice as wide keeps the narrower width */
    for (int i = 0; i < N; i++)
        v[N + i] = 2.0 * i, g[N + i] = 1;
    bins_of(v, g, 2 * N, 2, 0.01, &b);
    CHECK(t, b.width == 25 && b.n == 8, "two points: width %g, %zu bins", b.width, b.n);
    /* absent values count for nothing */
    v[0] = NAN, v[N - 1] = NAN;
    bins_of(v, g, N, 1, 0.01, &b);
    CHECK(t, b.lo == 0 && b.n == 4, "with NAN: from %g, %zu bins", b.lo, b.n);
    /* IQR 0 (most values equal): (max − min)/√n = 10/10 → 1 */
    for (int i = 0; i < N; i++)
        v[i] = i == 0 ? 40.0 : i == N - 1 ? 50.0 : 45.0;
    bins_of(v, g, N, 1, 0.01, &b);
    CHECK(t, b.width == 1 && b.lo == 40 && b.n == 11, "IQR 0: width %g from %g, %zu bins",
          b.width, b.lo, b.n);
    /* finer than the solver resolves: the resolution, 0.01 */
    for (int i = 0; i < N; i++)
        v[i] = 30.0 + 1e-5 * i;
    bins_of(v, g, N, 1, 0.01, &b);
    CHECK(t, b.width == 0.01 && b.n == 1, "below resolution: width %g, %zu bins", b.width, b.n);
    /* a narrow point far from a wide one: the width rises to 100 bins or fewer;
     * 0.25 → ... → 10 gives 101 bins, 20 gives 51 */
    for (int i = 0; i < N; i++)
        v[i] = 0.01 * i, v[N + i] = 1000.0, g[N + i] = 1;
    bins_of(v, g, 2 * N, 2, 0.001, &b);
    CHECK(t, b.width == 20 && b.lo == 0 && b.n == 51 && b.rule == 0.25,
          "far apart: width %g (rule %g), %zu bins", b.width, b.rule, b.n);
    /* nothing to count */
    for (int i = 0; i < N; i++)
        v[i] = NAN;
    bins_of(v, g, N, 1, 0.01, &b);
    CHECK(t, b.n == 0, "no values: %zu bins", b.n);
}

/* ---- Grids ------------------------------------------------------------------------ */

enum { GRID_LEVELS = 3, GRID_POINTS = 3 };
static const double grid_h_mm[GRID_LEVELS] = {0.06, 0.04, 0.05}; /* as a case lists them */

static double grid_zeta(double h_mm, size_t o)
{
    return 0.1 + 4.0 * (h_mm - 0.04) + 0.05 * (double)o;
}

/* ζ against h at three set pressures; the run at h = 0.04 mm, 150 bar
 * failed. One line per outer point, its points sorted by h, a gap there. */
static void test_grid_outer(struct tally *t, const struct folder *f)
{
    struct fake_study fs;
    const char *keys[1] = {"h"};
    fake_init(&fs, "grid", DESIGN_GRID, keys, 1, "p_set", GRID_LEVELS, GRID_POINTS);
    fs.keys[0].levels = (struct design_levels){LEVELS_LIST, NULL, GRID_LEVELS, 0, 0};
    static const double p_set[GRID_POINTS] = {100, 150, 192};
    for (size_t k = 0; k < fs.res.design.n_runs; k++) {
        size_t i = k % GRID_LEVELS, o = k / GRID_LEVELS;
        *cell(&fs, k, 0) = grid_h_mm[i] * 1e-3;
        *cell(&fs, k, 1) = p_set[o] * 1e5;
        fs.res.outcomes[k].metrics.zeta = grid_zeta(grid_h_mm[i], o);
    }
    size_t failed = 1 * GRID_LEVELS + 1;
    fail_run(&fs, failed);
    const char *measures[] = {"zeta"};
    struct csv_rows rows;
    if (render(t, f, &fs, measures, 1) == 0 && read_csv(t, f, "grid-zeta.csv", &rows) == 0) {
        CHECK(t, exists(f, "grid-zeta.png") && exists(f, "grid-zeta.svg"), "grid figure missing");
        CHECK(t, !exists(f, "grid-hist-zeta.png"), "a histogram of a grid");
        CHECK(t, rows.n == GRID_POINTS * GRID_LEVELS, "%d rows", rows.n);
        static const double sorted[GRID_LEVELS] = {0.04, 0.05, 0.06};
        for (int r = 0; r < rows.n; r++) {
            size_t o = (size_t)r / GRID_LEVELS, i = (size_t)r % GRID_LEVELS;
            char want[64];
            snprintf(want, sizeof want, "pset = %g bar", p_set[o]);
            int gap = o == 1 && i == 0;
            CHECK(t, !strcmp(rows.series[r], want), "row %d: series \"%s\", want \"%s\"", r,
                  rows.series[r], want);
            CHECK(t, fabs(rows.x[r] - sorted[i]) < 1e-12, "row %d: h %g, want %g", r, rows.x[r],
                  sorted[i]);
            if (gap)
                CHECK(t, isnan(rows.y[r]), "row %d: the failed run drawn at %g", r, rows.y[r]);
            else
                CHECK(t, fabs(rows.y[r] - grid_zeta(sorted[i], o)) < 1e-12,
                      "row %d: zeta %g, want %g", r, rows.y[r], grid_zeta(sorted[i], o));
        }
    }
    fake_free(&fs);
}

/* Two grid keys, h (3 levels) and V1 (2 levels): ζ against h, one line
 * per V1, each through its three levels. With an outer key at two points,
 * one panel per outer point, the same lines in each. */
static void test_grid_two_keys(struct tally *t, const struct folder *f, int with_outer)
{
    struct fake_study fs;
    const char *keys[2] = {"h", "V1"};
    enum { V1_LEVELS = 2, N_LINE = GRID_LEVELS * V1_LEVELS };
    size_t points = with_outer ? 2 : 1;
    fake_init(&fs, with_outer ? "grid2o" : "grid2", DESIGN_GRID, keys, 2,
              with_outer ? "p_set" : NULL, N_LINE, points);
    fs.keys[0].levels = (struct design_levels){LEVELS_LIST, NULL, GRID_LEVELS, 0, 0};
    fs.keys[1].levels = (struct design_levels){LEVELS_LINEAR, NULL, V1_LEVELS, 1.5e-3, 2e-3};
    static const double v1_l[V1_LEVELS] = {1.5, 2.0};
    for (size_t k = 0; k < fs.res.design.n_runs; k++) {
        size_t o = k / N_LINE, i = (k % N_LINE) / V1_LEVELS, j = k % V1_LEVELS;
        *cell(&fs, k, 0) = grid_h_mm[i] * 1e-3; /* the last key fastest */
        *cell(&fs, k, 1) = v1_l[j] * 1e-3;
        if (with_outer)
            *cell(&fs, k, 2) = (100.0 + 50.0 * (double)o) * 1e5;
        fs.res.outcomes[k].metrics.zeta = grid_zeta(grid_h_mm[i], o) * v1_l[j];
    }
    const char *measures[] = {"zeta"};
    const char *csv = with_outer ? "grid2o-zeta.csv" : "grid2-zeta.csv";
    struct csv_rows rows;
    if (render(t, f, &fs, measures, 1) == 0 && read_csv(t, f, csv, &rows) == 0) {
        CHECK(t, rows.n == (int)(points * N_LINE), "%s: %d rows", csv, rows.n);
        for (int r = 0; r < rows.n; r++) {
            size_t o = (size_t)r / N_LINE, j = ((size_t)r % N_LINE) / GRID_LEVELS;
            double h = 0.04 + 0.01 * (double)(r % GRID_LEVELS);
            double zeta = grid_zeta(h, o) * v1_l[j];
            char want[64];
            if (with_outer)
                snprintf(want, sizeof want, "V1 = %g L, pset = %d bar", v1_l[j], 100 + 50 * (int)o);
            else
                snprintf(want, sizeof want, "V1 = %g L", v1_l[j]);
            CHECK(t, !strcmp(rows.series[r], want) && rows.panel[r] == (int)o + 1,
                  "%s row %d: panel %d, series \"%s\", want %zu, \"%s\"", csv, r, rows.panel[r],
                  rows.series[r], o + 1, want);
            CHECK(t, fabs(rows.x[r] - h) < 1e-12 && fabs(rows.y[r] - zeta) < 1e-12,
                  "%s row %d: (%g, %g), want (%g, %g)", csv, r, rows.x[r], rows.y[r], h, zeta);
        }
    }
    fake_free(&fs);
}

/* ---- A real study through prv study -------------------------------------------- */

enum { REAL_RUNS = 12, REAL_COLS = 40 };

/* The study table's rows: h, p_set and T_s (NAN when empty), and whether
 * the run was ok. The status is the last column; only it is quoted. */
struct study_table {
    int n;
    double h[2 * REAL_RUNS], p_set[2 * REAL_RUNS], ts[2 * REAL_RUNS];
    int ok[2 * REAL_RUNS];
};

static int column_of(char *header, const char *name)
{
    int col = 0;
    for (char *tok = strtok(header, ",\n"); tok; tok = strtok(NULL, ",\n"), col++)
        if (!strcmp(tok, name))
            return col;
    return -1;
}

static void read_table(const char *path, struct study_table *tb)
{
    char line[4096], header[4096];
    FILE *fp = fopen(path, "r");
    tb->n = 0;
    if (!fp || !fgets(header, sizeof header, fp)) {
        if (fp)
            fclose(fp);
        return;
    }
    char copy[4096];
    int col_h = column_of(strcpy(copy, header), "h [mm]");
    int col_p = column_of(strcpy(copy, header), "p_set [bar]");
    int col_t = column_of(strcpy(copy, header), "t_settle_ms");
    while (tb->n < 2 * REAL_RUNS && fgets(line, sizeof line, fp)) {
        const char *p = line;
        double v[REAL_COLS];
        int col = 0;
        for (; col < REAL_COLS && *p && *p != '"'; col++) {
            char *end;
            v[col] = strtod(p, &end);
            if (end == p)
                v[col] = NAN;
            p = strchr(end, ',');
            if (!p)
                break;
            p++;
        }
        tb->h[tb->n] = v[col_h], tb->p_set[tb->n] = v[col_p], tb->ts[tb->n] = v[col_t];
        tb->ok[tb->n] = strstr(line, ",ok\n") != NULL;
        tb->n++;
    }
    fclose(fp);
}

/* LHS over h at 100 and 400 bar, where no spring reaches the setting: the
 * figures of T_s say what the study table says. */
static void test_real_study(struct tally *t, const struct folder *f)
{
    char path[600], cwd[1024], text[2048], args[2048];
    snprintf(path, sizeof path, "%s/real.ini", f->dir);
    snprintf(text, sizeof text,
             "[study]\ncase = %s/cases/transient-100bar.ini\ndesign = lhs\nruns = %d\n"
             "seed = 3\nfigures = t_settle_ms\n[vary]\nh = uniform 0.03 mm 0.07 mm\n"
             "[grid]\np_set = 100 bar, 400 bar\n[spec]\nt_settle_ms <= 150 ms\n",
             getcwd(cwd, sizeof cwd) ? cwd : ".", REAL_RUNS);
    write_file(path, text);
    struct run_out out;
    snprintf(args, sizeof args, "study '%s' -o '%s' --figures '%s'", path, f->dir, f->dir);
    run_prv(args, &out);
    CHECK(t, out.exit_code == 2, "prv study: exit %d, want 2 (runs failed): %s", out.exit_code,
          out.text);
    struct study_table tb;
    snprintf(path, sizeof path, "%s/real.study.csv", f->dir);
    read_table(path, &tb);
    CHECK(t, tb.n == 2 * REAL_RUNS, "%d rows in %s", tb.n, path);
    const char *files[] = {"real-hist-t_settle_ms.png", "real-hist-t_settle_ms.svg",
                           "real-scatter-t_settle_ms-h.png", "real-scatter-t_settle_ms-h.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        CHECK(t, exists(f, files[i]), "%s not written", files[i]);
    struct csv_rows hist, scatter;
    if (tb.n != 2 * REAL_RUNS || read_csv(t, f, "real-hist-t_settle_ms.csv", &hist) != 0 ||
        read_csv(t, f, "real-scatter-t_settle_ms-h.csv", &scatter) != 0)
        return;
    int with_ts[2] = {0, 0}, matched = 0;
    for (int k = 0; k < tb.n; k++) {
        int o = tb.p_set[k] > 200;
        if (!tb.ok[k] || isnan(tb.ts[k]))
            continue;
        with_ts[o]++;
        for (int r = 0; r < scatter.n; r++)
            matched += fabs(scatter.x[r] - tb.h[k]) <= 1e-8 * tb.h[k] &&
                       fabs(scatter.y[r] - tb.ts[k]) <= 1e-8 * tb.ts[k];
    }
    double counted[2] = {0, 0};
    for (int r = 0; r < hist.n; r++)
        counted[strstr(hist.series[r], "400 bar") != NULL] += hist.y[r];
    CHECK(t, with_ts[0] == REAL_RUNS && with_ts[1] == 0, "runs with T_s: %d at 100 bar, %d at 400",
          with_ts[0], with_ts[1]);
    CHECK(t, counted[0] == with_ts[0] && counted[1] == 0, "histogram counts %g and %g, table %d, %d",
          counted[0], counted[1], with_ts[0], with_ts[1]);
    CHECK(t, scatter.n == with_ts[0] && matched == with_ts[0],
          "scatter: %d rows, %d of the table's %d points", scatter.n, matched, with_ts[0]);
}

int main(void)
{
    struct tally t = {0, 0};
    struct folder f = {.keep = 0};
    const char *keep = getenv("PRV_STUDYFIG_DIR");
    if (keep && *keep) {
        snprintf(f.dir, sizeof f.dir, "%s", keep);
        f.keep = 1;
    } else {
        snprintf(f.dir, sizeof f.dir, "/tmp/prv_test_studyfig_XXXXXX");
        if (!mkdtemp(f.dir)) {
            perror("mkdtemp");
            return 1;
        }
    }
    test_bins(&t);
    test_mc(&t, &f);
    test_sobol_plain(&t, &f);
    test_grid_outer(&t, &f);
    test_grid_two_keys(&t, &f, 0);
    test_grid_two_keys(&t, &f, 1);
    test_real_study(&t, &f);
    folder_clear(&f);
    return tally_report(&t, "study_figures");
}
