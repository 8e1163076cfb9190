/* plot_coords.h — the coordinates of a laid-out figure: the axes' ranges,
 * the plot areas on the canvas (points, y down) and the mapping of data
 * onto them.
 *
 * A leaf of the plot modules: plot_layout.c fills a struct plot_geom, and
 * the modules that draw on it or test what it covers (axes, hits, legend,
 * marks, paint) read it here, so that none of them includes the layout and
 * the layout includes them without a cycle. */
#ifndef PRV_PLOT_COORDS_H
#define PRV_PLOT_COORDS_H

#include <cairo.h>

#include "plot/plot.h"
#include "plot/ticks.h"

struct plot_extent {
    double lo, hi;
};

struct plot_axis {
    struct plot_ticks tk;
    double lo, hi; /* the axis range, data units */
    int whole;     /* 1: ticks, minor ones too, at whole numbers only */
};

/* Heights of the texts whose size does not depend on the layout; 0 for a
 * text the figure does not have. */
struct plot_fixed_text {
    double title_h, xlabel_h, ylabel_h, tick_h;
};

struct plot_geom {
    double width, height;                /* canvas, pt */
    double x0, x1;                       /* plot area, shared by panels */
    double y0[PLOT_MAX_PANELS], y1[PLOT_MAX_PANELS];
    struct plot_axis xa, ya[PLOT_MAX_PANELS];
    int legend_out[PLOT_MAX_PANELS];
    struct plot_rect legend[PLOT_MAX_PANELS]; /* pt; zero size: none */
    double legend_w[PLOT_MAX_PANELS], legend_h[PLOT_MAX_PANELS];
    double legend_row;
    double legend_line;                  /* one line of a legend label, pt */
    struct plot_fixed_text text;
};

/* Data to pt on panel p's plot area. */
static inline double plot_map_x(const struct plot_geom *g, double x)
{
    return g->x0 + (x - g->xa.lo) / (g->xa.hi - g->xa.lo) * (g->x1 - g->x0);
}

static inline double plot_map_y(const struct plot_geom *g, int p, double y)
{
    const struct plot_axis *a = &g->ya[p];
    return g->y1[p] - (y - a->lo) / (a->hi - a->lo) * (g->y1[p] - g->y0[p]);
}

/* Clips cr to panel p's plot area grown by `by` pt on every side. */
void plot_coords_clip(cairo_t *cr, const struct plot_geom *g, int p, double by);

#endif
