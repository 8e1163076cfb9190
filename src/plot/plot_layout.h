/* plot_layout.h — where everything of a figure goes: canvas, plot areas,
 * axis ranges and ticks, legends; in points, y down.
 *
 * Ticks set the margins and the margins the ticks, so the layout iterates
 * to a fixed point before it settles the legends. */
#ifndef PRV_PLOT_LAYOUT_H
#define PRV_PLOT_LAYOUT_H

#include "plot/plot.h"
#include "plot/plot_axes.h"

struct plot_canvas;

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
void plot_layout_clip(cairo_t *cr, const struct plot_geom *g, int p, double by);

/* Extents of the finite data of the x axis (all panels) and of each
 * panel's y axis, marks included; lo > hi where there is none. */
void plot_data_extents(const struct plot_figure *fig, struct plot_extent *ex,
                       struct plot_extent ey[PLOT_MAX_PANELS]);
/* The extent, or [0, 1] when it holds no data. */
struct plot_extent plot_usable_extent(struct plot_extent e);

/* Lays out the figure at its size, measuring text on the canvas. */
void plot_layout_compute(struct plot_canvas *cv, const struct plot_figure *fig,
                         struct plot_geom *g);

/* The public view of a layout, in device units (pt × scale). */
void plot_layout_export(const struct plot_geom *g, int n_panels, double scale,
                        struct plot_layout *out);

#endif
