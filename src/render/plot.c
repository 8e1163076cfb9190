/* plot.c — figure model, layout, drawing and CSV for plot.h.
 *
 * All layout is done in points (1/72 in) in cairo user space; the PNG surface
 * scales user space by dpi/72, so one drawing code serves PNG, SVG and PDF.
 * Pango runs at a fixed 72 dpi resolution with hint metrics off, so text
 * sizes in points are the same at every output resolution. */
#include "render/plot.h"

#include "io/atomic.h"
#include "render/ticks.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- Style --------------------------------------------------------------- */

#define PT_PER_MM (72.0 / 25.4)
#define HALF_TURN 3.14159265358979323846 /* M_PI is not C11 */

static const char font_family[] = "DejaVu Sans";
static const double font_tick = 8.0, font_label = 9.0, font_legend = 8.0,
                    font_title = 10.0, font_note = 8.0;

static const double line_width = 1.5, axis_width = 0.8, grid_width = 0.5,
                    minor_width = 0.6, mark_line_width = 0.7,
                    arrow_width = 0.7;
static const double tick_major = 3.5, tick_minor = 2.0;
static const double canvas_pad = 6.0;   /* free border of the canvas */
static const double text_gap = 3.0;     /* between tick, label and text */
static const double legend_inset = 4.0; /* legend to plot frame */
static const double legend_pad = 4.0, legend_sample = 22.0;
static const double marker_radius = 2.6;

/* Okabe–Ito; yellow last because it is faint on white. */
static const unsigned palette[] = {0x000000, 0xE69F00, 0x56B4E9, 0x009E73,
                                   0x0072B2, 0xD55E00, 0xCC79A7, 0xF0E442};
enum { N_STYLES = sizeof palette / sizeof palette[0] };

/* One dash pattern per colour so series stay apart in greyscale (pt). */
static const struct {
    int n;
    double on_off[6];
} dashes[N_STYLES] = {
    {0, {0}},
    {2, {6.0, 3.0}},
    {2, {1.5, 2.0}},
    {4, {8.0, 2.5, 1.5, 2.5}},
    {2, {3.0, 2.0}},
    {2, {11.0, 3.0}},
    {6, {8.0, 2.0, 1.5, 2.0, 1.5, 2.0}},
    {4, {4.5, 1.5, 1.5, 1.5}},
};

enum marker_shape { MK_CIRCLE, MK_SQUARE, MK_TRIANGLE, MK_DIAMOND,
                    MK_TRIANGLE_DOWN, N_SHAPES };

static const unsigned grid_rgb = 0xDDDDDD, mark_rgb = 0x555555,
                      legend_edge_rgb = 0x999999;

/* ---- Figure model ---------------------------------------------------------- */

enum series_kind { S_LINE, S_MARKERS, S_BAND, S_HBAND };

struct series {
    enum series_kind kind;
    char *label;        /* NULL: no legend entry */
    size_t n;
    double *x, *y, *y2; /* y2: upper edge of a band */
    double c_lo, c_hi;  /* constant band */
    int style;          /* index into palette/dashes/shapes */
};

enum mark_kind { M_HLINE, M_VLINE, M_ARROW, M_DIMENSION };

struct mark {
    enum mark_kind kind;
    char *text;         /* may be NULL */
    double x0, y0, x1, y1;
    double dx_mm, dy_mm;
};

struct panel {
    char *ylabel;
    double ylo, yhi;    /* fixed range when ylo < yhi */
    struct series *series;
    size_t n_series;
    struct mark *marks;
    size_t n_marks;
};

struct plot_figure {
    int n_panels;
    double width_mm, height_mm;
    char *title, *xlabel;
    double xlo, xhi;
    struct panel panel[PLOT_MAX_PANELS];
};

static int fail(char *err, size_t errlen, const char *fmt, ...)
{
    if (err && errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static char *copy_string(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c)
        memcpy(c, s, n);
    return c;
}

static double *copy_doubles(const double *v, size_t n)
{
    double *c = malloc((n ? n : 1) * sizeof *c);
    if (c && n)
        memcpy(c, v, n * sizeof *c);
    return c;
}

struct plot_figure *plot_figure_new(int n_panels, double width_mm,
                                    double height_mm, char *err, size_t errlen)
{
    if (n_panels < 1 || n_panels > PLOT_MAX_PANELS) {
        fail(err, errlen, "plot: %d panels (1..%d)", n_panels, PLOT_MAX_PANELS);
        return NULL;
    }
    struct plot_figure *fig = calloc(1, sizeof *fig);
    if (!fig) {
        fail(err, errlen, "plot: out of memory");
        return NULL;
    }
    fig->n_panels = n_panels;
    fig->width_mm = width_mm > 0 ? width_mm : 160.0;
    fig->height_mm = height_mm > 0 ? height_mm
                     : n_panels == 1 ? 100.0 : 20.0 + 60.0 * n_panels;
    fig->xlo = fig->xhi = NAN;
    for (int p = 0; p < n_panels; p++)
        fig->panel[p].ylo = fig->panel[p].yhi = NAN;
    return fig;
}

static void free_panel(struct panel *pn)
{
    for (size_t i = 0; i < pn->n_series; i++) {
        struct series *s = &pn->series[i];
        free(s->label);
        free(s->x);
        free(s->y);
        free(s->y2);
    }
    for (size_t i = 0; i < pn->n_marks; i++)
        free(pn->marks[i].text);
    free(pn->series);
    free(pn->marks);
    free(pn->ylabel);
}

void plot_figure_free(struct plot_figure *fig)
{
    if (!fig)
        return;
    for (int p = 0; p < fig->n_panels; p++)
        free_panel(&fig->panel[p]);
    free(fig->title);
    free(fig->xlabel);
    free(fig);
}

static int replace_string(char **slot, const char *markup, char *err,
                          size_t errlen)
{
    char *c = copy_string(markup);
    if (markup && !c)
        return fail(err, errlen, "plot: out of memory");
    free(*slot);
    *slot = c;
    return 0;
}

static int check_panel(const struct plot_figure *fig, int panel, char *err,
                       size_t errlen)
{
    if (!fig || panel < 0 || panel >= fig->n_panels)
        return fail(err, errlen, "plot: no panel %d", panel);
    return 0;
}

int plot_set_title(struct plot_figure *fig, const char *markup, char *err,
                   size_t errlen)
{
    return replace_string(&fig->title, markup, err, errlen);
}

int plot_set_xlabel(struct plot_figure *fig, const char *markup, char *err,
                    size_t errlen)
{
    return replace_string(&fig->xlabel, markup, err, errlen);
}

int plot_set_ylabel(struct plot_figure *fig, int panel, const char *markup,
                    char *err, size_t errlen)
{
    if (check_panel(fig, panel, err, errlen) != 0)
        return -1;
    return replace_string(&fig->panel[panel].ylabel, markup, err, errlen);
}

void plot_set_xrange(struct plot_figure *fig, double lo, double hi)
{
    fig->xlo = lo;
    fig->xhi = hi;
}

void plot_set_yrange(struct plot_figure *fig, int panel, double lo, double hi)
{
    if (panel < 0 || panel >= fig->n_panels)
        return;
    fig->panel[panel].ylo = lo;
    fig->panel[panel].yhi = hi;
}

static int fixed_range(double lo, double hi)
{
    return isfinite(lo) && isfinite(hi) && lo < hi;
}

/* Appends a series with the panel's next style; the arrays are copied. */
static int add_series(struct plot_figure *fig, int panel, struct series s,
                      const double *x, const double *y, const double *y2,
                      char *err, size_t errlen)
{
    if (check_panel(fig, panel, err, errlen) != 0)
        return -1;
    struct panel *pn = &fig->panel[panel];
    struct series *grown =
        realloc(pn->series, (pn->n_series + 1) * sizeof *grown);
    if (!grown)
        return fail(err, errlen, "plot: out of memory");
    pn->series = grown;
    /* bands are background: they count apart from lines and markers, so
     * the first line stays black and solid whatever order things come in */
    int is_band = s.kind == S_BAND || s.kind == S_HBAND;
    int same_kind = 0;
    for (size_t i = 0; i < pn->n_series; i++)
        same_kind += (pn->series[i].kind == S_BAND ||
                      pn->series[i].kind == S_HBAND) == is_band;
    s.style = same_kind % N_STYLES;
    s.x = x ? copy_doubles(x, s.n) : NULL;
    s.y = y ? copy_doubles(y, s.n) : NULL;
    s.y2 = y2 ? copy_doubles(y2, s.n) : NULL;
    const char *wanted_label = s.label;
    s.label = copy_string(wanted_label);
    if ((wanted_label && !s.label) || (x && !s.x) || (y && !s.y) ||
        (y2 && !s.y2)) {
        free(s.label);
        free(s.x);
        free(s.y);
        free(s.y2);
        return fail(err, errlen, "plot: out of memory");
    }
    pn->series[pn->n_series++] = s;
    return 0;
}

static int check_arrays(size_t n, const double *x, const double *y,
                        char *err, size_t errlen)
{
    if (n > 0 && (!x || !y))
        return fail(err, errlen, "plot: %zu points but no data", n);
    return 0;
}

int plot_add_line(struct plot_figure *fig, int panel, const char *label,
                  const double *x, const double *y, size_t n, char *err,
                  size_t errlen)
{
    if (check_arrays(n, x, y, err, errlen) != 0)
        return -1;
    struct series s = {.kind = S_LINE, .label = (char *)label, .n = n};
    return add_series(fig, panel, s, x, y, NULL, err, errlen);
}

int plot_add_markers(struct plot_figure *fig, int panel, const char *label,
                     const double *x, const double *y, size_t n, char *err,
                     size_t errlen)
{
    if (check_arrays(n, x, y, err, errlen) != 0)
        return -1;
    struct series s = {.kind = S_MARKERS, .label = (char *)label, .n = n};
    return add_series(fig, panel, s, x, y, NULL, err, errlen);
}

int plot_add_band(struct plot_figure *fig, int panel, const char *label,
                  const double *x, const double *ylo, const double *yhi,
                  size_t n, char *err, size_t errlen)
{
    if (check_arrays(n, x, ylo, err, errlen) != 0 ||
        check_arrays(n, x, yhi, err, errlen) != 0)
        return -1;
    struct series s = {.kind = S_BAND, .label = (char *)label, .n = n};
    return add_series(fig, panel, s, x, ylo, yhi, err, errlen);
}

int plot_add_hband(struct plot_figure *fig, int panel, const char *label,
                   double ylo, double yhi, char *err, size_t errlen)
{
    if (!isfinite(ylo) || !isfinite(yhi))
        return fail(err, errlen, "plot: band limits not finite");
    struct series s = {.kind = S_HBAND, .label = (char *)label,
                       .c_lo = fmin(ylo, yhi), .c_hi = fmax(ylo, yhi)};
    return add_series(fig, panel, s, NULL, NULL, NULL, err, errlen);
}

static int add_mark(struct plot_figure *fig, int panel, struct mark m,
                    char *err, size_t errlen)
{
    if (check_panel(fig, panel, err, errlen) != 0)
        return -1;
    struct panel *pn = &fig->panel[panel];
    struct mark *grown = realloc(pn->marks, (pn->n_marks + 1) * sizeof *grown);
    if (!grown)
        return fail(err, errlen, "plot: out of memory");
    pn->marks = grown;
    const char *wanted_text = m.text;
    m.text = copy_string(wanted_text);
    if (wanted_text && !m.text)
        return fail(err, errlen, "plot: out of memory");
    pn->marks[pn->n_marks++] = m;
    return 0;
}

int plot_add_hline(struct plot_figure *fig, int panel, double y,
                   const char *label, char *err, size_t errlen)
{
    if (!isfinite(y))
        return fail(err, errlen, "plot: marker line not finite");
    struct mark m = {.kind = M_HLINE, .text = (char *)label, .y0 = y, .y1 = y};
    return add_mark(fig, panel, m, err, errlen);
}

int plot_add_vline(struct plot_figure *fig, int panel, double x,
                   const char *label, char *err, size_t errlen)
{
    if (!isfinite(x))
        return fail(err, errlen, "plot: marker line not finite");
    if (panel >= 0) {
        struct mark m = {.kind = M_VLINE, .text = (char *)label, .x0 = x};
        return add_mark(fig, panel, m, err, errlen);
    }
    for (int p = 0; p < fig->n_panels; p++) {
        struct mark m = {.kind = M_VLINE, .text = p == 0 ? (char *)label : NULL,
                         .x0 = x};
        if (add_mark(fig, p, m, err, errlen) != 0)
            return -1;
    }
    return 0;
}

int plot_add_arrow(struct plot_figure *fig, int panel, double x, double y,
                   double dx_mm, double dy_mm, const char *text, char *err,
                   size_t errlen)
{
    if (!isfinite(x) || !isfinite(y))
        return fail(err, errlen, "plot: annotation point not finite");
    struct mark m = {.kind = M_ARROW, .text = (char *)text, .x0 = x, .y0 = y,
                     .dx_mm = dx_mm, .dy_mm = dy_mm};
    return add_mark(fig, panel, m, err, errlen);
}

int plot_add_dimension(struct plot_figure *fig, int panel, double x0,
                       double y0, double x1, double y1, const char *text,
                       char *err, size_t errlen)
{
    if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1))
        return fail(err, errlen, "plot: dimension end not finite");
    struct mark m = {.kind = M_DIMENSION, .text = (char *)text,
                     .x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1};
    return add_mark(fig, panel, m, err, errlen);
}

/* ---- Text ------------------------------------------------------------------ */

struct render {
    cairo_t *cr;
    PangoContext *pango;
    plot_text_fn on_text;
    void *user;
};

struct text_req {
    const char *markup;
    double size;      /* pt */
    int bold;
    double max_width; /* pt; <= 0: unlimited */
    int max_lines;    /* 1: ellipsize on one line; > 1: wrap, then ellipsize */
    int centred;      /* centre wrapped lines */
};

/* Pango 1.50 sizes <sub>/<sup> by font_scale, which it computes from the
 * device-space font size: under the PNG's dpi/72 scale the scripts come out
 * larger than the text. Spans with an absolute size and rise (in 1/1024 pt
 * of user space) look the same at every scale. */
static const struct {
    const char *tag;
    double size, rise; /* fractions of the font size */
} scripts[] = {{"<sub>", 0.72, -0.20}, {"</sub>", 0, 0},
               {"<sup>", 0.72, 0.36}, {"</sup>", 0, 0}};

static char *rewrite_scripts(const char *markup, double size)
{
    size_t n = strlen(markup), tags = 0;
    for (const char *c = strchr(markup, '<'); c; c = strchr(c + 1, '<'))
        tags++;
    char *out = malloc(n + 48 * tags + 1);
    if (!out)
        return NULL;
    char *o = out;
    for (const char *c = markup; *c;) {
        size_t k = 0;
        while (k < sizeof scripts / sizeof *scripts &&
               strncmp(c, scripts[k].tag, strlen(scripts[k].tag)) != 0)
            k++;
        if (k == sizeof scripts / sizeof *scripts) {
            *o++ = *c++;
            continue;
        }
        if (scripts[k].size > 0)
            o += sprintf(o, "<span size=\"%ld\" rise=\"%ld\">",
                         lround(scripts[k].size * size * PANGO_SCALE),
                         lround(scripts[k].rise * size * PANGO_SCALE));
        else
            o += sprintf(o, "</span>");
        c += strlen(scripts[k].tag);
    }
    *o = '\0';
    return out;
}

/* Invalid markup is shown as plain text rather than dropped. */
static void set_layout_text(PangoLayout *layout, const char *markup,
                            double size)
{
    char *spans = rewrite_scripts(markup, size);
    GError *error = NULL;
    if (spans && pango_parse_markup(spans, -1, 0, NULL, NULL, NULL, &error)) {
        pango_layout_set_markup(layout, spans, -1);
        free(spans);
        return;
    }
    if (error)
        g_error_free(error);
    free(spans);
    pango_layout_set_text(layout, markup, -1);
}

static PangoLayout *make_layout(struct render *r, const struct text_req *q)
{
    PangoLayout *layout = pango_layout_new(r->pango);
    PangoFontDescription *font = pango_font_description_new();
    pango_font_description_set_family(font, font_family);
    pango_font_description_set_size(font, (gint)lround(q->size * PANGO_SCALE));
    pango_font_description_set_weight(font, q->bold ? PANGO_WEIGHT_BOLD
                                                    : PANGO_WEIGHT_NORMAL);
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);
    if (q->max_width > 0) {
        pango_layout_set_width(layout, (int)floor(q->max_width * PANGO_SCALE));
        pango_layout_set_ellipsize(layout, PANGO_ELLIPSIZE_END);
        if (q->max_lines > 1) {
            pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
            pango_layout_set_height(layout, -q->max_lines);
        }
    }
    if (q->centred)
        pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
    set_layout_text(layout, q->markup, q->size);
    return layout;
}

/* Logical extent in pt: x offset (non-zero for centred lines), width and
 * height. Logical, not ink, boxes so that spacing includes line height. */
static void layout_box(PangoLayout *layout, double *x, double *w, double *h)
{
    PangoRectangle logical;
    pango_layout_get_extents(layout, NULL, &logical);
    *x = (double)logical.x / PANGO_SCALE;
    *w = (double)logical.width / PANGO_SCALE;
    *h = (double)logical.height / PANGO_SCALE;
}

static void text_size(struct render *r, const struct text_req *q, double *w,
                      double *h)
{
    PangoLayout *layout = make_layout(r, q);
    double x;
    layout_box(layout, &x, w, h);
    g_object_unref(layout);
}

static struct plot_rect device_bounds(cairo_t *cr, double x0, double y0,
                                      double x1, double y1)
{
    double xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    struct plot_rect b = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < 4; i++) {
        cairo_user_to_device(cr, &xs[i], &ys[i]);
        b.x0 = fmin(b.x0, xs[i]);
        b.y0 = fmin(b.y0, ys[i]);
        b.x1 = fmax(b.x1, xs[i]);
        b.y1 = fmax(b.y1, ys[i]);
    }
    return b;
}

struct text_place {
    double x, y;     /* anchor point, pt */
    double ax, ay;   /* anchor within the box: 0 left/top .. 1 right/bottom */
    int vertical;    /* 1: rotated to read bottom to top */
    enum plot_text_role role;
    int panel;
};

/* Draws the text with its anchor at (x, y) and reports its device-space box
 * to the text callback (for vertical text, the rotated box). */
static void draw_text(struct render *r, const struct text_req *q,
                      const struct text_place *at)
{
    PangoLayout *layout = make_layout(r, q);
    double lx, w, h;
    layout_box(layout, &lx, &w, &h);
    cairo_t *cr = r->cr;
    cairo_save(cr);
    cairo_translate(cr, at->x, at->y);
    if (at->vertical)
        cairo_rotate(cr, -HALF_TURN / 2);
    double left = -at->ax * w, top = -at->ay * h;
    cairo_move_to(cr, left - lx, top);
    pango_cairo_update_context(cr, r->pango);
    pango_layout_context_changed(layout);
    cairo_set_source_rgb(cr, 0, 0, 0);
    pango_cairo_show_layout(cr, layout);
    if (r->on_text) {
        struct plot_text_box box = {
            .role = at->role, .panel = at->panel,
            .box = device_bounds(cr, left, top, left + w, top + h),
            .shortened = pango_layout_is_ellipsized(layout),
            .markup = q->markup};
        r->on_text(r->user, &box);
    }
    cairo_restore(cr);
    pango_cairo_update_context(cr, r->pango);
    g_object_unref(layout);
}

/* ---- Geometry ------------------------------------------------------------- */

struct axis {
    struct plot_ticks tk;
    double lo, hi;
};

struct geom {
    double width, height;                /* canvas, pt */
    double x0, x1;                       /* plot area, shared by panels */
    double y0[PLOT_MAX_PANELS], y1[PLOT_MAX_PANELS];
    struct axis xa, ya[PLOT_MAX_PANELS];
    int legend_out[PLOT_MAX_PANELS];
    struct plot_rect legend[PLOT_MAX_PANELS]; /* pt; zero size: none */
    double legend_w[PLOT_MAX_PANELS], legend_h[PLOT_MAX_PANELS];
    double legend_row;
};

static double map_x(const struct geom *g, double x)
{
    return g->x0 + (x - g->xa.lo) / (g->xa.hi - g->xa.lo) * (g->x1 - g->x0);
}

static double map_y(const struct geom *g, int p, double y)
{
    const struct axis *a = &g->ya[p];
    return g->y1[p] - (y - a->lo) / (a->hi - a->lo) * (g->y1[p] - g->y0[p]);
}

struct extent {
    double lo, hi;
};

static void extend(struct extent *e, double v)
{
    if (!isfinite(v))
        return;
    e->lo = fmin(e->lo, v);
    e->hi = fmax(e->hi, v);
}

static void series_extent(const struct series *s, struct extent *ex,
                          struct extent *ey)
{
    if (s->kind == S_HBAND) {
        extend(ey, s->c_lo);
        extend(ey, s->c_hi);
        return;
    }
    for (size_t i = 0; i < s->n; i++) {
        int visible = isfinite(s->x[i]) && isfinite(s->y[i]);
        if (s->kind == S_BAND)
            visible = visible && isfinite(s->y2[i]);
        if (!visible)
            continue;
        extend(ex, s->x[i]);
        extend(ey, s->y[i]);
        if (s->y2)
            extend(ey, s->y2[i]);
    }
}

static void mark_extent(const struct mark *m, struct extent *ex,
                        struct extent *ey)
{
    switch (m->kind) {
    case M_HLINE: extend(ey, m->y0); break;
    case M_VLINE: extend(ex, m->x0); break;
    case M_ARROW: extend(ex, m->x0); extend(ey, m->y0); break;
    case M_DIMENSION:
        extend(ex, m->x0); extend(ex, m->x1);
        extend(ey, m->y0); extend(ey, m->y1);
        break;
    }
}

/* Data extents of the x axis (all panels) and of each panel's y axis. */
static void data_extents(const struct plot_figure *fig, struct extent *ex,
                         struct extent ey[PLOT_MAX_PANELS])
{
    *ex = (struct extent){INFINITY, -INFINITY};
    for (int p = 0; p < fig->n_panels; p++) {
        const struct panel *pn = &fig->panel[p];
        ey[p] = (struct extent){INFINITY, -INFINITY};
        for (size_t i = 0; i < pn->n_series; i++)
            series_extent(&pn->series[i], ex, &ey[p]);
        for (size_t i = 0; i < pn->n_marks; i++)
            mark_extent(&pn->marks[i], ex, &ey[p]);
    }
}

static struct extent usable_extent(struct extent e)
{
    if (e.lo > e.hi)
        return (struct extent){0.0, 1.0}; /* no data at all */
    return e;
}

static struct text_req tick_text(const char *label)
{
    return (struct text_req){.markup = label, .size = font_tick, .max_lines = 1};
}

/* Do labels centred on the ticks along a length keep clear of each other? */
static int x_labels_fit(struct render *r, const struct axis *a, double len)
{
    double prev_right = -INFINITY;
    for (int i = 0; i < a->tk.n; i++) {
        char label[64];
        double w, h;
        plot_ticks_format(&a->tk, a->tk.v[i], label, sizeof label);
        text_size(r, &(struct text_req){.markup = label, .size = font_tick,
                                        .max_lines = 1}, &w, &h);
        double centre = (a->tk.v[i] - a->lo) / (a->hi - a->lo) * len;
        if (centre - w / 2 < prev_right + 4.0)
            return 0;
        prev_right = centre + w / 2;
    }
    return 1;
}

static int y_labels_fit(double label_h, const struct axis *a, double len)
{
    if (a->tk.n < 2)
        return 1;
    double gap = (a->tk.v[1] - a->tk.v[0]) / (a->hi - a->lo) * len;
    return gap >= label_h + 1.0;
}

/* Ticks for an axis of `len` pt, one tick per `spacing` pt wanted, with
 * fewer ticks while the labels would collide. */
static void choose_axis(struct render *r, struct axis *a, struct extent data,
                        double flo, double fhi, double len, double spacing,
                        int horizontal, double label_h)
{
    int fixed = fixed_range(flo, fhi);
    double lo = fixed ? flo : data.lo, hi = fixed ? fhi : data.hi;
    int target = (int)lround(len / spacing);
    target = target < 2 ? 2 : target > 10 ? 10 : target;
    for (; target >= 2; target--) {
        if (plot_ticks_choose(lo, hi, target, !fixed, &a->tk) != 0)
            break;
        a->lo = a->tk.lo;
        a->hi = a->tk.hi;
        int fits = horizontal ? x_labels_fit(r, a, len)
                              : y_labels_fit(label_h, a, len);
        if (fits)
            return;
    }
}

static double widest_tick_label(struct render *r, const struct axis *a)
{
    double widest = 0;
    for (int i = 0; i < a->tk.n; i++) {
        char label[64];
        double w, h;
        plot_ticks_format(&a->tk, a->tk.v[i], label, sizeof label);
        text_size(r, &(struct text_req){.markup = label, .size = font_tick,
                                        .max_lines = 1}, &w, &h);
        widest = fmax(widest, w);
    }
    return widest;
}

static double last_tick_half_width(struct render *r, const struct axis *a)
{
    if (a->tk.n == 0)
        return 0;
    char label[64];
    double w, h;
    plot_ticks_format(&a->tk, a->tk.v[a->tk.n - 1], label, sizeof label);
    text_size(r, &(struct text_req){.markup = label, .size = font_tick,
                                    .max_lines = 1}, &w, &h);
    /* only the part beyond the plot's right edge needs a margin */
    double pos = (a->tk.v[a->tk.n - 1] - a->lo) / (a->hi - a->lo);
    return pos > 0.999 ? w / 2 : 0;
}

static struct text_req legend_text(const struct plot_figure *fig,
                                   const char *label)
{
    return (struct text_req){.markup = label, .size = font_legend,
                             .max_width = 0.4 * fig->width_mm * PT_PER_MM,
                             .max_lines = 1};
}

static void measure_legends(struct render *r, const struct plot_figure *fig,
                            struct geom *g)
{
    double w, h;
    struct text_req sample = tick_text("Mg");
    text_size(r, &sample, &w, &h);
    g->legend_row = fmax(h, 9.0);
    for (int p = 0; p < fig->n_panels; p++) {
        const struct panel *pn = &fig->panel[p];
        double widest = 0;
        int rows = 0;
        for (size_t i = 0; i < pn->n_series; i++) {
            if (!pn->series[i].label)
                continue;
            struct text_req q = legend_text(fig, pn->series[i].label);
            text_size(r, &q, &w, &h);
            widest = fmax(widest, w);
            rows++;
        }
        g->legend_w[p] = rows ? 2 * legend_pad + legend_sample + 4 + widest : 0;
        g->legend_h[p] = rows ? 2 * legend_pad + rows * g->legend_row : 0;
    }
}

/* ---- Where marks put their text --------------------------------------------- */

static struct text_req note_text(const char *text)
{
    return (struct text_req){.markup = text, .size = font_note, .max_lines = 1,
                             .max_width = 60 * PT_PER_MM};
}

static struct plot_rect box_at(const struct text_place *at, double w, double h)
{
    double left = at->x - at->ax * w, top = at->y - at->ay * h;
    return (struct plot_rect){left, top, left + w, top + h};
}

static int series_hits(const struct geom *g, int p, const struct series *s,
                       const struct plot_rect *rc);

static double cross(double ax, double ay, double bx, double by)
{
    return ax * by - ay * bx;
}

/* Do segments AB and CD cross? */
static int segments_cross(double ax, double ay, double bx, double by,
                          double cx, double cy, double dx, double dy)
{
    double d1 = cross(bx - ax, by - ay, cx - ax, cy - ay);
    double d2 = cross(bx - ax, by - ay, dx - ax, dy - ay);
    double d3 = cross(dx - cx, dy - cy, ax - cx, ay - cy);
    double d4 = cross(dx - cx, dy - cy, bx - cx, by - cy);
    return (d1 > 0) != (d2 > 0) && (d3 > 0) != (d4 > 0);
}

static int line_crosses(const struct geom *g, int p, const struct series *s,
                        double ax, double ay, double bx, double by)
{
    for (size_t k = 0; k + 1 < s->n; k++) {
        double x0 = map_x(g, s->x[k]), y0 = map_y(g, p, s->y[k]);
        double x1 = map_x(g, s->x[k + 1]), y1 = map_y(g, p, s->y[k + 1]);
        if (isfinite(x0 + y0 + x1 + y1) &&
            segments_cross(ax, ay, bx, by, x0, y0, x1, y1))
            return 1;
    }
    return 0;
}

/* Does text centred at (cx, cy), with its arrow to (px, py), stay off every
 * line and marker? The arrow's last 6 pt reach the curve by design. */
static int arrow_clear(const struct geom *g, int p, const struct panel *pn,
                       double cx, double cy, double w, double h, double px,
                       double py)
{
    struct plot_rect box = {cx - w / 2 - 1.5, cy - h / 2 - 1.5,
                            cx + w / 2 + 1.5, cy + h / 2 + 1.5};
    double len = hypot(px - cx, py - cy);
    double keep = len > 6 ? (len - 6) / len : 0;
    double ex = cx + (px - cx) * keep, ey = cy + (py - cy) * keep;
    for (size_t i = 0; i < pn->n_series; i++) {
        const struct series *s = &pn->series[i];
        if (s->kind == S_HBAND || s->kind == S_BAND)
            continue; /* text over a light band stays readable */
        if (series_hits(g, p, s, &box))
            return 0;
        if (s->kind == S_LINE && line_crosses(g, p, s, cx, cy, ex, ey))
            return 0;
    }
    return 1;
}

/* The asked offset first, then its mirror images; the asked one when none
 * is clear. */
static void place_arrow_text(const struct geom *g, int p,
                             const struct panel *pn, const struct mark *m,
                             double w, double h, struct text_place *at)
{
    static const double flips[4][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    double px = map_x(g, m->x0), py = map_y(g, p, m->y0);
    const double margin = 2.0;
    at->ax = at->ay = 0.5;
    for (int f = 0; f < 5; f++) {
        int asked = f == 4; /* nothing was clear: back to the asked offset */
        double cx = px + flips[asked ? 0 : f][0] * m->dx_mm * PT_PER_MM;
        double cy = py - flips[asked ? 0 : f][1] * m->dy_mm * PT_PER_MM;
        /* keep the text inside the plot area, off the frame and ticks */
        cx = fmin(fmax(cx, g->x0 + margin + w / 2), g->x1 - margin - w / 2);
        cy = fmin(fmax(cy, g->y0[p] + margin + h / 2),
                  g->y1[p] - margin - h / 2);
        if (asked || arrow_clear(g, p, pn, cx, cy, w, h, px, py)) {
            at->x = cx;
            at->y = cy;
            return;
        }
    }
}

/* The label of a marker line or dimension, or the text of an arrow, placed
 * for panel p. Returns 0 when the mark has no text. */
static int mark_text_place(struct render *r, const struct geom *g, int p,
                           const struct panel *pn, const struct mark *m,
                           struct text_place *at, struct plot_rect *box)
{
    if (!m->text)
        return 0;
    double w, h;
    struct text_req note = note_text(m->text);
    text_size(r, &note, &w, &h);
    *at = (struct text_place){.role = PLOT_TEXT_ANNOTATION, .panel = p};
    double px = map_x(g, m->x0), py = map_y(g, p, m->y0);
    switch (m->kind) {
    case M_HLINE:
        at->x = g->x1 - 3;
        at->ax = 1;
        at->y = py - h - 1.5 < g->y0[p] ? py + 1.5 : py - 1.5;
        at->ay = py - h - 1.5 < g->y0[p] ? 0 : 1;
        break;
    case M_VLINE:
        at->x = px + 2.5;
        at->y = g->y0[p] + 2;
        if (at->x + w > g->x1) { /* no room right of the line: go left */
            at->x = px - 2.5;
            at->ax = 1;
        }
        break;
    case M_ARROW:
        place_arrow_text(g, p, pn, m, w, h, at);
        break;
    case M_DIMENSION: {
        double qx = map_x(g, m->x1), qy = map_y(g, p, m->y1);
        at->x = 0.5 * (px + qx);
        at->y = 0.5 * (py + qy);
        /* beside the middle of a vertical one; after the right end of a
         * horizontal one, where a label never crowds a short span */
        if (fabs(qx - px) < fabs(qy - py)) {
            at->x += 3;
        } else {
            at->x = fmax(px, qx) + 3;
            at->y = 0.5 * (py + qy);
        }
        at->ay = 0.5;
        break;
    }
    }
    *box = box_at(at, w, h);
    return 1;
}

/* ---- Legend placement ------------------------------------------------------- */

/* Liang–Barsky: does the segment touch the rectangle? */
static int segment_hits(double x0, double y0, double x1, double y1,
                        const struct plot_rect *rc)
{
    double dx = x1 - x0, dy = y1 - y0;
    double pq[4][2] = {{-dx, x0 - rc->x0}, {dx, rc->x1 - x0},
                       {-dy, y0 - rc->y0}, {dy, rc->y1 - y0}};
    double t0 = 0, t1 = 1;
    for (int i = 0; i < 4; i++) {
        double pk = pq[i][0], qk = pq[i][1];
        if (pk == 0) {
            if (qk < 0)
                return 0;
            continue;
        }
        double t = qk / pk;
        if (pk < 0)
            t0 = fmax(t0, t);
        else
            t1 = fmin(t1, t);
        if (t0 > t1)
            return 0;
    }
    return 1;
}

static int boxes_overlap(const struct plot_rect *a, const struct plot_rect *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

static struct plot_rect grown(struct plot_rect rc, double by)
{
    return (struct plot_rect){rc.x0 - by, rc.y0 - by, rc.x1 + by, rc.y1 + by};
}

static int polyline_hits(const struct geom *g, int p, size_t n,
                         const double *x, const double *y,
                         const struct plot_rect *rc)
{
    for (size_t i = 0; i + 1 < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]) || !isfinite(x[i + 1]) ||
            !isfinite(y[i + 1]))
            continue;
        if (segment_hits(map_x(g, x[i]), map_y(g, p, y[i]), map_x(g, x[i + 1]),
                         map_y(g, p, y[i + 1]), rc))
            return 1;
    }
    return 0;
}

static int series_hits(const struct geom *g, int p, const struct series *s,
                       const struct plot_rect *rc)
{
    switch (s->kind) {
    case S_LINE:
        return polyline_hits(g, p, s->n, s->x, s->y, rc);
    case S_MARKERS: {
        struct plot_rect wide = grown(*rc, marker_radius + 1);
        for (size_t i = 0; i < s->n; i++) {
            double px = map_x(g, s->x[i]), py = map_y(g, p, s->y[i]);
            if (px >= wide.x0 && px <= wide.x1 && py >= wide.y0 && py <= wide.y1)
                return 1;
        }
        return 0;
    }
    case S_BAND:
        for (size_t i = 0; i < s->n; i++)
            if (isfinite(s->x[i]) &&
                segment_hits(map_x(g, s->x[i]), map_y(g, p, s->y[i]),
                             map_x(g, s->x[i]), map_y(g, p, s->y2[i]), rc))
                return 1;
        return polyline_hits(g, p, s->n, s->x, s->y, rc) ||
               polyline_hits(g, p, s->n, s->x, s->y2, rc);
    case S_HBAND:
        return map_y(g, p, s->c_lo) >= rc->y0 && map_y(g, p, s->c_hi) <= rc->y1;
    }
    return 0;
}

static int mark_hits(struct render *r, const struct geom *g, int p,
                     const struct panel *pn, const struct mark *m,
                     const struct plot_rect *rc)
{
    struct text_place at;
    struct plot_rect text_box;
    if (mark_text_place(r, g, p, pn, m, &at, &text_box) &&
        boxes_overlap(&text_box, rc))
        return 1;
    double px = map_x(g, m->x0), py = map_y(g, p, m->y0);
    switch (m->kind) {
    case M_HLINE: return py >= rc->y0 && py <= rc->y1;
    case M_VLINE: return px >= rc->x0 && px <= rc->x1;
    case M_ARROW:
        return segment_hits(px, py, at.x, at.y, rc) ||
               (px >= rc->x0 && px <= rc->x1 && py >= rc->y0 && py <= rc->y1);
    case M_DIMENSION:
        return segment_hits(px, py, map_x(g, m->x1), map_y(g, p, m->y1), rc);
    }
    return 0;
}

static int legend_clear(struct render *r, const struct plot_figure *fig,
                        const struct geom *g, int p, struct plot_rect rc)
{
    const struct panel *pn = &fig->panel[p];
    struct plot_rect wide = grown(rc, 1.5);
    for (size_t i = 0; i < pn->n_series; i++)
        if (series_hits(g, p, &pn->series[i], &wide))
            return 0;
    for (size_t i = 0; i < pn->n_marks; i++)
        if (mark_hits(r, g, p, pn, &pn->marks[i], &wide))
            return 0;
    return 1;
}

/* Upper right, upper left, lower right, lower left: the first free one. */
static int legend_corner(struct render *r, const struct plot_figure *fig,
                         const struct geom *g, int p, struct plot_rect *out)
{
    double w = g->legend_w[p], h = g->legend_h[p];
    if (w > g->x1 - g->x0 - 2 * legend_inset ||
        h > g->y1[p] - g->y0[p] - 2 * legend_inset)
        return 0;
    double left = g->x0 + legend_inset, right = g->x1 - legend_inset - w;
    double top = g->y0[p] + legend_inset, bottom = g->y1[p] - legend_inset - h;
    const double corners[4][2] = {{right, top}, {left, top}, {right, bottom},
                                  {left, bottom}};
    for (int c = 0; c < 4; c++) {
        struct plot_rect rc = {corners[c][0], corners[c][1],
                               corners[c][0] + w, corners[c][1] + h};
        if (legend_clear(r, fig, g, p, rc)) {
            *out = rc;
            return 1;
        }
    }
    return 0;
}

static const double legend_gap_out = 8.0;

/* Places every legend; returns 1 when one had to move outside. */
static int place_legends(struct render *r, const struct plot_figure *fig,
                         struct geom *g)
{
    int moved_out = 0;
    for (int p = 0; p < fig->n_panels; p++) {
        g->legend[p] = (struct plot_rect){0, 0, 0, 0};
        if (g->legend_w[p] <= 0)
            continue;
        if (!g->legend_out[p] && legend_corner(r, fig, g, p, &g->legend[p]))
            continue;
        moved_out |= !g->legend_out[p];
        g->legend_out[p] = 1;
        double left = g->x1 + legend_gap_out, top = g->y0[p];
        g->legend[p] = (struct plot_rect){left, top, left + g->legend_w[p],
                                          top + g->legend_h[p]};
    }
    return moved_out;
}

/* ---- Margins and axes --------------------------------------------------------- */

struct fixed_text {
    double title_h, xlabel_h, ylabel_h, tick_h;
};

struct margins {
    double left, right, top, bottom, panel_gap;
};

static struct text_req title_text(const struct plot_figure *fig)
{
    return (struct text_req){.markup = fig->title, .size = font_title,
                             .bold = 1, .max_lines = 2, .centred = 1,
                             .max_width = fig->width_mm * PT_PER_MM -
                                          2 * canvas_pad};
}

static void measure_fixed(struct render *r, const struct plot_figure *fig,
                          struct fixed_text *ft)
{
    double w;
    *ft = (struct fixed_text){0};
    if (fig->title) {
        struct text_req title = title_text(fig);
        text_size(r, &title, &w, &ft->title_h);
    }
    text_size(r, &(struct text_req){.markup = "Mg", .size = font_label,
                                    .max_lines = 1}, &w, &ft->xlabel_h);
    ft->ylabel_h = ft->xlabel_h;
    if (!fig->xlabel)
        ft->xlabel_h = 0;
    int any_ylabel = 0;
    for (int p = 0; p < fig->n_panels; p++)
        any_ylabel |= fig->panel[p].ylabel != NULL;
    if (!any_ylabel)
        ft->ylabel_h = 0;
    struct text_req digits = tick_text("0123456789");
    text_size(r, &digits, &w, &ft->tick_h);
}

/* Margins that the current ticks and legends need. */
static struct margins margins_for(struct render *r,
                                  const struct plot_figure *fig,
                                  const struct geom *g,
                                  const struct fixed_text *ft)
{
    struct margins mg;
    double widest = 0, legend_w = 0;
    for (int p = 0; p < fig->n_panels; p++) {
        widest = fmax(widest, widest_tick_label(r, &g->ya[p]));
        if (g->legend_out[p])
            legend_w = fmax(legend_w, legend_gap_out + g->legend_w[p]);
    }
    mg.left = canvas_pad + (ft->ylabel_h ? ft->ylabel_h + text_gap : 0) +
              widest + text_gap + tick_major;
    mg.right = canvas_pad + fmax(last_tick_half_width(r, &g->xa), legend_w);
    mg.top = canvas_pad + (ft->title_h ? ft->title_h + 2 * text_gap : 0) +
             ft->tick_h / 2;
    mg.bottom = tick_major + text_gap + ft->tick_h +
                (ft->xlabel_h ? text_gap + ft->xlabel_h : 0) + canvas_pad;
    mg.panel_gap = fmax(ft->tick_h + 4.0, tick_major + 6.0);
    return mg;
}

static void place_plot_area(const struct plot_figure *fig, struct geom *g,
                            const struct margins *mg)
{
    int n = fig->n_panels;
    g->x0 = mg->left;
    g->x1 = fmax(g->width - mg->right, g->x0 + 10);
    double avail = g->height - mg->top - mg->bottom - mg->panel_gap * (n - 1);
    double panel_h = fmax(avail / n, 10);
    for (int p = 0; p < n; p++) {
        g->y0[p] = mg->top + p * (panel_h + mg->panel_gap);
        g->y1[p] = g->y0[p] + panel_h;
    }
}

static void choose_ticks(struct render *r, const struct plot_figure *fig,
                         struct geom *g, const struct extent *ex,
                         const struct extent *ey, double tick_h)
{
    choose_axis(r, &g->xa, *ex, fig->xlo, fig->xhi, g->x1 - g->x0, 62.0, 1, 0);
    for (int p = 0; p < fig->n_panels; p++)
        choose_axis(r, &g->ya[p], ey[p], fig->panel[p].ylo, fig->panel[p].yhi,
                    g->y1[p] - g->y0[p], 36.0, 0, tick_h);
}

static int margins_differ(const struct margins *a, const struct margins *b)
{
    return fabs(a->left - b->left) > 0.01 || fabs(a->right - b->right) > 0.01;
}

static void compute_geometry(struct render *r, const struct plot_figure *fig,
                             struct geom *g, struct fixed_text *ft)
{
    memset(g, 0, sizeof *g);
    g->width = fig->width_mm * PT_PER_MM;
    g->height = fig->height_mm * PT_PER_MM;
    measure_fixed(r, fig, ft);
    measure_legends(r, fig, g);
    struct extent ex, ey[PLOT_MAX_PANELS];
    data_extents(fig, &ex, ey);
    ex = usable_extent(ex);
    for (int p = 0; p < fig->n_panels; p++)
        ey[p] = usable_extent(ey[p]);
    /* Ticks set the margins and the margins the ticks: iterate to a fixed
     * point (a few passes at most), then settle the legends. */
    struct margins mg = margins_for(r, fig, g, ft);
    mg.left += 30; /* first guess for y tick labels not yet chosen */
    for (int pass = 0; pass < 8; pass++) {
        place_plot_area(fig, g, &mg);
        choose_ticks(r, fig, g, &ex, ey, ft->tick_h);
        struct margins need = margins_for(r, fig, g, ft);
        if (margins_differ(&need, &mg)) {
            mg = need;
            continue;
        }
        if (!place_legends(r, fig, g))
            break;
        mg = margins_for(r, fig, g, ft);
    }
    place_plot_area(fig, g, &mg);
    choose_ticks(r, fig, g, &ex, ey, ft->tick_h);
    place_legends(r, fig, g);
}

/* ---- Drawing ------------------------------------------------------------------ */

static void set_rgb(cairo_t *cr, unsigned rgb)
{
    cairo_set_source_rgb(cr, ((rgb >> 16) & 0xFF) / 255.0,
                         ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0);
}

static void set_style_line(cairo_t *cr, int style)
{
    set_rgb(cr, palette[style]);
    cairo_set_line_width(cr, line_width);
    cairo_set_dash(cr, dashes[style].on_off, dashes[style].n, 0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

static void set_plain_line(cairo_t *cr, unsigned rgb, double width)
{
    set_rgb(cr, rgb);
    cairo_set_line_width(cr, width);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

static void clip_to_panel(cairo_t *cr, const struct geom *g, int p, double by)
{
    cairo_rectangle(cr, g->x0 - by, g->y0[p] - by, g->x1 - g->x0 + 2 * by,
                    g->y1[p] - g->y0[p] + 2 * by);
    cairo_clip(cr);
}

static void draw_grid(cairo_t *cr, const struct geom *g, int p)
{
    set_plain_line(cr, grid_rgb, grid_width);
    for (int i = 0; i < g->xa.tk.n; i++) {
        double x = map_x(g, g->xa.tk.v[i]);
        if (x > g->x0 + 0.5 && x < g->x1 - 0.5) {
            cairo_move_to(cr, x, g->y0[p]);
            cairo_line_to(cr, x, g->y1[p]);
        }
    }
    for (int i = 0; i < g->ya[p].tk.n; i++) {
        double y = map_y(g, p, g->ya[p].tk.v[i]);
        if (y > g->y0[p] + 0.5 && y < g->y1[p] - 0.5) {
            cairo_move_to(cr, g->x0, y);
            cairo_line_to(cr, g->x1, y);
        }
    }
    cairo_stroke(cr);
}

/* Polyline through the finite points; gaps at non-finite ones. */
static void trace_polyline(cairo_t *cr, const struct geom *g, int p, size_t n,
                           const double *x, const double *y)
{
    int pen_down = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) {
            pen_down = 0;
            continue;
        }
        double px = map_x(g, x[i]), py = map_y(g, p, y[i]);
        if (pen_down)
            cairo_line_to(cr, px, py);
        else
            cairo_move_to(cr, px, py);
        pen_down = 1;
    }
}

static void marker_path(cairo_t *cr, int shape, double x, double y)
{
    double r = marker_radius;
    cairo_new_sub_path(cr);
    switch (shape) {
    case MK_CIRCLE:
        cairo_arc(cr, x, y, r, 0, 2 * HALF_TURN);
        break;
    case MK_SQUARE:
        cairo_rectangle(cr, x - 0.9 * r, y - 0.9 * r, 1.8 * r, 1.8 * r);
        break;
    case MK_TRIANGLE:
    case MK_TRIANGLE_DOWN: {
        double s = shape == MK_TRIANGLE ? 1 : -1;
        cairo_move_to(cr, x, y - s * 1.15 * r);
        cairo_line_to(cr, x + r, y + s * 0.75 * r);
        cairo_line_to(cr, x - r, y + s * 0.75 * r);
        cairo_close_path(cr);
        break;
    }
    case MK_DIAMOND:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    }
}

/* Open markers: white inside, so points stay readable where they crowd. */
static void draw_marker(cairo_t *cr, int style, double x, double y)
{
    marker_path(cr, style % N_SHAPES, x, y);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    set_plain_line(cr, palette[style], 1.0);
    cairo_stroke(cr);
}

static void set_band_fill(cairo_t *cr, int style)
{
    unsigned rgb = palette[style];
    cairo_set_source_rgba(cr, ((rgb >> 16) & 0xFF) / 255.0,
                          ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0,
                          style == 0 ? 0.12 : 0.25);
}

static void draw_band(cairo_t *cr, const struct geom *g, int p,
                      const struct series *s)
{
    if (s->kind == S_HBAND) {
        double top = map_y(g, p, s->c_hi), bottom = map_y(g, p, s->c_lo);
        cairo_rectangle(cr, g->x0, top, g->x1 - g->x0, bottom - top);
        set_band_fill(cr, s->style);
        cairo_fill(cr);
        set_plain_line(cr, palette[s->style], 0.5);
        cairo_move_to(cr, g->x0, top);
        cairo_line_to(cr, g->x1, top);
        cairo_move_to(cr, g->x0, bottom);
        cairo_line_to(cr, g->x1, bottom);
        cairo_stroke(cr);
        return;
    }
    int open = 0;
    for (size_t i = 0; i <= s->n; i++) {
        int ok = i < s->n && isfinite(s->x[i]) && isfinite(s->y[i]) &&
                 isfinite(s->y2[i]);
        if (!ok) {
            /* close this run: back along the upper edge */
            for (size_t k = i; open && k-- > 0;) {
                if (!isfinite(s->x[k]) || !isfinite(s->y[k]) ||
                    !isfinite(s->y2[k]))
                    break;
                cairo_line_to(cr, map_x(g, s->x[k]), map_y(g, p, s->y2[k]));
            }
            if (open) {
                cairo_close_path(cr);
                set_band_fill(cr, s->style);
                cairo_fill(cr);
            }
            open = 0;
            continue;
        }
        double px = map_x(g, s->x[i]), py = map_y(g, p, s->y[i]);
        if (open)
            cairo_line_to(cr, px, py);
        else
            cairo_move_to(cr, px, py);
        open = 1;
    }
}

static void draw_series(cairo_t *cr, const struct geom *g, int p,
                        const struct series *s)
{
    cairo_save(cr);
    clip_to_panel(cr, g, p, s->kind == S_MARKERS ? marker_radius + 1 : 0);
    switch (s->kind) {
    case S_LINE:
        set_style_line(cr, s->style);
        trace_polyline(cr, g, p, s->n, s->x, s->y);
        cairo_stroke(cr);
        break;
    case S_MARKERS:
        for (size_t i = 0; i < s->n; i++)
            if (isfinite(s->x[i]) && isfinite(s->y[i]))
                draw_marker(cr, s->style, map_x(g, s->x[i]),
                            map_y(g, p, s->y[i]));
        break;
    case S_BAND:
    case S_HBAND:
        draw_band(cr, g, p, s);
        break;
    }
    cairo_restore(cr);
}

/* Filled arrowhead with its tip at (tx, ty), pointing along (ux, uy). */
static void arrow_head(cairo_t *cr, double tx, double ty, double ux,
                       double uy)
{
    const double length = 5.0, half_width = 1.8;
    double bx = tx - ux * length, by = ty - uy * length;
    cairo_move_to(cr, tx, ty);
    cairo_line_to(cr, bx - uy * half_width, by + ux * half_width);
    cairo_line_to(cr, bx + uy * half_width, by - ux * half_width);
    cairo_close_path(cr);
    cairo_fill(cr);
}

static void draw_arrow(cairo_t *cr, const struct text_place *at,
                       const struct plot_rect *box, double px, double py)
{
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_arc(cr, px, py, 1.4, 0, 2 * HALF_TURN);
    cairo_fill(cr);
    double dx = px - at->x, dy = py - at->y, len = hypot(dx, dy);
    if (len < 1e-9)
        return;
    double ux = dx / len, uy = dy / len;
    /* leave the text box where the ray from its centre crosses its edge */
    double half_w = 0.5 * (box->x1 - box->x0) + 1.5;
    double half_h = 0.5 * (box->y1 - box->y0) + 1.5;
    double t_exit = fmin(fabs(ux) > 1e-12 ? half_w / fabs(ux) : INFINITY,
                         fabs(uy) > 1e-12 ? half_h / fabs(uy) : INFINITY);
    double tip = len - 2.2;
    if (tip - t_exit < 6.0)
        return; /* text sits on the point: no room for an arrow */
    set_plain_line(cr, 0x000000, arrow_width);
    cairo_move_to(cr, at->x + ux * t_exit, at->y + uy * t_exit);
    cairo_line_to(cr, at->x + ux * (tip - 4.0), at->y + uy * (tip - 4.0));
    cairo_stroke(cr);
    arrow_head(cr, at->x + ux * tip, at->y + uy * tip, ux, uy);
}

static void draw_dimension(cairo_t *cr, double ax, double ay, double bx,
                           double by)
{
    double dx = bx - ax, dy = by - ay, len = hypot(dx, dy);
    if (len < 1e-9)
        return;
    double ux = dx / len, uy = dy / len;
    set_plain_line(cr, 0x000000, arrow_width);
    if (len > 10.0) {
        cairo_move_to(cr, ax + 4 * ux, ay + 4 * uy);
        cairo_line_to(cr, bx - 4 * ux, by - 4 * uy);
        cairo_stroke(cr);
    }
    arrow_head(cr, ax, ay, -ux, -uy);
    arrow_head(cr, bx, by, ux, uy);
}

static void draw_mark_line(cairo_t *cr, const struct geom *g, int p,
                           const struct mark *m)
{
    static const double mark_dash[] = {4.0, 2.0};
    cairo_save(cr);
    clip_to_panel(cr, g, p, 0);
    set_plain_line(cr, mark_rgb, mark_line_width);
    cairo_set_dash(cr, mark_dash, 2, 0);
    if (m->kind == M_HLINE) {
        double y = map_y(g, p, m->y0);
        cairo_move_to(cr, g->x0, y);
        cairo_line_to(cr, g->x1, y);
    } else {
        double x = map_x(g, m->x0);
        cairo_move_to(cr, x, g->y0[p]);
        cairo_line_to(cr, x, g->y1[p]);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void draw_mark(struct render *r, const struct geom *g, int p,
                      const struct panel *pn, const struct mark *m)
{
    cairo_t *cr = r->cr;
    struct text_place at;
    struct plot_rect box;
    int has_text = mark_text_place(r, g, p, pn, m, &at, &box);
    double px = map_x(g, m->x0), py = map_y(g, p, m->y0);
    if (m->kind == M_HLINE || m->kind == M_VLINE)
        draw_mark_line(cr, g, p, m);
    else if (m->kind == M_ARROW && has_text)
        draw_arrow(cr, &at, &box, px, py);
    else if (m->kind == M_DIMENSION)
        draw_dimension(cr, px, py, map_x(g, m->x1), map_y(g, p, m->y1));
    if (has_text) {
        struct text_req note = note_text(m->text);
        draw_text(r, &note, &at);
    }
}

static void draw_ticks_along(cairo_t *cr, const struct axis *a, int minors,
                             double from, double to, double at_edge,
                             int horizontal)
{
    /* minor ticks first, every 1/minors of a step, inside the axis range */
    set_plain_line(cr, 0x000000, minor_width);
    double minor_step = a->tk.step / minors;
    double first = ceil((a->lo - 1e-9 * a->tk.step) / minor_step);
    for (double k = first;; k++) {
        double v = k * minor_step;
        if (v > a->hi + 1e-9 * a->tk.step)
            break;
        double pos = from + (v - a->lo) / (a->hi - a->lo) * (to - from);
        double out = horizontal ? tick_minor : -tick_minor;
        if (horizontal) {
            cairo_move_to(cr, pos, at_edge);
            cairo_line_to(cr, pos, at_edge + out);
        } else {
            cairo_move_to(cr, at_edge, pos);
            cairo_line_to(cr, at_edge + out, pos);
        }
    }
    cairo_stroke(cr);
    set_plain_line(cr, 0x000000, axis_width);
    for (int i = 0; i < a->tk.n; i++) {
        double pos = from + (a->tk.v[i] - a->lo) / (a->hi - a->lo) * (to - from);
        if (horizontal) {
            cairo_move_to(cr, pos, at_edge);
            cairo_line_to(cr, pos, at_edge + tick_major);
        } else {
            cairo_move_to(cr, at_edge, pos);
            cairo_line_to(cr, at_edge - tick_major, pos);
        }
    }
    cairo_stroke(cr);
}

static void draw_frame(cairo_t *cr, const struct geom *g, int p)
{
    set_plain_line(cr, 0x000000, axis_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    cairo_rectangle(cr, g->x0, g->y0[p], g->x1 - g->x0, g->y1[p] - g->y0[p]);
    cairo_stroke(cr);
    draw_ticks_along(cr, &g->xa, plot_ticks_minor_count(&g->xa.tk), g->x0,
                     g->x1, g->y1[p], 1);
    draw_ticks_along(cr, &g->ya[p], plot_ticks_minor_count(&g->ya[p].tk),
                     g->y1[p], g->y0[p], g->x0, 0);
}

static void draw_tick_labels(struct render *r, const struct geom *g, int p,
                             int with_x)
{
    char label[64];
    for (int i = 0; i < g->ya[p].tk.n; i++) {
        plot_ticks_format(&g->ya[p].tk, g->ya[p].tk.v[i], label, sizeof label);
        struct text_req q = tick_text(label);
        struct text_place at = {g->x0 - tick_major - text_gap,
                                map_y(g, p, g->ya[p].tk.v[i]), 1, 0.5, 0,
                                PLOT_TEXT_YTICK, p};
        draw_text(r, &q, &at);
    }
    for (int i = 0; with_x && i < g->xa.tk.n; i++) {
        plot_ticks_format(&g->xa.tk, g->xa.tk.v[i], label, sizeof label);
        struct text_req q = tick_text(label);
        struct text_place at = {map_x(g, g->xa.tk.v[i]),
                                g->y1[p] + tick_major + text_gap, 0.5, 0, 0,
                                PLOT_TEXT_XTICK, p};
        draw_text(r, &q, &at);
    }
}

static void draw_legend(struct render *r, const struct plot_figure *fig,
                        const struct geom *g, int p)
{
    const struct plot_rect *rc = &g->legend[p];
    if (rc->x1 <= rc->x0)
        return;
    cairo_t *cr = r->cr;
    cairo_rectangle(cr, rc->x0, rc->y0, rc->x1 - rc->x0, rc->y1 - rc->y0);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    set_plain_line(cr, legend_edge_rgb, 0.5);
    cairo_stroke(cr);
    const struct panel *pn = &fig->panel[p];
    double y = rc->y0 + legend_pad + g->legend_row / 2;
    double sample_x = rc->x0 + legend_pad;
    for (size_t i = 0; i < pn->n_series; i++) {
        const struct series *s = &pn->series[i];
        if (!s->label)
            continue;
        if (s->kind == S_LINE) {
            set_style_line(cr, s->style);
            cairo_move_to(cr, sample_x, y);
            cairo_line_to(cr, sample_x + legend_sample, y);
            cairo_stroke(cr);
        } else if (s->kind == S_MARKERS) {
            draw_marker(cr, s->style, sample_x + legend_sample / 2, y);
        } else {
            cairo_rectangle(cr, sample_x, y - 3.5, legend_sample, 7);
            set_band_fill(cr, s->style);
            cairo_fill(cr);
        }
        struct text_req q = legend_text(fig, s->label);
        struct text_place at = {sample_x + legend_sample + 4, y, 0, 0.5, 0,
                                PLOT_TEXT_LEGEND, p};
        draw_text(r, &q, &at);
        y += g->legend_row;
    }
}

static void draw_panel(struct render *r, const struct plot_figure *fig,
                       const struct geom *g, const struct fixed_text *ft,
                       int p)
{
    const struct panel *pn = &fig->panel[p];
    draw_grid(r->cr, g, p);
    for (int pass = 0; pass < 2; pass++) /* bands under lines and markers */
        for (size_t i = 0; i < pn->n_series; i++) {
            int is_band = pn->series[i].kind == S_BAND ||
                          pn->series[i].kind == S_HBAND;
            if (is_band == (pass == 0))
                draw_series(r->cr, g, p, &pn->series[i]);
        }
    for (size_t i = 0; i < pn->n_marks; i++)
        draw_mark(r, g, p, pn, &pn->marks[i]);
    draw_frame(r->cr, g, p);
    draw_tick_labels(r, g, p, p == fig->n_panels - 1);
    if (pn->ylabel) {
        struct text_req q = {.markup = pn->ylabel, .size = font_label,
                             .max_lines = 1, .max_width = g->y1[p] - g->y0[p]};
        struct text_place at = {canvas_pad + ft->ylabel_h / 2,
                                0.5 * (g->y0[p] + g->y1[p]), 0.5, 0.5, 1,
                                PLOT_TEXT_YLABEL, p};
        draw_text(r, &q, &at);
    }
    draw_legend(r, fig, g, p);
}

static void draw_figure(struct render *r, const struct plot_figure *fig,
                        const struct geom *g, const struct fixed_text *ft)
{
    cairo_set_source_rgb(r->cr, 1, 1, 1);
    cairo_paint(r->cr);
    for (int p = 0; p < fig->n_panels; p++)
        draw_panel(r, fig, g, ft, p);
    if (fig->xlabel) {
        struct text_req q = {.markup = fig->xlabel, .size = font_label,
                             .max_lines = 1, .max_width = g->x1 - g->x0};
        struct text_place at = {0.5 * (g->x0 + g->x1),
                                g->height - canvas_pad, 0.5, 1, 0,
                                PLOT_TEXT_XLABEL, -1};
        draw_text(r, &q, &at);
    }
    if (fig->title) {
        struct text_req q = title_text(fig);
        struct text_place at = {0.5 * g->width, canvas_pad, 0.5, 0, 0,
                                PLOT_TEXT_TITLE, -1};
        draw_text(r, &q, &at);
    }
}

/* ---- Output ------------------------------------------------------------------- */

/* Where cairo's output goes: straight to the file, or (SVG) to memory
 * first, because cairo names the SVG's top group after a process-wide
 * surface counter ("surface85"), which differs from render to render. */
struct sink {
    FILE *fp;
    int buffered;
    unsigned char *buf;
    size_t n, cap;
};

static cairo_status_t write_to_sink(void *closure, const unsigned char *data,
                                    unsigned int length)
{
    struct sink *sk = closure;
    if (!sk->buffered)
        return fwrite(data, 1, length, sk->fp) == length
                   ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
    if (sk->n + length > sk->cap) {
        size_t cap = sk->cap ? sk->cap : 65536;
        while (cap < sk->n + length)
            cap *= 2;
        unsigned char *grown = realloc(sk->buf, cap);
        if (!grown)
            return CAIRO_STATUS_NO_MEMORY;
        sk->buf = grown;
        sk->cap = cap;
    }
    memcpy(sk->buf + sk->n, data, length);
    sk->n += length;
    return CAIRO_STATUS_SUCCESS;
}

/* Writes the buffered SVG with its group id "surfaceN" made "surface1". */
static int flush_svg(struct sink *sk)
{
    static const char key[] = "<g id=\"surface";
    size_t k = sizeof key - 1, at = 0;
    while (at + k <= sk->n && memcmp(sk->buf + at, key, k) != 0)
        at++;
    if (at + k > sk->n)
        return fwrite(sk->buf, 1, sk->n, sk->fp) == sk->n ? 0 : -1;
    size_t digits = at + k;
    while (digits < sk->n && sk->buf[digits] >= '0' && sk->buf[digits] <= '9')
        digits++;
    int ok = fwrite(sk->buf, 1, at + k, sk->fp) == at + k && fputc('1', sk->fp) != EOF &&
             fwrite(sk->buf + digits, 1, sk->n - digits, sk->fp) == sk->n - digits;
    return ok ? 0 : -1;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    if (n < k)
        return 0;
    for (size_t i = 0; i < k; i++) {
        char c = s[n - k + i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != suffix[i])
            return 0;
    }
    return 1;
}

static enum plot_format format_of(const char *path, enum plot_format asked)
{
    if (asked != PLOT_AUTO)
        return asked;
    if (ends_with(path, ".png"))
        return PLOT_PNG;
    if (ends_with(path, ".svg"))
        return PLOT_SVG;
    if (ends_with(path, ".pdf"))
        return PLOT_PDF;
    return PLOT_AUTO;
}

/* ISO 8601 from SOURCE_DATE_EPOCH, so PDFs are reproducible; the epoch
 * itself when the variable is unset or not a number. */
static void build_date(char *buf, size_t len)
{
    const char *env = getenv("SOURCE_DATE_EPOCH");
    time_t when = 0;
    if (env && *env) {
        char *end;
        errno = 0;
        long long v = strtoll(env, &end, 10);
        if (errno == 0 && *end == '\0' && v >= 0)
            when = (time_t)v;
    }
    struct tm utc;
    if (!gmtime_r(&when, &utc) ||
        strftime(buf, len, "%Y-%m-%dT%H:%M:%SZ", &utc) == 0)
        snprintf(buf, len, "1970-01-01T00:00:00Z");
}

static cairo_surface_t *make_surface(enum plot_format format,
                                     const struct plot_figure *fig, double dpi,
                                     struct sink *sk, double *scale)
{
    double w_pt = fig->width_mm * PT_PER_MM, h_pt = fig->height_mm * PT_PER_MM;
    *scale = 1.0;
    if (format == PLOT_PNG) {
        int w_px = (int)lround(fig->width_mm / 25.4 * dpi);
        int h_px = (int)lround(fig->height_mm / 25.4 * dpi);
        /* exact pixels per pt in each direction */
        *scale = dpi / 72.0;
        return cairo_image_surface_create(CAIRO_FORMAT_RGB24, w_px, h_px);
    }
    if (format == PLOT_SVG)
        return cairo_svg_surface_create_for_stream(write_to_sink, sk, w_pt, h_pt);
    cairo_surface_t *pdf =
        cairo_pdf_surface_create_for_stream(write_to_sink, sk, w_pt, h_pt);
    char date[32], title[512];
    build_date(date, sizeof date);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_MOD_DATE, date);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "prvsim");
    if (fig->title) {
        plot_strip_markup(fig->title, title, sizeof title);
        cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, title);
    }
    return pdf;
}

static PangoContext *make_pango(PangoFontMap *fonts, cairo_t *cr)
{
    PangoContext *pango = pango_font_map_create_context(fonts);
    cairo_font_options_t *opts = cairo_font_options_create();
    cairo_font_options_set_antialias(opts, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(opts, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(opts, CAIRO_HINT_METRICS_OFF);
    pango_cairo_context_set_font_options(pango, opts);
    cairo_font_options_destroy(opts);
    /* 72 dpi: a font size in pt is that many user units */
    pango_cairo_context_set_resolution(pango, 72.0);
    pango_cairo_update_context(cr, pango);
    return pango;
}

static void export_layout(const struct geom *g, int n_panels, double s,
                          struct plot_layout *out)
{
    memset(out, 0, sizeof *out);
    out->width = g->width * s;
    out->height = g->height * s;
    out->n_panels = n_panels;
    out->x_lo = g->xa.lo;
    out->x_hi = g->xa.hi;
    for (int p = 0; p < n_panels; p++) {
        out->panel[p] = (struct plot_rect){g->x0 * s, g->y0[p] * s, g->x1 * s,
                                           g->y1[p] * s};
        out->y_lo[p] = g->ya[p].lo;
        out->y_hi[p] = g->ya[p].hi;
        const struct plot_rect *l = &g->legend[p];
        out->legend[p] = (struct plot_rect){l->x0 * s, l->y0 * s, l->x1 * s,
                                            l->y1 * s};
        out->legend_outside[p] = g->legend_out[p];
    }
}

/* Lays out and draws the figure on a surface; cairo errors are left in the
 * surface's status. */
static void paint(cairo_surface_t *surface, double scale,
                  const struct plot_figure *fig,
                  const struct plot_render_opts *opts, struct plot_layout *out)
{
    cairo_t *cr = cairo_create(surface);
    cairo_scale(cr, scale, scale);
    PangoFontMap *fonts = pango_cairo_font_map_new();
    struct render r = {cr, make_pango(fonts, cr), opts->on_text, opts->user};
    struct geom g;
    struct fixed_text ft;
    compute_geometry(&r, fig, &g, &ft);
    draw_figure(&r, fig, &g, &ft);
    if (out)
        export_layout(&g, fig->n_panels, scale, out);
    g_object_unref(r.pango);
    g_object_unref(fonts);
    cairo_destroy(cr);
}

static cairo_status_t emit(cairo_surface_t *surface, enum plot_format format,
                           struct sink *sk)
{
    if (format == PLOT_PNG) {
        cairo_surface_flush(surface);
        return cairo_surface_write_to_png_stream(surface, write_to_sink, sk);
    }
    cairo_surface_finish(surface);
    cairo_status_t status = cairo_surface_status(surface);
    if (status == CAIRO_STATUS_SUCCESS && sk->buffered && flush_svg(sk) != 0)
        status = CAIRO_STATUS_WRITE_ERROR;
    return status;
}

int plot_render(const struct plot_figure *fig, const char *path,
                const struct plot_render_opts *opts, struct plot_layout *layout,
                char *err, size_t errlen)
{
    static const struct plot_render_opts defaults = {PLOT_AUTO, 150.0, NULL,
                                                     NULL};
    if (!opts)
        opts = &defaults;
    enum plot_format format = format_of(path, opts->format);
    if (format == PLOT_AUTO)
        return fail(err, errlen, "%s: extension is not .png, .svg or .pdf", path);
    double dpi = opts->dpi > 0 ? opts->dpi : 150.0;
    struct atomic_file af;
    if (atomic_open(&af, path) != 0)
        return fail(err, errlen, "%s: %s", path, strerror(errno));
    double scale;
    struct sink sk = {af.fp, format == PLOT_SVG, NULL, 0, 0};
    cairo_surface_t *surface = make_surface(format, fig, dpi, &sk, &scale);
    cairo_status_t status = cairo_surface_status(surface);
    if (status == CAIRO_STATUS_SUCCESS) {
        paint(surface, scale, fig, opts, layout);
        status = cairo_surface_status(surface);
    }
    if (status == CAIRO_STATUS_SUCCESS)
        status = emit(surface, format, &sk);
    cairo_surface_destroy(surface);
    free(sk.buf);
    if (status != CAIRO_STATUS_SUCCESS) {
        atomic_abort(&af);
        return fail(err, errlen, "%s: %s", path, cairo_status_to_string(status));
    }
    if (atomic_commit(&af) != 0)
        return fail(err, errlen, "%s: %s", path, strerror(errno));
    return 0;
}

int plot_draw(const struct plot_figure *fig, cairo_t *cr, double x, double y,
              double w_pt, double h_pt, char *err, size_t errlen)
{
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        return fail(err, errlen, "plot_draw: %s", cairo_status_to_string(cairo_status(cr)));
    /* The same figure at the rectangle's size: the layout reads only
     * width_mm and height_mm, and the copy shares the (const) data. */
    struct plot_figure sized = *fig;
    sized.width_mm = w_pt / PT_PER_MM;
    sized.height_mm = h_pt / PT_PER_MM;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rectangle(cr, 0, 0, w_pt, h_pt);
    cairo_clip(cr);
    PangoFontMap *fonts = pango_cairo_font_map_new();
    struct render r = {cr, make_pango(fonts, cr), NULL, NULL};
    struct geom g;
    struct fixed_text ft;
    compute_geometry(&r, &sized, &g, &ft);
    draw_figure(&r, &sized, &g, &ft);
    g_object_unref(r.pango);
    g_object_unref(fonts);
    cairo_restore(cr);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        return fail(err, errlen, "plot_draw: %s", cairo_status_to_string(cairo_status(cr)));
    return 0;
}

void plot_source_date(char *buf, size_t len)
{
    build_date(buf, len);
}

void plot_data_to_device(const struct plot_layout *layout, int panel,
                         double x, double y, double *dev_x, double *dev_y)
{
    const struct plot_rect *rc = &layout->panel[panel];
    *dev_x = rc->x0 + (x - layout->x_lo) / (layout->x_hi - layout->x_lo) *
                          (rc->x1 - rc->x0);
    *dev_y = rc->y1 - (y - layout->y_lo[panel]) /
                          (layout->y_hi[panel] - layout->y_lo[panel]) *
                          (rc->y1 - rc->y0);
}

/* ---- CSV ---------------------------------------------------------------------- */

static const struct {
    const char *name;
    const char *text;
} entities[] = {{"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"},
                {"&quot;", "\""}, {"&apos;", "'"}};

int plot_strip_markup(const char *markup, char *buf, size_t len)
{
    size_t out = 0;
    int in_tag = 0;
    for (const char *c = markup ? markup : ""; *c; c++) {
        if (in_tag) {
            in_tag = *c != '>';
            continue;
        }
        if (*c == '<') {
            in_tag = 1;
            continue;
        }
        const char *text = NULL;
        size_t skip = 0;
        for (size_t e = 0; *c == '&' && e < sizeof entities / sizeof *entities; e++)
            if (strncmp(c, entities[e].name, strlen(entities[e].name)) == 0) {
                text = entities[e].text;
                skip = strlen(entities[e].name) - 1;
            }
        char one[2] = {*c, '\0'};
        for (const char *t = text ? text : one; *t; t++, out++)
            if (out + 1 < len)
                buf[out] = *t;
        c += skip;
    }
    if (len)
        buf[out < len ? out : len - 1] = '\0';
    return (int)out;
}

int plot_csv_path(const char *figure_path, char *buf, size_t len)
{
    const char *slash = strrchr(figure_path, '/');
    const char *dot = strrchr(figure_path, '.');
    size_t stem = dot && (!slash || dot > slash) ? (size_t)(dot - figure_path)
                                                 : strlen(figure_path);
    int n = snprintf(buf, len, "%.*s.csv", (int)stem, figure_path);
    return n >= 0 && (size_t)n < len ? 0 : -1;
}

static void put_quoted(FILE *fp, const char *text)
{
    fputc('"', fp);
    for (const char *c = text; *c; c++) {
        if (*c == '"')
            fputc('"', fp);
        fputc(*c, fp);
    }
    fputc('"', fp);
}

static void put_number(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, "%.9g", v);
}

/* The CSV column of each panel's y values: one per distinct y label. */
struct csv_columns {
    int n;
    char names[PLOT_MAX_PANELS][256];
    int of_panel[PLOT_MAX_PANELS];
};

static void csv_columns(const struct plot_figure *fig, struct csv_columns *cc)
{
    cc->n = 0;
    for (int p = 0; p < fig->n_panels; p++) {
        char name[256];
        if (fig->panel[p].ylabel)
            plot_strip_markup(fig->panel[p].ylabel, name, sizeof name);
        else
            snprintf(name, sizeof name, "y%d", p + 1);
        int col = 0;
        while (col < cc->n && strcmp(cc->names[col], name) != 0)
            col++;
        if (col == cc->n)
            memcpy(cc->names[cc->n++], name, sizeof name);
        cc->of_panel[p] = col;
    }
}

static void csv_row(FILE *fp, int p, const char *series, double x, double y,
                    const struct csv_columns *cc)
{
    fprintf(fp, "%d,", p + 1);
    put_quoted(fp, series);
    fputc(',', fp);
    put_number(fp, x);
    for (int c = 0; c < cc->n; c++) {
        fputc(',', fp);
        if (c == cc->of_panel[p])
            put_number(fp, y);
    }
    fputc('\n', fp);
}

static void csv_series(FILE *fp, const struct plot_figure *fig, int p,
                       size_t i, const struct extent *ex,
                       const struct csv_columns *cc)
{
    const struct series *s = &fig->panel[p].series[i];
    char name[300], lower[320], upper[320];
    if (s->label) {
        plot_strip_markup(s->label, name, sizeof name);
    } else if (fig->panel[p].ylabel) {
        /* an unnamed series is the panel's quantity: its label sans unit */
        plot_strip_markup(fig->panel[p].ylabel, name, sizeof name);
        char *unit = strstr(name, " [");
        if (unit && unit != name)
            *unit = '\0';
    } else {
        snprintf(name, sizeof name, "series %zu", i + 1);
    }
    snprintf(lower, sizeof lower, "%s (lower)", name);
    snprintf(upper, sizeof upper, "%s (upper)", name);
    if (s->kind == S_HBAND) {
        csv_row(fp, p, lower, ex->lo, s->c_lo, cc);
        csv_row(fp, p, upper, ex->lo, s->c_hi, cc);
        csv_row(fp, p, lower, ex->hi, s->c_lo, cc);
        csv_row(fp, p, upper, ex->hi, s->c_hi, cc);
        return;
    }
    for (size_t k = 0; k < s->n; k++) {
        if (s->kind == S_BAND) {
            csv_row(fp, p, lower, s->x[k], s->y[k], cc);
            csv_row(fp, p, upper, s->x[k], s->y2[k], cc);
        } else {
            csv_row(fp, p, name, s->x[k], s->y[k], cc);
        }
    }
}

int plot_write_csv(const struct plot_figure *fig, const char *path, char *err,
                   size_t errlen)
{
    struct atomic_file af;
    if (atomic_open(&af, path) != 0)
        return fail(err, errlen, "%s: %s", path, strerror(errno));
    struct csv_columns cc;
    csv_columns(fig, &cc);
    char xname[256];
    plot_strip_markup(fig->xlabel ? fig->xlabel : "x", xname, sizeof xname);
    fputs("\"panel\",\"series\",", af.fp);
    put_quoted(af.fp, xname);
    for (int c = 0; c < cc.n; c++) {
        fputc(',', af.fp);
        put_quoted(af.fp, cc.names[c]);
    }
    fputc('\n', af.fp);
    /* a constant band spans the x axis: the fixed range, else the data */
    struct extent ex, ey[PLOT_MAX_PANELS];
    data_extents(fig, &ex, ey);
    ex = fixed_range(fig->xlo, fig->xhi) ? (struct extent){fig->xlo, fig->xhi}
                                         : usable_extent(ex);
    for (int p = 0; p < fig->n_panels; p++)
        for (size_t i = 0; i < fig->panel[p].n_series; i++)
            csv_series(af.fp, fig, p, i, &ex, &cc);
    if (atomic_commit(&af) != 0)
        return fail(err, errlen, "%s: write failed", path);
    return 0;
}
