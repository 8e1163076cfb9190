/* metrics.h — step-response measures of a transient (model.md, "What the
 * paper reports": settling time and the measures of paper Fig. 7).
 *
 * Pressures are read from p1, settling from the main opening y. A measure
 * that does not exist for a run is NAN (written as JSON null): no second
 * overshoot peak gives no period and no damping ratio; a y still outside the
 * ±2 % band in the last 5 % of the run gives no settling time. */
#ifndef PRV_METRICS_H
#define PRV_METRICS_H

#include "solver/trace.h"

struct metrics {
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
    double t_settle;      /* s, last time y is outside the ±2 % band */
    double y_initial, y_settled; /* m */
    double x_settled;     /* m */
    double band_lo, band_hi; /* m, the ±2 % band of the settling opening */
    enum trace_col settle_col; /* that opening: TR_Y, or TR_X when direct-acting */
    double ripple_late;   /* Pa, largest |p1 − p_settled| from 200 ms on (paper:
                           * "the vibration disappeared after 0.2 s"); NAN if shorter */
    double p_crack_pilot; /* Pa, p1 when x first leaves its seat; NAN if never */
    double p_crack_main;  /* Pa, p1 when y first leaves its seat; NAN if never */
};

/* Computes every measure from a trace with at least two rows. settle_col is
 * the opening whose band defines settling: TR_Y (model.md), or TR_X for a
 * direct-acting valve, which has no main stage. t_crack_pilot/t_crack_main
 * are the first lift-off times (NAN when none). Times are from t = 0. */
void metrics_compute(const struct trace *tr, enum trace_col settle_col,
                     double t_crack_pilot, double t_crack_main, struct metrics *m);

#endif
