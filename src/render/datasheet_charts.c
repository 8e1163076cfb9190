/* datasheet_charts.c — the charts of a datasheet (datasheet_charts.h).
 *
 * Inputs are SI (struct datasheet); the charts show bar, L/min, ms. */
#include "render/datasheet_charts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/error.h"
#include "render/case_figures.h"
#include "render/datasheet_page.h"
#include "render/figures.h"

/* The smallest 1, 2 or 5 × 10^k multiple of half a decade at or above v. */
static double round_up(double v)
{
    if (!(v > 0))
        return 1.0;
    double step = pow(10.0, floor(log10(v))) / 2.0;
    return ceil(v / step - 1e-9) * step;
}

/* The symbol of the datasheet's settings. */
static const char *setting_symbol(const struct datasheet *ds)
{
    return ds->setting_kind == DS_SETTING_P_SET ? "p<sub>set</sub>" : "p<sub>crack</sub>";
}

/* What a setting is: "p_set = p1 at 9.24 L/min" or "p_crack = pilot
 * cracking pressure" (the symbol and "= " left out when !with_symbol). */
static void setting_meaning(const struct datasheet *ds, int with_symbol, char *buf,
                            size_t len)
{
    char symbol[64];
    snprintf(symbol, sizeof symbol, "%s = ", setting_symbol(ds));
    if (ds->setting_kind == DS_SETTING_P_SET)
        snprintf(buf, len, "%sp<sub>1</sub> at %.4g L/min", with_symbol ? symbol : "",
                 ds->Q_ref * UNITS_TO_LPM);
    else
        snprintf(buf, len, "%spilot cracking pressure", with_symbol ? symbol : "");
}

/* [lo, hi] widened to multiples of half the decade of its span. */
static void round_range(double lo, double hi, double *r_lo, double *r_hi)
{
    double step = pow(10.0, floor(log10(hi - lo))) / 2.0;
    *r_lo = floor(lo / step + 1e-9) * step;
    *r_hi = ceil(hi / step - 1e-9) * step;
}

static void setting_label(const struct datasheet *ds, int i, char *buf, size_t len)
{
    snprintf(buf, len, "%s = %.0f bar", setting_symbol(ds),
             ds->set[i].p_setting * UNITS_TO_BAR);
}

/* ---- Each chart ----------------------------------------------------------------- */

static const char *const chart_names[DSDOC_N_CHARTS] = {
    [DSDOC_PQ] = "pq", [DSDOC_CRACKING] = "cracking", [DSDOC_MINIMUM] = "minimum",
    [DSDOC_TANK] = "tank", [DSDOC_STEP] = "step", [DSDOC_STABILITY] = "stability",
};

const char *dsdoc_chart_name(enum dsdoc_chart chart)
{
    return (int)chart >= 0 && chart < DSDOC_N_CHARTS ? chart_names[chart] : "?";
}

/* Every chart has the size of its slot on the page, so the PNG and the
 * PDF show the same layout. */
static struct plot_figure *new_chart(int n_panels, const char *title, const char *xlabel,
                                     char *err, size_t errlen)
{
    double w_mm = (DSDOC_PAGE_W - 2 * DSDOC_MARGIN_X) / DSDOC_PT_PER_MM;
    double h_mm = DSDOC_CHART_H / DSDOC_PT_PER_MM;
    struct plot_figure *fig = plot_figure_new(n_panels, w_mm, h_mm, err, errlen);
    if (fig && (plot_set_title(fig, title, err, errlen) != 0 ||
                plot_set_xlabel(fig, xlabel, err, errlen) != 0)) {
        plot_figure_free(fig);
        return NULL;
    }
    return fig;
}

/* A one-panel chart against the flow, Q from zero to the rated flow. */
static struct plot_figure *new_flow_chart(const struct datasheet *ds, const char *title,
                                          const char *ylabel, char *err, size_t errlen)
{
    struct plot_figure *fig = new_chart(1, title, "Q [L/min]", err, errlen);
    if (!fig)
        return NULL;
    if (plot_set_ylabel(fig, 0, ylabel, err, errlen) != 0) {
        plot_figure_free(fig);
        return NULL;
    }
    plot_set_xrange(fig, 0.0, round_up(ds->Q_rated * UNITS_TO_LPM));
    return fig;
}

static struct plot_figure *finish(struct plot_figure *fig, int rc)
{
    if (rc == 0)
        return fig;
    plot_figure_free(fig);
    return NULL;
}

/* p1 [bar] against Q [L/min] of n steady points; p_lo, p_top widen to
 * cover them. */
static int add_points_line(struct plot_figure *fig, const struct steady_point *pts, size_t n,
                           const char *label, double *p_lo, double *p_top, char *err,
                           size_t errlen)
{
    double q[DATASHEET_N_CURVE], p[DATASHEET_N_CURVE];
    if (n > DATASHEET_N_CURVE)
        n = DATASHEET_N_CURVE;
    for (size_t i = 0; i < n; i++) {
        q[i] = pts[i].Q * UNITS_TO_LPM;
        p[i] = pts[i].p1 * UNITS_TO_BAR;
        *p_lo = fmin(*p_lo, p[i]);
        *p_top = fmax(*p_top, p[i]);
    }
    return plot_add_line(fig, 0, label, q, p, n, err, errlen);
}

static int add_pq_line(struct plot_figure *fig, const struct static_curve *c,
                       const char *label, double *p_top, char *err, size_t errlen)
{
    double p_lo = INFINITY;
    return add_points_line(fig, c->pts, c->n, label, &p_lo, p_top, err, errlen);
}

static struct plot_figure *chart_pq(const struct datasheet *ds, char *err, size_t errlen)
{
    char title[256], meaning[128];
    setting_meaning(ds, 1, meaning, sizeof meaning);
    snprintf(title, sizeof title, "Inlet pressure against flow at each setting, %s", meaning);
    struct plot_figure *fig = new_flow_chart(ds, title, "p<sub>1</sub> [bar]", err, errlen);
    if (!fig)
        return NULL;
    int rc = 0;
    double top = 0.0;
    for (int i = 0; rc == 0 && i < ds->n_settings; i++) {
        char label[64];
        setting_label(ds, i, label, sizeof label);
        rc = add_pq_line(fig, &ds->set[i].curve, label, &top, err, errlen);
    }
    /* Catalogue style: both axes from zero; a quarter on top for the legend. */
    plot_set_yrange(fig, 0, 0.0, round_up(top * 1.25));
    return finish(fig, rc);
}

/* " with the tank at 5 bar", or "" at 0 bar. */
static void tank_words(const struct datasheet *ds, char *buf, size_t len)
{
    if (ds->p_T > 0.0)
        snprintf(buf, len, ", tank at %.4g bar", ds->p_T * UNITS_TO_BAR);
    else
        buf[0] = '\0';
}

static struct plot_figure *chart_minimum(const struct datasheet *ds, char *err,
                                         size_t errlen)
{
    char title[160], tank[64];
    tank_words(ds, tank, sizeof tank);
    snprintf(title, sizeof title, "Minimum pressure against flow%s", tank);
    struct plot_figure *fig = new_flow_chart(ds, title, "p<sub>1</sub> [bar]", err, errlen);
    if (!fig)
        return NULL;
    double lo = INFINITY, top = 0.0;
    int rc = add_pq_line(fig, &ds->minimum, "lowest setting: pilot spring relaxed "
                         "(x<sub>0</sub> = 0)", &top, err, errlen);
    if (rc == 0 && ds->has_vented)
        rc = add_points_line(fig, ds->vented, DATASHEET_N_CURVE, "port X vented to the tank", &lo, &top, err, errlen);
    plot_set_yrange(fig, 0, 0.0, round_up(top * 1.25));
    return finish(fig, rc);
}

/* The middle setting at each tank pressure, with the rise at the rated
 * flow dimensioned. */
static struct plot_figure *chart_tank(const struct datasheet *ds, char *err, size_t errlen)
{
    char title[256], meaning[128], label[96];
    const struct datasheet_setting *set = &ds->set[ds->tank_setting];
    setting_meaning(ds, 0, meaning, sizeof meaning);
    snprintf(title, sizeof title, "Tank back pressure at the setting %s = %.0f bar (%s, "
             "tank at 0 bar)", setting_symbol(ds), set->p_setting * UNITS_TO_BAR, meaning);
    struct plot_figure *fig = new_flow_chart(ds, title, "p<sub>1</sub> [bar]", err, errlen);
    if (!fig)
        return NULL;
    double lo = INFINITY, top = -INFINITY;
    int rc = 0;
    for (int j = 0; rc == 0 && j < DATASHEET_N_TANK; j++) {
        snprintf(label, sizeof label, "tank pressure p<sub>T</sub> = %.4g bar",
                 ds->tank_p_T[j] * UNITS_TO_BAR);
        rc = add_points_line(fig, ds->tank[j].pts, ds->tank[j].n, label, &lo, &top, err,
                             errlen);
    }
    /* The rise from each tank pressure to the next, dimensioned near the
     * rated flow, where the lines run apart from the legend. */
    for (int j = 1; rc == 0 && j < DATASHEET_N_TANK; j++) {
        const struct static_curve *c0 = &ds->tank[j - 1], *c1 = &ds->tank[j];
        size_t k = (size_t)(0.8 * (double)(c0->n - 1));
        if (c0->n < 2 || c1->n != c0->n)
            break;
        snprintf(label, sizeof label, "+%.4g bar", (c1->pts[k].p1 - c0->pts[k].p1) *
                 UNITS_TO_BAR);
        rc = plot_add_dimension(fig, 0, c0->pts[k].Q * UNITS_TO_LPM,
                                c0->pts[k].p1 * UNITS_TO_BAR, c1->pts[k].Q * UNITS_TO_LPM,
                                c1->pts[k].p1 * UNITS_TO_BAR, label, err, errlen);
    }
    /* Close in on the curves, so that a few bar show; room above for the
     * legend. */
    double span = fmax(top - lo, 1.0), y_lo, y_hi;
    round_range(lo - 0.1 * span, top + 0.6 * span, &y_lo, &y_hi);
    plot_set_yrange(fig, 0, y_lo, y_hi);
    return finish(fig, rc);
}

/* One quantity of the cracking sweep against the setting, in bar. */
static int add_sweep_line(struct plot_figure *fig, int panel, const struct datasheet *ds,
                          const char *label, double (*value)(const struct datasheet_crack *),
                          char *err, size_t errlen)
{
    double x[DATASHEET_N_SWEEP], y[DATASHEET_N_SWEEP];
    for (int i = 0; i < DATASHEET_N_SWEEP; i++) {
        x[i] = ds->sweep[i].p_setting * UNITS_TO_BAR;
        y[i] = value(&ds->sweep[i]) * UNITS_TO_BAR;
    }
    return plot_add_line(fig, panel, label, x, y, DATASHEET_N_SWEEP, err, errlen);
}

static double pilot_crack(const struct datasheet_crack *c) { return c->p_crack_pilot; }
static double main_crack(const struct datasheet_crack *c) { return c->p_crack_main; }
static double rated(const struct datasheet_crack *c) { return c->p_rated; }
static double override(const struct datasheet_crack *c) { return c->p_override; }
static double main_over_pilot(const struct datasheet_crack *c)
{
    return c->p_crack_main - c->p_crack_pilot;
}

static struct plot_figure *chart_cracking(const struct datasheet *ds, char *err,
                                          size_t errlen)
{
    char xlabel[160], meaning[128];
    setting_meaning(ds, 1, meaning, sizeof meaning);
    snprintf(xlabel, sizeof xlabel, "setting: %s [bar]", meaning);
    struct plot_figure *fig =
        new_chart(2, "Cracking pressures and pressure override against the setting", xlabel,
                  err, errlen);
    if (!fig)
        return NULL;
    char rated_label[96];
    snprintf(rated_label, sizeof rated_label, "at the rated flow, %.4g L/min",
             ds->Q_rated * UNITS_TO_LPM);
    int rc = plot_set_ylabel(fig, 0, "p<sub>1</sub> [bar]", err, errlen);
    if (rc == 0)
        rc = plot_set_ylabel(fig, 1, "Δp [bar]", err, errlen);
    if (rc == 0)
        rc = add_sweep_line(fig, 0, ds, "pilot cracks", pilot_crack, err, errlen);
    if (rc == 0)
        rc = add_sweep_line(fig, 0, ds, "main stage cracks", main_crack, err, errlen);
    if (rc == 0)
        rc = add_sweep_line(fig, 0, ds, rated_label, rated, err, errlen);
    if (rc == 0)
        rc = add_sweep_line(fig, 1, ds, "override: at the rated flow minus pilot cracking",
                            override, err, errlen);
    if (rc == 0)
        rc = add_sweep_line(fig, 1, ds, "main cracking minus pilot cracking", main_over_pilot,
                            err, errlen);
    double top = 0.0, dp_top = 0.0;
    for (int i = 0; i < DATASHEET_N_SWEEP; i++) {
        top = fmax(top, ds->sweep[i].p_rated * UNITS_TO_BAR);
        dp_top = fmax(dp_top, ds->sweep[i].p_override * UNITS_TO_BAR);
    }
    double last_setting = ds->sweep[DATASHEET_N_SWEEP - 1].p_setting * UNITS_TO_BAR;
    plot_set_xrange(fig, 0.0, round_up(last_setting));
    plot_set_yrange(fig, 0, 0.0, round_up(top * 1.1));
    plot_set_yrange(fig, 1, 0.0, round_up(dp_top * 1.6));
    return finish(fig, rc);
}

/* The time the step chart shows: twice the longest settling time and three
 * times the latest peak, so every rise and its ringing are in view; the
 * whole run when no setting has either. */
static double step_window(const struct datasheet *ds)
{
    double t_end = 0.0, wanted = 0.0;
    for (int i = 0; i < ds->n_settings; i++) {
        const struct trace *tr = &ds->set[i].step.trace;
        const struct metrics *m = &ds->set[i].step.metrics;
        if (tr->n > 0)
            t_end = fmax(t_end, tr->col[TR_T][tr->n - 1]);
        if (isfinite(m->t_settle))
            wanted = fmax(wanted, 2.0 * m->t_settle);
        if (isfinite(m->t_peak))
            wanted = fmax(wanted, 3.0 * m->t_peak);
    }
    if (wanted <= 0.0)
        return t_end;
    return fmin(t_end, round_up(wanted * UNITS_TO_MS) / UNITS_TO_MS);
}

static int add_step_line(struct plot_figure *fig, const struct trace *tr, double t_show,
                         const char *label, char *err, size_t errlen)
{
    size_t n = 0;
    while (n < tr->n && tr->col[TR_T][n] <= t_show * (1.0 + 1e-9))
        n++;
    double *t = malloc((n ? n : 1) * sizeof *t), *p = malloc((n ? n : 1) * sizeof *p);
    int rc = -1;
    if (t && p) {
        for (size_t i = 0; i < n; i++) {
            t[i] = tr->col[TR_T][i] * UNITS_TO_MS;
            p[i] = tr->col[TR_P1][i] * UNITS_TO_BAR;
        }
        rc = plot_add_line(fig, 0, label, t, p, n, err, errlen);
    } else {
        err_set(err, errlen, "out of memory");
    }
    free(t);
    free(p);
    return rc;
}

static struct plot_figure *chart_step(const struct datasheet *ds, char *err, size_t errlen)
{
    char title[256], meaning[128];
    setting_meaning(ds, 1, meaning, sizeof meaning);
    snprintf(title, sizeof title, "Step response: flow step 0 → %.4g L/min at t = 0; %s",
             ds->Q_rated * UNITS_TO_LPM, meaning);
    struct plot_figure *fig = new_chart(1, title, "t [ms]", err, errlen);
    if (!fig)
        return NULL;
    int rc = plot_set_ylabel(fig, 0, "p<sub>1</sub> [bar]", err, errlen);
    double t_show = step_window(ds), top = 0.0;
    for (int i = 0; rc == 0 && i < ds->n_settings; i++) {
        char label[64];
        setting_label(ds, i, label, sizeof label);
        rc = add_step_line(fig, &ds->set[i].step.trace, t_show, label, err, errlen);
        top = fmax(top, ds->set[i].step.metrics.p_peak * UNITS_TO_BAR);
        top = fmax(top, ds->set[i].step.metrics.p_settled * UNITS_TO_BAR);
    }
    plot_set_xrange(fig, 0.0, t_show * UNITS_TO_MS);
    plot_set_yrange(fig, 0, 0.0, round_up(top * 1.12));
    return finish(fig, rc);
}

/* Lowest ζ on the chart, for the extent of the chatter band. */
static double lowest_zeta(const struct datasheet *ds, int *i_min, int *k_min)
{
    double lo = INFINITY;
    for (int i = 0; i < ds->n_settings; i++)
        for (int k = 0; k < DATASHEET_N_FLOWS; k++)
            if (ds->set[i].stab[k].zeta < lo) {
                lo = ds->set[i].stab[k].zeta;
                *i_min = i;
                *k_min = k;
            }
    return lo;
}

static double highest_zeta(const struct datasheet *ds)
{
    double hi = -INFINITY;
    for (int i = 0; i < ds->n_settings; i++)
        for (int k = 0; k < DATASHEET_N_FLOWS; k++)
            if (isfinite(ds->set[i].stab[k].zeta))
                hi = fmax(hi, ds->set[i].stab[k].zeta);
    return hi;
}

/* The point of setting i that a chatter label points at: the chattering
 * flow nearest to slot (j + 1) / (m + 1) of the axis, so that m labels
 * spread along it; -1 when the setting never chatters. */
static int chatter_point(const struct datasheet *ds, int i, int j, int m)
{
    int want = (j + 1) * DATASHEET_N_FLOWS / (m + 1), best = -1;
    for (int k = 0; k < DATASHEET_N_FLOWS; k++)
        if (ds->set[i].stab[k].chatter && (best < 0 || abs(k - want) < abs(best - want)))
            best = k;
    return best;
}

/* "chatter, 250 bar" in the lower part of the band, with an arrow to each
 * setting's line where it chatters. The offset is in mm: the data height
 * is turned into mm with the panel's approximate height. */
static int mark_chatter(struct plot_figure *fig, const struct datasheet *ds, double band_lo,
                        double top, char *err, size_t errlen)
{
    int m = 0;
    for (int i = 0; i < ds->n_settings; i++)
        m += chatter_point(ds, i, 0, 1) >= 0;
    double panel_mm = 0.72 * DSDOC_CHART_H / DSDOC_PT_PER_MM;
    double mm_per_zeta = panel_mm / (top - band_lo);
    for (int i = 0, j = 0; i < ds->n_settings; i++) {
        int k = chatter_point(ds, i, j, m);
        if (k < 0)
            continue;
        double zeta = ds->set[i].stab[k].zeta;
        zeta = isfinite(zeta) ? zeta : 0.0;
        char text[96];
        snprintf(text, sizeof text, "chatter, %.0f bar", ds->set[i].p_setting * UNITS_TO_BAR);
        double dy_mm = (0.6 * band_lo - zeta) * mm_per_zeta;
        if (plot_add_arrow(fig, 0, ds->flows[k] * UNITS_TO_LPM, zeta, 6.0, dy_mm, text, err,
                           errlen) != 0)
            return -1;
        j++;
    }
    return 0;
}

static struct plot_figure *chart_stability(const struct datasheet *ds, char *err,
                                           size_t errlen)
{
    char title[256], meaning[128];
    setting_meaning(ds, 1, meaning, sizeof meaning);
    snprintf(title, sizeof title, "Damping ratio of the least-damped mode, linearised; %s",
             meaning);
    struct plot_figure *fig = new_flow_chart(ds, title, "ζ [–]", err, errlen);
    if (!fig)
        return NULL;
    int i_min = 0, k_min = 0;
    double lo = lowest_zeta(ds, &i_min, &k_min);
    double band_lo = -0.1;
    if (isfinite(lo) && lo < -0.05)
        band_lo = -round_up(-1.3 * lo);
    int rc = plot_add_hband(fig, 0, "ζ ≤ 0: chatter", band_lo, 0.0, err, errlen);
    for (int i = 0; rc == 0 && i < ds->n_settings; i++) {
        double q[DATASHEET_N_FLOWS], z[DATASHEET_N_FLOWS];
        for (int k = 0; k < DATASHEET_N_FLOWS; k++) {
            q[k] = ds->flows[k] * UNITS_TO_LPM;
            z[k] = ds->set[i].stab[k].zeta;
        }
        char label[64];
        setting_label(ds, i, label, sizeof label);
        rc = plot_add_line(fig, 0, label, q, z, DATASHEET_N_FLOWS, err, errlen);
    }
    /* Head room above the lines for the legend of every setting. */
    double top = round_up(fmax(highest_zeta(ds), 0.05) * 1.6);
    if (rc == 0)
        rc = mark_chatter(fig, ds, band_lo, top, err, errlen);
    plot_set_yrange(fig, 0, band_lo, top);
    return finish(fig, rc);
}

struct plot_figure *dsdoc_chart(const struct datasheet *ds, enum dsdoc_chart chart,
                                char *err, size_t errlen)
{
    if (ds->n_settings < 1) {
        err_set(err, errlen, "datasheet: no settings");
        return NULL;
    }
    switch (chart) {
    case DSDOC_PQ: return chart_pq(ds, err, errlen);
    case DSDOC_CRACKING: return chart_cracking(ds, err, errlen);
    case DSDOC_MINIMUM: return chart_minimum(ds, err, errlen);
    case DSDOC_TANK: return chart_tank(ds, err, errlen);
    case DSDOC_STEP: return chart_step(ds, err, errlen);
    case DSDOC_STABILITY: return chart_stability(ds, err, errlen);
    default: break;
    }
    err_set(err, errlen, "datasheet: no chart %d", (int)chart);
    return NULL;
}

/* ---- Files ---------------------------------------------------------------------- */

int dsdoc_write_charts(struct outset *set, const char *stem, const struct datasheet *ds,
                       char *err, size_t errlen)
{
    const struct casefig_out out = {.set = set}; /* no PDF, the default resolution */
    for (int c = 0; c < DSDOC_N_CHARTS; c++)
        if (casefig_emit(dsdoc_chart(ds, (enum dsdoc_chart)c, err, errlen), &out, stem,
                         dsdoc_chart_name((enum dsdoc_chart)c), err, errlen) != 0)
            return -1;
    return 0;
}
