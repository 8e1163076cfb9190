/* test_plot.c — plot.h and figures.h: bytes, pixels, text boxes, CSV.
 *
 * Files go to a fresh temporary directory that is removed afterwards, or to
 * $PRV_PLOT_DIR when set (kept, for looking at the figures). */
#include "harness.h"
#include "shell.h"
#include "render/figures.h"
#include "plot/plot.h"
#include "util/outset.h"

#include <cairo.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* LeakSanitizer hook (read only in ASan builds): fontconfig keeps one
 * 288-byte allocation per process that it never frees. It is not ours, and
 * a leak report would end the program before the summary line is flushed. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}

/* ---- Files ------------------------------------------------------------------ */

struct files {
    char dir[256];
    int keep;
    int n;
    char made[128][400];
};

static const char *path_in(struct files *fs, const char *name)
{
    int i = fs->n < 128 ? fs->n++ : 127;
    char path[400];
    snprintf(path, sizeof path, "%.255s/%.120s", fs->dir, name);
    memcpy(fs->made[i], path, sizeof path);
    return fs->made[i];
}

static void remove_files(struct files *fs)
{
    if (fs->keep)
        return;
    for (int i = 0; i < fs->n; i++) {
        remove(fs->made[i]);
        char csv[420];
        if (plot_csv_path(fs->made[i], csv, sizeof csv) == 0)
            remove(csv);
    }
    rmdir(fs->dir);
}

static int same_bytes(const char *a, const char *b)
{
    size_t na = 0, nb = 0;
    char *x = slurp_file(a, &na), *y = slurp_file(b, &nb);
    int same = x && y && na == nb && na > 0 && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

static int contains(const unsigned char *buf, size_t n, const char *needle)
{
    size_t k = strlen(needle);
    for (size_t i = 0; i + k <= n; i++)
        if (memcmp(buf + i, needle, k) == 0)
            return 1;
    return 0;
}

/* ---- Fake transients ------------------------------------------------------- */

#define PI 3.14159265358979323846 /* M_PI is not C11 */

enum { N_ROWS = 801 };
static const double t_end = 0.4, zeta = 0.25, omega_n = 120.0;

/* A second-order step: the shape of p1 after the pump starts. */
static double step(double t)
{
    double wd = omega_n * sqrt(1 - zeta * zeta);
    double phase = atan2(zeta, sqrt(1 - zeta * zeta));
    return 1 - exp(-zeta * omega_n * t) * cos(wd * t - phase) /
                   sqrt(1 - zeta * zeta);
}

static void fake_trace(struct trace *tr, double p_rise_bar)
{
    trace_init(tr);
    for (int i = 0; i < N_ROWS; i++) {
        double t = t_end * i / (N_ROWS - 1), s = step(t);
        double row[TR_NCOL] = {0};
        row[TR_T] = t;
        row[TR_P1] = (98.3 + p_rise_bar * s) * 1e5;
        row[TR_P3] = (row[TR_P1] * 0.93) - 2e5 * s;
        row[TR_P2] = row[TR_P1] * 0.96;
        row[TR_PSC] = row[TR_P1] * 0.97 - 1e5 * step(t * 0.8);
        row[TR_PDC] = row[TR_P3] * 0.99;
        row[TR_Y] = fmax(0, 0.153e-3 * step(t - 0.004));
        row[TR_X] = fmax(0, 0.06e-3 * step(t * 1.3));
        row[TR_Q4] = 0.6 / 6e4 * fmax(0, step(t * 1.3));
        row[TR_Q5] = 28.0 / 6e4 * fmax(0, step(t - 0.004));
        row[TR_Q1] = 30.0 / 6e4;
        trace_append(tr, row);
    }
}

/* Measures of the fake step, worked out from the formula. */
static void fake_metrics(const struct trace *tr, struct metrics *m)
{
    double wd = omega_n * sqrt(1 - zeta * zeta);
    double rise = (tr->col[TR_P1][N_ROWS - 1] - tr->col[TR_P1][0]);
    *m = (struct metrics){0};
    m->p_initial = tr->col[TR_P1][0];
    m->p_settled = tr->col[TR_P1][N_ROWS - 1];
    m->p_increment = rise;
    m->t_peak = PI / wd;
    m->p_peak = m->p_initial + rise * step(m->t_peak);
    m->overshoot = m->p_peak - m->p_settled;
    m->overshoot_pct = 100 * m->overshoot / rise;
    m->period = 2 * PI / wd;
    m->y_settled = tr->col[TR_Y][N_ROWS - 1];
    m->band_lo = 0.98 * m->y_settled;
    m->band_hi = 1.02 * m->y_settled;
    m->t_settle = 4.0 / (zeta * omega_n);
    m->p_crack_pilot = m->p_crack_main = NAN;
    m->amplitude_ratio = m->zeta = NAN;
}

/* ---- Text boxes --------------------------------------------------------------- */

enum { MAX_BOXES = 512 };

struct boxes {
    int n;
    struct plot_text_box box[MAX_BOXES];
};

static void record_box(void *user, const struct plot_text_box *b)
{
    struct boxes *bs = user;
    if (bs->n < MAX_BOXES) {
        bs->box[bs->n] = *b;
        bs->box[bs->n].markup = NULL; /* only valid during the callback */
        bs->n++;
    }
}

static int inside(const struct plot_rect *r, double w, double h)
{
    const double slack = 0.01;
    return r->x0 >= -slack && r->y0 >= -slack && r->x1 <= w + slack &&
           r->y1 <= h + slack;
}

static int overlap(const struct plot_rect *a, const struct plot_rect *b)
{
    const double slack = 0.01;
    return a->x0 < b->x1 - slack && b->x0 < a->x1 - slack &&
           a->y0 < b->y1 - slack && b->y0 < a->y1 - slack;
}

/* Every text on the canvas; no two tick labels of one axis overlap. */
static void check_boxes(struct tally *t, const struct boxes *bs,
                        const struct plot_layout *lay, const char *what)
{
    CHECK(t, bs->n > 0, "%s: no text recorded", what);
    for (int i = 0; i < bs->n; i++) {
        const struct plot_rect *r = &bs->box[i].box;
        CHECK(t, inside(r, lay->width, lay->height),
              "%s: text %d (role %d) at %.1f,%.1f..%.1f,%.1f outside %gx%g",
              what, i, bs->box[i].role, r->x0, r->y0, r->x1, r->y1,
              lay->width, lay->height);
        for (int j = i + 1; j < bs->n; j++) {
            const struct plot_text_box *a = &bs->box[i], *b = &bs->box[j];
            int tick = a->role == PLOT_TEXT_XTICK || a->role == PLOT_TEXT_YTICK;
            if (tick && a->role == b->role && a->panel == b->panel)
                CHECK(t, !overlap(&a->box, &b->box),
                      "%s: tick labels %d and %d overlap", what, i, j);
        }
    }
}

static int count_role(const struct boxes *bs, enum plot_text_role role)
{
    int n = 0;
    for (int i = 0; i < bs->n; i++)
        n += bs->box[i].role == role;
    return n;
}

/* ---- A simple figure ------------------------------------------------------------ */

static struct plot_figure *two_lines(void)
{
    char err[256];
    double x[11], flat[11], low[11];
    for (int i = 0; i < 11; i++) {
        x[i] = i;
        flat[i] = 5.0;
        low[i] = 2.0;
    }
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_title(fig, "Two constant lines", err, sizeof err);
    plot_set_xlabel(fig, "t [ms]", err, sizeof err);
    plot_set_ylabel(fig, 0, "p<sub>1</sub> [bar]", err, sizeof err);
    plot_add_line(fig, 0, "p<sub>1</sub>", x, flat, 11, err, sizeof err);
    plot_add_line(fig, 0, "p<sub>3</sub>", x, low, 11, err, sizeof err);
    plot_set_yrange(fig, 0, 0, 10);
    return fig;
}

static void test_determinism(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct plot_figure *fig = two_lines();
    const char *ext[] = {"png", "svg", "pdf"};
    for (int k = 0; k < 3; k++) {
        char a[64], b[64];
        snprintf(a, sizeof a, "twice_a.%s", ext[k]);
        snprintf(b, sizeof b, "twice_b.%s", ext[k]);
        const char *pa = path_in(fs, a), *pb = path_in(fs, b);
        int rc = plot_render(fig, pa, NULL, NULL, err, sizeof err) |
                 plot_render(fig, pb, NULL, NULL, err, sizeof err);
        CHECK(t, rc == 0, "render %s: %s", ext[k], err);
        CHECK(t, same_bytes(pa, pb), "%s differs between two renders", ext[k]);
    }
    plot_figure_free(fig);
}

static int near_rgb(unsigned px, unsigned rgb, int tol)
{
    for (int shift = 0; shift <= 16; shift += 8) {
        int a = (px >> shift) & 0xFF, b = (rgb >> shift) & 0xFF;
        if (abs(a - b) > tol)
            return 0;
    }
    return 1;
}

static unsigned pixel(cairo_surface_t *img, int x, int y)
{
    const unsigned char *data = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    const unsigned *row = (const unsigned *)(const void *)(data + y * stride);
    return row[x] & 0xFFFFFF;
}

static void test_png_pixels(struct tally *t, struct files *fs, double dpi)
{
    char err[256] = "", name[64];
    snprintf(name, sizeof name, "pixels_%g.png", dpi);
    const char *path = path_in(fs, name);
    struct plot_figure *fig = two_lines();
    struct plot_render_opts opts = {PLOT_AUTO, dpi, NULL, NULL};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path, &opts, &lay, err, sizeof err) == 0,
          "render: %s", err);
    cairo_surface_t *img = cairo_image_surface_create_from_png(path);
    CHECK(t, cairo_surface_status(img) == CAIRO_STATUS_SUCCESS, "PNG unreadable");
    int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    CHECK(t, w == (int)lround(160 / 25.4 * dpi) && h == (int)lround(100 / 25.4 * dpi),
          "%g dpi: %dx%d px", dpi, w, h);
    CHECK_NEAR(t, lay.width, w, 0.5, "layout width");
    CHECK(t, lay.x_lo == 0 && lay.x_hi == 10 && lay.y_lo[0] == 0 && lay.y_hi[0] == 10,
          "axes %g..%g, %g..%g", lay.x_lo, lay.x_hi, lay.y_lo[0], lay.y_hi[0]);
    /* the black line y = 5 at x = 5, and white well above it */
    double px, py;
    plot_data_to_device(&lay, 0, 5.0, 5.0, &px, &py);
    unsigned on = pixel(img, (int)px, (int)floor(py));
    CHECK(t, near_rgb(on, 0x000000, 60), "pixel on p1 line is %06x", on);
    unsigned above = pixel(img, (int)px + 3, (int)floor(py) - (int)(0.02 * dpi) - 4);
    CHECK(t, near_rgb(above, 0xFFFFFF, 40), "pixel above p1 line is %06x", above);
    /* the second (orange, dashed) line y = 2: orange somewhere along its row */
    plot_data_to_device(&lay, 0, 0.0, 2.0, &px, &py);
    int orange = 0;
    for (int x = (int)px + 2; x < (int)lay.panel[0].x1 - 2; x++)
        orange += near_rgb(pixel(img, x, (int)floor(py)), 0xE69F00, 60);
    CHECK(t, orange > (lay.panel[0].x1 - lay.panel[0].x0) / 3,
          "orange pixels on the p3 row: %d", orange);
    cairo_surface_destroy(img);
    plot_figure_free(fig);
}

/* A y label far too long for its panel is shortened, not drawn on its
 * neighbour; so is a too-long x label. */
static void test_long_labels(struct tally *t, struct files *fs)
{
    char err[256] = "";
    double x[3] = {0, 1, 2}, y[3] = {0, 1, 4};
    struct plot_figure *fig = plot_figure_new(2, 0, 120, err, sizeof err);
    const char *long_label =
        "main stage inlet chamber pressure upstream of the poppet seat, "
        "averaged over the measurement window p<sub>1</sub> [bar]";
    plot_set_ylabel(fig, 0, long_label, err, sizeof err);
    plot_set_ylabel(fig, 1, "y [mm]", err, sizeof err);
    plot_set_xlabel(fig, "time since the directional control valve was switched "
                         "to block the pump line, measured at the valve inlet "
                         "port, in milliseconds t [ms]", err, sizeof err);
    plot_add_line(fig, 0, NULL, x, y, 3, err, sizeof err);
    plot_add_line(fig, 1, NULL, x, y, 3, err, sizeof err);
    struct boxes bs = {0};
    struct plot_render_opts opts = {PLOT_AUTO, 150, record_box, &bs};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path_in(fs, "long_labels.png"), &opts, &lay, err,
                         sizeof err) == 0, "render: %s", err);
    check_boxes(t, &bs, &lay, "long labels");
    const struct plot_text_box *yl[2] = {NULL, NULL}, *xl = NULL;
    for (int i = 0; i < bs.n; i++) {
        if (bs.box[i].role == PLOT_TEXT_YLABEL)
            yl[bs.box[i].panel] = &bs.box[i];
        if (bs.box[i].role == PLOT_TEXT_XLABEL)
            xl = &bs.box[i];
    }
    CHECK(t, yl[0] && yl[1] && xl, "labels missing");
    if (yl[0] && yl[1] && xl) {
        CHECK(t, yl[0]->shortened && !yl[1]->shortened, "y label not shortened");
        CHECK(t, yl[0]->box.y0 >= lay.panel[0].y0 - 0.5 &&
                     yl[0]->box.y1 <= lay.panel[0].y1 + 0.5,
              "long y label %.1f..%.1f leaves its panel %.1f..%.1f",
              yl[0]->box.y0, yl[0]->box.y1, lay.panel[0].y0, lay.panel[0].y1);
        CHECK(t, !overlap(&yl[0]->box, &yl[1]->box), "y labels overlap");
        CHECK(t, xl->shortened && xl->box.x1 - xl->box.x0 <=
                                      lay.panel[1].x1 - lay.panel[1].x0 + 0.5,
              "x label %.1f wide", xl->box.x1 - xl->box.x0);
    }
    CHECK(t, count_role(&bs, PLOT_TEXT_XTICK) > 0, "no x tick labels");
    for (int i = 0; i < bs.n; i++)
        CHECK(t, bs.box[i].role != PLOT_TEXT_XTICK || bs.box[i].panel == 1,
              "x tick labels on an upper panel");
    plot_figure_free(fig);
}

/* Data that leaves only corner `free_corner` (0 upper right, 1 upper left,
 * 2 lower right, 3 lower left) empty; the legend must go there. */
static void test_legend_corner(struct tally *t, struct files *fs, int free_corner)
{
    char err[256] = "", name[64];
    /* points in three corners and the middle; none in the free one */
    static const double cx[4] = {9.5, 0.5, 9.5, 0.5}, cy[4] = {9.5, 9.5, 0.5, 0.5};
    double x[5], y[5];
    int n = 0;
    for (int c = 0; c < 4; c++)
        if (c != free_corner) {
            x[n] = cx[c];
            y[n++] = cy[c];
        }
    x[n] = 5;
    y[n++] = 5;
    double lx[2] = {0, 10}, ly[2] = {5, 5};
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_xrange(fig, 0, 10);
    plot_set_yrange(fig, 0, 0, 10);
    plot_add_markers(fig, 0, "measured", x, y, (size_t)n, err, sizeof err);
    plot_add_line(fig, 0, "model", lx, ly, 2, err, sizeof err);
    struct plot_layout lay;
    snprintf(name, sizeof name, "legend_%d.png", free_corner);
    CHECK(t, plot_render(fig, path_in(fs, name), NULL, &lay, err, sizeof err) == 0,
          "render: %s", err);
    const struct plot_rect *lg = &lay.legend[0], *pa = &lay.panel[0];
    CHECK(t, !lay.legend_outside[0], "corner %d: legend went outside", free_corner);
    int right = lg->x0 > 0.5 * (pa->x0 + pa->x1), top = lg->y1 < 0.5 * (pa->y0 + pa->y1);
    int corner = top ? (right ? 0 : 1) : (right ? 2 : 3);
    CHECK(t, corner == free_corner, "legend in corner %d, free corner %d", corner,
          free_corner);
    for (int i = 0; i < n; i++) {
        double px, py;
        plot_data_to_device(&lay, 0, x[i], y[i], &px, &py);
        CHECK(t, !(px >= lg->x0 && px <= lg->x1 && py >= lg->y0 && py <= lg->y1),
              "legend covers point %d", i);
    }
    plot_figure_free(fig);
}

/* Points in the four corners: the legend goes to the middle of the top
 * edge; with points there and at the bottom too, outside. */
static void test_legend_middle(struct tally *t, struct files *fs)
{
    char err[256] = "";
    double x[4] = {0.3, 9.7, 0.3, 9.7}, y[4] = {9.7, 9.7, 0.3, 0.3};
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_xrange(fig, 0, 10);
    plot_set_yrange(fig, 0, 0, 10);
    plot_add_markers(fig, 0, "all corners", x, y, 4, err, sizeof err);
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path_in(fs, "legend_middle.png"), NULL, &lay, err, sizeof err) == 0,
          "render: %s", err);
    const struct plot_rect *lg = &lay.legend[0], *pa = &lay.panel[0];
    CHECK(t, !lay.legend_outside[0] && fabs(lg->x0 + lg->x1 - pa->x0 - pa->x1) < 1 &&
                 lg->y1 < 0.5 * (pa->y0 + pa->y1),
          "legend %.1f..%.1f, %.1f..%.1f: not at the top middle of %.1f..%.1f", lg->x0, lg->x1,
          lg->y0, lg->y1, pa->x0, pa->x1);
    plot_figure_free(fig);
}

static void test_legend_outside(struct tally *t, struct files *fs)
{
    char err[256] = "";
    double x[6] = {0.3, 9.7, 0.3, 9.7, 5, 5}, y[6] = {9.7, 9.7, 0.3, 0.3, 9.7, 0.3};
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_xrange(fig, 0, 10);
    plot_set_yrange(fig, 0, 0, 10);
    plot_add_markers(fig, 0, "all corners, both middles", x, y, 6, err, sizeof err);
    struct boxes bs = {0};
    struct plot_render_opts opts = {PLOT_AUTO, 150, record_box, &bs};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path_in(fs, "legend_out.png"), &opts, &lay, err,
                         sizeof err) == 0, "render: %s", err);
    CHECK(t, lay.legend_outside[0] && lay.legend[0].x0 >= lay.panel[0].x1,
          "legend not outside: %.1f vs plot edge %.1f", lay.legend[0].x0,
          lay.panel[0].x1);
    CHECK(t, inside(&lay.legend[0], lay.width, lay.height), "legend off canvas");
    check_boxes(t, &bs, &lay, "legend outside");
    plot_figure_free(fig);
}

/* A width at which the last x tick label overhangs the frame, and one at
 * which the ticks change so that it does not: the right margin must not
 * flip between the two for ever, leaving no room for a legend that goes
 * outside (a study's histogram of zeta_lin at four outer points did). */
static void test_legend_outside_flipping_ticks(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_title(fig, "machining-tolerance: &#950;<sub>lin</sub>, all 4000 runs; bins "
                        "widened from 0.0025 to 0.005", err, sizeof err);
    plot_set_xlabel(fig, "&#950;<sub>lin</sub>", err, sizeof err);
    plot_set_ylabel(fig, 0, "runs", err, sizeof err);
    double x[2] = {-0.05, 0.35}, y[2] = {300, 0};
    for (int i = 0; i < 4; i++) {
        char label[96];
        snprintf(label, sizeof label, "p<sub>set</sub> = %d bar, b<sub>p</sub> = %d N.s/m: 1000 runs",
                 i < 2 ? 100 : 192, i % 2 ? 16 : 160);
        y[0] = 300 - 10 * i;
        plot_add_line(fig, 0, label, x, y, 2, err, sizeof err);
    }
    double cx[6] = {-0.04, 0.34, -0.04, 0.34, 0.15, 0.15}; /* no free place */
    double cy[6] = {290, 290, 10, 10, 290, 10};
    plot_add_markers(fig, 0, NULL, cx, cy, 6, err, sizeof err);
    plot_set_xrange(fig, -0.05, 0.35);
    plot_set_yrange(fig, 0, 0, 300);
    struct boxes bs = {0};
    struct plot_render_opts opts = {PLOT_AUTO, 150, record_box, &bs};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path_in(fs, "legend_flip.png"), &opts, &lay, err, sizeof err) == 0,
          "render: %s", err);
    CHECK(t, lay.legend_outside[0] && lay.legend[0].x0 >= lay.panel[0].x1 &&
                 inside(&lay.legend[0], lay.width, lay.height),
          "legend %.1f..%.1f, plot to %.1f, canvas %.1f wide", lay.legend[0].x0,
          lay.legend[0].x1, lay.panel[0].x1, lay.width);
    check_boxes(t, &bs, &lay, "legend outside, flipping ticks");
    /* The plot, narrowed by its legend, still has four x labels (0, 0.1, 0.2,
     * 0.3), not two (0 and 0.2 when the target was one per 62 pt). */
    CHECK(t, count_role(&bs, PLOT_TEXT_XTICK) >= 4, "%d x tick labels on %.0f pt",
          count_role(&bs, PLOT_TEXT_XTICK), lay.panel[0].x1 - lay.panel[0].x0);
    plot_figure_free(fig);
}

/* A legend label too long for 40 % of the figure's width wraps onto a
 * second line instead of losing its end (r and n of a study's scatter
 * plot), and the next row moves down to make room. */
static void test_legend_wraps(struct tally *t, struct files *fs)
{
    char err[256] = "";
    double x[2] = {0, 10}, y[2] = {0, 1};
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_add_markers(fig, 0, "p<sub>set</sub> = 192 bar, b<sub>p</sub> = 16 N.s/m, "
                     "d<sub>a</sub> = 0.5 mm: r = &#8722;0.31, n = 999", x, y, 2, err, sizeof err);
    plot_add_markers(fig, 0, "short", x, y, 2, err, sizeof err);
    struct boxes bs = {0};
    struct plot_render_opts opts = {PLOT_AUTO, 150, record_box, &bs};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path_in(fs, "legend_wraps.png"), &opts, &lay, err, sizeof err) == 0,
          "render: %s", err);
    const struct plot_text_box *rows[2] = {NULL, NULL};
    for (int i = 0, k = 0; i < bs.n; i++)
        if (bs.box[i].role == PLOT_TEXT_LEGEND && k < 2)
            rows[k++] = &bs.box[i];
    CHECK(t, rows[0] && rows[1], "legend rows missing");
    if (rows[0] && rows[1]) {
        double h0 = rows[0]->box.y1 - rows[0]->box.y0, h1 = rows[1]->box.y1 - rows[1]->box.y0;
        CHECK(t, !rows[0]->shortened && h0 > 1.5 * h1, "long label: shortened %d, %.1f high "
              "against %.1f", rows[0]->shortened, h0, h1);
        CHECK(t, !overlap(&rows[0]->box, &rows[1]->box), "legend rows overlap");
        CHECK(t, rows[1]->box.y1 <= lay.legend[0].y1 + 0.5 &&
                     rows[0]->box.y0 >= lay.legend[0].y0 - 0.5,
              "rows %.1f..%.1f outside the legend %.1f..%.1f", rows[0]->box.y0,
              rows[1]->box.y1, lay.legend[0].y0, lay.legend[0].y1);
    }
    check_boxes(t, &bs, &lay, "legend wraps");
    plot_figure_free(fig);
}

static void test_pdf_date(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct plot_figure *fig = two_lines();
    const char *epochs[] = {"0", "86400"}, *wanted[] = {"19700101", "19700102"};
    for (int k = 0; k < 2; k++) {
        setenv("SOURCE_DATE_EPOCH", epochs[k], 1);
        char name[64];
        snprintf(name, sizeof name, "date_%d.pdf", k);
        const char *path = path_in(fs, name);
        CHECK(t, plot_render(fig, path, NULL, NULL, err, sizeof err) == 0,
              "pdf: %s", err);
        size_t n;
        unsigned char *pdf = (unsigned char *)slurp_file(path, &n);
        CHECK(t, pdf && n > 4 && memcmp(pdf, "%PDF", 4) == 0, "not a PDF");
        CHECK(t, pdf && contains(pdf, n, wanted[k]), "no %s in the PDF", wanted[k]);
        CHECK(t, pdf && contains(pdf, n, "/CreationDate") &&
                     contains(pdf, n, "/ModDate"), "PDF dates missing");
        free(pdf);
    }
    unsetenv("SOURCE_DATE_EPOCH");
    plot_figure_free(fig);
}

static void test_errors(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct plot_figure *fig = two_lines();
    const char *bad = path_in(fs, "figure.bmp");
    CHECK(t, plot_render(fig, bad, NULL, NULL, err, sizeof err) == -1 && err[0],
          "unknown extension accepted");
    CHECK(t, access(bad, F_OK) != 0, "file left behind");
    err[0] = '\0';
    CHECK(t, plot_render(fig, "/nonexistent-dir/x.png", NULL, NULL, err,
                         sizeof err) == -1 && err[0], "missing dir accepted");
    err[0] = '\0';
    double v[1] = {0};
    CHECK(t, plot_add_line(fig, 3, "x", v, v, 1, err, sizeof err) == -1 && err[0],
          "panel 3 of 1 accepted");
    CHECK(t, plot_figure_new(0, 0, 0, err, sizeof err) == NULL, "0 panels accepted");
    CHECK(t, fig_time_history(NULL, FIG_ALL_HISTORIES, NULL, err, sizeof err) == NULL,
          "NULL trace accepted");
    plot_figure_free(fig);
}

static void test_markup_and_csv(struct tally *t, struct files *fs)
{
    char buf[128], err[256] = "";
    plot_strip_markup("p<sub>1</sub> [bar]", buf, sizeof buf);
    CHECK(t, strcmp(buf, "p1 [bar]") == 0, "stripped: %s", buf);
    plot_strip_markup("a &amp; b &lt; c", buf, sizeof buf);
    CHECK(t, strcmp(buf, "a & b < c") == 0, "entities: %s", buf);
    /* measure symbols (analysis/measures.h) are written as references */
    plot_strip_markup("&#950;<sub>lin</sub>, &#x394;p, &#8722;1", buf, sizeof buf);
    CHECK(t, strcmp(buf, "\xCE\xB6lin, \xCE\x94p, \xE2\x88\x92" "1") == 0, "references: %s", buf);
    plot_strip_markup("100&#160;bar", buf, sizeof buf);
    CHECK(t, strcmp(buf, "100 bar") == 0, "no-break space: %s", buf);
    plot_strip_markup("&#; &#xZZ; &# 9; &#0;", buf, sizeof buf);
    CHECK(t, strcmp(buf, "&#; &#xZZ; &# 9; &#0;") == 0, "not references: %s", buf);
    CHECK(t, plot_csv_path("out/fig.v2.png", buf, sizeof buf) == 0 &&
                 strcmp(buf, "out/fig.v2.csv") == 0, "csv path %s", buf);

    double x[2] = {0, 0.5}, p[2] = {98.3, 117.2}, mm[2] = {0, 0.153};
    struct plot_figure *fig = plot_figure_new(2, 0, 0, err, sizeof err);
    plot_set_xlabel(fig, "t [ms]", err, sizeof err);
    plot_set_ylabel(fig, 0, "p<sub>1</sub> [bar]", err, sizeof err);
    plot_set_ylabel(fig, 1, "y [mm]", err, sizeof err);
    plot_add_line(fig, 0, "p<sub>1</sub>", x, p, 2, err, sizeof err);
    plot_add_line(fig, 1, "y \"main\"", x, mm, 2, err, sizeof err);
    plot_add_hband(fig, 1, "band", 0.1, 0.2, err, sizeof err);
    const char *path = path_in(fs, "data.csv");
    CHECK(t, plot_write_csv(fig, path, err, sizeof err) == 0, "csv: %s", err);
    size_t n;
    unsigned char *csv = (unsigned char *)slurp_file(path, &n);
    const char *want =
        "\"panel\",\"series\",\"t [ms]\",\"p1 [bar]\",\"y [mm]\"\n"
        "1,\"p1\",0,98.3,\n"
        "1,\"p1\",0.5,117.2,\n"
        "2,\"y \"\"main\"\"\",0,,0\n"
        "2,\"y \"\"main\"\"\",0.5,,0.153\n"
        "2,\"band (lower)\",0,,0.1\n"
        "2,\"band (upper)\",0,,0.2\n"
        "2,\"band (lower)\",0.5,,0.1\n"
        "2,\"band (upper)\",0.5,,0.2\n";
    CHECK(t, csv && strcmp((const char *)csv, want) == 0, "csv was:\n%s", csv);
    free(csv);
    plot_figure_free(fig);
}

/* ---- Step lines, lines with markers, whole-number axes ------------------------ */

struct tick_texts {
    int n, fractional; /* y tick labels, and how many hold a decimal point */
};

static void record_ytick(void *user, const struct plot_text_box *b)
{
    struct tick_texts *tt = user;
    if (b->role != PLOT_TEXT_YTICK)
        return;
    tt->n++;
    tt->fractional += strchr(b->markup, '.') != NULL;
}

/* A histogram's outline of counts 1, 3, 2 over the edges 0, 1, 2, 3, and a
 * line with markers through (0.5, 0.5), (2.5, 2.5). */
static struct plot_figure *steps_figure(int whole)
{
    char err[256];
    double hx[5] = {0, 0, 1, 2, 3}, hy[5] = {0, 1, 3, 2, 0};
    double lx[2] = {0.5, 2.5}, ly[2] = {0.5, 2.5};
    struct plot_figure *fig = plot_figure_new(1, 0, 0, err, sizeof err);
    plot_set_xlabel(fig, "h [mm]", err, sizeof err);
    plot_set_ylabel(fig, 0, "runs", err, sizeof err);
    plot_add_steps(fig, 0, "counts", hx, hy, 5, err, sizeof err);
    plot_add_line_markers(fig, 0, "level", lx, ly, 2, err, sizeof err);
    if (whole)
        plot_set_ywhole(fig, 0);
    return fig;
}

/* Steps go across, then up or down: at x = 1.5 the outline is at 3 and not
 * on the slope to (2, 2); the CSV has the points as given. A line with
 * markers is one style: orange line, orange markers. Counts 0..3 get ticks
 * 0, 1, 2, 3 on a whole-number axis, and halves without it. */
static void test_steps_and_whole(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct plot_figure *fig = steps_figure(1);
    const char *path = path_in(fs, "steps.png");
    struct tick_texts whole = {0, 0}, plain = {0, 0};
    struct plot_render_opts opts = {PLOT_PNG, 150, record_ytick, &whole};
    struct plot_layout lay;
    CHECK(t, plot_render(fig, path, &opts, &lay, err, sizeof err) == 0, "render: %s", err);
    CHECK(t, whole.n >= 2 && whole.fractional == 0, "%d of %d y ticks fractional",
          whole.fractional, whole.n);
    cairo_surface_t *img = cairo_image_surface_create_from_png(path);
    double px, py;
    plot_data_to_device(&lay, 0, 1.5, 3.0, &px, &py);
    unsigned top = pixel(img, (int)px, (int)floor(py));
    CHECK(t, near_rgb(top, 0x000000, 60), "step top at x = 1.5 is %06x", top);
    plot_data_to_device(&lay, 0, 1.5, 2.5, &px, &py);
    unsigned slope = pixel(img, (int)px, (int)floor(py));
    CHECK(t, near_rgb(slope, 0xFFFFFF, 40), "no slope: pixel at (1.5, 2.5) is %06x", slope);
    plot_data_to_device(&lay, 0, 1.5, 1.5, &px, &py);
    unsigned line = pixel(img, (int)px, (int)floor(py));
    CHECK(t, near_rgb(line, 0xE69F00, 60), "line with markers at (1.5, 1.5) is %06x", line);
    plot_data_to_device(&lay, 0, 2.5, 2.5, &px, &py);
    int orange_ring = 0;
    for (int dx = -6; dx <= 6; dx++)
        orange_ring += near_rgb(pixel(img, (int)px + dx, (int)floor(py)), 0xE69F00, 60);
    CHECK(t, orange_ring >= 2, "marker at (2.5, 2.5): %d orange pixels", orange_ring);
    cairo_surface_destroy(img);

    const char *csv_path = path_in(fs, "steps.csv");
    CHECK(t, plot_write_csv(fig, csv_path, err, sizeof err) == 0, "csv: %s", err);
    size_t n;
    unsigned char *csv = (unsigned char *)slurp_file(csv_path, &n);
    const char *want = "\"panel\",\"series\",\"h [mm]\",\"runs\"\n"
                       "1,\"counts\",0,0\n1,\"counts\",0,1\n1,\"counts\",1,3\n"
                       "1,\"counts\",2,2\n1,\"counts\",3,0\n"
                       "1,\"level\",0.5,0.5\n1,\"level\",2.5,2.5\n";
    CHECK(t, csv && strcmp((const char *)csv, want) == 0, "csv was:\n%s", csv);
    free(csv);
    plot_figure_free(fig);

    fig = steps_figure(0);
    opts.user = &plain;
    CHECK(t, plot_render(fig, path_in(fs, "steps_plain.png"), &opts, NULL, err, sizeof err) == 0,
          "render: %s", err);
    CHECK(t, plain.fractional > 0, "the plain axis has whole ticks too: the test shows nothing");
    plot_figure_free(fig);
}

/* ---- Every plot kind, every format ------------------------------------------- */

static int count_lines(const char *path)
{
    size_t n;
    unsigned char *buf = (unsigned char *)slurp_file(path, &n);
    int lines = 0;
    for (size_t i = 0; buf && i < n; i++)
        lines += buf[i] == '\n';
    free(buf);
    return lines;
}

static void write_kind(struct tally *t, struct files *fs, struct plot_figure *fig,
                       const char *stem, const char *csv_header, int csv_rows)
{
    CHECK(t, fig != NULL, "%s: not built", stem);
    if (!fig)
        return;
    const char *ext[] = {"png", "svg", "pdf"};
    for (int k = 0; k < 3; k++) {
        char name[96], err[256] = "";
        snprintf(name, sizeof name, "%s.%s", stem, ext[k]);
        const char *path = path_in(fs, name);
        struct boxes bs = {0};
        struct plot_render_opts opts = {PLOT_AUTO, 150, record_box, &bs};
        struct plot_layout lay;
        CHECK(t, plot_render(fig, path, &opts, &lay, err, sizeof err) == 0,
              "%s: %s", name, err);
        check_boxes(t, &bs, &lay, name);
    }
    /* The same names again, the CSV with them, as one set. */
    char err[256] = "";
    struct outset set;
    CHECK(t, outset_open(&set, fs->dir, err, sizeof err) == 0 &&
             fig_write(fig, &set, stem, 150, 1, err, sizeof err) == 0 &&
             outset_commit(&set, err, sizeof err) == 0, "%s: %s", stem, err);
    char csv[400];
    plot_csv_path(fs->made[fs->n - 1], csv, sizeof csv);
    size_t n;
    unsigned char *text = (unsigned char *)slurp_file(csv, &n);
    CHECK(t, text && strncmp((const char *)text, csv_header, strlen(csv_header)) == 0,
          "%s CSV header: %.120s", stem, text ? (const char *)text : "(none)");
    CHECK(t, count_lines(csv) == csv_rows + 1, "%s CSV: %d lines, want %d", stem,
          count_lines(csv), csv_rows + 1);
    free(text);
    plot_figure_free(fig);
}

static void test_kinds(struct tally *t, struct files *fs)
{
    char err[256] = "";
    struct trace tr[3];
    fake_trace(&tr[0], 18.9);
    fake_trace(&tr[1], 14.0);
    fake_trace(&tr[2], 22.0);
    struct metrics m;
    fake_metrics(&tr[0], &m);

    write_kind(t, fs, fig_time_history(&tr[0], FIG_ALL_HISTORIES,
                                       "Transient at 100 bar", err, sizeof err),
               "history",
               "\"panel\",\"series\",\"t [ms]\",\"p [bar]\",\"x, y [mm]\",\"Q [L/min]\"\n",
               8 * N_ROWS);
    write_kind(t, fs, fig_time_history(&tr[0], FIG_PRESSURES, NULL, err, sizeof err),
               "history_pressures", "\"panel\",\"series\",\"t [ms]\",\"p [bar]\"\n",
               4 * N_ROWS);

    /* static curves: p rises with Q above cracking */
    enum { NQ = 40 };
    double q[2][NQ], p[2][NQ], mq[6], mp[6];
    for (int i = 0; i < NQ; i++)
        for (int c = 0; c < 2; c++) {
            q[c][i] = (60.0 * i / (NQ - 1)) / 6e4;
            p[c][i] = (95.0 + 5 * c + 6.0 * sqrt(i / (NQ - 1.0))) * 1e5;
        }
    for (int i = 0; i < 6; i++) {
        mq[i] = (5.0 + 10.0 * i) / 6e4;
        mp[i] = (95.6 + 5.5 * sqrt((5.0 + 10.0 * i) / 60.0)) * 1e5;
    }
    struct fig_curve curves[2] = {{"V<sub>1</sub> = 1.5 L", NQ, q[0], p[0]},
                                  {"V<sub>1</sub> = 2.0 L", NQ, q[1], p[1]}};
    struct fig_curve measured = {NULL, 6, mq, mp};
    struct fig_point marks[3] = {{"pilot cracking", q[0][1], p[0][1]},
                                 {"main cracking", q[0][6], p[0][6]},
                                 {"override 6 bar", NAN, NAN}};
    write_kind(t, fs, fig_static_pq(curves, 2, &measured, marks, 3,
                                    "Static characteristic", err, sizeof err),
               "static_pq", "\"panel\",\"series\",\"Q [L/min]\",\"p1 [bar]\"\n",
               2 * NQ + 6);
    write_kind(t, fs, fig_main_vs_pilot(&tr[0], "Main against pilot pressure",
                                        err, sizeof err),
               "main_vs_pilot", "\"panel\",\"series\",\"p3 [bar]\",\"p1 [bar]\"\n",
               N_ROWS);
    write_kind(t, fs, fig_pq_trajectory(&tr[0], "p-Q trajectory", err, sizeof err),
               "pq_trajectory",
               "\"panel\",\"series\",\"Q4 + Q5 [L/min]\",\"p1 [bar]\"\n", N_ROWS);

    const struct trace *sweep[3] = {&tr[0], &tr[1], &tr[2]};
    const char *labels[3] = {"h = 0.02 mm", "h = 0.04 mm", "h = 0.08 mm"};
    write_kind(t, fs, fig_sweep(sweep, labels, 3, TR_P1, NAN, NAN, "Damping clearance h",
                                err, sizeof err),
               "sweep", "\"panel\",\"series\",\"t [ms]\",\"p1 [bar]\"\n", 3 * N_ROWS);

    write_kind(t, fs, fig_step_response(&tr[0], &m, "Step response", err, sizeof err),
               "step_response",
               "\"panel\",\"series\",\"t [ms]\",\"p1 [bar]\",\"p1, detail [bar]\",\"y [mm]\"\n",
               3 * N_ROWS + 4);
    /* absent measures are left out, not drawn at NAN */
    struct metrics none = m;
    none.period = none.t_settle = none.p_peak = none.t_peak = NAN;
    none.band_lo = none.band_hi = NAN;
    write_kind(t, fs, fig_step_response(&tr[0], &none, NULL, err, sizeof err),
               "step_response_absent",
               "\"panel\",\"series\",\"t [ms]\",\"p1 [bar]\",\"y [mm]\"\n",
               2 * N_ROWS);
    for (int i = 0; i < 3; i++)
        trace_free(&tr[i]);
}

int main(void)
{
    struct tally t = {0, 0};
    struct files fs = {.n = 0};
    const char *keep = getenv("PRV_PLOT_DIR");
    if (keep && *keep) {
        snprintf(fs.dir, sizeof fs.dir, "%s", keep);
        fs.keep = 1;
    } else {
        snprintf(fs.dir, sizeof fs.dir, "/tmp/prv_test_plot_XXXXXX");
        if (!mkdtemp(fs.dir)) {
            perror("mkdtemp");
            return 1;
        }
    }
    test_determinism(&t, &fs);
    test_png_pixels(&t, &fs, 150);
    test_png_pixels(&t, &fs, 300);
    test_long_labels(&t, &fs);
    for (int c = 0; c < 4; c++)
        test_legend_corner(&t, &fs, c);
    test_legend_middle(&t, &fs);
    test_legend_outside(&t, &fs);
    test_legend_outside_flipping_ticks(&t, &fs);
    test_legend_wraps(&t, &fs);
    test_pdf_date(&t, &fs);
    test_errors(&t, &fs);
    test_markup_and_csv(&t, &fs);
    test_steps_and_whole(&t, &fs);
    test_kinds(&t, &fs);
    remove_files(&fs);
    return tally_report(&t, "plot");
}
