/* metrics.c — step-response measures, as model.md defines them. */
#include "analysis/metrics.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
/* Excursions above the settled pressure smaller than this share of Po are
 * solver noise around the final value, not overshoot peaks. */
#define PEAK_FLOOR 1e-3
#define RIPPLE_FROM 0.2 /* s */

static int is_tail(const struct trace *tr, size_t i, double t_tail)
{
    return !tr->is_event[i] && tr->col[TR_T][i] >= t_tail;
}

/* Mean of column c over the grid rows of the last 5 % of the run. */
static double tail_mean(const struct trace *tr, enum trace_col c, double t_tail)
{
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < tr->n; i++)
        if (is_tail(tr, i, t_tail)) {
            sum += tr->col[c][i];
            n++;
        }
    return n ? sum / n : NAN;
}

/* Value of column c at time t (the first row at or after t). */
static double value_at(const struct trace *tr, enum trace_col c, double t)
{
    if (isnan(t))
        return NAN;
    for (size_t i = 0; i < tr->n; i++)
        if (tr->col[TR_T][i] >= t)
            return tr->col[c][i];
    return NAN;
}

/* The k-th excursion of p1 above p_settled (k = 0, 1) with a peak above the
 * noise floor: its height and time. Returns 0 when there is none. */
static int overshoot_peak(const struct trace *tr, double p_settled, double floor_pa,
                          int k, double *height, double *t_at)
{
    int found = 0;
    double best = 0.0, t_best = NAN;
    int inside = 0;
    for (size_t i = 0; i <= tr->n; i++) {
        double e = i < tr->n ? tr->col[TR_P1][i] - p_settled : -1.0;
        if (e > 0.0) {
            if (!inside)
                best = 0.0;
            inside = 1;
            if (e > best) {
                best = e;
                t_best = tr->col[TR_T][i];
            }
            continue;
        }
        if (inside && best > floor_pa) {
            if (found == k) {
                *height = best;
                *t_at = t_best;
                return 1;
            }
            found++;
        }
        inside = 0;
    }
    return 0;
}

/* Last time the settling signal is outside its band; NAN if the run ends outside. */
static double settling_time(const struct trace *tr, enum trace_col c, double lo,
                            double hi, double t_tail)
{
    double t_last_out = NAN;
    for (size_t i = 0; i < tr->n; i++) {
        double v = tr->col[c][i];
        if (v >= lo && v <= hi)
            continue;
        if (is_tail(tr, i, t_tail))
            return NAN;
        t_last_out = tr->col[TR_T][i];
    }
    return t_last_out;
}

static double late_ripple(const struct trace *tr, double p_settled)
{
    if (tr->col[TR_T][tr->n - 1] < RIPPLE_FROM)
        return NAN;
    double worst = 0.0;
    for (size_t i = 0; i < tr->n; i++)
        if (tr->col[TR_T][i] >= RIPPLE_FROM)
            worst = fmax(worst, fabs(tr->col[TR_P1][i] - p_settled));
    return worst;
}

static void pressure_measures(const struct trace *tr, struct metrics *m)
{
    double a1, t1, a2, t2;
    double floor_pa = PEAK_FLOOR * fabs(m->p_increment);
    m->p_peak = m->overshoot = m->overshoot_pct = m->t_peak = NAN;
    m->period = m->amplitude_ratio = m->zeta = NAN;
    if (!overshoot_peak(tr, m->p_settled, floor_pa, 0, &a1, &t1))
        return;
    m->p_peak = m->p_settled + a1;
    m->overshoot = a1;
    m->overshoot_pct = m->p_increment != 0.0 ? 100.0 * a1 / m->p_increment : NAN;
    m->t_peak = t1;
    if (!overshoot_peak(tr, m->p_settled, floor_pa, 1, &a2, &t2))
        return;
    m->period = t2 - t1;
    m->amplitude_ratio = a2 / a1;
    double decrement = log(a1 / a2); /* logarithmic decrement δ */
    m->zeta = decrement / sqrt(4.0 * PI * PI + decrement * decrement);
}

void metrics_compute(const struct trace *tr, enum trace_col settle_col,
                     double t_crack_pilot, double t_crack_main, struct metrics *m)
{
    memset(m, 0, sizeof *m);
    double t_end = tr->col[TR_T][tr->n - 1];
    double t_tail = 0.95 * t_end;
    m->p_initial = tr->col[TR_P1][0];
    m->p_settled = tail_mean(tr, TR_P1, t_tail);
    m->p_increment = m->p_settled - m->p_initial;
    pressure_measures(tr, m);
    m->ripple_late = late_ripple(tr, m->p_settled);

    m->y_initial = tr->col[TR_Y][0];
    m->y_settled = tail_mean(tr, TR_Y, t_tail);
    m->x_settled = tail_mean(tr, TR_X, t_tail);
    m->settle_col = settle_col;
    double s0 = tr->col[settle_col][0], s_end = tail_mean(tr, settle_col, t_tail);
    double half_band = 0.02 * fabs(s_end - s0);
    m->band_lo = s_end - half_band;
    m->band_hi = s_end + half_band;
    m->t_settle = half_band > 0.0
                      ? settling_time(tr, settle_col, m->band_lo, m->band_hi, t_tail)
                      : NAN;
    m->p_crack_pilot = value_at(tr, TR_P1, t_crack_pilot);
    m->p_crack_main = value_at(tr, TR_P1, t_crack_main);
}
