/* plot_legend.c — legend size, placement and drawing for plot_legend.h. */
#include "plot/plot_legend.h"

#include "plot/plot_coords.h"
#include "plot/plot_hits.h"
#include "plot/plot_internal.h"
#include "plot/plot_marks.h"
#include "plot/plot_style.h"
#include "plot/plot_text.h"

#include <math.h>

static const double legend_inset = 4.0; /* legend to plot frame */
static const double legend_pad = 4.0, legend_sample = 22.0;
static const unsigned legend_edge_rgb = 0x999999;

static struct plot_text_req legend_text(const struct plot_figure *fig,
                                        const char *label)
{
    return (struct plot_text_req){.markup = label, .size = plot_font_legend,
                                  .max_width = 0.4 * fig->width_mm *
                                               PLOT_PT_PER_MM,
                                  .max_lines = 2};
}

/* The height of the row of a label h high: one legend row, and a line more
 * for a label too long for one (wrapped rather than cut, so the legend
 * hides nothing). */
static double entry_height(const struct plot_geom *g, double h)
{
    return h > 1.5 * g->legend_line ? g->legend_row + (h - g->legend_line) : g->legend_row;
}

void plot_legend_measure(struct plot_canvas *cv, const struct plot_figure *fig,
                         struct plot_geom *g)
{
    double w, h;
    struct plot_text_req sample = plot_text_tick("Mg"), line = legend_text(fig, "Mg");
    plot_text_size(cv, &sample, &w, &h);
    g->legend_row = fmax(h, 9.0);
    plot_text_size(cv, &line, &w, &g->legend_line);
    for (int p = 0; p < fig->n_panels; p++) {
        const struct plot_panel *pn = &fig->panel[p];
        double widest = 0, rows_h = 0;
        int rows = 0;
        for (size_t i = 0; i < pn->n_series; i++) {
            if (!pn->series[i].label)
                continue;
            struct plot_text_req q = legend_text(fig, pn->series[i].label);
            plot_text_size(cv, &q, &w, &h);
            widest = fmax(widest, w);
            rows_h += entry_height(g, h);
            rows++;
        }
        g->legend_w[p] = rows ? 2 * legend_pad + legend_sample + 4 + widest : 0;
        g->legend_h[p] = rows ? 2 * legend_pad + rows_h : 0;
    }
}

/* ---- Placement -------------------------------------------------------------------- */

static int legend_clear(struct plot_canvas *cv, const struct plot_figure *fig,
                        const struct plot_geom *g, int p, struct plot_rect rc)
{
    const struct plot_panel *pn = &fig->panel[p];
    struct plot_rect wide = plot_rect_grown(rc, 1.5);
    for (size_t i = 0; i < pn->n_series; i++)
        if (plot_series_hits(g, p, &pn->series[i], &wide))
            return 0;
    for (size_t i = 0; i < pn->n_marks; i++)
        if (plot_mark_hits(cv, g, p, pn, &pn->marks[i], &wide))
            return 0;
    return 1;
}

/* Upper right, upper left, lower right, lower left, then the middle of the
 * top and of the bottom edge (between two groups of data, as a study's
 * histograms at two set pressures leave): the first free one. */
static int legend_corner(struct plot_canvas *cv, const struct plot_figure *fig,
                         const struct plot_geom *g, int p,
                         struct plot_rect *out)
{
    double w = g->legend_w[p], h = g->legend_h[p];
    if (w > g->x1 - g->x0 - 2 * legend_inset ||
        h > g->y1[p] - g->y0[p] - 2 * legend_inset)
        return 0;
    double left = g->x0 + legend_inset, right = g->x1 - legend_inset - w;
    double top = g->y0[p] + legend_inset, bottom = g->y1[p] - legend_inset - h;
    double middle = 0.5 * (g->x0 + g->x1 - w);
    const double corners[6][2] = {{right, top},   {left, top},    {right, bottom},
                                  {left, bottom}, {middle, top}, {middle, bottom}};
    for (int c = 0; c < 6; c++) {
        struct plot_rect rc = {corners[c][0], corners[c][1],
                               corners[c][0] + w, corners[c][1] + h};
        if (legend_clear(cv, fig, g, p, rc)) {
            *out = rc;
            return 1;
        }
    }
    return 0;
}

int plot_legend_place(struct plot_canvas *cv, const struct plot_figure *fig,
                      struct plot_geom *g)
{
    int moved_out = 0;
    for (int p = 0; p < fig->n_panels; p++) {
        g->legend[p] = (struct plot_rect){0, 0, 0, 0};
        if (g->legend_w[p] <= 0)
            continue;
        if (!g->legend_out[p] && legend_corner(cv, fig, g, p, &g->legend[p]))
            continue;
        moved_out |= !g->legend_out[p];
        g->legend_out[p] = 1;
        double left = g->x1 + plot_legend_gap_out, top = g->y0[p];
        g->legend[p] = (struct plot_rect){left, top, left + g->legend_w[p],
                                          top + g->legend_h[p]};
    }
    return moved_out;
}

/* ---- Drawing ------------------------------------------------------------------------ */

/* What the series looks like, on a row centred at y from x on. */
static void draw_sample(cairo_t *cr, const struct plot_series *s, double x,
                        double y)
{
    if (plot_series_is_band(s)) {
        cairo_rectangle(cr, x, y - 3.5, legend_sample, 7);
        plot_style_band_fill(cr, s->style);
        cairo_fill(cr);
        return;
    }
    if (plot_series_has_line(s)) {
        plot_style_series_line(cr, s->style);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + legend_sample, y);
        cairo_stroke(cr);
    }
    if (plot_series_has_markers(s))
        plot_style_marker(cr, s->style, x + legend_sample / 2, y);
}

static void draw_box(cairo_t *cr, const struct plot_rect *rc)
{
    cairo_rectangle(cr, rc->x0, rc->y0, rc->x1 - rc->x0, rc->y1 - rc->y0);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    plot_style_plain_line(cr, legend_edge_rgb, 0.5);
    cairo_stroke(cr);
}

void plot_legend_draw(struct plot_canvas *cv, const struct plot_figure *fig,
                      const struct plot_geom *g, int p)
{
    const struct plot_rect *rc = &g->legend[p];
    if (rc->x1 <= rc->x0)
        return;
    draw_box(cv->cr, rc);
    const struct plot_panel *pn = &fig->panel[p];
    double top = rc->y0 + legend_pad;
    double sample_x = rc->x0 + legend_pad;
    for (size_t i = 0; i < pn->n_series; i++) {
        const struct plot_series *s = &pn->series[i];
        if (!s->label)
            continue;
        struct plot_text_req q = legend_text(fig, s->label);
        double w, h;
        plot_text_size(cv, &q, &w, &h);
        double row_h = entry_height(g, h), y = top + row_h / 2;
        draw_sample(cv->cr, s, sample_x, y);
        struct plot_text_place at = {sample_x + legend_sample + 4, y, 0, 0.5, 0,
                                     PLOT_TEXT_LEGEND, p};
        plot_text_draw(cv, &q, &at);
        top += row_h;
    }
}
