/* plot_axes.c — tick choice and axis drawing for plot_axes.h. */
#include "plot/plot_axes.h"

#include "plot/plot_coords.h"
#include "plot/plot_internal.h"
#include "plot/plot_style.h"
#include "plot/plot_text.h"

#include <math.h>

static const double axis_width = 0.8, grid_width = 0.5, minor_width = 0.6;
static const double tick_minor = 2.0;
static const unsigned grid_rgb = 0xDDDDDD;

static double tick_label_width(struct plot_canvas *cv,
                               const struct plot_ticks *tk, double v)
{
    char label[64];
    double w, h;
    plot_ticks_format(tk, v, label, sizeof label);
    struct plot_text_req q = plot_text_tick(label);
    plot_text_size(cv, &q, &w, &h);
    return w;
}

/* Do labels centred on the ticks along a length keep clear of each other? */
static int x_labels_fit(struct plot_canvas *cv, const struct plot_axis *a,
                        double len)
{
    double prev_right = -INFINITY;
    for (int i = 0; i < a->tk.n; i++) {
        double w = tick_label_width(cv, &a->tk, a->tk.v[i]);
        double centre = (a->tk.v[i] - a->lo) / (a->hi - a->lo) * len;
        if (centre - w / 2 < prev_right + 4.0)
            return 0;
        prev_right = centre + w / 2;
    }
    return 1;
}

static int y_labels_fit(double label_h, const struct plot_axis *a, double len)
{
    if (a->tk.n < 2)
        return 1;
    double gap = (a->tk.v[1] - a->tk.v[0]) / (a->hi - a->lo) * len;
    return gap >= label_h + 1.0;
}

static int whole_number(double v)
{
    return v >= 1.0 && v == floor(v);
}

void plot_axis_choose(struct plot_canvas *cv, struct plot_axis *a,
                      struct plot_extent data, double flo, double fhi,
                      double len, double spacing, int horizontal,
                      double label_h)
{
    int fixed = plot_fixed_range(flo, fhi);
    double lo = fixed ? flo : data.lo, hi = fixed ? fhi : data.hi;
    /* About one tick per spacing, but at least four on an axis with room
     * for them at half that spacing: a plot narrowed by a legend beside it
     * otherwise gets two or three labels (0 and 0.2 over 0 to 0.3). */
    int target = (int)lround(len / spacing);
    if (target < 4 && len >= 4 * 0.5 * spacing)
        target = 4;
    target = target < 2 ? 2 : target > 10 ? 10 : target;
    for (; target >= 2; target--) {
        if (plot_ticks_choose(lo, hi, target, !fixed, &a->tk) != 0)
            break;
        a->lo = a->tk.lo;
        a->hi = a->tk.hi;
        if (a->whole && !whole_number(a->tk.step) && target > 2)
            continue;
        int fits = horizontal ? x_labels_fit(cv, a, len)
                              : y_labels_fit(label_h, a, len);
        if (fits)
            return;
    }
}

double plot_axis_widest_label(struct plot_canvas *cv, const struct plot_axis *a)
{
    double widest = 0;
    for (int i = 0; i < a->tk.n; i++)
        widest = fmax(widest, tick_label_width(cv, &a->tk, a->tk.v[i]));
    return widest;
}

double plot_axis_label_overhang(struct plot_canvas *cv,
                                const struct plot_axis *a)
{
    if (a->tk.n == 0)
        return 0;
    double last = a->tk.v[a->tk.n - 1];
    double w = tick_label_width(cv, &a->tk, last);
    /* only the part beyond the plot's right edge needs a margin */
    double pos = (last - a->lo) / (a->hi - a->lo);
    return pos > 0.999 ? w / 2 : 0;
}

void plot_axes_draw_grid(cairo_t *cr, const struct plot_geom *g, int p)
{
    plot_style_plain_line(cr, grid_rgb, grid_width);
    for (int i = 0; i < g->xa.tk.n; i++) {
        double x = plot_map_x(g, g->xa.tk.v[i]);
        if (x > g->x0 + 0.5 && x < g->x1 - 0.5) {
            cairo_move_to(cr, x, g->y0[p]);
            cairo_line_to(cr, x, g->y1[p]);
        }
    }
    for (int i = 0; i < g->ya[p].tk.n; i++) {
        double y = plot_map_y(g, p, g->ya[p].tk.v[i]);
        if (y > g->y0[p] + 0.5 && y < g->y1[p] - 0.5) {
            cairo_move_to(cr, g->x0, y);
            cairo_line_to(cr, g->x1, y);
        }
    }
    cairo_stroke(cr);
}

/* Where v of the axis lands on from..to (pt). */
static double axis_pos(const struct plot_axis *a, double v, double from,
                       double to)
{
    return from + (v - a->lo) / (a->hi - a->lo) * (to - from);
}

/* One tick at pos along the axis, out of the frame edge at `edge`: down
 * from a horizontal axis, left of a vertical one. */
static void tick_path(cairo_t *cr, double pos, double edge, double length,
                      int horizontal)
{
    if (horizontal) {
        cairo_move_to(cr, pos, edge);
        cairo_line_to(cr, pos, edge + length);
    } else {
        cairo_move_to(cr, edge, pos);
        cairo_line_to(cr, edge - length, pos);
    }
}

/* Minor ticks every 1/minors of a step, inside the axis range. */
static void draw_minor_ticks(cairo_t *cr, const struct plot_axis *a,
                             int minors, double from, double to, double edge,
                             int horizontal)
{
    plot_style_plain_line(cr, 0x000000, minor_width);
    double minor_step = a->tk.step / minors;
    double first = ceil((a->lo - 1e-9 * a->tk.step) / minor_step);
    for (double k = first;; k++) {
        double v = k * minor_step;
        if (v > a->hi + 1e-9 * a->tk.step)
            break;
        tick_path(cr, axis_pos(a, v, from, to), edge, tick_minor, horizontal);
    }
    cairo_stroke(cr);
}

static void draw_major_ticks(cairo_t *cr, const struct plot_axis *a,
                             double from, double to, double edge,
                             int horizontal)
{
    plot_style_plain_line(cr, 0x000000, axis_width);
    for (int i = 0; i < a->tk.n; i++)
        tick_path(cr, axis_pos(a, a->tk.v[i], from, to), edge, plot_tick_major,
                  horizontal);
    cairo_stroke(cr);
}

/* The ticks of an axis mapped onto from..to (pt) along the edge. */
static void draw_ticks_along(cairo_t *cr, const struct plot_axis *a,
                             double from, double to, double edge,
                             int horizontal)
{
    int minors = plot_ticks_minor_count(&a->tk);
    /* a step of 1 has no whole minor ticks, one of 2 only the odd numbers */
    if (a->whole && whole_number(a->tk.step) && fmod(a->tk.step, minors) != 0)
        minors = (int)a->tk.step;
    if (minors > 1)
        draw_minor_ticks(cr, a, minors, from, to, edge, horizontal);
    draw_major_ticks(cr, a, from, to, edge, horizontal);
}

void plot_axes_draw_frame(cairo_t *cr, const struct plot_geom *g, int p)
{
    plot_style_plain_line(cr, 0x000000, axis_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    cairo_rectangle(cr, g->x0, g->y0[p], g->x1 - g->x0, g->y1[p] - g->y0[p]);
    cairo_stroke(cr);
    draw_ticks_along(cr, &g->xa, g->x0, g->x1, g->y1[p], 1);
    draw_ticks_along(cr, &g->ya[p], g->y1[p], g->y0[p], g->x0, 0);
}

void plot_axes_draw_tick_labels(struct plot_canvas *cv,
                                const struct plot_geom *g, int p, int with_x)
{
    char label[64];
    for (int i = 0; i < g->ya[p].tk.n; i++) {
        plot_ticks_format(&g->ya[p].tk, g->ya[p].tk.v[i], label, sizeof label);
        struct plot_text_req q = plot_text_tick(label);
        struct plot_text_place at = {
            g->x0 - plot_tick_major - plot_text_gap,
            plot_map_y(g, p, g->ya[p].tk.v[i]), 1, 0.5, 0, PLOT_TEXT_YTICK, p};
        plot_text_draw(cv, &q, &at);
    }
    for (int i = 0; with_x && i < g->xa.tk.n; i++) {
        plot_ticks_format(&g->xa.tk, g->xa.tk.v[i], label, sizeof label);
        struct plot_text_req q = plot_text_tick(label);
        struct plot_text_place at = {
            plot_map_x(g, g->xa.tk.v[i]),
            g->y1[p] + plot_tick_major + plot_text_gap, 0.5, 0, 0,
            PLOT_TEXT_XTICK, p};
        plot_text_draw(cv, &q, &at);
    }
}
