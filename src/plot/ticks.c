/* ticks.c — extended Wilkinson tick selection (Talbot, Lin & Hanrahan 2010).
 *
 * The search follows the paper: for each nice number q, tick count k and
 * power of ten z it scores simplicity, coverage and density, and prunes with
 * the best score any candidate of that (q, k, z) could still reach. The
 * paper's skip factor j is fixed at 1 so that every step is q·10^z: steps
 * such as 6 or 8 (j = 2) are not wanted on engineering axes. */
#include "plot/ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double nice_q[] = {1, 5, 2, 2.5, 4, 3};
enum { N_NICE = sizeof nice_q / sizeof nice_q[0] };

static const double w_simplicity = 0.25, w_coverage = 0.2, w_density = 0.5,
                    w_legibility = 0.05;

/* At most 10 ticks: more would crowd any axis of a printed figure. */
enum { MAX_TICK_COUNT = 10, MAX_TARGET = 8, MAX_Z_STEPS = 40 };

struct best {
    double score;
    double start;      /* first tick = start · step */
    int k;             /* ticks */
    int qi;            /* index into nice_q */
    int z;             /* step = q · 10^z */
};

static double sq(double v) { return v * v; }

/* q·n·10^z computed so that negative powers divide by an exact 10^-z:
 * 3 · 0.1 would be 0.30000000000000004, 3 / 10 is the double nearest 0.3. */
static double scaled(double qn, int z)
{
    return z >= 0 ? qn * pow(10.0, z) : qn / pow(10.0, -z);
}

static double simplicity(int qi, int has_zero)
{
    return 1.0 - qi / (N_NICE - 1.0) - 1.0 + has_zero;
}

static double simplicity_max(int qi)
{
    return 1.0 - qi / (N_NICE - 1.0);
}

static double coverage(double dmin, double dmax, double lmin, double lmax)
{
    double range = dmax - dmin;
    return 1.0 - 0.5 * (sq(dmax - lmax) + sq(dmin - lmin)) / sq(0.1 * range);
}

static double coverage_max(double dmin, double dmax, double span)
{
    double range = dmax - dmin;
    if (span <= range)
        return 1.0;
    double half = (span - range) / 2.0;
    return 1.0 - 0.5 * (2.0 * sq(half)) / sq(0.1 * range);
}

static double density(int k, int m, double dmin, double dmax, double lmin,
                      double lmax)
{
    double r = (k - 1) / (lmax - lmin);
    double rt = (m - 1) / (fmax(lmax, dmax) - fmin(dmin, lmin));
    return 2.0 - fmax(r / rt, rt / r);
}

static double density_max(int k, int m)
{
    return k >= m ? 2.0 - (k - 1.0) / (m - 1.0) : 1.0;
}

static double score(double s, double c, double d)
{
    return w_simplicity * s + w_coverage * c + w_density * d + w_legibility;
}

/* Scores every start position for one (q, k, z); keeps the best. */
static void try_starts(double dmin, double dmax, int m, int loose, int qi,
                       int k, int z, struct best *b)
{
    double step = scaled(nice_q[qi], z);
    double tol = 1e-9 * step;
    double first = floor(dmax / step) - (k - 1);
    double last = ceil(dmin / step);
    for (double start = first; start <= last; start++) {
        double lmin = scaled(nice_q[qi] * start, z);
        double lmax = scaled(nice_q[qi] * (start + k - 1), z);
        if (loose && (lmin > dmin + tol || lmax < dmax - tol))
            continue;
        int has_zero = lmin <= 0 && lmax >= 0;
        double sc = score(simplicity(qi, has_zero),
                          coverage(dmin, dmax, lmin, lmax),
                          density(k, m, dmin, dmax, lmin, lmax));
        if (sc > b->score)
            *b = (struct best){sc, start, k, qi, z};
    }
}

/* Powers of ten for one (q, k), from the smallest that can span the data up. */
static void try_powers(double dmin, double dmax, int m, int loose, int qi,
                       int k, struct best *b)
{
    double sm = simplicity_max(qi), dm = density_max(k, m);
    double delta = (dmax - dmin) / (k + 1) / nice_q[qi];
    int z0 = (int)ceil(log10(delta));
    for (int z = z0; z < z0 + MAX_Z_STEPS; z++) {
        double cm = coverage_max(dmin, dmax, scaled(nice_q[qi], z) * (k - 1));
        if (score(sm, cm, dm) < b->score)
            break;
        try_starts(dmin, dmax, m, loose, qi, k, z, b);
    }
}

static void search(double dmin, double dmax, int m, int loose, struct best *b)
{
    for (int qi = 0; qi < N_NICE; qi++) {
        double sm = simplicity_max(qi);
        if (score(sm, 1.0, 1.0) < b->score)
            break;
        for (int k = 2; k <= MAX_TICK_COUNT; k++) {
            if (score(sm, 1.0, density_max(k, m)) < b->score)
                break;
            try_powers(dmin, dmax, m, loose, qi, k, b);
        }
    }
}

/* A constant or rounding-lost span has no scale of its own: give it one. */
static void widen_degenerate(double *lo, double *hi)
{
    double mag = fmax(fabs(*lo), fabs(*hi));
    if (*hi - *lo > 1e-12 * mag && *hi > *lo)
        return;
    double mid = 0.5 * (*lo + *hi);
    double half = mid != 0.0 ? 0.01 * fabs(mid) : 1.0;
    *lo = mid - half;
    *hi = mid + half;
}

/* Fewest decimals that print every multiple of step exactly. */
static int decimals_for(double step)
{
    for (int d = 0; d < 15; d++) {
        double scaled_step = step * pow(10.0, d);
        if (fabs(scaled_step - round(scaled_step)) < 1e-6 * scaled_step)
            return d;
    }
    return 15;
}

static void fill_ticks(const struct best *b, double lo, double hi, int loose,
                       struct plot_ticks *out)
{
    double q = nice_q[b->qi];
    out->q = q;
    out->step = scaled(q, b->z);
    out->decimals = decimals_for(out->step);
    double tol = 1e-9 * out->step;
    double first = loose ? b->start : ceil(lo / out->step - 1e-9);
    out->n = 0;
    for (double n = first; out->n < PLOT_TICKS_MAX; n++) {
        double v = scaled(q * n, b->z);
        if (loose ? n >= b->start + b->k : v > hi + tol)
            break;
        out->v[out->n++] = v == 0.0 ? 0.0 : v; /* no -0 */
    }
    out->lo = loose ? fmin(out->v[0], lo) : lo;
    out->hi = loose ? fmax(out->v[out->n - 1], hi) : hi;
}

int plot_ticks_choose(double lo, double hi, int target, int loose,
                      struct plot_ticks *out)
{
    memset(out, 0, sizeof *out);
    if (!isfinite(lo) || !isfinite(hi))
        return -1;
    if (lo > hi) {
        double swap = lo;
        lo = hi;
        hi = swap;
    }
    widen_degenerate(&lo, &hi);
    int m = target < 2 ? 2 : target > MAX_TARGET ? MAX_TARGET : target;
    struct best b = {-INFINITY, 0, 0, 0, 0};
    search(lo, hi, m, loose, &b);
    if (b.k == 0)
        return -1;
    fill_ticks(&b, lo, hi, loose, out);
    return out->n >= 1 ? 0 : -1;
}

int plot_ticks_minor_count(const struct plot_ticks *tk)
{
    /* 1 and 5 split into fifths, 2 and 4 into quarters (0.5 units), 2.5
     * into fifths (0.5 units), 3 into thirds. */
    if (tk->q == 2.0 || tk->q == 4.0)
        return 4;
    if (tk->q == 3.0)
        return 3;
    return 5;
}

int plot_ticks_format(const struct plot_ticks *tk, double v, char *buf,
                      size_t len)
{
    char digits[64];
    /* Values that print as zero get no sign. */
    if (fabs(v) < 0.5 * pow(10.0, -tk->decimals))
        v = 0.0;
    snprintf(digits, sizeof digits, "%.*f", tk->decimals, fabs(v));
    return snprintf(buf, len, "%s%s", v < 0 ? "\xE2\x88\x92" : "", digits);
}
