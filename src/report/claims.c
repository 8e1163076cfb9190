/* claims.c — the paper-against-model table. */
#include "report/claims.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/claim.h"
#include "report/format.h"

#define MAX_ALTS 4

struct lookup_ctx {
    struct report_inputs *in;
    int missing_key;   /* the case exists, the key does not */
    char msg[1024];
};

static int lookup(const char *name, const char *key, double *value, void *ctx)
{
    struct lookup_ctx *lc = ctx;
    if (report_inputs_value(lc->in, name, key, value, lc->msg, sizeof lc->msg) == 0)
        return 0;
    lc->missing_key = report_inputs_metrics(lc->in, name, NULL, 0) != NULL;
    return -1;
}

struct row {
    char *statement, *paper, *expr;   /* point into a copy of the row */
    struct claim claim;
    struct claim_result res;
    int alt_used;                     /* index of the alternative used */
    int absent;                       /* no alternative's measures exist */
};

/* Splits "STATEMENT | PAPER | EXPR" at its last two bars. */
static int split_row(char *text, struct row *r)
{
    char *bar2 = strrchr(text, '|');
    if (!bar2)
        return -1;
    *bar2 = '\0';
    char *bar1 = strrchr(text, '|');
    if (!bar1)
        return -1;
    *bar1 = '\0';
    r->statement = report_trim(text);
    r->paper = report_trim(bar1 + 1);
    r->expr = report_trim(bar2 + 1);
    return *r->statement && *r->expr ? 0 : -1;
}

/* Parses every alternative of EXPR; evaluates the first whose keys exist. */
static int evaluate_row(struct row *r, struct report_inputs *in, int line, struct report_err *e)
{
    char copy[1024], *alts[MAX_ALTS];
    int n = 0;
    snprintf(copy, sizeof copy, "%s", r->expr);
    for (char *p = copy; p && n < MAX_ALTS;) {
        char *q = strstr(p, "??");
        if (q)
            *q = '\0';
        alts[n++] = report_trim(p);
        p = q ? q + 2 : NULL;
    }
    struct claim claims[MAX_ALTS];
    char msg[512];
    int last_absent = n > 1 && !strcmp(alts[n - 1], "absent");
    if (last_absent)
        n--;
    for (int k = 0; k < n; k++)
        if (claim_parse(alts[k], &claims[k], msg, sizeof msg) != 0) {
            report_fail(e, line, "prv claims: %s", msg);
            return -1;
        }
    for (int k = 0; k < n; k++) {
        struct lookup_ctx lc = {in, 0, ""};
        if (claim_eval(&claims[k], lookup, &lc, &r->res, msg, sizeof msg) == 0) {
            r->claim = claims[k];
            r->alt_used = k;
            return 0;
        }
        if (!lc.missing_key || (k == n - 1 && !last_absent)) {
            report_fail(e, line, "prv claims: %s", lc.msg[0] ? lc.msg : msg);
            return -1;
        }
    }
    r->claim = claims[0];
    r->absent = 1;
    r->res.met = 0;
    return 0;
}

static void operand_text(struct report_buf *out, const struct claim_operand *op, double v)
{
    char text[64];
    if (op->is_number) {
        snprintf(text, sizeof text, "%g", op->number);
        report_buf_add(out, text);
        return;
    }
    report_format_value(v, report_key_format(op->key), text, sizeof text);
    report_buf_add(out, text);
    const char *unit = report_key_unit(op->key);
    if (unit[0] && !isnan(v))
        report_buf_printf(out, "&nbsp;%s", unit);
}

static void model_cell(struct report_buf *out, const struct row *r)
{
    report_buf_add(out, "<td class=\"model\">");
    operand_text(out, &r->claim.lhs, r->res.a);
    if (r->claim.kind >= CLAIM_GREATER) {
        report_buf_add(out, " vs ");
        operand_text(out, &r->claim.rhs, r->res.b);
    }
    int trend = r->claim.kind >= CLAIM_GREATER;
    if (isnan(r->res.a) || (trend && isnan(r->res.b)))
        report_buf_add(out, " <span class=\"na-note\">(no value: not reached)</span>");
    report_buf_add(out, "</td>");
}

static void absent_cells(struct report_buf *out, const struct row *r)
{
    report_buf_add(out, "<td class=\"model\"><span class=\"na-note\">not computed: no "
                        "alternative's measure is in the metrics files</span></td>"
                        "<td class=\"test\"><code>");
    report_buf_html(out, r->expr);
    report_buf_add(out, "</code></td>");
}

static void row_html(struct report_buf *out, int index, const struct row *r)
{
    int met = r->res.met;
    report_buf_printf(out, "<tr class=\"%s\"><td class=\"num\">%d</td><td>", met ? "met" : "miss",
                      index);
    report_buf_html(out, r->statement);
    report_buf_add(out, "</td><td class=\"paper\">");
    report_buf_html(out, r->paper);
    report_buf_add(out, "</td>");
    if (r->absent) {
        absent_cells(out, r);
        report_buf_add(out, "<td class=\"agree\"><strong>\xE2\x9C\x97 no</strong></td></tr>\n");
        return;
    }
    model_cell(out, r);
    char text[512];
    claim_format(&r->claim, text, sizeof text);
    report_buf_add(out, "<td class=\"test\"><code>");
    report_buf_html(out, text);
    report_buf_add(out, "</code>");
    if (r->alt_used > 0)
        report_buf_add(out, " <span class=\"na-note\">(stated alternative: the first "
                            "test's measure is not in the metrics)</span>");
    report_buf_printf(out, "</td><td class=\"agree\">%s</td></tr>\n",
                      met ? "yes" : "<strong>\xE2\x9C\x97 no</strong>");
}

static void summary(struct report_buf *out, const int *met, int n)
{
    int good = 0;
    for (int i = 0; i < n; i++)
        good += met[i];
    report_buf_printf(out, "<p class=\"claims-summary\">Reproduced by the model: %d of %d "
                           "statements.", good, n);
    if (good < n) {
        report_buf_add(out, " Not reproduced: ");
        for (int i = 0, k = 0; i < n; i++)
            if (!met[i])
                report_buf_printf(out, "%s%d", k++ ? ", " : "", i + 1);
        report_buf_add(out, ".");
    }
    report_buf_add(out, "</p>\n");
}

int report_claims_html(const struct report_block *b, struct report_inputs *in,
                       struct report_buf *out, struct report_err *e)
{
    if (b->n_rows == 0) {
        report_fail(e, b->line, "prv claims: no rows 'STATEMENT | PAPER | EXPR'");
        return -1;
    }
    int met[REPORT_BLOCK_ROWS];
    struct report_buf rows;
    report_buf_init(&rows);
    for (int i = 0; i < b->n_rows; i++) {
        char copy[2048];
        struct row r = {0};
        snprintf(copy, sizeof copy, "%s", b->rows[i]);
        if (split_row(copy, &r) != 0) {
            report_fail(e, b->row_lines[i], "prv claims: expected 'STATEMENT | PAPER | EXPR'");
            report_buf_free(&rows);
            return -1;
        }
        if (evaluate_row(&r, in, b->row_lines[i], e) != 0) {
            report_buf_free(&rows);
            return -1;
        }
        met[i] = r.res.met;
        row_html(&rows, i + 1, &r);
    }
    report_buf_add(out, "<table class=\"claims\">\n<thead><tr><th class=\"num\">#</th>"
                        "<th>the paper says</th><th>paper</th><th>model</th><th>test</th>"
                        "<th>agrees</th></tr></thead>\n<tbody>\n");
    report_buf_add(out, rows.s ? rows.s : "");
    report_buf_add(out, "</tbody>\n</table>\n");
    summary(out, met, b->n_rows);
    report_buf_free(&rows);
    return 0;
}
