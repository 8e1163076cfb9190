/* ticks.h — axis tick selection by the extended Wilkinson algorithm.
 *
 * Talbot, Lin & Hanrahan, "An Extension of Wilkinson's Algorithm for
 * Positioning Tick Labels on Axes", InfoVis 2010. Nice numbers
 * Q = {1, 5, 2, 2.5, 4, 3}; weights simplicity 0.25, coverage 0.2,
 * density 0.5, legibility 0.05 (legibility is taken as constant here; the
 * renderer checks label overlap itself and asks again with fewer ticks).
 *
 * Every tick is an integer multiple of step, and step = q·10^k·j with q in Q
 * (j = 1 for all but very sparse labelings). */
#ifndef PRV_PLOT_TICKS_H
#define PRV_PLOT_TICKS_H

#include <stddef.h>

#define PLOT_TICKS_MAX 32

struct plot_ticks {
    double lo, hi;     /* axis range: the outer ticks when loose, else fixed */
    double step;       /* distance between major ticks */
    double q;          /* the nice number the step was built from */
    int n;             /* major ticks in v[] */
    double v[PLOT_TICKS_MAX];
    int decimals;      /* digits after the point that label every tick exactly */
};

/* Chooses about `target` (2..8) ticks, never more than 10, for [lo, hi].
 * loose != 0: the axis range grows to the outer ticks, which cover the data.
 * loose == 0: the range stays [lo, hi] and only ticks inside it are kept.
 * lo == hi (or a span lost in rounding) is widened around the value first.
 * Returns 0, or -1 when lo/hi are not finite. */
int plot_ticks_choose(double lo, double hi, int target, int loose,
                      struct plot_ticks *out);

/* Number of minor intervals between two major ticks for the chosen q. */
int plot_ticks_minor_count(const struct plot_ticks *tk);

/* Formats v with tk->decimals digits, a true minus sign (U+2212) and no "-0".
 * Returns the length written (as snprintf). */
int plot_ticks_format(const struct plot_ticks *tk, double v, char *buf,
                      size_t len);

#endif
