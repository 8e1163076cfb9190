/* studysum.c — the table of a study's summary. */
#include "report/studysum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "analysis/measures.h"
#include "analysis/summary.h"
#include "report/format.h"

static double number(json_t *obj, const char *key)
{
    json_t *v = json_object_get(obj, key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

/* A number of the table, a quantile of a measure or an outer key's value,
 * to four digits: the spread of a study is in the third. */
static void cell_value(struct report_buf *out, double v)
{
    char text[64];
    report_format_display(v, "%.4g", text, sizeof text);
    report_buf_add(out, text);
}

/* A parameter's name as the report writes symbols: p_set as p<sub>set</sub>. */
static void name_html(struct report_buf *out, const char *name, size_t n)
{
    const char *under = memchr(name, '_', n);
    size_t head = under ? (size_t)(under - name) : n;
    char part[128];
    snprintf(part, sizeof part, "%.*s", (int)head, name);
    report_buf_html(out, part);
    if (under) {
        snprintf(part, sizeof part, "%.*s", (int)(n - head - 1), under + 1);
        report_buf_add(out, "<sub>");
        report_buf_html(out, part);
        report_buf_add(out, "</sub>");
    }
}

/* A unit as the prose writes it: N.s/m as N·s/m. */
static void unit_html(struct report_buf *out, const char *unit, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char c[2] = {unit[i], '\0'};
        if (unit[i] == '.')
            report_buf_add(out, "&#183;");
        else
            report_buf_html(out, c);
    }
}

/* One key of an outer point, its heading "p_set [bar]" and its value:
 * "p<sub>set</sub> = 100 bar"; a choice's word as it is. */
static void outer_key(struct report_buf *out, const char *heading, json_t *v)
{
    const char *open = strstr(heading, " [");
    const char *close = open ? strchr(open, ']') : NULL;
    name_html(out, heading, open && close ? (size_t)(open - heading) : strlen(heading));
    if (json_is_string(v)) {
        report_buf_add(out, " = ");
        report_buf_html(out, json_string_value(v));
        return;
    }
    report_buf_add(out, " = ");
    cell_value(out, json_number_value(v));
    if (open && close) {
        report_buf_add(out, "&#160;");
        unit_html(out, open + 2, (size_t)(close - open - 2));
    }
}

/* The outer point of a group: "p<sub>set</sub> = 100 bar, b<sub>p</sub> = 160 N·s/m". */
static void outer_cell(struct report_buf *out, json_t *outer)
{
    const char *k;
    json_t *v;
    int first = 1;
    report_buf_add(out, "<td>");
    json_object_foreach(outer, k, v) {
        report_buf_add(out, first ? "" : ", ");
        outer_key(out, k, v);
        first = 0;
    }
    if (first)
        report_buf_add(out, "every run");
    report_buf_add(out, "</td>");
}

/* The cells of the measures of one group. A measure that fewer of the
 * group's runs have than ran (a run that never settles has no T_s) says
 * over how many its quantiles are: the others are not in them. */
static int measure_cells(struct report_buf *out, json_t *measures, long long ran, char **keys,
                         int n_keys, const struct report_block *b, struct report_err *e)
{
    for (int i = 0; i < n_keys; i++) {
        json_t *m = json_object_get(measures, keys[i]);
        if (!json_is_object(m)) {
            report_fail(e, b->line, "prv study: the summary has no measure '%s'", keys[i]);
            return -1;
        }
        report_buf_add(out, "<td class=\"num\">");
        cell_value(out, number(m, "q50"));
        report_buf_add(out, "<br><span class=\"na-note\" style=\"white-space:nowrap\">");
        cell_value(out, number(m, "q05"));
        report_buf_add(out, "&#160;&ndash;&#160;");
        cell_value(out, number(m, "q95"));
        json_t *count = json_object_get(m, "count");
        if (json_is_integer(count) && json_integer_value(count) < ran)
            report_buf_printf(out, "<br>%lld of %lld runs have it",
                              (long long)json_integer_value(count), ran);
        report_buf_add(out, "</span></td>");
    }
    return 0;
}

static void yield_cell(struct report_buf *out, json_t *y)
{
    json_t *iv = json_object_get(y, "wilson95");
    report_buf_printf(out, "<td class=\"num\">%lld of %lld: %.1f&#160;%%<br><span "
                           "class=\"na-note\">%.1f&#160;&ndash;&#160;%.1f&#160;%%</span></td>",
                      (long long)json_integer_value(json_object_get(y, "met")),
                      (long long)json_integer_value(json_object_get(y, "of")),
                      100.0 * number(y, "share"), 100.0 * json_number_value(json_array_get(iv, 0)),
                      100.0 * json_number_value(json_array_get(iv, 1)));
}

/* A condition of the spec, "zeta_lin >= 0.1", with the measure's symbol
 * and unit: "ζ<sub>lin</sub> ≥ 0.1"; one that names no measure or
 * comparison (analysis/summary.h) as it is written. */
static void spec_html(struct report_buf *out, const char *cond)
{
    static const char *const op_html[] = {[SUMMARY_LE] = "&#8804;", [SUMMARY_GE] = "&#8805;",
                                          [SUMMARY_LT] = "&lt;", [SUMMARY_GT] = "&gt;"};
    char key[64], op[4], value[64];
    enum summary_op o;
    const struct measure_def *d = NULL;
    if (cond && sscanf(cond, "%63s %3s %63s", key, op, value) == 3 &&
        summary_op_parse(op, &o, NULL, 0) == 0)
        d = measure_find(key);
    if (!d) {
        report_buf_html(out, cond ? cond : "");
        return;
    }
    const char *unit = report_key_unit(key);
    report_buf_printf(out, "%s %s %s%s%s", d->symbol, op_html[o], value, unit[0] ? "&#160;" : "",
                      unit);
}

static void header(struct report_buf *out, char **keys, int n_keys, int has_yield, json_t *spec)
{
    report_buf_add(out, "<table>\n<thead><tr><th>runs at</th><th>runs</th><th>failed</th>");
    for (int i = 0; i < n_keys; i++) {
        char h[512];
        report_key_header(keys[i], h, sizeof h);
        report_buf_printf(out, "<th>%s<br><span class=\"na-note\">median<br>5&#160;&ndash;"
                               "&#160;95&#160;%%</span></th>", h);
    }
    if (has_yield) {
        report_buf_add(out, "<th>yield<br><span class=\"na-note\">");
        for (size_t i = 0; i < json_array_size(spec); i++) {
            report_buf_add(out, i ? ", " : "");
            spec_html(out, json_string_value(json_array_get(spec, i)));
        }
        report_buf_add(out, "<br>95&#160;% Wilson interval</span></th>");
    }
    report_buf_add(out, "</tr></thead>\n<tbody>\n");
}

int report_study_html(const struct report_block *b, struct report_inputs *in,
                      struct report_buf *out, struct report_err *e)
{
    const struct report_field *study = report_block_need(b, "study", e);
    const struct report_field *measures = study ? report_block_need(b, "measures", e) : NULL;
    if (!measures)
        return -1;
    char path[4096], msg[4200], store[1024], *keys[REPORT_LIST_MAX];
    /* The list is copied into store: its length is checked first. */
    int n_keys = strlen(measures->value) < sizeof store
                     ? report_split_list(measures->value, store, keys) : -1;
    if (n_keys <= 0) {
        report_fail(e, measures->line, "prv study: expected measures: KEY, KEY, ... (at most "
                    "%zu characters)", sizeof store - 1);
        return -1;
    }
    snprintf(path, sizeof path, "%s/%s.summary.json", in->data_dir, study->value);
    char *text = report_inputs_read(in, path, NULL, msg, sizeof msg);
    if (!text) {
        report_fail(e, study->line, "prv study: unknown study '%s' (%s)", study->value, msg);
        return -1;
    }
    json_error_t je;
    json_t *js = json_loads(text, 0, &je);
    free(text);
    json_t *groups = js ? json_object_get(js, "groups") : NULL;
    if (!json_is_array(groups)) {
        report_fail(e, study->line, "prv study: %s: %s", path, js ? "no groups" : je.text);
        json_decref(js);
        return -1;
    }
    json_t *spec = json_object_get(js, "spec");
    int has_yield = json_array_size(spec) > 0;
    header(out, keys, n_keys, has_yield, spec);
    int rc = 0;
    for (size_t g = 0; rc == 0 && g < json_array_size(groups); g++) {
        json_t *grp = json_array_get(groups, g);
        report_buf_add(out, "<tr>");
        outer_cell(out, json_object_get(grp, "outer"));
        long long runs = json_integer_value(json_object_get(grp, "runs"));
        long long failed = json_integer_value(json_object_get(grp, "failed"));
        report_buf_printf(out, "<td class=\"num\">%lld</td><td class=\"num\">%lld</td>", runs,
                          failed);
        rc = measure_cells(out, json_object_get(grp, "measures"), runs - failed, keys, n_keys,
                           b, e);
        if (rc == 0 && has_yield)
            yield_cell(out, json_object_get(grp, "yield"));
        report_buf_add(out, "</tr>\n");
    }
    report_buf_add(out, "</tbody>\n</table>\n");
    json_decref(js);
    return rc;
}
