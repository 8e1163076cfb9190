/* datasheet_doc.c — the A4 PDF of a datasheet (datasheet_doc.h).
 *
 * The charts (datasheet_charts.h) are drawn onto the PDF pages with
 * plot_draw; the page text and the tables are set here with pango on the
 * same cairo context. */
#include "render/datasheet_doc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <pango/pangocairo.h>

#include "util/atomic.h"
#include "util/outset.h"
#include "util/error.h"
#include "plot/plot_text.h"
#include "render/datasheet_page.h"
#include "render/datasheet_source.h"
#include "render/datasheet_stamp.h"

/* The rest of the A4 page; datasheet_page.h has its width and side margins. */
static const double page_h = 841.89;
static const double margin_top = 36.0, margin_bottom = 36.0;
static const double text_x1 = DSDOC_PAGE_W - DSDOC_MARGIN_X; /* right edge of the text */

/* ---- Page text ------------------------------------------------------------------ */

struct doc {
    cairo_t *cr;
    struct plot_canvas canvas; /* pango, with the plots' fixed font options */
    const struct case_def *cd;
    const struct datasheet *ds;
    const struct dsdoc_stamp *stamp;
    int page, n_pages;
    int tank_page_number; /* the page of the tank pressure chart, which the front cites */
};

static const char font_family[] = "DejaVu Sans";
static const double font_body = 8.5, font_small = 7.5, font_head = 9.5, font_title = 15.0;
static const double rule_grey = 0.55;

struct text_style {
    double size;
    int bold;
    PangoAlignment align;
    double grey; /* 0 black */
};

static PangoLayout *make_layout(struct doc *d, const struct text_style *ts, double width,
                                const char *markup)
{
    PangoLayout *layout = pango_layout_new(d->canvas.pango);
    PangoFontDescription *font = pango_font_description_new();
    pango_font_description_set_family(font, font_family);
    pango_font_description_set_size(font, (gint)lround(ts->size * PANGO_SCALE));
    pango_font_description_set_weight(font, ts->bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);
    if (width > 0) {
        pango_layout_set_width(layout, (int)floor(width * PANGO_SCALE));
        pango_layout_set_wrap(layout, PANGO_WRAP_WORD);
    }
    pango_layout_set_alignment(layout, ts->align);
    /* Bad markup is shown as plain text rather than dropped. */
    if (pango_parse_markup(markup, -1, 0, NULL, NULL, NULL, NULL))
        pango_layout_set_markup(layout, markup, -1);
    else
        pango_layout_set_text(layout, markup, -1);
    return layout;
}

/* Draws markup with its top left at (x, y), wrapped to width; returns the
 * height it took. */
static double text_at(struct doc *d, double x, double y, double width,
                      const struct text_style *ts, const char *markup)
{
    PangoLayout *layout = make_layout(d, ts, width, markup);
    PangoRectangle logical;
    pango_layout_get_extents(layout, NULL, &logical);
    cairo_set_source_rgb(d->cr, ts->grey, ts->grey, ts->grey);
    cairo_move_to(d->cr, x, y);
    pango_cairo_show_layout(d->cr, layout);
    g_object_unref(layout);
    return (double)logical.height / PANGO_SCALE;
}

static void hrule(struct doc *d, double y, double width_pt, double grey)
{
    cairo_set_source_rgb(d->cr, grey, grey, grey);
    cairo_set_line_width(d->cr, width_pt);
    cairo_move_to(d->cr, DSDOC_MARGIN_X, y);
    cairo_line_to(d->cr, text_x1, y);
    cairo_stroke(d->cr);
}

/* Valve name and page number above a rule; the input, its date, the
 * program's commit and the model below. */
static double page_header(struct doc *d)
{
    char left[512], right[64], foot[1600];
    char *name = g_markup_escape_text(d->cd->name, -1);
    snprintf(left, sizeof left, "<b>%s pressure relief valve</b>  ·  %s",
             d->cd->params.valve.variant == VARIANT_DIRECT ? "Direct-acting" : "Pilot-operated",
             name);
    g_free(name);
    snprintf(right, sizeof right, "page %d of %d", d->page, d->n_pages);
    struct text_style head = {font_head, 0, PANGO_ALIGN_LEFT, 0};
    struct text_style head_r = {font_head, 0, PANGO_ALIGN_RIGHT, 0};
    double w = text_x1 - DSDOC_MARGIN_X;
    text_at(d, DSDOC_MARGIN_X, margin_top - 14, w, &head, left);
    text_at(d, DSDOC_MARGIN_X, margin_top - 14, w, &head_r, right);
    hrule(d, margin_top + 2, 0.8, 0);
    char *path = g_markup_escape_text(d->cd->path, -1);
    snprintf(foot, sizeof foot, "prvsim %s  ·  %s, %s (%s)  ·  model: docs/model.md",
             d->stamp->commit, path, d->stamp->date, d->stamp->basis);
    g_free(path);
    struct text_style small = {font_small, 0, PANGO_ALIGN_LEFT, rule_grey};
    hrule(d, page_h - margin_bottom + 4, 0.4, rule_grey);
    text_at(d, DSDOC_MARGIN_X, page_h - margin_bottom + 7, w, &small, foot);
    return margin_top + 12;
}

/* ---- Tables --------------------------------------------------------------------- */

#define TABLE_MAX_COLS 10
#define TABLE_MAX_ROWS 64
#define CELL_LEN 160

struct table {
    int n_cols, n_rows;
    const char *head[TABLE_MAX_COLS];
    double width[TABLE_MAX_COLS];   /* pt */
    PangoAlignment align[TABLE_MAX_COLS];
    char cell[TABLE_MAX_ROWS][TABLE_MAX_COLS][CELL_LEN];
    double size;                    /* font, pt */
};

static double table_row(struct doc *d, const struct table *t, double y, const char *const *cells,
                        int bold)
{
    double x = DSDOC_MARGIN_X, h = 0;
    struct text_style ts = {t->size, bold, PANGO_ALIGN_LEFT, 0};
    for (int c = 0; c < t->n_cols; c++) {
        ts.align = t->align[c];
        h = fmax(h, text_at(d, x + 2, y, t->width[c] - 4, &ts, cells[c]));
        x += t->width[c];
    }
    return h;
}

/* Header row above a rule, then the rows with light rules; returns the
 * height. */
static double table_draw(struct doc *d, const struct table *t, double y)
{
    double y0 = y;
    hrule(d, y, 0.8, 0);
    y += 2.5 + table_row(d, t, y + 2.5, t->head, 1) + 2.5;
    hrule(d, y, 0.5, 0);
    for (int r = 0; r < t->n_rows; r++) {
        const char *cells[TABLE_MAX_COLS];
        for (int c = 0; c < t->n_cols; c++)
            cells[c] = t->cell[r][c];
        y += 1.8 + table_row(d, t, y + 1.8, cells, 0) + 1.8;
        hrule(d, y, r + 1 == t->n_rows ? 0.8 : 0.25, r + 1 == t->n_rows ? 0 : 0.75);
    }
    return y - y0;
}

static void table_set(struct table *t, int c, const char *head, double width,
                      PangoAlignment align)
{
    t->head[c] = head;
    t->width[c] = width;
    t->align[c] = align;
    if (c + 1 > t->n_cols)
        t->n_cols = c + 1;
}

/* A table of n_cols equal, right-aligned columns with heads, in the body
 * font; NULL when out of memory. */
static struct table *uniform_table(const char *const *heads, int n_cols)
{
    struct table *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->size = font_body;
    double w = (text_x1 - DSDOC_MARGIN_X) / n_cols;
    for (int c = 0; c < n_cols; c++)
        table_set(t, c, heads[c], w, PANGO_ALIGN_RIGHT);
    return t;
}

/* Draws t at y and frees it; returns the height. */
static double table_finish(struct doc *d, struct table *t, double y)
{
    double h = table_draw(d, t, y);
    free(t);
    return h;
}

/* The head of a table's settings column: the setting's symbol. */
static const char *setting_head(const struct datasheet *ds)
{
    return ds->setting_kind == DS_SETTING_P_SET ? "setting p<sub>set</sub> [bar]"
                                                : "setting p<sub>crack</sub> [bar]";
}

/* A number, or an en dash for a measure that does not exist (NAN). */
static void cell_num(char *cell, double v, const char *fmt)
{
    if (isfinite(v))
        snprintf(cell, CELL_LEN, fmt, v);
    else
        snprintf(cell, CELL_LEN, "–");
}

/* ---- Front page ------------------------------------------------------------------ */

/* Parameter names as symbols: "d_m" → d<sub>m</sub>, "V1" → V<sub>1</sub>,
 * "rho" → ρ. */
static void symbol_markup(const char *name, char *out, size_t len)
{
    static const struct { const char *name, *symbol; } named[] = {
        {"rho", "ρ"}, {"beta", "β"}, {"nu", "ν"}, {"phi", "φ"}, {"theta", "θ"},
        {"Cd", "C<sub>d</sub>"}, {"sc_area_ratio", "A<sub>sc</sub>/A<sub>m</sub>"},
        {"x0_max", "x<sub>0,max</sub>"}, {"y0", "y<sub>0</sub>"}, {"x0", "x<sub>0</sub>"},
    };
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
        if (strcmp(name, named[i].name) == 0) {
            snprintf(out, len, "%s", named[i].symbol);
            return;
        }
    const char *underscore = strchr(name, '_');
    if (underscore)
        snprintf(out, len, "%.*s<sub>%s</sub>", (int)(underscore - name), name, underscore + 1);
    else if (name[0] == 'V' && name[1])
        snprintf(out, len, "V<sub>%s</sub>", name + 1);
    else
        snprintf(out, len, "%s", name);
}

/* Units as printed: "N.s/m" → N·s/m, "kg/m3" → kg/m³, "cm3" → cm³. */
static const char *unit_markup(const char *unit)
{
    if (!unit)
        return "–";
    if (strcmp(unit, "N.s/m") == 0)
        return "N·s/m";
    if (strcmp(unit, "kg/m3") == 0)
        return "kg/m³";
    if (strcmp(unit, "cm3") == 0)
        return "cm³";
    if (strcmp(unit, "deg") == 0)
        return "°";
    return unit;
}

/* The sections of a valve, and within them the parameters its variant has:
 * no spool chamber without a spool, no main stage when direct-acting. */
static int shown_on_front(const struct param_def *d, int variant)
{
    static const char *const sections[] = {"valve", "fluid", "main", "pilot",
                                           "spool", "orifices", "volumes"};
    int in_valve = 0;
    for (size_t i = 0; i < sizeof sections / sizeof sections[0]; i++)
        in_valve |= strcmp(d->section, sections[i]) == 0;
    if (!in_valve)
        return 0;
    int spool_part = !strcmp(d->section, "spool") || !strcmp(d->name, "Vdc");
    if (variant != VARIANT_TWO_STAGE && spool_part)
        return 0;
    int main_part = !strcmp(d->section, "main") || !strcmp(d->section, "orifices") ||
                    !strcmp(d->name, "V2") || !strcmp(d->name, "Vsc") ||
                    !strcmp(d->name, "V3");
    return variant != VARIANT_DIRECT || !main_part;
}

static void param_row(const struct case_def *cd, const struct param_def *d,
                      const char *section_shown, char row[][CELL_LEN])
{
    snprintf(row[0], CELL_LEN, "%s", section_shown);
    symbol_markup(d->name, row[1], CELL_LEN);
    char *desc = g_markup_escape_text(d->desc, -1);
    snprintf(row[2], CELL_LEN, "%s", desc);
    g_free(desc);
    double si = param_get(&cd->params, d);
    if (d->kind == UK_CHOICE)
        param_choice_word(d, (int)si, row[3], CELL_LEN);
    else
        snprintf(row[3], CELL_LEN, "%.4g", param_display(d, si));
    snprintf(row[4], CELL_LEN, "%s", unit_markup(d->unit));
    char source[CELL_LEN];
    dsdoc_source(cd, d, source, sizeof source);
    char *escaped = g_markup_escape_text(source, -1);
    snprintf(row[5], CELL_LEN, "%s", escaped);
    g_free(escaped);
}

static double parameter_table(struct doc *d, double y)
{
    struct table *t = calloc(1, sizeof *t);
    if (!t)
        return 0;
    t->size = font_small;
    double w = text_x1 - DSDOC_MARGIN_X;
    table_set(t, 0, "section", 52, PANGO_ALIGN_LEFT);
    table_set(t, 1, "symbol", 42, PANGO_ALIGN_LEFT);
    table_set(t, 2, "parameter", w - 52 - 42 - 58 - 38 - 112, PANGO_ALIGN_LEFT);
    table_set(t, 3, "value", 58, PANGO_ALIGN_RIGHT);
    table_set(t, 4, "unit", 38, PANGO_ALIGN_LEFT);
    table_set(t, 5, "source", 112, PANGO_ALIGN_LEFT);
    size_t n;
    const struct param_def *defs = param_table(&n);
    const char *last_section = "";
    for (size_t i = 0; i < n && t->n_rows < TABLE_MAX_ROWS; i++) {
        if (!shown_on_front(&defs[i], d->cd->params.valve.variant))
            continue;
        int new_section = strcmp(defs[i].section, last_section) != 0;
        last_section = defs[i].section;
        param_row(d->cd, &defs[i], new_section ? defs[i].section : "", t->cell[t->n_rows++]);
    }
    double h = table_finish(d, t, y);
    struct text_style note = {font_small, 0, PANGO_ALIGN_LEFT, 0.3};
    h += 3 + text_at(d, DSDOC_MARGIN_X, y + h + 3, w, &note,
                     "Sources of the paper valve's values and the model's defaults: T1 = the "
                     "paper's Table 1, S = its text, A = assumed, calibrated = fitted by prv "
                     "calibrate. valve file NAME, case file NAME: set by that file, this valve's own value; "
                     "--set: the command line.");
    return h;
}

/* "50, 100, 150 bar" */
static void settings_text(const struct datasheet *ds, char *buf, size_t len)
{
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0; i < ds->n_settings && at < len; i++)
        at += (size_t)snprintf(buf + at, len - at, "%s%.4g", i ? ", " : "",
                               ds->set[i].p_setting * UNITS_TO_BAR);
    if (at < len)
        snprintf(buf + at, len - at, " bar");
}

/* What the settings are, in words: the set pressure at the reference flow
 * (the catalogue convention), or the pilot cracking pressure. */
static void setting_meaning(const struct datasheet *ds, char *buf, size_t len)
{
    if (ds->setting_kind == DS_SETTING_P_SET)
        snprintf(buf, len, "set pressures p<sub>set</sub>: the settled p<sub>1</sub> at the "
                 "reference flow Q<sub>ref</sub> = %.4g L/min, tank at 0 bar (as catalogues "
                 "quote them); the static solver finds each one's pilot spring precompression "
                 "x<sub>0</sub>", ds->Q_ref * UNITS_TO_LPM);
    else
        snprintf(buf, len, "pilot cracking pressures p<sub>crack</sub>, tank at 0 bar: the "
                 "pilot spring precompression is x<sub>0</sub> = p<sub>crack</sub> "
                 "A<sub>p</sub> / k<sub>p</sub>");
}

static double ratings_block(struct doc *d, double y)
{
    const struct case_params *cp = &d->cd->params;
    static const char *const types[] = {
        [VARIANT_TWO_STAGE] = "pilot-operated (two-stage): poppet main stage, pilot poppet "
                              "with damping spool",
        [VARIANT_NO_SPOOL] = "pilot-operated (two-stage): poppet main stage, pilot poppet "
                             "without damping spool",
        [VARIANT_DIRECT] = "direct-acting (single stage)",
    };
    char settings[256], meaning[512], text[2048];
    settings_text(d->ds, settings, sizeof settings);
    setting_meaning(d->ds, meaning, sizeof meaning);
    snprintf(text, sizeof text,
             "<b>Type</b>  %s\n"
             "<b>Settings</b>  %s: %s\n"
             "<b>Rated flow</b>  Q<sub>rated</sub> = %.4g L/min     <b>Maximum setting</b>  "
             "p<sub>max</sub> = %.4g bar     <b>Pilot spring range</b>  x<sub>0</sub> ≤ %.4g mm "
             "(settings up to %.0f bar)\n"
             "<b>Tank pressure</b>  p<sub>T</sub> = %.4g bar at the outlet T and the pilot "
             "drain; it adds to the setting (page %d)",
             types[cp->valve.variant], settings, meaning, d->ds->Q_rated * UNITS_TO_LPM,
             d->ds->p_max * UNITS_TO_BAR, cp->valve.x0_max * UNITS_TO_MM,
             d->ds->p_reach * UNITS_TO_BAR, d->ds->p_T * UNITS_TO_BAR, d->tank_page_number);
    struct text_style body = {font_body, 0, PANGO_ALIGN_LEFT, 0};
    return text_at(d, DSDOC_MARGIN_X, y, text_x1 - DSDOC_MARGIN_X, &body, text);
}

/* The oil named from its viscosity grade when it is the ISO VG 32 of
 * docs/model.md §Parameters. */
static void oil_text(const struct valve_params *p, char *buf, size_t len)
{
    double cst = p->nu * UNITS_TO_CST;
    snprintf(buf, len, "hydraulic oil%s, ν = %.3g cSt, ρ = %.4g kg/m³, bulk modulus "
             "β = %.4g MPa", fabs(cst - 32.0) < 0.05 ? " ISO VG 32 near 40 °C" : "", cst,
             p->rho, p->beta * UNITS_TO_MPA);
}

/* The chambers the variant has (docs/model.md §Topology, §Valve variants). */
static void volumes_text(const struct valve_params *p, char *buf, size_t len)
{
    int at = snprintf(buf, len, "V<sub>1</sub> = %.3g L", p->V1 * UNITS_TO_L);
    if (p->variant != VARIANT_DIRECT && at > 0 && (size_t)at < len)
        at += snprintf(buf + at, len - (size_t)at, ", V<sub>2</sub> = %.3g cm³, V<sub>sc</sub> "
                       "= %.4g cm³, V<sub>3</sub> = %.4g cm³", p->V2 * UNITS_TO_CM3,
                       p->Vsc * UNITS_TO_CM3, p->V3 * UNITS_TO_CM3);
    if (p->variant == VARIANT_TWO_STAGE && at > 0 && (size_t)at < len)
        snprintf(buf + at, len - (size_t)at, ", V<sub>dc</sub> = %.3g cm³", p->Vdc * UNITS_TO_CM3);
}

/* Each assumption of the paper (section 2, a–g) with the values it fixes. */
static double assumptions_block(struct doc *d, double y)
{
    const struct valve_params *p = &d->cd->params.valve;
    char oil[256], volumes[256], text[4096];
    oil_text(p, oil, sizeof oil);
    volumes_text(p, volumes, sizeof volumes);
    snprintf(text, sizeof text,
             "<b>Conditions</b>  %s; outlet T and pilot drain at p<sub>T</sub> = %.4g bar; "
             "%.3g L of oil in front of the valve (V<sub>1</sub>).\n"
             "<b>Assumptions of the model</b> (the paper, section 2, as read in docs/model.md)\n"
             "a) constant supply: each static point is a steady state at a constant flow; "
             "the step response is the pump flow stepping from 0 to %.4g L/min at t = 0\n"
             "b) constant fluid properties: ν = %.3g cSt, ρ = %.4g kg/m³, β = %.4g MPa, "
             "independent of pressure and temperature\n"
             "c) constant discharge coefficient: C<sub>d</sub> = %.3g at both seats and "
             "every opening\n"
             "d) constant chamber volumes: %s; the poppets' motion enters only as the "
             "displacement flows A ẏ and A ẋ\n"
             "e) no Coulomb friction: viscous damping only, b<sub>m</sub> = %.4g N·s/m, "
             "b<sub>p</sub> = %.4g N·s/m\n"
             "f) linear springs: main k<sub>m</sub> = %.4g N/mm with y<sub>0</sub> = %.3g mm "
             "precompression, pilot k<sub>p</sub> = %.4g N/mm\n"
             "g) zero outlet pressure: pressures are gauge, the tank at p<sub>T</sub> (the "
             "paper: 0 bar; page %d: 5 and 10 bar)",
             oil, p->p_T * UNITS_TO_BAR, p->V1 * UNITS_TO_L, d->ds->Q_rated * UNITS_TO_LPM,
             p->nu * UNITS_TO_CST, p->rho, p->beta * UNITS_TO_MPA, p->Cd, volumes, p->b_m, p->b_p,
             p->k_m * UNITS_TO_N_PER_MM, p->y0 * UNITS_TO_MM, p->k_p * UNITS_TO_N_PER_MM,
             d->tank_page_number);
    struct text_style body = {font_body, 0, PANGO_ALIGN_LEFT, 0};
    return text_at(d, DSDOC_MARGIN_X, y, text_x1 - DSDOC_MARGIN_X, &body, text);
}

static int front_page(struct doc *d)
{
    double y = page_header(d);
    char title[512];
    struct text_style big = {font_title, 1, PANGO_ALIGN_LEFT, 0};
    char *name = g_markup_escape_text(d->cd->name, -1);
    snprintf(title, sizeof title, "Datasheet: %s", name);
    g_free(name);
    y += 4 + text_at(d, DSDOC_MARGIN_X, y + 4, text_x1 - DSDOC_MARGIN_X, &big, title);
    struct text_style sub = {font_body, 0, PANGO_ALIGN_LEFT, 0.3};
    y += 2 + text_at(d, DSDOC_MARGIN_X, y + 2, text_x1 - DSDOC_MARGIN_X, &sub,
                     "From the compound relief valve model; the source column says where "
                     "each value comes from.");
    y += 10 + ratings_block(d, y + 10);
    y += 8 + assumptions_block(d, y + 8);
    y += 10;
    parameter_table(d, y);
    return 0;
}

/* ---- Chart pages ------------------------------------------------------------------ */

static int draw_chart(struct doc *d, const struct datasheet *ds, enum dsdoc_chart chart,
                      double y, char *err, size_t errlen)
{
    struct plot_figure *fig = dsdoc_chart(ds, chart, err, errlen);
    if (!fig)
        return -1;
    int rc = plot_draw(fig, d->cr, DSDOC_MARGIN_X, y, text_x1 - DSDOC_MARGIN_X, DSDOC_CHART_H, err,
                       errlen);
    plot_figure_free(fig);
    return rc;
}

static double note(struct doc *d, double y, const char *markup)
{
    struct text_style ts = {font_small, 0, PANGO_ALIGN_LEFT, 0.25};
    return text_at(d, DSDOC_MARGIN_X, y, text_x1 - DSDOC_MARGIN_X, &ts, markup);
}

static int static_page(struct doc *d, char *err, size_t errlen)
{
    int two_stage = d->ds->has_vented;
    double y = page_header(d);
    if (draw_chart(d, d->ds, DSDOC_PQ, y, err, errlen) != 0)
        return -1;
    y += DSDOC_CHART_H + 4;
    y += note(d, y, two_stage ? "Steady states from zero flow (pilot cracking) to the rated "
                                "flow. The steep start is the pilot stage alone; the main "
                                "stage takes over where the line bends."
                              : "Steady states from zero flow (cracking) to the rated flow.") +
         10;
    if (draw_chart(d, d->ds, DSDOC_MINIMUM, y, err, errlen) != 0)
        return -1;
    y += DSDOC_CHART_H + 4;
    note(d, y, two_stage
                   ? "The lowest inlet pressures. Lowest setting: the pilot spring fully "
                     "relaxed (x<sub>0</sub> = 0); the pilot still cracks, and the main poppet "
                     "is held by its spring and the pilot line's pressure drop. Port X vented: "
                     "the pilot line chamber, and with it the main spring chamber, connected "
                     "to the tank, so the main stage opens against its spring alone and "
                     "orifice 7 passes flow to the tank (docs/model.md §Tank pressure (B6)); "
                     "the pressure a vented, unloaded valve needs to pass the flow."
                   : "The lowest inlet pressure: the spring fully relaxed (x<sub>0</sub> = 0). "
                     "A direct-acting valve has no pilot stage to vent.");
    return 0;
}

static double static_table(struct doc *d, double y)
{
    const struct datasheet *ds = d->ds;
    const char *heads[] = {setting_head(ds), "x<sub>0</sub> [mm]",
                           "p<sub>1</sub> at Q<sub>ref</sub> [bar]", "pilot cracks [bar]",
                           "main cracks [bar]", "main cracks at [L/min]",
                           "p<sub>1</sub> at Q<sub>rated</sub> [bar]", "override [bar]"};
    struct table *t = uniform_table(heads, 8);
    if (!t)
        return 0;
    for (int i = 0; i < ds->n_settings; i++) {
        const struct static_curve *c = &ds->set[i].curve;
        char (*row)[CELL_LEN] = t->cell[t->n_rows++];
        cell_num(row[0], ds->set[i].p_setting * UNITS_TO_BAR, "%.4g");
        cell_num(row[1], ds->set[i].x0 * UNITS_TO_MM, "%.2f");
        cell_num(row[2], ds->set[i].p_ref * UNITS_TO_BAR, "%.1f");
        cell_num(row[3], c->p_crack_pilot * UNITS_TO_BAR, "%.1f");
        cell_num(row[4], c->p_crack_main * UNITS_TO_BAR, "%.1f");
        cell_num(row[5], c->Q_crack_main * UNITS_TO_LPM, "%.2f");
        cell_num(row[6], c->p_rated * UNITS_TO_BAR, "%.1f");
        cell_num(row[7], c->p_override * UNITS_TO_BAR, "%.1f");
    }
    return table_finish(d, t, y);
}

/* A page of one chart, its table below, and a note below that. */
static int chart_page(struct doc *d, enum dsdoc_chart chart,
                      double (*table)(struct doc *d, double y), const char *text, char *err,
                      size_t errlen)
{
    double y = page_header(d);
    if (draw_chart(d, d->ds, chart, y, err, errlen) != 0)
        return -1;
    y += DSDOC_CHART_H + 10;
    y += table(d, y) + 4;
    note(d, y, text);
    return 0;
}

static int cracking_page(struct doc *d, char *err, size_t errlen)
{
    char text[1024];
    snprintf(text, sizeof text,
             "The pilot cracks at zero flow, at k<sub>p</sub> x<sub>0</sub> / A<sub>p</sub> "
             "over the tank%s. The main stage cracks when the "
             "pilot flow's pressure drop across orifice 7 overcomes the main spring "
             "(k<sub>m</sub> y<sub>0</sub> / A<sub>m</sub>). Pressure override: inlet "
             "pressure at the rated flow (%.4g L/min) minus the pilot cracking pressure.",
             d->ds->setting_kind == DS_SETTING_P_SET
                 ? ", below the set pressure, which is p<sub>1</sub> at Q<sub>ref</sub>"
                 : ": the setting",
             d->ds->Q_rated * UNITS_TO_LPM);
    return chart_page(d, DSDOC_CRACKING, static_table, text, err, errlen);
}

static double tank_table(struct doc *d, double y)
{
    const struct datasheet *ds = d->ds;
    const char *heads[] = {"tank p<sub>T</sub> [bar]", "pilot cracks [bar]",
                           "main cracks [bar]", "p<sub>1</sub> at Q<sub>rated</sub> [bar]",
                           "rise at Q<sub>rated</sub> [bar]", "override [bar]"};
    struct table *t = uniform_table(heads, 6);
    if (!t)
        return 0;
    for (int j = 0; j < DATASHEET_N_TANK; j++) {
        const struct static_curve *c = &ds->tank[j];
        char (*row)[CELL_LEN] = t->cell[t->n_rows++];
        cell_num(row[0], ds->tank_p_T[j] * UNITS_TO_BAR, "%.4g");
        cell_num(row[1], c->p_crack_pilot * UNITS_TO_BAR, "%.1f");
        cell_num(row[2], c->p_crack_main * UNITS_TO_BAR, "%.1f");
        cell_num(row[3], c->p_rated * UNITS_TO_BAR, "%.1f");
        cell_num(row[4], (c->p_rated - ds->tank[0].p_rated) * UNITS_TO_BAR, "%.2f");
        cell_num(row[5], c->p_override * UNITS_TO_BAR, "%.1f");
    }
    return table_finish(d, t, y);
}

static int tank_page(struct doc *d, char *err, size_t errlen)
{
    return chart_page(d, DSDOC_TANK, tank_table, "The setting's pilot spring is set with the "
               "tank at 0 bar, then the tank (outlet T and the pilot drain) is held at "
               "p<sub>T</sub>. The tank's pressure acts downstream of both seats and on the "
               "back of the pilot poppet over its seat area A<sub>p</sub>, so the pilot "
               "cracks exactly p<sub>T</sub> higher, and every pressure of the valve rises by "
               "p<sub>T</sub> at every flow: the back pressure adds 1 : 1 to the setting "
               "(docs/model.md §Tank pressure). The override and the damping do not change.",
               err, errlen);
}

static double metrics_table(struct doc *d, double y)
{
    const struct datasheet *ds = d->ds;
    const char *heads[] = {setting_head(ds), "P<sub>o</sub> [bar]", "P<sub>1</sub> [bar]",
                           "P<sub>1</sub> [%]", "T<sub>1</sub> [ms]", "T<sub>d</sub> [ms]",
                           "r<sub>d</sub>", "ζ", "T<sub>s</sub> [ms]", "ζ<sub>lin</sub>"};
    struct table *t = uniform_table(heads, 10);
    if (!t)
        return 0;
    for (int i = 0; i < ds->n_settings; i++) {
        const struct metrics *m = &ds->set[i].step.metrics;
        char (*row)[CELL_LEN] = t->cell[t->n_rows++];
        cell_num(row[0], ds->set[i].p_setting * UNITS_TO_BAR, "%.4g");
        cell_num(row[1], m->p_increment * UNITS_TO_BAR, "%.1f");
        cell_num(row[2], m->overshoot * UNITS_TO_BAR, "%.2f");
        cell_num(row[3], m->overshoot_pct, "%.1f");
        cell_num(row[4], m->t_peak * UNITS_TO_MS, "%.1f");
        cell_num(row[5], m->period * UNITS_TO_MS, "%.1f");
        cell_num(row[6], m->amplitude_ratio, "%.3f");
        cell_num(row[7], m->zeta, "%.3f");
        cell_num(row[8], m->t_settle * UNITS_TO_MS, "%.1f");
        cell_num(row[9], ds->set[i].stab[DATASHEET_N_FLOWS - 1].zeta, "%.3f");
    }
    return table_finish(d, t, y);
}

static int step_page(struct doc *d, char *err, size_t errlen)
{
    return chart_page(d, DSDOC_STEP, metrics_table, "Measures of the step response (the paper's Fig. 7), read from p<sub>1</sub>: "
               "P<sub>o</sub> pressure increment (settled minus initial), P<sub>1</sub> "
               "overshoot above the settled pressure, T<sub>1</sub> peak time, T<sub>d</sub> "
               "period of the damped vibration, r<sub>d</sub> ratio of successive overshoots, "
               "ζ from their logarithmic decrement; T<sub>s</sub> settling time, the last time "
               "the main opening y is outside ±2 % of its step. ζ<sub>lin</sub>: damping ratio "
               "of the least-damped mode of the model linearised at the rated flow. A "
               "dash: the measure does not exist (no second peak, or not settled by the end "
               "of the run).", err, errlen);
}

/* Least-damped point of one setting over the flows of the map. */
static int least_damped(const struct datasheet_setting *set)
{
    int k_lo = 0;
    for (int k = 1; k < DATASHEET_N_FLOWS; k++)
        if (set->stab[k].zeta < set->stab[k_lo].zeta || isnan(set->stab[k_lo].zeta))
            k_lo = k;
    return k_lo;
}

static void chatter_range(const struct datasheet *ds, const struct datasheet_setting *set,
                          char *cell)
{
    int first = -1, last = -1;
    for (int k = 0; k < DATASHEET_N_FLOWS; k++)
        if (set->stab[k].chatter) {
            if (first < 0)
                first = k;
            last = k;
        }
    if (first < 0)
        snprintf(cell, CELL_LEN, "stable");
    else
        snprintf(cell, CELL_LEN, "<b>chatter</b> %.3g–%.3g L/min",
                 ds->flows[first] * UNITS_TO_LPM, ds->flows[last] * UNITS_TO_LPM);
}

static double stability_table(struct doc *d, double y)
{
    struct table *t = calloc(1, sizeof *t);
    if (!t)
        return 0;
    const struct datasheet *ds = d->ds;
    t->size = font_body;
    double w = text_x1 - DSDOC_MARGIN_X;
    table_set(t, 0, setting_head(ds), 0.15 * w, PANGO_ALIGN_RIGHT);
    table_set(t, 1, "lowest ζ", 0.13 * w, PANGO_ALIGN_RIGHT);
    table_set(t, 2, "at Q [L/min]", 0.15 * w, PANGO_ALIGN_RIGHT);
    table_set(t, 3, "frequency [Hz]", 0.17 * w, PANGO_ALIGN_RIGHT);
    table_set(t, 4, "verdict", 0.40 * w, PANGO_ALIGN_LEFT);
    for (int i = 0; i < ds->n_settings; i++) {
        const struct datasheet_setting *set = &ds->set[i];
        int k = least_damped(set);
        char (*row)[CELL_LEN] = t->cell[t->n_rows++];
        cell_num(row[0], set->p_setting * UNITS_TO_BAR, "%.4g");
        cell_num(row[1], set->stab[k].zeta, "%.3f");
        cell_num(row[2], ds->flows[k] * UNITS_TO_LPM, "%.3g");
        cell_num(row[3], set->stab[k].freq, "%.0f");
        chatter_range(ds, set, row[4]);
    }
    return table_finish(d, t, y);
}

static int stability_page(struct doc *d, char *err, size_t errlen)
{
    return chart_page(d, DSDOC_STABILITY, stability_table, "At each steady state the model is linearised with its analytic Jacobian, "
               "open poppets free; the eigenvalues λ of the active states give each mode's "
               "damping ratio ζ = −Re λ / |λ|. The line is the least-damped oscillatory "
               "mode. Where ζ ≤ 0 (or a real eigenvalue is positive) a small disturbance "
               "grows: the valve chatters at that flow instead of settling.", err, errlen);
}

/* ---- The document ------------------------------------------------------------------ */

typedef int (*page_fn)(struct doc *d, char *err, size_t errlen);

static int front(struct doc *d, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    return front_page(d);
}

static const page_fn pages[] = {front, static_page, cracking_page, tank_page, step_page,
                                stability_page};
enum { N_PAGES = sizeof pages / sizeof pages[0] };

static cairo_status_t write_stream(void *closure, const unsigned char *data,
                                   unsigned int length)
{
    return fwrite(data, 1, length, closure) == length ? CAIRO_STATUS_SUCCESS
                                                      : CAIRO_STATUS_WRITE_ERROR;
}

static void set_metadata(cairo_surface_t *pdf, const struct case_def *cd,
                         const struct dsdoc_stamp *stamp)
{
    char title[512];
    snprintf(title, sizeof title, "Datasheet: %s", cd->name);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, stamp->iso);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_MOD_DATE, stamp->iso);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "prvsim");
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, title);
}

static int draw_pages(cairo_surface_t *pdf, const struct case_def *cd,
                      const struct datasheet *ds, const struct dsdoc_stamp *stamp, char *err,
                      size_t errlen)
{
    struct doc d = {.cr = cairo_create(pdf), .cd = cd, .ds = ds, .stamp = stamp,
                    .n_pages = N_PAGES};
    for (int i = 0; i < N_PAGES; i++)
        if (pages[i] == tank_page)
            d.tank_page_number = i + 1;
    plot_canvas_open(&d.canvas, d.cr, NULL, NULL);
    int rc = 0;
    for (int i = 0; i < N_PAGES && rc == 0; i++) {
        d.page = i + 1;
        rc = pages[i](&d, err, errlen);
        cairo_show_page(d.cr);
    }
    if (rc == 0 && cairo_status(d.cr) != CAIRO_STATUS_SUCCESS)
        rc = err_set(err, errlen, "PDF: %s", cairo_status_to_string(cairo_status(d.cr)));
    plot_canvas_close(&d.canvas);
    cairo_destroy(d.cr);
    return rc;
}

static int write_pdf(const char *path, const struct case_def *cd, const struct datasheet *ds,
                     const struct dsdoc_stamp *stamp, char *err, size_t errlen)
{
    struct atomic_file af;
    if (atomic_open(&af, path) != 0)
        return err_set(err, errlen, "%s", af.error);
    cairo_surface_t *pdf = cairo_pdf_surface_create_for_stream(write_stream, af.fp, DSDOC_PAGE_W,
                                                               page_h);
    int rc = 0;
    if (cairo_surface_status(pdf) == CAIRO_STATUS_SUCCESS) {
        set_metadata(pdf, cd, stamp);
        rc = draw_pages(pdf, cd, ds, stamp, err, errlen);
    }
    cairo_surface_finish(pdf);
    cairo_status_t status = cairo_surface_status(pdf);
    cairo_surface_destroy(pdf);
    if (rc == 0 && status != CAIRO_STATUS_SUCCESS)
        rc = err_set(err, errlen, "%s: %s", path,
                     af.ws.error ? strerror(af.ws.error) : cairo_status_to_string(status));
    if (rc != 0) {
        atomic_abort(&af);
        return -1;
    }
    if (atomic_commit(&af) != 0)
        return err_set(err, errlen, "%s", af.error);
    return 0;
}

int dsdoc_write_pdf(const char *path, const struct case_def *cd, const struct datasheet *ds,
                    int *n_pages, char *err, size_t errlen)
{
    struct dsdoc_stamp stamp;
    if (dsdoc_stamp_make(cd, &stamp, err, errlen) != 0 ||
        write_pdf(path, cd, ds, &stamp, err, errlen) != 0)
        return -1;
    if (n_pages)
        *n_pages = N_PAGES;
    return 0;
}

int dsdoc_write(struct outset *set, const struct case_def *cd, const struct datasheet *ds,
                char *err, size_t errlen)
{
    struct dsdoc_stamp stamp; /* first: a bad SOURCE_DATE_EPOCH writes nothing */
    if (dsdoc_stamp_make(cd, &stamp, err, errlen) != 0 ||
        dsdoc_write_charts(set, "datasheet", ds, err, errlen) != 0)
        return -1;
    const char *pdf = outset_tmp_path(set, "datasheet.pdf", err, errlen);
    return pdf ? write_pdf(pdf, cd, ds, &stamp, err, errlen) : -1;
}
