/* claims.c — the paper against the model, from the claims file. */
#include "report/claims.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/claim.h"
#include "analysis/measures.h"
#include "analysis/summary.h"
#include "analysis/verdict.h"
#include "io/ini_doc.h"
#include "report/format.h"
#include "report/studytab.h"

#define MAX_TESTS 16
#define MAX_WORDS 16
#define MAX_STUDIES 8
#define MODEL_TEXT 1024

static const char *const bases[] = {"fitted", "structural", "predicted"};
enum { N_BASES = 3 };

/* One claim of the file, and what the model makes of it. */
struct paper_claim {
    const struct ini_entry *statement, *claim, *paper, *basis, *target, *why, *define, *test;
    const char *id;
    int line, basis_index;
    enum verdict verdict;
    char model_html[MODEL_TEXT * 2];
    char model_text[MODEL_TEXT];
};

/* What the tests read: the cases' metrics and the studies' tables. */
struct sources {
    struct report_inputs *in;
    struct studytab studies[MAX_STUDIES];
    size_t n_studies;
};

/* ---- Studies ---------------------------------------------------------------- */

static const struct studytab *study_table(struct sources *src, const char *name, char *err,
                                          size_t errlen)
{
    for (size_t i = 0; i < src->n_studies; i++)
        if (!strcmp(src->studies[i].name, name))
            return &src->studies[i];
    if (src->n_studies == MAX_STUDIES)
        return err_set(err, errlen, "more than %d studies", MAX_STUDIES), NULL;
    char path[4096], msg[4200];
    snprintf(path, sizeof path, "%s/%s.study.csv", src->in->data_dir, name);
    char *text = report_inputs_read(src->in, path, NULL, msg, sizeof msg);
    if (!text)
        return err_set(err, errlen, "unknown study '%s': no table (%s)", name, msg), NULL;
    struct studytab *st = &src->studies[src->n_studies];
    int rc = studytab_parse(text, name, st, err, errlen);
    free(text);
    if (rc != 0) {
        studytab_free(st);
        return NULL;
    }
    src->n_studies++;
    return st;
}

/* ---- Words -------------------------------------------------------------------- */

struct words {
    char buf[1024];
    char *w[MAX_WORDS];
    int n;
};

static int split_words(const char *text, struct words *ws)
{
    if (strlen(text) >= sizeof ws->buf)
        return -1;
    strcpy(ws->buf, text);
    ws->n = 0;
    for (char *save, *t = strtok_r(ws->buf, " \t", &save); t; t = strtok_r(NULL, " \t", &save)) {
        if (ws->n == MAX_WORDS)
            return -1;
        ws->w[ws->n++] = t;
    }
    return 0;
}

static int parse_number(const char *text, double *v)
{
    char *end;
    *v = strtod(text, &end);
    return end != text && *end == '\0' && isfinite(*v) ? 0 : -1;
}

/* ---- Values and their text ----------------------------------------------------- */

static double key_resolution(const char *key)
{
    const struct measure_def *d = measure_find(key);
    return d ? measure_resolution(d) : 0.0;
}

/* Four significant digits: enough to see a difference at a measure's
 * resolution, whatever its size. */
static void value_text(double v, const char *key, char *out, size_t outlen)
{
    char num[64];
    report_format_value(v, "%.4g", num, sizeof num);
    const char *unit = report_key_unit(key);
    snprintf(out, outlen, "%s%s%s", num, unit[0] && isfinite(v) ? " " : "",
             isfinite(v) ? unit : "");
}

/* Appends to the text at out. */
static void add_text(char *out, size_t outlen, const char *fmt, ...) PRV_PRINTF(3, 4);
static void add_text(char *out, size_t outlen, const char *fmt, ...)
{
    size_t n = strlen(out);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out + n, outlen - n, fmt, ap);
    va_end(ap);
}

/* CASE.KEY or a number. */
static int operand(struct sources *src, const char *text, double *v, char *key, size_t keylen,
                   char *err, size_t errlen)
{
    struct claim_operand op;
    if (claim_parse_operand(text, &op) != 0)
        return err_set(err, errlen, "'%s': expected CASE.KEY or a number", text);
    snprintf(key, keylen, "%s", op.is_number ? "" : op.key);
    if (op.is_number) {
        *v = op.number;
        return 0;
    }
    return report_inputs_value(src->in, op.name, op.key, v, err, errlen);
}

/* ---- The test forms ------------------------------------------------------------ */

/* claim_eval's lookup: a measure of a case, from its metrics. The message
 * of a refusal (an unknown case or key, a text) is kept as the test's:
 * claim_eval's own would say only "unknown measure". */
struct case_lookup {
    struct report_inputs *in;
    char *err;
    size_t errlen;
};

static int case_value(const char *name, const char *key, double *value, void *ctx)
{
    struct case_lookup *l = ctx;
    return report_inputs_value(l->in, name, key, value, l->err, l->errlen);
}

/* A ~ V +- TOL, A in LO .. HI, A > B, A < B (analysis/claim.h). */
static int test_claim(struct sources *src, const char *text, enum verdict *v, char *model,
                      size_t modellen, char *err, size_t errlen)
{
    struct claim c;
    struct claim_result r;
    struct case_lookup l = {src->in, err, errlen};
    if (claim_parse(text, &c, err, errlen) != 0 ||
        claim_eval(&c, case_value, &l, &r, NULL, 0) != 0)
        return -1;
    /* A number is in the unit of the measure on the other side. */
    const char *ka = c.lhs.is_number ? c.rhs.key : c.lhs.key;
    char ta[96], tb[96];
    value_text(r.a, ka, ta, sizeof ta);
    if (c.kind != CLAIM_GREATER && c.kind != CLAIM_LESS) {
        *v = verdict_met(r.met);
        add_text(model, modellen, "%s", ta);
        return 0;
    }
    value_text(r.b, c.rhs.is_number ? ka : c.rhs.key, tb, sizeof tb);
    *v = verdict_trend(r.a, r.b, c.kind == CLAIM_LESS, key_resolution(ka));
    add_text(model, modellen, "%s vs %s", ta, tb);
    return 0;
}

/* A differs B: a difference above the resolution. */
static int test_differs(struct sources *src, const struct words *ws, enum verdict *v,
                        char *model, size_t modellen, char *err, size_t errlen)
{
    char ka[CLAIM_KEY_MAX], kb[CLAIM_KEY_MAX], ta[96], tb[96];
    double a, b;
    if (operand(src, ws->w[0], &a, ka, sizeof ka, err, errlen) != 0 ||
        operand(src, ws->w[2], &b, kb, sizeof kb, err, errlen) != 0)
        return -1;
    value_text(a, ka, ta, sizeof ta);
    value_text(b, kb, tb, sizeof tb);
    enum verdict up = verdict_trend(a, b, 0, key_resolution(ka));
    *v = up == VERDICT_NO_EFFECT ? VERDICT_NO_EFFECT : isfinite(a) && isfinite(b)
                                                           ? VERDICT_REPRODUCED
                                                           : VERDICT_NOT_REPRODUCED;
    add_text(model, modellen, "%s vs %s", ta, tb);
    return 0;
}

/* change A B >= PERCENT */
static int test_change(struct sources *src, const struct words *ws, enum verdict *v,
                       char *model, size_t modellen, char *err, size_t errlen)
{
    double a, b, share;
    char ka[CLAIM_KEY_MAX], kb[CLAIM_KEY_MAX], ta[96], tb[96], pct[64];
    if (ws->n != 5 || strcmp(ws->w[3], ">=") || parse_number(ws->w[4], &share) != 0)
        return err_set(err, errlen, "expected 'change A B >= PERCENT'");
    if (operand(src, ws->w[1], &a, ka, sizeof ka, err, errlen) != 0 ||
        operand(src, ws->w[2], &b, kb, sizeof kb, err, errlen) != 0)
        return -1;
    *v = verdict_change(a, b, share / 100.0, key_resolution(ka));
    value_text(a, ka, ta, sizeof ta);
    value_text(b, kb, tb, sizeof tb);
    snprintf(pct, sizeof pct, " (%+.0f %%)", 100.0 * (a - b) / fabs(b));
    add_text(model, modellen, "%s vs %s", ta, tb);
    add_text(model, modellen, "%s", isfinite(a) && isfinite(b) ? pct : "");
    return 0;
}

/* "where COL = V [and COL = V]..." from word i on: the rows it keeps. */
static int where_rows(const struct studytab *st, const struct words *ws, int i,
                      unsigned char *keep, char *err, size_t errlen)
{
    memset(keep, 1, st->n_rows);
    if (i >= ws->n)
        return 0;
    if (strcmp(ws->w[i], "where") != 0)
        return err_set(err, errlen, "expected 'where COLUMN = VALUE', got '%s'", ws->w[i]);
    for (i++; i < ws->n; i += 4) {
        double value;
        int c = i + 2 < ws->n ? studytab_col(st, ws->w[i]) : -1;
        if (c < 0 || strcmp(ws->w[i + 1], "="))
            return err_set(err, errlen, "expected 'COLUMN = VALUE' of a column of %s.study.csv "
                           "after 'where'", st->name);
        /* A number compares as one; anything else is a choice's word. */
        int is_number = parse_number(ws->w[i + 2], &value) == 0;
        for (size_t r = 0; r < st->n_rows; r++)
            keep[r] &= (unsigned char)(is_number ? studytab_row_has(st, r, c, value)
                                                 : studytab_row_is(st, r, c, ws->w[i + 2]));
        if (i + 3 < ws->n && strcmp(ws->w[i + 3], "and"))
            return err_set(err, errlen, "expected 'and' between conditions");
    }
    return 0;
}

/* STUDY.KEY as a study table and the column of KEY. */
static const struct studytab *study_operand(struct sources *src, const char *text, int *col,
                                            char *key, size_t keylen, char *err, size_t errlen)
{
    struct claim_operand op;
    if (claim_parse_operand(text, &op) != 0 || op.is_number)
        return err_set(err, errlen, "'%s': expected STUDY.KEY", text), NULL;
    const struct studytab *st = study_table(src, op.name, err, errlen);
    if (!st)
        return NULL;
    *col = studytab_col(st, op.key);
    snprintf(key, keylen, "%s", op.key);
    if (*col < 0)
        return err_set(err, errlen, "%s.study.csv has no column '%s'", op.name, op.key), NULL;
    return st;
}

/* The rows a study test reads: those of STUDY.KEY that "where ..." keeps. */
struct study_rows {
    const struct studytab *st;
    char key[CLAIM_KEY_MAX];
    int xcol;      /* the column the test is over, or -1 */
    double *x, *y; /* n values of column xcol (x NULL without one) and of KEY */
    size_t n;
};

/* Fills r with the rows of STUDY.KEY (word 1) that the conditions from word
 * 4 on keep, and their values of column OVER (NULL: none) as x. Returns 0,
 * or -1 with a message; study_rows_free(r) either way. */
static int study_rows(struct sources *src, const struct words *ws, const char *over,
                      struct study_rows *r, char *err, size_t errlen)
{
    int col;
    *r = (struct study_rows){.xcol = -1};
    r->st = study_operand(src, ws->w[1], &col, r->key, sizeof r->key, err, errlen);
    if (!r->st)
        return -1;
    if (over && (r->xcol = studytab_col(r->st, over)) < 0)
        return err_set(err, errlen, "%s.study.csv has no column '%s'", r->st->name, over);
    size_t rows = r->st->n_rows, stride = r->st->n_cols;
    unsigned char *keep = malloc(rows + 1);
    r->y = malloc((rows + 1) * sizeof *r->y);
    r->x = over ? malloc((rows + 1) * sizeof *r->x) : NULL;
    int rc = keep && r->y && (r->x || !over) ? where_rows(r->st, ws, 4, keep, err, errlen)
                                             : err_set(err, errlen, "out of memory");
    for (size_t k = 0; rc == 0 && k < rows; k++) {
        if (!keep[k])
            continue;
        if (over)
            r->x[r->n] = r->st->cells[k * stride + (size_t)r->xcol];
        r->y[r->n++] = r->st->cells[k * stride + (size_t)col];
    }
    free(keep);
    return rc;
}

static void study_rows_free(struct study_rows *r)
{
    free(r->x);
    free(r->y);
}

struct xy {
    double x, y;
};

static int by_x(const void *a, const void *b)
{
    double u = ((const struct xy *)a)->x, w = ((const struct xy *)b)->x;
    return (u > w) - (u < w);
}

/* min|max STUDY.KEY over COLUMN [where ...] */
static int test_optimum(struct sources *src, const struct words *ws, enum verdict *v,
                        char *model, size_t modellen, char *err, size_t errlen)
{
    if (ws->n < 4 || strcmp(ws->w[2], "over"))
        return err_set(err, errlen, "expected 'min|max STUDY.KEY over COLUMN [where ...]'");
    struct study_rows r;
    int rc = study_rows(src, ws, ws->w[3], &r, err, errlen);
    struct xy *pts = rc == 0 ? malloc((r.n + 1) * sizeof *pts) : NULL;
    if (rc == 0 && !pts)
        rc = err_set(err, errlen, "out of memory");
    if (rc == 0) {
        size_t n = r.n, at = 0;
        for (size_t i = 0; i < n; i++)
            pts[i] = (struct xy){r.x[i], r.y[i]};
        qsort(pts, n, sizeof *pts, by_x);
        for (size_t i = 0; i < n; i++)
            r.y[i] = pts[i].y;
        int maximum = !strcmp(ws->w[0], "max");
        *v = verdict_optimum(r.y, n, maximum, key_resolution(r.key), &at);
        char unit[32], text[400], val[96];
        studytab_col_unit(r.st, r.xcol, unit, sizeof unit);
        value_text(n ? r.y[at] : NAN, r.key, val, sizeof val);
        snprintf(text, sizeof text, "%s %s at %s = %.4g%s%s%s", maximum ? "max" : "min", val,
                 ws->w[3], n ? pts[at].x : NAN, unit[0] ? " " : "", unit,
                 n && (at == 0 || at + 1 == n) ? ", an end of the range" : "");
        add_text(model, modellen, "%s", text);
    }
    free(pts);
    study_rows_free(&r);
    return rc;
}

/* spread STUDY.KEY >= PERCENT [where ...]: (q95 − q05) / |q50|. */
static int test_spread(struct sources *src, const struct words *ws, enum verdict *v,
                       char *model, size_t modellen, char *err, size_t errlen)
{
    double share;
    if (ws->n < 4 || strcmp(ws->w[2], ">=") || parse_number(ws->w[3], &share) != 0)
        return err_set(err, errlen, "expected 'spread STUDY.KEY >= PERCENT [where ...]'");
    struct study_rows r;
    struct summary_stats s;
    int rc = study_rows(src, ws, NULL, &r, err, errlen);
    if (rc == 0)
        rc = summary_stats(r.y, 1, r.n, &s, err, errlen);
    if (rc == 0) {
        double width = s.q95 - s.q05, rel = width / fabs(s.q50);
        *v = !(s.n >= 3) ? VERDICT_NOT_REPRODUCED
             : width <= verdict_resolution(s.q50, key_resolution(r.key)) ? VERDICT_NO_EFFECT
             : rel >= share / 100.0                                       ? VERDICT_REPRODUCED
                                                                          : VERDICT_NOT_REPRODUCED;
        char lo[96], hi[96], text[320];
        value_text(s.q05, r.key, lo, sizeof lo);
        value_text(s.q95, r.key, hi, sizeof hi);
        snprintf(text, sizeof text, "%s to %s over %zu runs (%.0f %% of the median)", lo, hi, s.n,
                 100.0 * rel);
        add_text(model, modellen, "%s", text);
    }
    study_rows_free(&r);
    return rc;
}

static int eval_test(struct sources *src, const char *text, enum verdict *v, char *model,
                     size_t modellen, char *err, size_t errlen)
{
    struct words ws;
    if (split_words(text, &ws) != 0 || ws.n == 0)
        return err_set(err, errlen, "a test is empty or too long");
    if (!strcmp(ws.w[0], "change"))
        return test_change(src, &ws, v, model, modellen, err, errlen);
    if (!strcmp(ws.w[0], "min") || !strcmp(ws.w[0], "max"))
        return test_optimum(src, &ws, v, model, modellen, err, errlen);
    if (!strcmp(ws.w[0], "spread"))
        return test_spread(src, &ws, v, model, modellen, err, errlen);
    if (ws.n == 3 && !strcmp(ws.w[1], "differs"))
        return test_differs(src, &ws, v, model, modellen, err, errlen);
    return test_claim(src, text, v, model, modellen, err, errlen);
}

/* ---- The claims ---------------------------------------------------------------- */

size_t report_claims_count(const struct report_claims *rc) { return rc->n; }

const char *report_claims_get(const struct report_claims *rc, size_t i, const char *key)
{
    const struct paper_claim *pc = &rc->claims[i];
    const struct ini_entry *e = !strcmp(key, "statement") ? pc->statement
                                : !strcmp(key, "basis")   ? pc->basis
                                : !strcmp(key, "target")  ? pc->target
                                : !strcmp(key, "claim")   ? pc->claim
                                : !strcmp(key, "test")    ? pc->test
                                                          : NULL;
    return !strcmp(key, "id") ? pc->id : e ? e->value : NULL;
}

static int basis_index(const char *word)
{
    for (int i = 0; i < N_BASES; i++)
        if (!strcmp(bases[i], word))
            return i;
    return -1;
}

/* The entries of one claim (section) of the file. */
static int read_claim(const struct ini_doc *doc, size_t first, struct paper_claim *pc,
                      char *err, size_t errlen)
{
    static const char *const keys[] = {"statement", "claim", "paper", "basis", "target",
                                       "why", "define", "test"};
    const struct ini_entry **slots[] = {&pc->statement, &pc->claim, &pc->paper, &pc->basis,
                                        &pc->target, &pc->why, &pc->define, &pc->test};
    memset(pc, 0, sizeof *pc);
    pc->id = doc->entries[first].section;
    pc->line = doc->entries[first].line;
    for (size_t k = first; k < doc->n && !strcmp(doc->entries[k].section, pc->id); k++) {
        const struct ini_entry *e = &doc->entries[k];
        size_t j = 0;
        while (j < sizeof keys / sizeof keys[0] && strcmp(keys[j], e->key))
            j++;
        if (j == sizeof keys / sizeof keys[0])
            return ini_entry_fail(doc, e, 0, err, errlen, "unknown key: expected statement, "
                                  "claim, paper, basis, target, why, define or test");
        *slots[j] = e;
    }
    const char *missing = !pc->statement ? "statement" : !pc->claim ? "claim"
                          : !pc->paper   ? "paper"     : !pc->basis ? "basis"
                          : !pc->test    ? "test"      : NULL;
    if (missing)
        return err_set(err, errlen, "%s:%d: [%s] %s: missing", doc->path, pc->line, pc->id,
                       missing);
    if ((pc->basis_index = basis_index(pc->basis->value)) < 0)
        return ini_entry_fail(doc, pc->basis, 0, err, errlen,
                              "expected fitted, structural or predicted");
    if (pc->basis_index == 0 && !pc->target)
        return ini_entry_fail(doc, pc->basis, 0, err, errlen, "a fitted claim names its "
                              "calibration targets: target = NAME, ...");
    if (pc->basis_index == 1 && !pc->why)
        return ini_entry_fail(doc, pc->basis, 0, err, errlen, "a structural claim says why it "
                              "holds by construction: why = ...");
    return 0;
}

/* Every test of the claim, and their verdicts together. */
static int evaluate(const struct ini_doc *doc, struct paper_claim *pc, struct sources *src,
                    char *err, size_t errlen)
{
    char list[4096], *save = NULL;
    enum verdict v[MAX_TESTS];
    size_t n = 0;
    snprintf(list, sizeof list, "%s", pc->test->value);
    for (char *t = strtok_r(list, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        while (isspace((unsigned char)*t))
            t++;
        if (n == MAX_TESTS)
            return ini_entry_fail(doc, pc->test, 0, err, errlen, "more than %d tests", MAX_TESTS);
        char msg[1024];
        if (n)
            add_text(pc->model_text, sizeof pc->model_text, "; ");
        if (eval_test(src, t, &v[n], pc->model_text, sizeof pc->model_text, msg, sizeof msg) != 0)
            return ini_entry_fail(doc, pc->test, (size_t)(t - list), err, errlen, "%s", msg);
        n++;
    }
    pc->verdict = verdict_combine(v, n);
    return 0;
}

/* ---- Output ------------------------------------------------------------------- */

static void row_html(struct report_buf *out, int index, const struct paper_claim *pc)
{
    static const char *const classes[] = {"met", "partly", "miss", "noeffect"};
    report_buf_printf(out, "<tr class=\"%s\"><td class=\"num\">%d</td><td>", classes[pc->verdict],
                      index);
    report_buf_html(out, pc->claim->value);
    report_buf_add(out, " <span class=\"na-note\">(");
    report_buf_html(out, pc->statement->value);
    report_buf_add(out, ")</span>");
    if (pc->define) {
        report_buf_add(out, "<br><span class=\"na-note\">Judged: ");
        report_buf_html(out, pc->define->value);
        report_buf_add(out, "</span>");
    }
    report_buf_add(out, "</td><td class=\"paper\">");
    report_buf_html(out, pc->paper->value);
    report_buf_add(out, "</td><td class=\"model\">");
    report_buf_html(out, pc->model_text);
    report_buf_add(out, "</td><td class=\"basis\">");
    report_buf_html(out, bases[pc->basis_index]);
    if (pc->why || pc->target) {
        report_buf_add(out, "<br><span class=\"na-note\">");
        report_buf_html(out, pc->why ? pc->why->value : pc->target->value);
        report_buf_add(out, "</span>");
    }
    report_buf_printf(out, "</td><td class=\"agree\">%s%s%s</td></tr>\n",
                      pc->verdict == VERDICT_REPRODUCED ? "" : "<strong>",
                      verdict_name(pc->verdict),
                      pc->verdict == VERDICT_REPRODUCED ? "" : "</strong>");
}

/* "predicted: 4 of 17 reproduced, 3 partly, 6 not reproduced, 4 no measurable effect". */
static void summary_html(struct report_buf *out, const struct paper_claim *pcs, size_t n)
{
    report_buf_add(out, "<p class=\"claims-summary\">");
    for (int b = N_BASES - 1; b >= 0; b--) {
        size_t count[4] = {0}, total = 0;
        for (size_t i = 0; i < n; i++)
            if (pcs[i].basis_index == b) {
                count[pcs[i].verdict]++;
                total++;
            }
        if (!total)
            continue;
        report_buf_printf(out, "%s<strong>%s</strong>: %zu of %zu reproduced", b == N_BASES - 1
                                                                                  ? ""
                                                                                  : "; ",
                          bases[b], count[VERDICT_REPRODUCED], total);
        static const enum verdict rest[] = {VERDICT_PARTLY, VERDICT_NOT_REPRODUCED,
                                            VERDICT_NO_EFFECT};
        for (size_t k = 0; k < 3; k++)
            if (count[rest[k]])
                report_buf_printf(out, ", %zu %s", count[rest[k]], verdict_name(rest[k]));
    }
    report_buf_add(out, ".</p>\n");
}

static void csv_field(FILE *fp, const char *text, int last)
{
    fputc('"', fp);
    for (const char *p = text; *p; p++) {
        if (*p == '"')
            fputc('"', fp);
        fputc(*p, fp);
    }
    fputc('"', fp);
    fputc(last ? '\n' : ',', fp);
}

static void write_csv(FILE *fp, const struct paper_claim *pcs, size_t n)
{
    fputs("id,claim,paper,model,verdict,basis\n", fp);
    for (size_t i = 0; i < n; i++) {
        csv_field(fp, pcs[i].id, 0);
        csv_field(fp, pcs[i].claim->value, 0);
        csv_field(fp, pcs[i].paper->value, 0);
        csv_field(fp, pcs[i].model_text, 0);
        csv_field(fp, verdict_name(pcs[i].verdict), 0);
        csv_field(fp, bases[pcs[i].basis_index], 1);
    }
}

int report_claims_read(const char *path, struct report_claims *rc, char *err, size_t errlen)
{
    memset(rc, 0, sizeof *rc);
    if (ini_doc_read(&rc->doc, path, err, errlen) != 0)
        return -1;
    size_t n = 0;
    for (size_t k = 0; k < rc->doc.n; k++)
        n += k == 0 || strcmp(rc->doc.entries[k].section, rc->doc.entries[k - 1].section);
    rc->claims = calloc(n ? n : 1, sizeof *rc->claims);
    if (!rc->claims)
        return err_set(err, errlen, "out of memory");
    for (size_t k = 0; k < rc->doc.n; k++) {
        if (k > 0 && !strcmp(rc->doc.entries[k].section, rc->doc.entries[k - 1].section))
            continue;
        if (!rc->doc.entries[k].section[0])
            return err_set(err, errlen, "%s:%d: a claim is a [section]", path,
                           rc->doc.entries[k].line);
        if (read_claim(&rc->doc, k, &rc->claims[rc->n++], err, errlen) != 0)
            return -1;
    }
    return 0;
}

void report_claims_free(struct report_claims *rc)
{
    ini_doc_free(&rc->doc);
    free(rc->claims);
    memset(rc, 0, sizeof *rc);
}

int report_claims_html(const struct report_block *b, const char *source_dir,
                       struct report_inputs *in, struct outset *os, struct report_buf *out,
                       struct report_err *e)
{
    const struct report_field *file = report_block_need(b, "file", e);
    if (!file)
        return -1;
    char path[4096], err[2048];
    snprintf(path, sizeof path, "%s%s%s", file->value[0] == '/' ? "" : source_dir,
             file->value[0] == '/' ? "" : "/", file->value);
    struct report_claims rc;
    struct sources src = {.in = in};
    int failed = report_claims_read(path, &rc, err, sizeof err);
    char *text = failed ? NULL : report_inputs_read(in, path, NULL, err, sizeof err);
    free(text);
    for (size_t i = 0; !failed && i < rc.n; i++)
        failed = evaluate(&rc.doc, &rc.claims[i], &src, err, sizeof err);
    const struct report_field *csv = report_block_get(b, "csv");
    FILE *fp = !failed && csv ? outset_fopen(os, csv->value, err, sizeof err) : NULL;
    if (!failed && csv && !fp)
        failed = -1;
    if (failed) {
        report_fail(e, file->line, "prv claims: %s", err);
    } else {
        if (fp)
            write_csv(fp, rc.claims, rc.n);
        report_buf_add(out, "<table class=\"claims\">\n<thead><tr><th class=\"num\">#</th>"
                            "<th>the paper says</th><th>paper</th><th>model</th>"
                            "<th>basis</th><th>verdict</th></tr></thead>\n<tbody>\n");
        for (size_t i = 0; i < rc.n; i++) {
            row_html(out, (int)i + 1, &rc.claims[i]);
            if (!failed && report_inputs_set_verdict(in, rc.claims[i].id,
                                                     verdict_name(rc.claims[i].verdict)) != 0) {
                report_fail(e, file->line, "prv claims: out of memory");
                failed = -1;
            }
        }
        report_buf_add(out, "</tbody>\n</table>\n");
        summary_html(out, rc.claims, rc.n);
    }
    for (size_t i = 0; i < src.n_studies; i++)
        studytab_free(&src.studies[i]);
    report_claims_free(&rc);
    return failed ? -1 : 0;
}
