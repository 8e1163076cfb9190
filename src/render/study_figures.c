/* study_figures.c — from a study's runs to its histograms, scatter plots
 * and grid curves. */
#include "render/study_figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "plot/ticks.h"
#include "util/error.h"

#define TEXT_MAX 512

/* What the figures of one study share, and the measure being drawn. */
struct study_view {
    const struct casefig_out *out;
    const struct study_def *sd;
    const struct study_result *res;
    char *name;                  /* the study's name as markup (g_free) */
    char (*outer)[TEXT_MAX];     /* per outer point "p<sub>set</sub> = 100 bar"; "" without */
    double *m;                   /* the measure per run, display unit; NAN: left out */
    double *a, *b;               /* scratch, a value per run each */
    size_t n_failed, n_absent;   /* runs left out of the measure's figures */
};

/* ---- Bins ------------------------------------------------------------------ */

/* q · 10^k with q in {1, 2, 2.5, 5}, the smallest not below x > 0. Negative
 * powers divide by an exact 10^−k, so 0.2 stays the double nearest 0.2. */
static double round_width(double x)
{
    static const double q[] = {1, 2, 2.5, 5, 10};
    int k = (int)floor(log10(x));
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
        double w = k >= 0 ? q[i] * pow(10.0, k) : q[i] / pow(10.0, -k);
        if (w >= x * (1 - 1e-12))
            return w;
    }
    return 10 * pow(10.0, k);
}

/* (max − min)/√n of n sorted values, or 0. */
static double root_n_width(const double *sorted, size_t n)
{
    return n >= 2 ? (sorted[n - 1] - sorted[0]) / sqrt((double)n) : 0.0;
}

/* Freedman–Diaconis of n sorted values, (max − min)/√n when their IQR is
 * 0; 0 when neither gives a width. */
static double group_width(const double *sorted, size_t n)
{
    if (n < 2)
        return 0.0;
    double iqr = gsl_stats_quantile_from_sorted_data(sorted, 1, n, 0.75) -
                 gsl_stats_quantile_from_sorted_data(sorted, 1, n, 0.25);
    return iqr > 0 ? 2 * iqr * pow((double)n, -1.0 / 3.0) : root_n_width(sorted, n);
}

/* The finite values of group g (every value when g is n_groups) into out,
 * sorted; returns how many. */
static size_t sorted_group(const double *v, const size_t *group, size_t n, size_t g,
                           size_t n_groups, double *out)
{
    size_t m = 0;
    for (size_t k = 0; k < n; k++)
        if (isfinite(v[k]) && (g == n_groups || group[k] == g))
            out[m++] = v[k];
    gsl_sort(out, 1, m);
    return m;
}

int studyfig_bins(const double *v, const size_t *group, size_t n, size_t n_groups,
                  double resolution, struct studyfig_bins *b, char *err, size_t errlen)
{
    *b = (struct studyfig_bins){0.0, 0.0, 0.0, 0};
    double *buf = malloc((n ? n : 1) * sizeof *buf);
    if (!buf)
        return err_set(err, errlen, "histogram of %zu values: out of memory", n);
    double width = INFINITY;
    for (size_t g = 0; g < n_groups; g++) {
        double w = group_width(buf, sorted_group(v, group, n, g, n_groups, buf));
        if (w > 0)
            width = fmin(width, w);
    }
    size_t all = sorted_group(v, group, n, n_groups, n_groups, buf);
    double lo = all ? buf[0] : NAN, hi = all ? buf[all - 1] : NAN;
    if (!isfinite(width))
        width = root_n_width(buf, all);
    free(buf);
    if (all == 0)
        return 0;
    width = round_width(fmax(width, resolution > 0 ? resolution : 1e-12 * fmax(fabs(hi), 1)));
    b->rule = width;
    for (;; width = round_width(1.01 * width)) {
        b->lo = floor(lo / width) * width;
        double bins = floor((hi - b->lo) / width) + 1;
        if (bins <= STUDYFIG_MAX_BINS) {
            b->width = width;
            b->n = (size_t)bins;
            return 0;
        }
    }
}

/* The bin of v, clamped to the bins (rounding at the outer edges). */
static size_t bin_of(const struct studyfig_bins *b, double v)
{
    double i = floor((v - b->lo) / b->width);
    return i < 0 ? 0 : i >= (double)b->n ? b->n - 1 : (size_t)i;
}

/* ---- Words on the figures ------------------------------------------------------ */

/* Appends ", TEXT" (or TEXT to an empty out). */
static void append_item(char *out, size_t outlen, const char *text)
{
    size_t used = strlen(out);
    if (text[0] && used < outlen)
        snprintf(out + used, outlen - used, "%s%s", used ? ", " : "", text);
}

static double run_value(const struct study_result *res, size_t k, size_t j)
{
    return res->design.x[k * res->design.n_cols + j];
}

/* Legend text keeps "p<sub>set</sub> = 100 bar" on one line when it wraps;
 * the CSV reads a plain space (plot_strip_markup). */
#define NBSP "&#160;"

/* "p<sub>set</sub> = 100 bar", "variant = no-spool", "zeta = 0.3". */
static void key_value(const struct param_def *p, double si, char *out, size_t outlen)
{
    char key[64], value[96];
    casefig_key_markup(p->name, key, sizeof key);
    if (p->kind == UK_CHOICE)
        param_choice_word(p, (int)lround(si), value, sizeof value);
    else
        snprintf(value, sizeof value, "%.6g%s%s", param_display(p, si), p->unit ? NBSP : "",
                 p->unit ? p->unit : "");
    snprintf(out, outlen, "%s" NBSP "=" NBSP "%s", key, value);
}

/* The keys of columns [from, to) at run k, appended to out. */
static void append_keys(const struct study_view *v, size_t k, size_t from, size_t to, char *out,
                        size_t outlen)
{
    for (size_t j = from; j < to; j++) {
        char item[TEXT_MAX];
        key_value(design_key_at(&v->sd->spec, j)->param, run_value(v->res, k, j), item,
                  sizeof item);
        append_item(out, outlen, item);
    }
}

/* "h [mm]"; a plain number without brackets. */
static void key_axis(const struct param_def *p, char *out, size_t outlen)
{
    char key[64];
    casefig_key_markup(p->name, key, sizeof key);
    if (p->unit)
        snprintf(out, outlen, "%s [%s]", key, p->unit);
    else
        snprintf(out, outlen, "%s", key);
}

/* "T<sub>s</sub> [ms]"; a plain number without brackets. */
static void measure_axis(const struct measure_def *d, char *out, size_t outlen)
{
    if (d->unit)
        snprintf(out, outlen, "%s [%s]", d->symbol, d->unit);
    else
        snprintf(out, outlen, "%s", d->symbol);
}

/* "NAME: T<sub>s</sub> against h, 197 of 200 runs (2 failed, 1 without
 * T<sub>s</sub>)"; `against` may be "". */
static void title_text(const struct study_view *v, const struct measure_def *d,
                       const char *against, char *out, size_t outlen)
{
    size_t n = v->res->design.n_runs, left_out = v->n_failed + v->n_absent;
    char runs[256], failed[64] = "", absent[128] = "";
    if (v->n_failed)
        snprintf(failed, sizeof failed, "%zu failed", v->n_failed);
    if (v->n_absent)
        snprintf(absent, sizeof absent, "%s%zu without %s", v->n_failed ? ", " : "",
                 v->n_absent, d->symbol);
    if (left_out == 0)
        snprintf(runs, sizeof runs, "all %zu runs", n);
    else
        snprintf(runs, sizeof runs, "%zu of %zu runs (%s%s)", n - left_out, n, failed, absent);
    /* the buffers hold it all: a cut would leave markup unclosed */
    if (snprintf(out, outlen, "%s: %s%s%s, %s", v->name, d->symbol,
                 against[0] ? " against " : "", against, runs) >= (int)outlen)
        out[0] = '\0';
}

static int set_labels(struct plot_figure *fig, int n_panels, const char *title,
                      const char *xlabel, const char *ylabel, char *err, size_t errlen)
{
    if (plot_set_title(fig, title, err, errlen) != 0 ||
        plot_set_xlabel(fig, xlabel, err, errlen) != 0)
        return -1;
    for (int p = 0; p < n_panels; p++)
        if (plot_set_ylabel(fig, p, ylabel, err, errlen) != 0)
            return -1;
    return 0;
}

/* A line at each spec limit on the measure, "spec ≤ 30 ms", in each of
 * n_panels: across the panel when the measure is on x (vertical), else
 * along it. */
static int spec_lines(struct plot_figure *fig, int n_panels, const struct study_view *v,
                      const struct measure_def *d, int vertical, char *err, size_t errlen)
{
    static const char *const op_markup[] = {
        [SUMMARY_LE] = "\xE2\x89\xA4", [SUMMARY_GE] = "\xE2\x89\xA5",
        [SUMMARY_LT] = "&lt;", [SUMMARY_GT] = "&gt;"};
    for (size_t i = 0; i < v->sd->n_conds; i++) {
        const struct summary_cond *c = &v->sd->conds[i];
        if (strcmp(c->key, d->key) != 0)
            continue;
        char label[128];
        snprintf(label, sizeof label, "spec %s %.6g%s%s", op_markup[c->op], c->value,
                 d->unit ? " " : "", d->unit ? d->unit : "");
        for (int p = 0; p < n_panels; p++) {
            int rc = vertical ? plot_add_vline(fig, p, c->value, label, err, errlen)
                              : plot_add_hline(fig, p, c->value, label, err, errlen);
            if (rc != 0)
                return -1;
        }
    }
    return 0;
}

/* The range [lo, hi] of the measure's axis taken out to every spec limit
 * on it, with pad to spare on the outside, then to round ticks: a limit
 * beyond the data is not drawn on the frame. 0 when there is nothing to
 * change (no limit reaches beyond lo + pad or hi − pad) and `always` is 0. */
static int spec_range(const struct study_view *v, const struct measure_def *d, double pad,
                      int always, double *lo, double *hi)
{
    int widened = 0;
    for (size_t i = 0; i < v->sd->n_conds; i++) {
        double limit = v->sd->conds[i].value;
        if (strcmp(v->sd->conds[i].key, d->key) != 0)
            continue;
        widened |= limit - pad < *lo || limit + pad > *hi;
        *lo = fmin(*lo, limit - pad);
        *hi = fmax(*hi, limit + pad);
    }
    struct plot_ticks tk;
    if (!(always || widened) || plot_ticks_choose(*lo, *hi, 5, 1, &tk) != 0)
        return 0;
    *lo = tk.lo, *hi = tk.hi;
    return 1;
}

/* The measure's y axis in a scatter or grid figure: automatic, unless a
 * spec limit lies beyond the values (or 5 % of their span from the edge),
 * or there are several panels: they share it, to be compared. */
static void measure_yrange(struct plot_figure *fig, int n_panels, const struct study_view *v,
                           const struct measure_def *d)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < v->res->design.n_runs; k++)
        if (isfinite(v->m[k]))
            lo = fmin(lo, v->m[k]), hi = fmax(hi, v->m[k]);
    if (lo > hi)
        return;
    double pad = hi > lo ? 0.05 * (hi - lo) : fmax(0.05 * fabs(hi), measure_resolution(d));
    if (spec_range(v, d, pad, n_panels > 1, &lo, &hi))
        for (int p = 0; p < n_panels; p++)
            plot_set_yrange(fig, p, lo, hi);
}

/* ---- The runs ------------------------------------------------------------------- */

/* The measure of every run into v->m, NAN for the runs left out. */
static void load_measure(struct study_view *v, const struct measure_def *d)
{
    v->n_failed = v->n_absent = 0;
    for (size_t k = 0; k < v->res->design.n_runs; k++) {
        const struct batch_outcome *o = &v->res->outcomes[k];
        double x = o->status == TRANSIENT_OK ? measure_display(d, &o->metrics) : NAN;
        v->n_failed += o->status != TRANSIENT_OK;
        v->n_absent += o->status == TRANSIENT_OK && !isfinite(x);
        v->m[k] = isfinite(x) ? x : NAN;
    }
}

/* Run k of outer point g: runs are outer point major (analysis/design.h). */
static size_t outer_run(const struct study_result *res, size_t g, size_t i)
{
    return g * res->design.n_design_runs + i;
}

static int view_open(struct study_view *v, const struct casefig_out *out,
                     const struct study_def *sd, const struct study_result *res, char *err,
                     size_t errlen)
{
    const struct design *d = &res->design;
    size_t n = d->n_runs ? d->n_runs : 1;
    *v = (struct study_view){.out = out, .sd = sd, .res = res};
    v->outer = calloc(d->n_outer_points ? d->n_outer_points : 1, sizeof *v->outer);
    v->m = malloc(n * sizeof *v->m);
    v->a = malloc(n * sizeof *v->a);
    v->b = malloc(n * sizeof *v->b);
    if (!v->outer || !v->m || !v->a || !v->b)
        return err_set(err, errlen, "figures of study %s: out of memory", sd->name);
    v->name = g_markup_escape_text(sd->name, -1);
    for (size_t g = 0; g < d->n_outer_points && d->n_design_runs > 0; g++)
        append_keys(v, outer_run(res, g, 0), sd->spec.n_keys, d->n_cols, v->outer[g], TEXT_MAX);
    return 0;
}

static void view_close(struct study_view *v)
{
    g_free(v->name);
    free(v->outer);
    free(v->m);
    free(v->a);
    free(v->b);
}

/* A new figure with its title and axis labels, or NULL. */
static struct plot_figure *new_figure(int n_panels, const char *title, const char *xlabel,
                                      const char *ylabel, char *err, size_t errlen)
{
    struct plot_figure *fig = plot_figure_new(n_panels, 0, 0, err, errlen);
    if (fig && set_labels(fig, n_panels, title, xlabel, ylabel, err, errlen) != 0) {
        plot_figure_free(fig);
        return NULL;
    }
    return fig;
}

/* Writes the figure when it was built whole (rc 0), else frees it. */
static int emit(struct plot_figure *fig, int rc, const struct study_view *v, const char *kind,
                char *err, size_t errlen)
{
    if (rc != 0) {
        plot_figure_free(fig);
        return -1;
    }
    return casefig_emit(fig, v->out, v->sd->name, kind, err, errlen);
}

/* ---- Histograms -------------------------------------------------------------------- */

/* Outer point g's outline over the bins: x = e0, e0, e1, ..., en and
 * y = 0, c0, ..., c(n−1), 0; returns its runs. */
static size_t outline(const struct study_view *v, const struct studyfig_bins *b, size_t g,
                      double *x, double *y)
{
    size_t counts[STUDYFIG_MAX_BINS] = {0}, runs = 0;
    for (size_t i = 0; i < v->res->design.n_design_runs; i++) {
        double m = v->m[outer_run(v->res, g, i)];
        if (isfinite(m))
            counts[bin_of(b, m)]++, runs++;
    }
    x[0] = b->lo, y[0] = 0.0;
    for (size_t i = 0; i < b->n; i++)
        x[i + 1] = b->lo + (double)i * b->width, y[i + 1] = (double)counts[i];
    x[b->n + 1] = b->lo + (double)b->n * b->width, y[b->n + 1] = 0.0;
    return runs;
}

/* Room above the tallest bin, out to a round tick: its top and the spec
 * labels are not on the frame. */
static void hist_yrange(struct plot_figure *fig, double tallest)
{
    struct plot_ticks tk;
    if (tallest > 0 && plot_ticks_choose(0, 1.1 * tallest, 5, 1, &tk) == 0)
        plot_set_yrange(fig, 0, 0, tk.hi);
}

static int hist_figure(struct study_view *v, const struct measure_def *d, char *err,
                       size_t errlen)
{
    const struct design *dz = &v->res->design;
    struct studyfig_bins b;
    if (studyfig_bins(v->m, dz->outer, dz->n_runs, dz->n_outer_points, measure_resolution(d), &b,
                      err, errlen) != 0)
        return -1;
    char title[2 * TEXT_MAX], xlabel[128], kind[128];
    title_text(v, d, "", title, sizeof title);
    if (b.width > b.rule) {
        size_t used = strlen(title);
        snprintf(title + used, sizeof title - used, "; bins widened from %g to %g%s%s",
                 b.rule, b.width, d->unit ? " " : "", d->unit ? d->unit : "");
    }
    measure_axis(d, xlabel, sizeof xlabel);
    struct plot_figure *fig = new_figure(1, title, xlabel, "runs", err, errlen);
    if (!fig)
        return -1;
    int rc = 0;
    double tallest = 0;
    for (size_t g = 0; g < dz->n_outer_points && b.n > 0 && rc == 0; g++) {
        double x[STUDYFIG_MAX_BINS + 2], y[STUDYFIG_MAX_BINS + 2];
        size_t runs = outline(v, &b, g, x, y);
        for (size_t i = 0; i < b.n + 2; i++)
            tallest = fmax(tallest, y[i]);
        char label[TEXT_MAX + 64];
        snprintf(label, sizeof label, "%s%s%zu" NBSP "run%s", v->outer[g],
                 v->outer[g][0] ? ": " : "", runs, runs == 1 ? "" : "s");
        /* an outer point without values is named, not drawn along the axis */
        rc = plot_add_steps(fig, 0, label, x, y, runs ? b.n + 2 : 0, err, errlen);
    }
    plot_set_ywhole(fig, 0);
    hist_yrange(fig, tallest);
    /* half a bin clear of the outline's first and last rise */
    double lo = b.lo - 0.5 * b.width, hi = b.lo + ((double)b.n + 0.5) * b.width;
    if (b.n > 0 && spec_range(v, d, 0.5 * b.width, 1, &lo, &hi))
        plot_set_xrange(fig, lo, hi);
    if (rc == 0)
        rc = spec_lines(fig, 1, v, d, 1, err, errlen);
    snprintf(kind, sizeof kind, "hist-%s", d->key);
    return emit(fig, rc, v, kind, err, errlen);
}

/* ---- Scatter plots ------------------------------------------------------------------ */

/* "r = 0.93", "r = −0.41" (a true minus), "r undefined". */
static void r_text(double r, char *out, size_t outlen)
{
    if (!isfinite(r))
        snprintf(out, outlen, "r" NBSP "undefined");
    else
        snprintf(out, outlen, "r" NBSP "=" NBSP "%s%.2f",
                 r < 0 && fabs(r) >= 0.005 ? "\xE2\x88\x92" : "", fabs(r));
}

/* Outer point g's runs that have the measure: key j in v->a, the measure
 * in v->b; returns how many. */
static size_t gather_pairs(struct study_view *v, size_t g, size_t j)
{
    const struct param_def *p = design_key_at(&v->sd->spec, j)->param;
    size_t n = 0;
    for (size_t i = 0; i < v->res->design.n_design_runs; i++) {
        size_t k = outer_run(v->res, g, i);
        if (!isfinite(v->m[k]))
            continue;
        v->a[n] = param_display(p, run_value(v->res, k, j));
        v->b[n++] = v->m[k];
    }
    return n;
}

static int scatter_figure(struct study_view *v, const struct measure_def *d, size_t j,
                          char *err, size_t errlen)
{
    const struct param_def *p = design_key_at(&v->sd->spec, j)->param;
    char key[64], title[2 * TEXT_MAX], xlabel[128], ylabel[128], kind[256];
    casefig_key_markup(p->name, key, sizeof key);
    title_text(v, d, key, title, sizeof title);
    key_axis(p, xlabel, sizeof xlabel);
    measure_axis(d, ylabel, sizeof ylabel);
    struct plot_figure *fig = new_figure(1, title, xlabel, ylabel, err, errlen);
    if (!fig)
        return -1;
    int rc = 0;
    for (size_t g = 0; g < v->res->design.n_outer_points && rc == 0; g++) {
        size_t n = gather_pairs(v, g, j);
        double r;
        char rt[32], count[48] = "", label[TEXT_MAX + 96];
        rc = summary_correlation(v->a, 1, v->b, 1, n, &r, err, errlen);
        r_text(r, rt, sizeof rt);
        /* over fewer runs than the outer point has, r says less: n says so */
        if (n < v->res->design.n_design_runs)
            snprintf(count, sizeof count, ", n" NBSP "=" NBSP "%zu", n);
        snprintf(label, sizeof label, "%s%s%s%s", v->outer[g], v->outer[g][0] ? ": " : "", rt,
                 count);
        if (rc == 0)
            rc = plot_add_markers(fig, 0, label, v->a, v->b, n, err, errlen);
    }
    measure_yrange(fig, 1, v, d);
    if (rc == 0)
        rc = spec_lines(fig, 1, v, d, 0, err, errlen);
    snprintf(kind, sizeof kind, "scatter-%s-%s", d->key, p->name);
    return emit(fig, rc, v, kind, err, errlen);
}

/* ---- Grids -------------------------------------------------------------------------- */

struct point {
    double x, y;
};

static int by_x(const void *pa, const void *pb)
{
    double a = ((const struct point *)pa)->x, b = ((const struct point *)pb)->x;
    return (a > b) - (a < b);
}

/* Runs of one outer point between two levels of the first key: the other
 * keys' combinations (the last key varies fastest, analysis/design.h). */
static int grid_stride(const struct study_view *v, size_t *stride, char *err, size_t errlen)
{
    const struct design_spec *s = &v->sd->spec;
    size_t runs = v->res->design.n_design_runs, levels = (size_t)s->keys[0].levels.n;
    if (levels == 0 || runs % levels != 0)
        return err_set(err, errlen, "study %s: %zu grid runs are not %zu levels of %s times the rest",
                       v->sd->name, runs, levels, s->keys[0].param->name);
    *stride = runs / levels;
    return 0;
}

/* One line on panel: outer point g, combination c of the other keys; its
 * points sorted by the first key, a run left out as a gap. */
static int grid_line(struct plot_figure *fig, int panel, struct study_view *v, size_t g,
                     size_t c, size_t stride, struct point *pts, char *err, size_t errlen)
{
    const struct param_def *p = design_key_at(&v->sd->spec, 0)->param;
    size_t levels = v->res->design.n_design_runs / stride;
    for (size_t i = 0; i < levels; i++) {
        size_t k = outer_run(v->res, g, i * stride + c);
        pts[i] = (struct point){param_display(p, run_value(v->res, k, 0)), v->m[k]};
    }
    qsort(pts, levels, sizeof *pts, by_x);
    for (size_t i = 0; i < levels; i++)
        v->a[i] = pts[i].x, v->b[i] = pts[i].y;
    char label[TEXT_MAX * 2] = "";
    append_keys(v, outer_run(v->res, g, c), 1, v->sd->spec.n_keys, label, sizeof label);
    append_item(label, sizeof label, v->outer[g]);
    return plot_add_line_markers(fig, panel, label[0] ? label : NULL, v->a, v->b, levels, err,
                                 errlen);
}

/* A panel per outer point when each holds several lines (two or more grid
 * keys) and they fit; else one panel. */
static int grid_panels(const struct study_view *v, size_t stride)
{
    size_t points = v->res->design.n_outer_points;
    return stride > 1 && points > 1 && points <= PLOT_MAX_PANELS ? (int)points : 1;
}

static int grid_figure(struct study_view *v, const struct measure_def *d, char *err,
                       size_t errlen)
{
    size_t stride = 1;
    if (grid_stride(v, &stride, err, errlen) != 0)
        return -1;
    int panels = grid_panels(v, stride);
    const struct param_def *p = design_key_at(&v->sd->spec, 0)->param;
    char key[64], title[2 * TEXT_MAX], xlabel[128], ylabel[128];
    casefig_key_markup(p->name, key, sizeof key);
    title_text(v, d, key, title, sizeof title);
    key_axis(p, xlabel, sizeof xlabel);
    measure_axis(d, ylabel, sizeof ylabel);
    struct point *pts = malloc((v->res->design.n_design_runs / stride) * sizeof *pts);
    struct plot_figure *fig = pts ? new_figure(panels, title, xlabel, ylabel, err, errlen) : NULL;
    if (!fig) {
        free(pts);
        return pts ? -1 : err_set(err, errlen, "study %s: out of memory", v->sd->name);
    }
    int rc = 0;
    for (size_t g = 0; g < v->res->design.n_outer_points && rc == 0; g++)
        for (size_t c = 0; c < stride && rc == 0; c++)
            rc = grid_line(fig, panels > 1 ? (int)g : 0, v, g, c, stride, pts, err, errlen);
    free(pts);
    measure_yrange(fig, panels, v, d);
    if (rc == 0)
        rc = spec_lines(fig, panels, v, d, 0, err, errlen);
    return emit(fig, rc, v, d->key, err, errlen);
}

/* ---- All of them --------------------------------------------------------------------- */

static int measure_figures(struct study_view *v, const struct measure_def *d, char *err,
                           size_t errlen)
{
    load_measure(v, d);
    if (v->sd->spec.kind == DESIGN_GRID)
        return grid_figure(v, d, err, errlen);
    if (hist_figure(v, d, err, errlen) != 0)
        return -1;
    for (size_t j = 0; j < v->sd->spec.n_keys; j++)
        if (scatter_figure(v, d, j, err, errlen) != 0)
            return -1;
    return 0;
}

int studyfig_write(const struct casefig_out *out, const struct study_def *sd,
                   const struct study_result *res,
                   const struct measure_def *const *measures, size_t n_measures,
                   char *err, size_t errlen)
{
    if (res->design.n_runs == 0 || n_measures == 0)
        return 0;
    struct study_view v;
    int rc = view_open(&v, out, sd, res, err, errlen);
    for (size_t i = 0; i < n_measures && rc == 0; i++)
        rc = measure_figures(&v, measures[i], err, errlen);
    view_close(&v);
    return rc;
}
