/* test_stability.c — the eigen routine on known systems, the paper valve's
 * steady state as a rest point of the model, the structural zeros, and the
 * stability verdict against the time domain: an operating point the
 * eigenvalues call unstable rings on in its transient, a stable one of the
 * same valve settles; and the pilot chatter case the report describes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "analysis/datasheet.h"
#include "analysis/stability.h"
#include "harness.h"
#include "load.h"

#define PAPER "cases/valves/paper.ini"


/* ẍ + 2ζω ẋ + ω² x = 0 has λ = −ζω ± iω√(1 − ζ²); a triangular matrix has
 * its diagonal as eigenvalues. */
static void test_known_eigenvalues(struct tally *t)
{
    double w = 10.0, zeta = 0.1;
    double a[4] = {0, 1, -w * w, -2 * zeta * w};
    double re[2], im[2];
    char err[256];
    CHECK(t, stability_eigenvalues(a, 2, re, im, err, sizeof err) == 0, "%s", err);
    CHECK_NEAR(t, re[0], -zeta * w, 1e-12, "Re λ1");
    CHECK_NEAR(t, re[1], -zeta * w, 1e-12, "Re λ2");
    CHECK_NEAR(t, fabs(im[0]), w * sqrt(1 - zeta * zeta), 1e-12, "|Im λ1|");
    CHECK_NEAR(t, im[0] + im[1], 0.0, 1e-12, "a conjugate pair");
    CHECK(t, a[0] == 0 && a[1] == 1, "the input matrix is left as it was");

    double tri[9] = {-3, 5, 7, 0, 2, -1, 0, 0, -0.5};
    double r3[3], i3[3], want[3] = {-3, 2, -0.5};
    CHECK(t, stability_eigenvalues(tri, 3, r3, i3, err, sizeof err) == 0, "%s", err);
    for (int k = 0; k < 3; k++) {
        int found = 0;
        for (int j = 0; j < 3; j++)
            found |= fabs(r3[j] - want[k]) < 1e-12 && fabs(i3[j]) < 1e-12;
        CHECK(t, found, "eigenvalue %g of the triangular matrix", want[k]);
    }
}

/* The model at the steady state of the paper valve's 100 bar setting (its
 * valve file: p_set = 100 bar at 9.24 L/min): every derivative ≈ 0. */
static void test_steady_is_rest(struct tally *t, const struct case_def *cd)
{
    const struct case_params *cp = &cd->params;
    double Q = 9.24 / 6e4, x0, s[VALVE_NSTATE], ds[VALVE_NSTATE];
    char err[512];
    CHECK(t, steady_resolve_x0(&cp->valve, cp->solver.dp_t, Q, &x0, err, sizeof err) == 0,
          "%s", err);
    struct valve_model vm;
    valve_init(&vm, &cp->valve, x0, cp->solver.dp_t);
    struct steady_point pt;
    CHECK(t, steady_solve(&vm, Q, &pt, err, sizeof err) == 0, "%s", err);
    CHECK_NEAR(t, pt.p1 * 1e-5, 100.0, 1e-6, "settled p1 [bar]");
    steady_state_vector(&pt, s);
    struct valve_modes free_modes = {POPPET_FREE, POPPET_FREE};
    CHECK(t, stability_modes(&vm, &pt).main == POPPET_FREE &&
             stability_modes(&vm, &pt).pilot == POPPET_FREE, "both poppets open at 100 bar");
    valve_rhs(&vm, &free_modes, Q, s, ds);
    /* Pressure rates as a flow imbalance (V/β dp/dt) against Q; accelerations
     * as a force (m dv/dt) against the spring force. */
    const double V[] = {cp->valve.V1, cp->valve.V2, cp->valve.Vsc, cp->valve.V3, cp->valve.Vdc};
    for (int i = S_P1; i <= S_PDC; i++)
        CHECK(t, fabs(ds[i] * V[i] / cp->valve.beta) < 1e-9 * Q,
              "state %d: dp/dt = %.3g Pa/s", i, ds[i]);
    CHECK(t, ds[S_Y] == 0.0 && ds[S_X] == 0.0, "velocities zero");
    double F_main = cp->valve.k_m * (cp->valve.y0 + pt.y), F_pilot = cp->valve.k_p * (x0 + pt.x);
    CHECK(t, fabs(ds[S_VY] * cp->valve.m_m) < 1e-9 * F_main, "main: m ÿ = %.3g N",
          ds[S_VY] * cp->valve.m_m);
    CHECK(t, fabs(ds[S_VX] * cp->valve.m_p) < 1e-9 * F_pilot, "pilot: m ẍ = %.3g N",
          ds[S_VX] * cp->valve.m_p);

    struct stability st;
    CHECK(t, stability_at(&vm, &pt, &st, err, sizeof err) == 0, "%s", err);
    CHECK(t, st.n_modes == VALVE_NSTATE, "all nine states active: %d", st.n_modes);
    CHECK(t, !st.chatter && st.zeta > 0.0 && st.max_real < 0.0,
          "paper valve stable at 100 bar: ζ %.4g, max Re %.4g", st.zeta, st.max_real);
}

/* Below the main stage's cracking flow the main poppet is seated: its two
 * states are dropped (exact zeros), seven modes remain; without a spool the
 * DC chamber's state goes too. */
static void test_structural_zeros(struct tally *t, const struct case_def *cd)
{
    const struct valve_params *p = &cd->params.valve;
    struct valve_model vm;
    valve_init(&vm, p, 0.0, cd->params.solver.dp_t);
    valve_init(&vm, p, 100e5 * vm.A_p / p->k_p, cd->params.solver.dp_t);
    struct stability st;
    char err[512];
    CHECK(t, stability_at_flow(&vm, 0.05 / 6e4, &st, err, sizeof err) == 0, "%s", err);
    CHECK(t, st.modes.main == POPPET_SEATED && st.n_modes == 7,
          "seated main poppet: %d modes", st.n_modes);
    for (int i = 0; i < st.n_modes; i++)
        CHECK(t, hypot(st.re[i], st.im[i]) > 1e-3, "no zero eigenvalue left: %g%+gi",
              st.re[i], st.im[i]);
    struct valve_params no_spool = *p;
    no_spool.variant = VARIANT_NO_SPOOL;
    valve_init(&vm, &no_spool, 100e5 * vm.A_p / p->k_p, cd->params.solver.dp_t);
    CHECK(t, stability_at_flow(&vm, 30.0 / 6e4, &st, err, sizeof err) == 0, "%s", err);
    CHECK(t, st.n_modes == 8, "no spool, both open: %d modes", st.n_modes);
}

/* Largest minus smallest of column c over rows [from, to). */
static double swing(const struct trace *tr, enum trace_col c, size_t from, size_t to)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = from; i < to; i++) {
        lo = fmin(lo, tr->col[c][i]);
        hi = fmax(hi, tr->col[c][i]);
    }
    return hi - lo;
}

/* The step to Q at setting p_set of valve cd, long enough and finely
 * sampled enough to see a 1.5 kHz ring. */
static int step_run(struct tally *t, const struct case_def *cd, double p_set, double Q,
                    struct transient *tr)
{
    struct case_def *step = malloc(sizeof *step);
    char err[1024];
    *step = *cd;
    datasheet_step_params(&cd->params, p_set, Q, &step->params);
    step->params.solver.t_end = 0.4;
    step->params.solver.dt_out = 2e-5;
    int rc = run_traced(step, tr, err, sizeof err);
    CHECK(t, rc == TRANSIENT_OK, "%s", err);
    free(step);
    return rc;
}

/* The paper valve without viscous damping on its poppets (b_m = b_p = 0):
 * at 60 L/min the eigenvalues call 250 bar unstable and 50 bar stable (the
 * pilot's 1.8 kHz mode loses its damping near 115 bar). */
static void test_verdict_matches_transient(struct tally *t, const struct case_def *paper)
{
    struct case_def *cd = malloc(sizeof *cd);
    *cd = *paper;
    cd->params.valve.b_m = 0.0;
    cd->params.valve.b_p = 0.0;
    double Q = 60.0 / 6e4;
    const double settings[2] = {250e5, 50e5};
    for (int k = 0; k < 2; k++) {
        int unstable = k == 0;
        struct valve_model vm;
        struct stability st;
        char err[512];
        valve_init(&vm, &cd->params.valve, 0.0, cd->params.solver.dp_t);
        valve_init(&vm, &cd->params.valve, settings[k] * vm.A_p / vm.p.k_p,
                   cd->params.solver.dp_t);
        CHECK(t, stability_at_flow(&vm, Q, &st, err, sizeof err) == 0, "%s", err);
        CHECK(t, st.chatter == unstable && (st.zeta <= 0.0) == unstable,
              "%.0f bar: ζ = %.4g, chatter %d", settings[k] * 1e-5, st.zeta, st.chatter);
        struct transient tr;
        if (step_run(t, cd, settings[k], Q, &tr) != TRANSIENT_OK) {
            transient_free(&tr);
            continue;
        }
        const struct trace *tc = &tr.trace;
        size_t n = tc->n;
        double late = swing(tc, TR_Y, n * 4 / 5, n), before = swing(tc, TR_Y, n * 3 / 5, n * 4 / 5);
        if (unstable) {
            /* A ring that does not decay: the last fifth swings as far as the
             * fifth before it (a decaying mode with ζ > 0 would lose e^-ζω·80ms). */
            CHECK(t, late >= 0.9 * before && late > 0.01 * tr.metrics.y_settled,
                  "250 bar rings on: y swings %.4g mm, before %.4g mm", late * 1e3, before * 1e3);
            CHECK(t, isnan(tr.metrics.t_settle), "250 bar never settles (Ts %.4g s)",
                  tr.metrics.t_settle);
        } else {
            CHECK(t, isfinite(tr.metrics.t_settle), "50 bar settles");
            CHECK(t, late < 1e-3 * tr.metrics.y_settled, "50 bar is still: y swings %.3g mm",
                  late * 1e3);
        }
        transient_free(&tr);
    }
    free(cd);
}

/* The two damping ratios of a run, ζ from the decrement of p1 and ζ_lin
 * from the eigenvalues at its final state, agree within 10 % wherever they
 * describe one mode: where p1 rings at the frequency of the least-damped
 * mode (1/T_d within 20 % of f_lin). Over the spool regime (the clearance
 * against the pilot damping, cases/studies/spool-regime.ini) that is the
 * main stage's mode; where the pilot's near 1.4 kHz is the least damped,
 * p1 does not ring in it and the two measure different modes. */
static void test_decrement_against_eigenvalues(struct tally *t)
{
    static const char *const b_p[] = {"b_p=160N.s/m", "b_p=50N.s/m", "b_p=16N.s/m"};
    static const char *const h[] = {"h=0.03mm", "h=0.05mm", "h=0.08mm"};
    int same_mode = 0, other_mode = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            const char *sets[] = {b_p[i], h[j]};
            struct case_def *cd = load_case(t, "cases/transient-100bar.ini", sets, 2);
            if (!cd)
                continue;
            struct transient tr;
            char err[1024];
            enum transient_status st = transient_run(&cd->params, cd->name, NULL, &tr, err,
                                                     sizeof err);
            CHECK(t, st == TRANSIENT_OK, "%s %s: %s", b_p[i], h[j], err);
            const struct metrics *m = &tr.metrics;
            if (st == TRANSIENT_OK && isfinite(m->zeta) && isfinite(m->zeta_lin)) {
                double f_ring = 1.0 / m->period;
                if (fabs(f_ring - m->f_lin) < 0.2 * m->f_lin) {
                    same_mode++;
                    CHECK(t, fabs(m->zeta - m->zeta_lin) <= 0.1 * m->zeta_lin,
                          "%s %s: ζ %.4f from the decrement, %.4f from the eigenvalues",
                          b_p[i], h[j], m->zeta, m->zeta_lin);
                } else {
                    other_mode++;
                    CHECK(t, m->f_lin > 10 * f_ring, "%s %s: the other mode is the pilot's: "
                          "%.0f Hz against p1's %.0f Hz", b_p[i], h[j], m->f_lin, f_ring);
                }
            }
            transient_free(&tr);
            unload(cd);
        }
    CHECK(t, same_mode >= 5 && other_mode >= 1,
          "both regimes seen: %d runs on one mode, %d on the pilot's", same_mode, other_mode);
}

/* The pilot's seat strikes of a run, counted by an event sink. */
struct strikes {
    long n;
    double t_first, t_last; /* s, of those after t_from */
    double t_from;
    long n_late;
};

static int count_strike(void *ctx, const struct sim_event *ev, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    struct strikes *s = ctx;
    if (ev->poppet != 1 || ev->kind != EV_SEAT)
        return 0;
    s->n++;
    if (ev->t >= s->t_from) {
        if (s->n_late++ == 0)
            s->t_first = ev->t;
        s->t_last = ev->t;
    }
    return 0;
}

/* cases/pilot-chatter-192bar.ini, as the report describes it: ζ_lin < 0 at
 * the final operating point; the pilot strikes its seat again and again,
 * at about the frequency of that mode, to the end of the run; nearly every
 * event of the run is such a strike; the run never settles; and p1's late
 * ripple stays below 0.05 % of the set pressure. */
static void test_pilot_chatter_case(struct tally *t)
{
    struct case_def *cd = load_case(t, "cases/pilot-chatter-192bar.ini", NULL, 0);
    if (!cd)
        return;
    struct strikes s = {.t_from = 0.3};
    struct sim_sink sink = {.ctx = &s, .event = count_strike};
    struct transient_opts opts = {.sinks = &sink, .n_sinks = 1};
    struct transient tr;
    char err[1024];
    enum transient_status st = transient_run(&cd->params, cd->name, &opts, &tr, err, sizeof err);
    CHECK(t, st == TRANSIENT_OK, "%s", err);
    if (st == TRANSIENT_OK) {
        const struct metrics *m = &tr.metrics;
        CHECK(t, m->zeta_lin < 0, "ζ_lin %.4g below zero", m->zeta_lin);
        double f_strike = (s.n_late - 1) / (s.t_last - s.t_first);
        CHECK(t, s.n_late > 100 && fabs(f_strike - m->f_lin) < 0.1 * m->f_lin,
              "%ld strikes after 300 ms, at %.0f Hz; the mode %.0f Hz", s.n_late, f_strike,
              m->f_lin);
        CHECK(t, cd->params.solver.t_end - s.t_last < 2.0 / m->f_lin,
              "strikes to the end: the last at %.4f s", s.t_last);
        CHECK(t, s.n >= tr.sim.stats.events - 2, "%ld of %ld events are strikes", s.n,
              tr.sim.stats.events);
        CHECK(t, isnan(m->t_settle), "never settles (Ts %.4g s)", m->t_settle);
        CHECK(t, m->ripple_late < 5e-4 * cd->params.valve.p_set,
              "late ripple of p1 %.4g bar", m->ripple_late * 1e-5);
    }
    transient_free(&tr);
    unload(cd);
}

int main(void)
{
    struct tally t = {0};
    gsl_set_error_handler_off();
    test_known_eigenvalues(&t);
    test_decrement_against_eigenvalues(&t);
    test_pilot_chatter_case(&t);
    struct case_def *cd = load_valve(&t, PAPER);
    if (cd) {
        test_steady_is_rest(&t, cd);
        test_structural_zeros(&t, cd);
        test_verdict_matches_transient(&t, cd);
    }
    unload(cd);
    return tally_report(&t, "stability");
}
