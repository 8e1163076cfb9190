/* metrics.c — step-response measures on the solver's dense output
 * (docs/model.md §Step-response measures, (D1)–(D14)). */
#include "analysis/metrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "analysis/roots.h"
#include "util/error.h"
#include "util/prv_math.h"

/* Excursions above the settled pressure smaller than this share of Po are
 * solver noise around the final value, not overshoot peaks. */
#define PEAK_FLOOR 1e-3
#define RIPPLE_FROM 0.2   /* s: "the vibration disappeared after 0.2 s" */
#define TAIL_SHARE 0.05   /* the settled value is the mean over this share */
#define BAND_SHARE 0.02   /* ±2 % of the step width */
/* A step's slope is looked at in this many parts for sign changes: CVODE's
 * steps are short against the motion they resolve, so an extremum pair
 * inside one part would be a wiggle far below the peak floor. */
#define SLOPE_PARTS 4
/* The settling opening's polynomials are kept for this many of the latest
 * steps (5 MB); a run that settles earlier than that many steps before its
 * end gets a second pass over the one stretch where the last exit lies. */
#define RECORDS_KEPT (1u << 16)
#define ROOT_ITER 100

struct point {
    double t, v;
};

/* The settling opening on one step: Σ c[k] (t − t_n)^k on [t_lo, t_hi]. */
struct record {
    double t_lo, t_hi, t_n;
    int order;
    double c[SIM_MAX_ORDER + 1];
};

/* Local extrema of one state, in time order, and the slope's sign where the
 * last step ended. */
struct extrema {
    struct point *pt;
    size_t n, cap;
    int slope_sign;
};

struct metrics_acc {
    double t_end, t_tail;
    int settle_state;
    double keep_lo, keep_hi;   /* records are kept for steps that overlap this */
    int started;
    double p1_start, settle_start, settle_end, p1_end, p1_ripple_from;
    struct extrema p1_ext;     /* of p1: peaks, the period, the late ripple */
    struct extrema settle_ext; /* of the settling opening: where a second pass looks */
    double tail_p1, tail_y, tail_x, tail_span; /* integrals over the tail */
    struct record *rec;        /* the settling opening, step by step */
    size_t n_rec, cap_rec;
    double t_dropped;          /* records that end before this were dropped */
    size_t records_kept;       /* RECORDS_KEPT; fewer in the tests of the second pass */
};

/* ---- Polynomials ------------------------------------------------------------ */

static double record_value(const struct record *r, double t)
{
    double dt = t - r->t_n, v = 0.0;
    for (int k = r->order; k >= 0; k--)
        v = v * dt + r->c[k];
    return v;
}

static double record_slope(const struct record *r, double t)
{
    double dt = t - r->t_n, v = 0.0;
    for (int k = r->order; k >= 1; k--)
        v = v * dt + k * r->c[k];
    return v;
}

/* One component of a step as a record. */
static void record_of(const struct sim_step *st, int i, struct record *r)
{
    r->t_lo = st->t_lo;
    r->t_hi = st->t_hi;
    r->t_n = st->t_n;
    r->order = st->order;
    for (int k = 0; k <= st->order; k++)
        r->c[k] = st->c[k][i];
}

struct root_fn {
    const struct record *r;
    int slope;        /* 1: the root of the slope, 0: of the value − level */
    double level;
};

static double root_eval(double t, void *params)
{
    const struct root_fn *f = params;
    return f->slope ? record_slope(f->r, t) : record_value(f->r, t) - f->level;
}

/* A root of the slope (slope = 1) or of value − level in [lo, hi], where the
 * function changes sign, by GSL's Brent solver. */
static double record_root(const struct record *r, int slope, double level, double lo, double hi)
{
    struct root_fn f = {r, slope, level};
    gsl_function fn = {root_eval, &f};
    double f_lo = root_eval(lo, &f), f_hi = root_eval(hi, &f);
    if (f_lo == 0.0)
        return lo;
    if (f_hi == 0.0 || (f_lo > 0) == (f_hi > 0))
        return hi;
    /* Whatever the status, the solver's last estimate is the best there is:
     * the bracket was checked above. */
    double root = 0.5 * (lo + hi);
    roots_brent(&fn, lo, hi, 1e-13, 1e-12, ROOT_ITER, &root);
    return root;
}

static int sign_of(double v) { return (v > 0) - (v < 0); }

/* ---- The accumulator -------------------------------------------------------- */

static struct metrics_acc *acc_new(double t_end, int settle_state, double keep_lo,
                                   double keep_hi)
{
    struct metrics_acc *a = calloc(1, sizeof *a);
    if (!a)
        return NULL;
    a->t_end = t_end;
    a->t_tail = (1.0 - TAIL_SHARE) * t_end;
    a->settle_state = settle_state;
    a->keep_lo = keep_lo;
    a->keep_hi = keep_hi;
    a->p1_ripple_from = NAN;
    a->records_kept = RECORDS_KEPT;
    return a;
}

void metrics_acc_keep(struct metrics_acc *a, size_t n)
{
    a->records_kept = n < 2 ? 2 : n;
}

struct metrics_acc *metrics_acc_new(double t_end, int settle_state)
{
    return acc_new(t_end, settle_state, 0.0, INFINITY);
}

struct metrics_acc *metrics_acc_new_window(double t_end, int settle_state, double t_lo,
                                          double t_hi)
{
    return acc_new(t_end, settle_state, t_lo, t_hi);
}

void metrics_acc_free(struct metrics_acc *a)
{
    if (!a)
        return;
    free(a->p1_ext.pt);
    free(a->settle_ext.pt);
    free(a->rec);
    free(a);
}

static int push_point(struct extrema *e, double t, double v)
{
    if (e->n == e->cap) {
        size_t cap = e->cap ? 2 * e->cap : 256;
        struct point *grown = realloc(e->pt, cap * sizeof *grown);
        if (!grown)
            return -1;
        e->pt = grown;
        e->cap = cap;
    }
    e->pt[e->n++] = (struct point){t, v};
    return 0;
}

/* The extrema of a state in a step: sign changes of its slope between the
 * parts of the step, and at its start against where the last step ended (a
 * kink, as at a seat impact). */
static int find_extrema(struct extrema *e, const struct record *r)
{
    double t_sign = r->t_lo;  /* where the current sign was last seen */
    int sign = e->slope_sign;
    for (int j = 0; j <= SLOPE_PARTS; j++) {
        double t = j == SLOPE_PARTS ? r->t_hi : r->t_lo + j * (r->t_hi - r->t_lo) / SLOPE_PARTS;
        int s = sign_of(record_slope(r, t));
        if (s == 0)
            continue;
        if (sign != 0 && s != sign) {
            double t_ext = j == 0 ? t : record_root(r, 1, 0.0, t_sign, t);
            if (push_point(e, t_ext, record_value(r, t_ext)) != 0)
                return -1;
        }
        sign = s;
        t_sign = t;
    }
    e->slope_sign = sign;
    return 0;
}

/* ∫ over [lo, hi] by three-point Gauss–Legendre: exact for degree ≤ 5. */
static double integral(const struct record *r, double lo, double hi)
{
    static const double node = 0.7745966692414834, w_side = 5.0 / 9.0, w_mid = 8.0 / 9.0;
    double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    return half * (w_side * record_value(r, mid - half * node) + w_mid * record_value(r, mid)
                   + w_side * record_value(r, mid + half * node));
}

static void tail_integrals(struct metrics_acc *a, const struct sim_step *st)
{
    double lo = fmax(st->t_lo, a->t_tail), hi = st->t_hi;
    if (hi <= lo)
        return;
    struct record r;
    record_of(st, S_P1, &r);
    a->tail_p1 += integral(&r, lo, hi);
    record_of(st, S_Y, &r);
    a->tail_y += integral(&r, lo, hi);
    record_of(st, S_X, &r);
    a->tail_x += integral(&r, lo, hi);
    a->tail_span += hi - lo;
}

/* Keeps the step's settling polynomial if it overlaps the kept stretch;
 * beyond RECORDS_KEPT the older half goes. */
static int push_record(struct metrics_acc *a, const struct sim_step *st)
{
    if (st->t_hi < a->keep_lo || st->t_lo > a->keep_hi)
        return 0;
    if (a->n_rec >= a->records_kept && isinf(a->keep_hi)) {
        size_t drop = a->n_rec / 2;
        a->t_dropped = a->rec[drop - 1].t_hi;
        a->n_rec -= drop;
        memmove(a->rec, a->rec + drop, a->n_rec * sizeof a->rec[0]);
    }
    if (a->n_rec == a->cap_rec) {
        size_t cap = a->cap_rec ? 2 * a->cap_rec : 1024;
        struct record *grown = realloc(a->rec, cap * sizeof *grown);
        if (!grown)
            return -1;
        a->rec = grown;
        a->cap_rec = cap;
    }
    record_of(st, a->settle_state, &a->rec[a->n_rec++]);
    return 0;
}

static int on_step(void *ctx, const struct sim_step *st, char *err, size_t errlen)
{
    struct metrics_acc *a = ctx;
    if (!(st->t_hi > st->t_lo))
        return 0;
    struct record p1, settle;
    record_of(st, S_P1, &p1);
    record_of(st, a->settle_state, &settle);
    if (!a->started) {
        a->started = 1;
        a->p1_start = record_value(&p1, st->t_lo);
        a->settle_start = record_value(&settle, st->t_lo);
    }
    if (st->t_lo <= RIPPLE_FROM && RIPPLE_FROM <= st->t_hi && isnan(a->p1_ripple_from))
        a->p1_ripple_from = record_value(&p1, RIPPLE_FROM);
    a->p1_end = record_value(&p1, st->t_hi);
    a->settle_end = record_value(&settle, st->t_hi);
    tail_integrals(a, st);
    if (find_extrema(&a->p1_ext, &p1) != 0 || find_extrema(&a->settle_ext, &settle) != 0 ||
        push_record(a, st) != 0)
        return err_set(err, errlen, "out of memory measuring the step response");
    return 0;
}

void metrics_acc_sink(struct metrics_acc *acc, struct sim_sink *sink)
{
    *sink = (struct sim_sink){.ctx = acc, .step = on_step};
}

/* ---- The measures ------------------------------------------------------------ */

/* p1 at the start, at every extremum and at the end: monotone in between. */
static double point_value(const struct metrics_acc *a, size_t i, double *t)
{
    if (i == 0) {
        *t = 0.0;
        return a->p1_start;
    }
    if (i <= a->p1_ext.n) {
        *t = a->p1_ext.pt[i - 1].t;
        return a->p1_ext.pt[i - 1].v;
    }
    *t = a->t_end;
    return a->p1_end;
}

/* The k-th excursion of p1 above p_settled (k = 0, 1) with a peak above the
 * noise floor: its height and time. Returns 0 when there is none. */
static int overshoot_peak(const struct metrics_acc *a, double p_settled, double floor_pa, int k,
                          double *height, double *t_at)
{
    int found = 0, inside = 0;
    double best = 0.0, t_best = NAN;
    size_t n = a->p1_ext.n + 2;
    for (size_t i = 0; i <= n; i++) {
        double t = NAN;
        double e = i < n ? point_value(a, i, &t) - p_settled : -1.0;
        if (e > 0.0) {
            if (!inside)
                best = 0.0;
            inside = 1;
            if (e > best) {
                best = e;
                t_best = t;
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

static void pressure_measures(const struct metrics_acc *a, struct metrics *m)
{
    double a1, t1, a2, t2;
    double floor_pa = PEAK_FLOOR * fabs(m->p_increment);
    if (!overshoot_peak(a, m->p_settled, floor_pa, 0, &a1, &t1))
        return;
    m->p_peak = m->p_settled + a1;
    m->overshoot = a1;
    m->overshoot_pct = m->p_increment != 0.0 ? 100.0 * a1 / m->p_increment : NAN;
    m->t_peak = t1;
    if (!overshoot_peak(a, m->p_settled, floor_pa, 1, &a2, &t2))
        return;
    m->period = t2 - t1;
    m->amplitude_ratio = a2 / a1;
    double decrement = log(a1 / a2); /* logarithmic decrement δ */
    m->zeta = decrement / sqrt(4.0 * PRV_PI * PRV_PI + decrement * decrement);
}

static double late_ripple(const struct metrics_acc *a, double p_settled)
{
    if (a->t_end < RIPPLE_FROM || isnan(a->p1_ripple_from))
        return NAN;
    double worst = fmax(fabs(a->p1_ripple_from - p_settled), fabs(a->p1_end - p_settled));
    for (size_t i = 0; i < a->p1_ext.n; i++)
        if (a->p1_ext.pt[i].t >= RIPPLE_FROM)
            worst = fmax(worst, fabs(a->p1_ext.pt[i].v - p_settled));
    return worst;
}

static int outside(double v, double lo, double hi) { return v < lo || v > hi; }

/* The last time in record r where the opening is outside [lo, hi]; NAN when
 * it stays inside. The opening is monotone between the record's ends and the
 * roots of its slope. */
static double record_last_outside(const struct record *r, double lo, double hi)
{
    double pts[SLOPE_PARTS + 3];
    int n = 0;
    pts[n++] = r->t_lo;
    double t_prev = r->t_lo;
    int sign = sign_of(record_slope(r, r->t_lo));
    for (int j = 1; j <= SLOPE_PARTS; j++) {
        double t = j == SLOPE_PARTS ? r->t_hi : r->t_lo + j * (r->t_hi - r->t_lo) / SLOPE_PARTS;
        int s = sign_of(record_slope(r, t));
        if (s != 0 && sign != 0 && s != sign)
            pts[n++] = record_root(r, 1, 0.0, t_prev, t);
        if (s != 0)
            sign = s;
        t_prev = t;
    }
    pts[n++] = r->t_hi;
    for (int j = n - 1; j >= 1; j--) {
        double v_hi = record_value(r, pts[j]), v_lo = record_value(r, pts[j - 1]);
        if (outside(v_hi, lo, hi))
            return pts[j];
        if (outside(v_lo, lo, hi))
            return record_root(r, 0, v_lo > hi ? hi : lo, pts[j - 1], pts[j]);
    }
    return outside(record_value(r, r->t_lo), lo, hi) ? r->t_lo : NAN;
}

/* The last exit from [lo, hi] in the kept records: NAN when there is none
 * (or when it falls in the tail: not settled). *unknown is set when the
 * records do not reach back far enough to tell. */
static double settling_time(const struct metrics_acc *a, double lo, double hi, int *unknown)
{
    *unknown = 0;
    for (size_t i = a->n_rec; i-- > 0;) {
        double t = record_last_outside(&a->rec[i], lo, hi);
        if (!isnan(t))
            return t >= a->t_tail ? NAN : t;
    }
    *unknown = a->t_dropped > 0.0;
    return NAN;
}

/* The nearest the opening comes to a band edge after it settled: its
 * extrema after t_settle and its end value
 * (docs/model.md §Step-response measures (D15)). */
static double settle_margin(const struct metrics_acc *a, double t_settle, double s_end,
                            double half_band)
{
    if (isnan(t_settle))
        return NAN;
    double worst = fabs(a->settle_end - s_end);
    for (size_t i = 0; i < a->settle_ext.n; i++)
        if (a->settle_ext.pt[i].t > t_settle)
            worst = fmax(worst, fabs(a->settle_ext.pt[i].v - s_end));
    return half_band - worst;
}

void metrics_acc_window(const struct metrics_acc *a, const struct metrics *m, double *t_lo,
                        double *t_hi)
{
    /* The opening is monotone between its extrema: the last exit lies after
     * the last of them (or the start) that is outside the band, before the
     * next one. */
    const struct extrema *e = &a->settle_ext;
    *t_lo = 0.0;
    *t_hi = a->t_dropped;
    for (size_t i = 0; i < e->n && e->pt[i].t <= a->t_dropped; i++) {
        if (outside(e->pt[i].v, m->band_lo, m->band_hi)) {
            *t_lo = e->pt[i].t;
            *t_hi = i + 1 < e->n ? fmin(e->pt[i + 1].t, a->t_dropped) : a->t_dropped;
        }
    }
}

void metrics_acc_settle_from(const struct metrics_acc *first, const struct metrics_acc *window,
                             struct metrics *m)
{
    int unknown;
    m->t_settle = settling_time(window, m->band_lo, m->band_hi, &unknown);
    double s_end = 0.5 * (m->band_lo + m->band_hi);
    m->settle_margin = settle_margin(first, m->t_settle, s_end, 0.5 * (m->band_hi - m->band_lo));
}

static double crack_pressure(double t_crack, const double row[TR_NCOL], int col)
{
    return isnan(t_crack) ? NAN : row[col];
}

void metrics_clear(struct metrics *m)
{
    memset(m, 0, sizeof *m);
    m->x0 = m->p_initial = m->p_settled = m->p_increment = NAN;
    m->p_peak = m->overshoot = m->overshoot_pct = m->t_peak = NAN;
    m->period = m->amplitude_ratio = m->zeta = m->t_settle = m->settle_margin = NAN;
    m->y_initial = m->y_settled = m->x_settled = m->band_lo = m->band_hi = NAN;
    m->ripple_late = m->t_crack_pilot = m->t_crack_main = NAN;
    m->p_crack_pilot = m->p_crack_main = m->main_opening = m->p3_crack_main = NAN;
    m->p_static = m->override = m->zeta_lin = m->f_lin = NAN;
    m->b_spool = m->zeta_pilot = NAN;
    m->Q_crack_main = m->Q_rated = m->p_rated = m->ramp_deviation = m->override_main = m->override_min = NAN;
    m->settle_col = TR_Y;
}

int metrics_acc_finish(const struct metrics_acc *a, const struct sim_result *res,
                       struct metrics *m)
{
    metrics_clear(m);
    double span = a->tail_span;
    m->p_initial = a->p1_start;
    m->p_settled = span > 0 ? a->tail_p1 / span : NAN;
    m->p_increment = m->p_settled - m->p_initial;
    pressure_measures(a, m);
    m->ripple_late = late_ripple(a, m->p_settled);

    m->y_initial = a->settle_state == S_Y ? a->settle_start : 0.0;
    m->y_settled = span > 0 ? a->tail_y / span : NAN;
    m->x_settled = span > 0 ? a->tail_x / span : NAN;
    m->settle_col = a->settle_state == S_Y ? TR_Y : TR_X;
    double s_end = a->settle_state == S_Y ? m->y_settled : m->x_settled;
    double half_band = BAND_SHARE * fabs(s_end - a->settle_start);
    m->band_lo = s_end - half_band;
    m->band_hi = s_end + half_band;
    int unknown = 0;
    m->t_settle = half_band > 0.0 ? settling_time(a, m->band_lo, m->band_hi, &unknown) : NAN;
    m->settle_margin = settle_margin(a, m->t_settle, s_end, half_band);

    m->t_crack_pilot = res->t_crack_pilot;
    m->t_crack_main = res->t_crack_main;
    m->p_crack_pilot = crack_pressure(res->t_crack_pilot, res->row_crack_pilot, TR_P1);
    m->p_crack_main = crack_pressure(res->t_crack_main, res->row_crack_main, TR_P1);
    m->main_opening = isnan(res->t_crack_main)
                          ? NAN
                          : res->row_crack_main[TR_P1] - res->row_crack_main[TR_PSC];
    m->p3_crack_main = crack_pressure(res->t_crack_main, res->row_crack_main, TR_P3);
    return unknown;
}
