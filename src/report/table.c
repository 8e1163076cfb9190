/* table.c — tables of measures per case. */
#include "report/table.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/format.h"

struct column {
    char key[96];
    char fmt[16];   /* "" for the key's default */
};

/* The cases of a block, checked to exist. Returns the count or -1. */
static int read_cases(const struct report_block *b, struct report_inputs *in, char *store,
                      char *cases[REPORT_LIST_MAX], struct report_err *e)
{
    const struct report_field *f = report_block_need(b, "cases", e);
    if (!f)
        return -1;
    int n = report_split_list(f->value, store, cases);
    if (n < 0) {
        report_fail(e, f->line, "prv %s: 'cases:' wants a list of names, separated by commas",
                    b->type);
        return -1;
    }
    char msg[1024];
    for (int i = 0; i < n; i++)
        if (!report_inputs_metrics(in, cases[i], msg, sizeof msg)) {
            report_fail(e, f->line, "%s", msg);
            return -1;
        }
    return n;
}

static int valid_key(const char *key)
{
    if (!isalpha((unsigned char)key[0]))
        return 0;
    for (const char *p = key; *p; p++)
        if (!isalnum((unsigned char)*p) && *p != '_' && *p != '.')
            return 0;
    return 1;
}

static int read_columns(const struct report_block *b, struct column cols[REPORT_LIST_MAX],
                        struct report_err *e)
{
    const struct report_field *f = report_block_need(b, "columns", e);
    if (!f)
        return -1;
    char *store = malloc(strlen(f->value) + 1), *items[REPORT_LIST_MAX];
    int n = store ? report_split_list(f->value, store, items) : -1;
    for (int i = 0; i < n; i++) {
        char *colon = strchr(items[i], ':');
        if (colon)
            *colon = '\0';
        snprintf(cols[i].key, sizeof cols[i].key, "%s", report_trim(items[i]));
        snprintf(cols[i].fmt, sizeof cols[i].fmt, "%s", colon ? report_trim(colon + 1) : "");
        if (!valid_key(cols[i].key) || (colon && !report_format_ok(cols[i].fmt))) {
            report_fail(e, f->line, "prv table: bad column '%s%s%s' (expected KEY or KEY:%%.Nf)",
                        cols[i].key, colon ? ":" : "", cols[i].fmt);
            n = -2;
        }
    }
    free(store);
    if (n == -1)
        report_fail(e, f->line, "prv table: 'columns:' wants a list of keys, separated by commas");
    return n < 0 ? -1 : n;
}

static void header_row(struct report_buf *out, const struct column *cols, int n)
{
    report_buf_add(out, "<thead><tr><th>case</th>");
    for (int i = 0; i < n; i++) {
        char head[512];
        report_key_header(cols[i].key, head, sizeof head);
        report_buf_printf(out, "<th class=\"num\" title=\"%s\">%s</th>", cols[i].key, head);
    }
    report_buf_add(out, "</tr></thead>\n");
}

static void value_cell(struct report_buf *out, double v, const char *fmt)
{
    char text[64];
    report_format_display(v, fmt, text, sizeof text);
    if (!strcmp(text, REPORT_NA))
        report_buf_add(out, "<td class=\"num na\" title=\"no value: not reached or none\">"
                            REPORT_NA "</td>");
    else
        report_buf_printf(out, "<td class=\"num\">%s</td>", text);
}

static int body_rows(struct report_buf *out, struct report_inputs *in, char **cases, int n_cases,
                     const struct column *cols, int n_cols, int line, struct report_err *e)
{
    report_buf_add(out, "<tbody>\n");
    for (int r = 0; r < n_cases; r++) {
        report_buf_add(out, "<tr><th scope=\"row\">");
        report_buf_html(out, cases[r]);
        report_buf_add(out, "</th>");
        for (int c = 0; c < n_cols; c++) {
            double v;
            char msg[1024];
            if (report_inputs_value(in, cases[r], cols[c].key, &v, msg, sizeof msg) != 0) {
                report_fail(e, line, "%s", msg);
                return -1;
            }
            value_cell(out, v, cols[c].fmt[0] ? cols[c].fmt : report_key_format(cols[c].key));
        }
        report_buf_add(out, "</tr>\n");
    }
    report_buf_add(out, "</tbody>\n");
    return 0;
}

/* The cases of a block and room for its columns, which both tables need. */
struct case_list {
    char *store;                  /* the cases field, cut into names */
    char *cases[REPORT_LIST_MAX];
    int n_cases;
    struct column *cols;
};

static int case_list_open(const struct report_block *b, struct report_inputs *in,
                          struct case_list *cl, struct report_err *e)
{
    const struct report_field *cf = report_block_get(b, "cases");
    cl->store = malloc(cf ? strlen(cf->value) + 1 : 1);
    cl->cols = malloc(REPORT_LIST_MAX * sizeof *cl->cols);
    if (!cl->store || !cl->cols) {
        report_fail(e, b->line, "out of memory");
        return -1;
    }
    cl->n_cases = read_cases(b, in, cl->store, cl->cases, e);
    return cl->n_cases < 0 ? -1 : 0;
}

static void case_list_close(struct case_list *cl)
{
    free(cl->store);
    free(cl->cols);
}

int report_table_html(const struct report_block *b, struct report_inputs *in,
                      struct report_buf *out, struct report_err *e)
{
    struct case_list cl;
    int rc = -1;
    if (case_list_open(b, in, &cl, e) == 0) {
        int n_cols = read_columns(b, cl.cols, e);
        if (n_cols >= 0) {
            const struct report_field *colf = report_block_get(b, "columns");
            report_buf_add(out, "<table class=\"metrics\">\n");
            header_row(out, cl.cols, n_cols);
            rc = body_rows(out, in, cl.cases, cl.n_cases, cl.cols, n_cols, colf->line, e);
            report_buf_add(out, "</table>\n");
        }
    }
    case_list_close(&cl);
    return rc;
}

/* ---- Solver statistics --------------------------------------------------- */

static int solver_columns(const struct report_json *j, struct column cols[REPORT_LIST_MAX])
{
    int n = 0;
    for (size_t i = 0; i < j->n && n < REPORT_LIST_MAX; i++) {
        const struct report_json_entry *en = &j->entries[i];
        if (strncmp(en->key, "solver.", 7) != 0 || en->type == RJ_STRING)
            continue;
        snprintf(cols[n].key, sizeof cols[n].key, "%s", en->key);
        snprintf(cols[n].fmt, sizeof cols[n].fmt, "%%.0f");
        n++;
    }
    return n;
}

static void solver_header(struct report_buf *out, const struct column *cols, int n)
{
    report_buf_add(out, "<thead><tr><th>case</th>");
    for (int i = 0; i < n; i++) {
        report_buf_add(out, "<th class=\"num\">");
        for (const char *p = cols[i].key + 7; *p; p++)
            report_buf_addn(out, *p == '_' ? " " : p, 1);
        report_buf_add(out, "</th>");
    }
    report_buf_add(out, "</tr></thead>\n");
}

/* The distinct solver libraries named by the cases. */
static void solver_libraries(struct report_buf *out, struct report_inputs *in, char **cases,
                             int n)
{
    report_buf_add(out, "<p class=\"table-note\">Integrator: ");
    int shown = 0;
    for (int i = 0; i < n; i++) {
        const struct report_json *j = report_inputs_metrics(in, cases[i], NULL, 0);
        const struct report_json_entry *lib = j ? report_json_find(j, "solver.library") : NULL;
        if (!lib || lib->type != RJ_STRING)
            continue;
        int seen = 0;
        for (int k = 0; k < i && !seen; k++) {
            const struct report_json *jk = report_inputs_metrics(in, cases[k], NULL, 0);
            const struct report_json_entry *lk = jk ? report_json_find(jk, "solver.library") : NULL;
            seen = lk && lk->type == RJ_STRING && !strcmp(lk->string, lib->string);
        }
        if (seen)
            continue;
        report_buf_add(out, shown++ ? "; " : "");
        report_buf_html(out, lib->string);
    }
    report_buf_add(out, shown ? ".</p>\n" : "not recorded in the metrics files.</p>\n");
}

int report_solver_html(const struct report_block *b, struct report_inputs *in,
                       struct report_buf *out, struct report_err *e)
{
    struct case_list cl;
    int rc = -1;
    if (case_list_open(b, in, &cl, e) == 0) {
        const struct report_field *cf = report_block_get(b, "cases");
        int n_cols = solver_columns(report_inputs_metrics(in, cl.cases[0], NULL, 0), cl.cols);
        if (n_cols == 0) {
            report_fail(e, cf->line, "prv solver: case '%s' has no \"solver\" statistics",
                        cl.cases[0]);
        } else {
            report_buf_add(out, "<table class=\"metrics solver\">\n");
            solver_header(out, cl.cols, n_cols);
            rc = body_rows(out, in, cl.cases, cl.n_cases, cl.cols, n_cols, cf->line, e);
            report_buf_add(out, "</table>\n");
            if (rc == 0)
                solver_libraries(out, in, cl.cases, cl.n_cases);
        }
    }
    case_list_close(&cl);
    return rc;
}
