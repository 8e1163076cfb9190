/* test_measures.c — the step-response measures are read off the solver's
 * solution, not off the output grid
 * (docs/model.md §Step-response measures):
 *   - on a second-order step response fed in as exact Taylor polynomials,
 *     the measures are the textbook values worked by hand;
 *   - the 100 bar transient gives the same measures at every dt_out and
 *     agrees with a run at rtol 1e-11;
 *   - an input breakpoint on any time runs; the CSV grid is exact;
 *   - memory stays bounded, and the second pass of a long run gives the
 *     settling time of the first. */
#define _DEFAULT_SOURCE /* wait4 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_rng.h>

#include "analysis/measures.h"
#include "analysis/transient.h"
#include "harness.h"
#include "load.h"
#include "shell.h"
#include "util/prv_math.h"

#define CASE_100 "cases/transient-100bar.ini"

/* ---- A second-order step response, by hand ---------------------------------- */

/* f(t) = A (1 − e^{−σt}(cos ωt + (σ/ω) sin ωt)) = A (1 − Re[c e^{λt}]) with
 * λ = −σ + iω, c = 1 − iσ/ω; its k-th derivative is −A Re[c λ^k e^{λt}]. */
struct second_order {
    double A, sigma, omega;
};

static double so_derivative(const struct second_order *so, int k, double t)
{
    double complex lambda = -so->sigma + I * so->omega, c = 1.0 - I * so->sigma / so->omega;
    double complex v = c * cpow(lambda, k) * cexp(lambda * t);
    return (k == 0 ? so->A : 0.0) - so->A * creal(v);
}

/* Steps of length h from 0 to t_end, each the order-5 Taylor polynomial of f
 * about its end, for p1 and y alike. */
static void feed_second_order(const struct second_order *so, double h, double t_end,
                              struct metrics_acc *acc)
{
    struct sim_sink sink;
    metrics_acc_sink(acc, &sink);
    char err[128];
    for (double t_lo = 0.0; t_lo < t_end - 1e-12; t_lo += h) {
        struct sim_step st = {.t_lo = t_lo, .t_hi = fmin(t_lo + h, t_end),
                              .order = SIM_MAX_ORDER};
        st.t_n = st.t_hi;
        double factorial = 1.0;
        for (int k = 0; k <= SIM_MAX_ORDER; k++) {
            if (k > 0)
                factorial *= k;
            double ck = so_derivative(so, k, st.t_n) / factorial;
            st.c[k][S_P1] = ck;
            st.c[k][S_Y] = ck * 1e-9; /* the opening in metres: A nm */
        }
        sink.step(sink.ctx, &st, err, sizeof err);
    }
}

/* The last time |f − A| > 2 % of A, by bisection on f itself. */
static double so_settling(const struct second_order *so, double t_end)
{
    double band = 0.02 * so->A, t_last = 0.0, dt = 1e-5;
    for (double t = 0.0; t < t_end; t += dt)
        if (fabs(so_derivative(so, 0, t) - so->A) > band)
            t_last = t;
    double lo = t_last, hi = t_last + dt;
    for (int i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        if (fabs(so_derivative(so, 0, mid) - so->A) > band)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void test_second_order(struct tally *t)
{
    const double zeta = 0.2, omega_n = 2 * PRV_PI * 60.0, t_end = 0.5;
    struct second_order so = {100e5, zeta * omega_n, omega_n * sqrt(1 - zeta * zeta)};
    struct metrics_acc *acc = metrics_acc_new(t_end, S_Y);
    feed_second_order(&so, 1e-4, t_end, acc);
    struct sim_result res;
    sim_result_init(&res);
    struct metrics m;
    metrics_acc_finish(acc, &res, &m);
    double t_peak = PRV_PI / so.omega;                     /* first peak */
    double overshoot = exp(-zeta * PRV_PI / sqrt(1 - zeta * zeta));
    CHECK_NEAR(t, m.p_settled, so.A, 1e-6, "settled value (Pa)");
    CHECK_NEAR(t, m.t_peak, t_peak, 1e-9, "T1 = π/ω_d (s)");
    CHECK_NEAR(t, m.overshoot / so.A, overshoot, 1e-9, "P1/Po = exp(−ζπ/√(1−ζ²))");
    CHECK_NEAR(t, m.period, 2 * t_peak, 1e-9, "Td = 2π/ω_d (s)");
    CHECK_NEAR(t, m.amplitude_ratio, overshoot * overshoot, 1e-9, "rd = e^(−2ζπ/√(1−ζ²))");
    CHECK_NEAR(t, m.zeta, zeta, 1e-9, "ζ from the log decrement");
    CHECK_NEAR(t, m.t_settle, so_settling(&so, t_end), 1e-9, "Ts: the last exit from ±2 %");
    CHECK(t, m.ripple_late < 1e-6 * so.A, "no ripple after 0.2 s: %g Pa", m.ripple_late);
    metrics_acc_free(acc);
}

/* ---- The 100 bar transient --------------------------------------------------- */

static int run_with(struct tally *t, const char *const *sets, int n_sets, struct metrics *m,
                    struct sim_stats *st)
{
    struct case_def *cd = load_case(t, CASE_100, sets, n_sets);
    if (!cd)
        return -1;
    struct transient tr;
    char err[1024];
    enum transient_status rc = transient_run(&cd->params, cd->name, NULL, &tr, err, sizeof err);
    CHECK(t, rc == TRANSIENT_OK, "%s", err);
    *m = tr.metrics;
    if (st)
        *st = tr.sim.stats;
    transient_free(&tr);
    unload(cd);
    return rc == TRANSIENT_OK ? 0 : -1;
}

/* The table, rerun: the same measures in every row. */
static void test_grid_free(struct tally *t)
{
    static const char *const spacings[] = {"dt_out=0.01ms", "dt_out=0.1ms", "dt_out=1ms",
                                           "dt_out=10ms"};
    struct metrics ref, m;
    if (run_with(t, &spacings[1], 1, &ref, NULL) != 0)
        return;
    for (int i = 0; i < 4; i++) {
        if (run_with(t, &spacings[i], 1, &m, NULL) != 0)
            continue;
        CHECK_NEAR(t, m.t_peak * 1e3, ref.t_peak * 1e3, 0.05, spacings[i]);
        CHECK_NEAR(t, m.period * 1e3, ref.period * 1e3, 0.05, spacings[i]);
        CHECK_NEAR(t, m.t_settle * 1e3, ref.t_settle * 1e3, 0.05, spacings[i]);
        CHECK_NEAR(t, m.overshoot * 1e-5, ref.overshoot * 1e-5, 2e-3, spacings[i]);
        CHECK_NEAR(t, m.zeta, ref.zeta, 2e-3, spacings[i]);
    }
}

/* Against rtol 1e-11 (absolute tolerances scaled with it). */
static void test_converged(struct tally *t)
{
    static const char *const tight[] = {"rtol=1e-11", "atol_p=1e-4Pa", "atol_x=1e-14m",
                                        "atol_v=1e-11m/s"};
    struct metrics def, ref;
    struct sim_stats st_def, st_ref;
    if (run_with(t, NULL, 0, &def, &st_def) != 0 || run_with(t, tight, 4, &ref, &st_ref) != 0)
        return;
    CHECK(t, st_ref.steps > 2 * st_def.steps, "the reference takes more steps: %ld vs %ld",
          st_ref.steps, st_def.steps);
    CHECK_NEAR(t, def.t_peak * 1e3, ref.t_peak * 1e3, 0.05, "T1 [ms] against rtol 1e-11");
    CHECK_NEAR(t, def.period * 1e3, ref.period * 1e3, 0.05, "Td [ms] against rtol 1e-11");
    /* Ts is a discontinuous measure: a swing of y that grazes a band edge
     * after the last exit moves it by half a period when it crosses. It must
     * converge, unless its margin says that such a swing decides it. */
    const struct measure_def *margin = measure_find("settle_margin_mm");
    double resolution_mm = measure_resolution(margin);
    int grazing = def.settle_margin * 1e3 < resolution_mm;
    CHECK(t, fabs(def.t_settle - ref.t_settle) * 1e3 <= 0.05 || grazing,
          "Ts %.4f ms against %.4f ms at rtol 1e-11 (margin %.3g mm)", def.t_settle * 1e3,
          ref.t_settle * 1e3, def.settle_margin * 1e3);
    if (grazing)
        printf("  Ts is ill-conditioned here: y stays %.2g mm inside its band after "
               "%.2f ms (resolution %.0e mm); at rtol 1e-11 Ts = %.2f ms\n",
               def.settle_margin * 1e3, def.t_settle * 1e3, resolution_mm, ref.t_settle * 1e3);
    CHECK_NEAR(t, def.overshoot * 1e-5, ref.overshoot * 1e-5, 2e-3, "P1 [bar] against rtol 1e-11");
    CHECK_NEAR(t, def.p_crack_pilot * 1e-5, ref.p_crack_pilot * 1e-5, 2e-3, "pilot cracking [bar]");
    CHECK_NEAR(t, def.p_crack_main * 1e-5, ref.p_crack_main * 1e-5, 2e-3, "main cracking [bar]");
}

/* A step or ramp at every whole millisecond, a table with a breakpoint at
 * each of them, and 50 random breakpoint times: every run completes. */
static void test_breakpoints(struct tally *t)
{
    int failed = 0;
    char a[64], b[64];
    for (int ms = 1; ms <= 100; ms++) {
        struct metrics m;
        snprintf(a, sizeof a, "t_step=%dms", ms);
        const char *step[] = {a};
        failed += run_with(t, step, 1, &m, NULL) != 0;
        snprintf(b, sizeof b, "t_ramp=%dms", ms);
        const char *ramp[] = {"profile=ramp", b};
        failed += run_with(t, ramp, 2, &m, NULL) != 0;
    }
    CHECK(t, failed == 0, "%d of 200 step and ramp times failed", failed);

    /* Tables of ten points each, 1..10 ms up to 91..100 ms. */
    failed = 0;
    for (int part = 0; part < 10; part++) {
        char table[512] = "table=";
        for (int ms = 1 + 10 * part; ms <= 10 + 10 * part; ms++) {
            size_t n = strlen(table);
            snprintf(table + n, sizeof table - n, "%s%d ms %.3g L/min", ms > 1 + 10 * part ? ";" : "",
                     ms, 9.24 * (ms % 7 + 1) / 7.0);
        }
        const char *sets[] = {"profile=table", table};
        struct metrics m;
        failed += run_with(t, sets, 2, &m, NULL) != 0;
    }
    CHECK(t, failed == 0, "%d of 10 tables with a breakpoint every ms failed", failed);

    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    failed = 0;
    for (int i = 0; i < 50; i++) {
        snprintf(a, sizeof a, "t_step=%.17gs", gsl_rng_uniform(rng) * 0.1);
        const char *step[] = {a};
        struct metrics m;
        failed += run_with(t, step, 1, &m, NULL) != 0;
    }
    gsl_rng_free(rng);
    CHECK(t, failed == 0, "%d of 50 random step times failed", failed);
}

/* ---- Through bin/prv ------------------------------------------------------------ */

/* Runs bin/prv with ARGS (argv, NULL-terminated); the child's exit code and
 * its peak resident memory in kB. */
static int run_child(char *const argv[], long *max_rss_kb)
{
    fflush(stdout); /* the child must not print this test's buffered lines again */
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(127);
        execv(argv[0], argv);
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    if (pid < 0 || wait4(pid, &status, 0, &ru) < 0)
        return -1;
    *max_rss_kb = ru.ru_maxrss;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* One row per multiple of dt_out from 0 to t_end, t_k = k·dt_out to 1e-12 s;
 * events apart in NAME.events.csv. */
static void test_csv_grid(struct tally *t, const char *dir)
{
    char out[512], path[600];
    snprintf(out, sizeof out, "%s/grid", dir);
    char *argv[] = {(char *)prv_bin(), "run", CASE_100, "-o", out, "--set", "dt_out=0.3ms",
                    NULL};
    long rss;
    CHECK(t, run_child(argv, &rss) == 0, "prv run with dt_out = 0.3 ms");
    snprintf(path, sizeof path, "%s/transient-100bar.csv", out);
    FILE *fp = fopen(path, "r");
    CHECK(t, fp != NULL, "%s", path);
    if (!fp)
        return;
    char line[4096];
    long rows = 0, off_grid = 0;
    CHECK(t, fgets(line, sizeof line, fp) && !strncmp(line, "t [s],p1 [bar]", 14), "header");
    while (fgets(line, sizeof line, fp)) {
        double tk = strtod(line, NULL);
        off_grid += fabs(tk - rows * 0.3e-3) > 1e-12;
        rows++;
    }
    fclose(fp);
    CHECK(t, rows == (long)floor(0.5 / 0.3e-3) + 1, "%ld rows, want %ld", rows,
          (long)floor(0.5 / 0.3e-3) + 1);
    CHECK(t, off_grid == 0, "%ld rows off the grid k·dt_out", off_grid);
    snprintf(path, sizeof path, "%s/transient-100bar.events.csv", out);
    fp = fopen(path, "r");
    CHECK(t, fp != NULL, "%s", path);
    if (!fp)
        return;
    int lift_offs = 0;
    CHECK(t, fgets(line, sizeof line, fp) && !strncmp(line, "t [s],event,poppet,", 19),
          "events header: %s", line);
    while (fgets(line, sizeof line, fp))
        lift_offs += strstr(line, ",lift-off,") != NULL;
    fclose(fp);
    CHECK(t, lift_offs == 2, "both poppets lift off once: %d", lift_offs);
}

/* A 1000 s run stays far below 100 MB resident, and needs no more memory
 * than a 1 s run (compared, so that a sanitizer's own memory cancels). */
static void test_memory(struct tally *t, const char *dir)
{
    char out[512];
    snprintf(out, sizeof out, "%s/long", dir);
    char *long_run[] = {(char *)prv_bin(), "run", CASE_100, "-o", out, "--set",
                        "t_end=1000000ms", "--set", "dt_out=100ms", NULL};
    char *short_run[] = {(char *)prv_bin(), "run", CASE_100, "-o", out, "--set",
                         "t_end=1000ms", "--set", "dt_out=100ms", NULL};
    long long_kb = 0, short_kb = 0;
    CHECK(t, run_child(long_run, &long_kb) == 0, "prv run to t_end = 1e6 ms");
    CHECK(t, run_child(short_run, &short_kb) == 0, "prv run to t_end = 1e3 ms");
    CHECK(t, long_kb > 0 && long_kb - short_kb < 20 * 1024,
          "1000 s: %ld kB, 1 s: %ld kB resident at the most", long_kb, short_kb);
    printf("  t_end = 1e6 ms: peak resident memory %.1f MB (1e3 ms: %.1f MB)\n",
           long_kb / 1024.0, short_kb / 1024.0);
}

/* A run that keeps only 40 step polynomials: the second pass finds the
 * settling time the full first pass finds, to the bit (CVODE repeats
 * itself exactly). */
static void test_second_pass(struct tally *t)
{
    struct case_def *cd = load_case(t, CASE_100, NULL, 0);
    if (!cd)
        return;
    struct transient full, few;
    char err[1024];
    struct transient_opts opts = {.records_kept = 40};
    CHECK(t, transient_run(&cd->params, cd->name, NULL, &full, err, sizeof err) == TRANSIENT_OK,
          "%s", err);
    CHECK(t, transient_run(&cd->params, cd->name, &opts, &few, err, sizeof err) == TRANSIENT_OK,
          "%s", err);
    CHECK(t, full.sim.stats.steps > 200, "a run of %ld steps", full.sim.stats.steps);
    CHECK(t, few.metrics.t_settle == full.metrics.t_settle,
          "settling time from the second pass %.17g s, first %.17g s", few.metrics.t_settle,
          full.metrics.t_settle);
    transient_free(&full);
    transient_free(&few);
    unload(cd);
}

/* The measure table: keys unique, every SI field named once. */
static void test_table(struct tally *t)
{
    size_t n;
    const struct measure_def *defs = measure_table(&n);
    int dup = 0, missing_unit = 0;
    for (size_t i = 0; i < n; i++) {
        for (size_t j = i + 1; j < n; j++)
            dup += !strcmp(defs[i].key, defs[j].key) || defs[i].offset == defs[j].offset;
        missing_unit += defs[i].kind != UK_NONE && units_factor(defs[i].kind, defs[i].unit) == 0;
        CHECK(t, measure_find(defs[i].key) == &defs[i], "find %s", defs[i].key);
    }
    CHECK(t, dup == 0, "%d duplicate keys or fields", dup);
    CHECK(t, missing_unit == 0, "%d measures with a unit the units module does not know",
          missing_unit);
    const struct measure_def *ts = measure_find("t_settle_ms");
    struct metrics m;
    metrics_clear(&m);
    m.t_settle = 0.1161;
    CHECK(t, ts && fabs(measure_display(ts, &m) - 116.1) < 1e-9, "0.1161 s shows as 116.1 ms");
}

int main(void)
{
    struct tally t = {0};
    gsl_set_error_handler_off();
    test_second_order(&t);
    test_table(&t);
    test_grid_free(&t);
    test_converged(&t);
    test_breakpoints(&t);
    test_second_pass(&t);
    char dir[] = "/tmp/prv-measures-XXXXXX";
    if (mkdtemp(dir)) {
        test_csv_grid(&t, dir);
        test_memory(&t, dir);
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        CHECK(&t, system(cmd) == 0, "cleanup");
    }
    return tally_report(&t, "measures");
}
