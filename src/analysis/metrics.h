/* metrics.h — step-response measures of a transient, read off the solver's
 * own solution (docs/model.md §Step-response measures, (D1)–(D14)).
 *
 * A metrics accumulator is a sink of the run (solver/sim.h): it sees every
 * step as CVODE's interpolating polynomial and keeps what the measures need,
 * so no measure depends on the output grid:
 *
 *   - every local extremum of p1, located as a root of dp1/dt on the step's
 *     polynomial (and every kink where the slope changes sign between
 *     steps, as at a seat impact). p1 is monotone between two of them, so the
 *     excursions above the settled value, their peaks (P1, T1, the second
 *     peak for Td, rd and ζ) and the late ripple follow exactly once the
 *     settled value is known;
 *   - the integrals of p1, y and x over the last 5 % of the run, by
 *     three-point Gauss–Legendre on each step's polynomial (exact for
 *     CVODE's order ≤ 5): the settled values are means of the solution;
 *   - the settling opening's polynomial on the latest steps, and its local
 *     extrema. The settling time is the last crossing of a band edge, a
 *     root on that polynomial. A run that settled more than RECORDS_KEPT
 *     steps before its end (a long run) asks for a second pass: the
 *     extrema say which stretch holds the last exit, and the run, repeated
 *     exactly, keeps the polynomials of that stretch alone. Memory stays
 *     bounded for a run of any length.
 *
 * Pressures are read from p1, settling from the main opening y (the pilot
 * opening x for a direct-acting valve). A measure that does not exist is
 * NAN (written as JSON null): no second overshoot peak gives no period and
 * no damping ratio; an opening still outside its band in the last 5 % of
 * the run gives no settling time. */
#ifndef PRV_METRICS_H
#define PRV_METRICS_H

#include "solver/sim.h"

struct metrics {
    double x0;            /* m, the pilot precompression the setting needs */
    double p_initial;     /* Pa, p1 at t = 0 */
    double p_settled;     /* Pa, mean p1 over the last 5 % of the run */
    double p_increment;   /* Pa, Po = p_settled - p_initial */
    double p_peak;        /* Pa, p1 at the first overshoot peak */
    double overshoot;     /* Pa, P1 = p_peak - p_settled */
    double overshoot_pct; /* %, P1 / Po * 100 */
    double t_peak;        /* s, T1: time of the first overshoot peak */
    double period;        /* s, Td: first to second overshoot peak */
    double amplitude_ratio; /* rd = a2 / a1 */
    double zeta;          /* from the logarithmic decrement ln(a1/a2) */
    double t_settle;      /* s, last time the opening is outside the ±2 % band */
    double settle_margin; /* m, how far inside the band the opening stays after
                           * t_settle, at its nearest approach to an edge: below
                           * what the solver resolves, t_settle is ill-conditioned
                           * (a grazing swing decides it) */
    double y_initial, y_settled; /* m */
    double x_settled;     /* m */
    double band_lo, band_hi; /* m, the ±2 % band of the settling opening */
    enum trace_col settle_col; /* that opening: TR_Y, or TR_X when direct-acting */
    double ripple_late;   /* Pa, largest |p1 − p_settled| from 200 ms on (paper:
                           * "the vibration disappeared after 0.2 s"); NAN if shorter */
    double t_crack_pilot, t_crack_main; /* s, first lift-off; NAN if never */
    double p_crack_pilot; /* Pa, p1 when x first leaves its seat; NAN if never */
    double p_crack_main;  /* Pa, p1 when y first leaves its seat; NAN if never */
    double main_opening;  /* Pa, p1 − psc when y first leaves its seat */
    double p3_crack_main; /* Pa, p3 when y first leaves its seat */
    /* The valve at the run's final flow, from the static solver: */
    double p_static;      /* Pa, steady p1 */
    double override;      /* Pa, p_static − the pilot cracking pressure k_p x0 / A_p */
    double zeta_lin;      /* ζ of the least-damped mode linearised there */
    /* The pilot's damping from its parameters (docs/model.md §Motion): */
    double b_spool;       /* N·s/m, A_s² / G_h: what the spool's clearance adds to b_p */
    double zeta_pilot;    /* b_p / (2 √(k_p m_p)): the pilot poppet alone on its spring */
    double f_lin;         /* Hz, its damped frequency */
    /* A static case's curve (analysis/study.h): */
    double Q_crack_main;  /* m³/s, flow where the main stage opens */
    double Q_rated, p_rated; /* the curve's last point */
    double override_main; /* Pa, the override where the main stage opens */
    double override_min;  /* Pa, the least override from the main stage's opening to Q_rated */
    double ramp_deviation;/* Pa, largest |p1 − static p1| on the slow ramp */
};

struct metrics_acc;

/* A new accumulator for a run to t_end whose settling is read from state
 * settle_state (S_Y or S_X). NULL when out of memory. */
struct metrics_acc *metrics_acc_new(double t_end, int settle_state);
/* One that keeps the settling polynomials of the steps in [t_lo, t_hi] only:
 * the second pass. */
struct metrics_acc *metrics_acc_new_window(double t_end, int settle_state, double t_lo,
                                          double t_hi);
void metrics_acc_free(struct metrics_acc *acc);

/* Fills sink so that the run feeds acc. */
void metrics_acc_sink(struct metrics_acc *acc, struct sim_sink *sink);

/* Every measure absent (NAN). */
void metrics_clear(struct metrics *m);

/* The measures of the finished run res. Fields that are not the step
 * response's (x0, p_static, override, zeta_lin, f_lin) are left NAN.
 * Returns 1 when the records kept do not reach back to the settling time,
 * which then needs the second pass (metrics_acc_window), else 0. */
int metrics_acc_finish(const struct metrics_acc *acc, const struct sim_result *res,
                       struct metrics *m);

/* The stretch [*t_lo, *t_hi] that the second pass must keep, for a run
 * whose metrics_acc_finish returned 1. */
void metrics_acc_window(const struct metrics_acc *acc, const struct metrics *m, double *t_lo,
                        double *t_hi);
/* The settling time of m from the second pass's accumulator (and its
 * margin from the first's). */
void metrics_acc_settle_from(const struct metrics_acc *first, const struct metrics_acc *window,
                             struct metrics *m);

/* How many step polynomials the accumulator may hold (the default bounds
 * memory; the tests of the second pass set fewer). */
void metrics_acc_keep(struct metrics_acc *acc, size_t n);

#endif
