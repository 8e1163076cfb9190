/* figdiff_csv.c — CSV against CSV, cell by cell with column tolerances
 * (figdiff_csv in figdiff.h). */
#include "figdiff/figdiff.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figdiff/figdiff_util.h"

/* ---- reading ----------------------------------------------------------------- */

struct csv {
    char *buf;
    char **cell;
    size_t ncell, capcell;
    size_t *start;  /* nrow + 1 entries: row r is cell[start[r] .. start[r+1]) */
    size_t *line;   /* first line of row r */
    size_t nrow, caprow;
};

static void csv_free(struct csv *c)
{
    free(c->buf);
    free(c->cell);
    free(c->start);
    free(c->line);
    memset(c, 0, sizeof *c);
}

static int csv_push_row(struct csv *c, size_t line)
{
    size_t cap = c->caprow;
    void *s = c->start, *l = c->line;
    if (figdiff_grow(&s, &cap, c->nrow + 2, sizeof(size_t)) != 0)
        return -1;
    c->start = s;
    cap = c->caprow;
    if (figdiff_grow(&l, &cap, c->nrow + 2, sizeof(size_t)) != 0)
        return -1;
    c->line = l;
    c->caprow = cap;
    c->start[c->nrow] = c->ncell;
    c->line[c->nrow] = line;
    c->nrow++;
    return 0;
}

static int csv_push_cell(struct csv *c, char *s)
{
    void *p = c->cell;
    if (figdiff_grow(&p, &c->capcell, c->ncell + 1, sizeof(char *)) != 0)
        return -1;
    c->cell = p;
    c->cell[c->ncell++] = s;
    return 0;
}

/* One field at *pp, unquoted in place. *delim is ',' or '\n' (also at the end). */
static int csv_field(char **pp, char *end, char **field, char *delim, size_t *newlines)
{
    char *p = *pp, *w = p, *f = p;
    if (p < end && *p == '"') {
        p++;
        for (;;) {
            if (p >= end)
                return -1;
            if (*p == '"') {
                if (p + 1 < end && p[1] == '"') {
                    *w++ = '"';
                    p += 2;
                    continue;
                }
                p++;
                break;
            }
            if (*p == '\n')
                (*newlines)++;
            *w++ = *p++;
        }
        while (p < end && *p != ',' && *p != '\n') {
            if (*p != '\r')
                *w++ = *p;
            p++;
        }
    } else {
        while (p < end && *p != ',' && *p != '\n')
            p++;
        w = p;
        if (w > f && w[-1] == '\r')
            w--;
    }
    *delim = p < end ? *p : '\n';
    *w = '\0'; /* w <= p, and buf has a byte past end */
    *field = f;
    *pp = p < end ? p + 1 : p;
    return 0;
}

/* The fields of the row at *pp; *line is advanced past the row, or, at an
 * unterminated quote, to the line of the field that opens it. Returns 0,
 * -1 out of memory, or 1 for an unterminated quote. */
static int csv_row(struct csv *c, char **pp, char *end, size_t *line)
{
    for (;;) {
        char *f;
        char delim;
        size_t nl = 0;
        if (csv_field(pp, end, &f, &delim, &nl) != 0)
            return 1;
        if (csv_push_cell(c, f) != 0)
            return -1;
        *line += nl;
        if (delim == '\n') {
            (*line)++;
            return 0;
        }
    }
}

/* Parses c->buf (len bytes, NUL after). Returns 0, -1 out of memory, or the
 * line (> 0) of an unterminated quote. */
static long csv_parse(struct csv *c, size_t len)
{
    char *p = c->buf, *end = c->buf + len;
    size_t line = 1;
    while (p < end) {
        if (*p == '\n') {
            p++;
            line++;
            continue;
        }
        if (*p == '\r' && (p + 1 == end || p[1] == '\n')) {
            p++;
            continue;
        }
        if (csv_push_row(c, line) != 0)
            return -1;
        int rc = csv_row(c, &p, end, &line);
        if (rc != 0)
            return rc < 0 ? -1 : (long)line;
    }
    c->start[c->nrow] = c->ncell; /* csv_push_row left room */
    return 0;
}

static size_t csv_width(const struct csv *c, size_t r)
{
    return c->start[r + 1] - c->start[r];
}

static const char *csv_at(const struct csv *c, size_t r, size_t j)
{
    return c->cell[c->start[r] + j];
}

/* Loads PATH into C; on failure fills msg and returns the status. */
static enum figdiff_status csv_load(struct csv *c, const char *path, const char *what,
                                    char *msg, size_t msgsize)
{
    size_t len;
    memset(c, 0, sizeof *c);
    if (figdiff_read_all(path, &c->buf, &len) != 0) {
        snprintf(msg, msgsize, "cannot read %s %s: %s", what, path, strerror(errno));
        return FIGDIFF_ERROR;
    }
    /* room for the row sentinel even when the file is empty */
    if (csv_push_row(c, 0) != 0) {
        snprintf(msg, msgsize, "out of memory reading %s", path);
        return FIGDIFF_ERROR;
    }
    c->nrow = 0;
    long r = csv_parse(c, len);
    if (r < 0) {
        snprintf(msg, msgsize, "out of memory reading %s", path);
        return FIGDIFF_ERROR;
    }
    if (r > 0) {
        snprintf(msg, msgsize, "cannot parse %s %s: unterminated quote from line %ld",
                 what, path, r);
        return FIGDIFF_FAIL;
    }
    if (c->nrow == 0) {
        snprintf(msg, msgsize, "%s %s has no header line", what, path);
        return FIGDIFF_FAIL;
    }
    return FIGDIFF_PASS;
}

/* ---- comparing --------------------------------------------------------------- */

/* A cell for a message: at most 40 characters. */
static void cell_text(char *buf, size_t size, const char *s)
{
    size_t n = strlen(s);
    if (n > 40)
        snprintf(buf, size, "\"%.37s...\"", s);
    else
        snprintf(buf, size, "\"%s\"", s);
}

void figdiff_csv_result_free(struct figdiff_csv_result *res)
{
    if (res->columns)
        for (size_t j = 0; j < res->ncols; j++)
            free(res->columns[j]);
    free(res->columns);
    free(res->max_diff);
    res->columns = NULL;
    res->max_diff = NULL;
    res->ncols = 0;
}

static enum figdiff_status out_of_memory(struct figdiff_csv_result *res)
{
    snprintf(res->message, sizeof res->message, "out of memory");
    return FIGDIFF_ERROR;
}

/* The row counts, the reference's column names and each column's atol
 * (*atol, the caller frees it also after a failure). */
static enum figdiff_status take_columns(struct figdiff_csv_result *res, const struct csv *ref,
                                        const struct csv *new, const struct figdiff_options *opt,
                                        double **atol)
{
    res->ref_rows = ref->nrow - 1;
    res->new_rows = new->nrow - 1;
    res->ncols = csv_width(ref, 0);
    size_t n = res->ncols ? res->ncols : 1;
    res->columns = calloc(n, sizeof *res->columns);
    res->max_diff = calloc(n, sizeof *res->max_diff);
    *atol = calloc(n, sizeof **atol);
    if (!res->columns || !res->max_diff || !*atol)
        return out_of_memory(res);
    for (size_t j = 0; j < res->ncols; j++) {
        res->columns[j] = strdup(csv_at(ref, 0, j));
        if (!res->columns[j])
            return out_of_memory(res);
        (*atol)[j] = opt->atol_for ? opt->atol_for(res->columns[j], opt->atol_ctx) : 0.0;
    }
    return FIGDIFF_PASS;
}

static enum figdiff_status compare_header(struct figdiff_csv_result *res, const struct csv *ref,
                                          const struct csv *new)
{
    if (csv_width(new, 0) != res->ncols) {
        snprintf(res->message, sizeof res->message,
                 "header differs: %zu columns in the reference, %zu in the result",
                 res->ncols, csv_width(new, 0));
        return FIGDIFF_FAIL;
    }
    for (size_t j = 0; j < res->ncols; j++) {
        if (strcmp(csv_at(ref, 0, j), csv_at(new, 0, j)) != 0) {
            char ta[64], tb[64];
            cell_text(ta, sizeof ta, csv_at(ref, 0, j));
            cell_text(tb, sizeof tb, csv_at(new, 0, j));
            snprintf(res->message, sizeof res->message,
                     "header differs: column %zu is %s in the reference, %s in the result",
                     j + 1, ta, tb);
            return FIGDIFF_FAIL;
        }
    }
    return FIGDIFF_PASS;
}

/* The data rows of two CSVs with the same header, and what differs. */
struct cell_compare {
    const struct csv *ref, *new;
    const double *atol;         /* per column */
    double rtol;
    struct figdiff_csv_result *res;
    char first[512];            /* the first offending cell, in words */
};

/* 1 when the cells differ: numbers beyond the column's tolerance, or other
 * text. Numbers set *d = |ref - new| and *tol and widen the column's
 * max_diff. */
static int cell_differs(struct cell_compare *cc, size_t j, const char *sa, const char *sb,
                        double *d, double *tol)
{
    double va, vb;
    if (!figdiff_parse_number(sa, &va) || !figdiff_parse_number(sb, &vb))
        return strcmp(sa, sb) != 0;
    if (va == vb || (isnan(va) && isnan(vb)))
        *d = 0.0;
    else
        *d = fabs(va - vb);
    if (isnan(*d))
        *d = INFINITY;
    *tol = cc->atol[j] + cc->rtol * fabs(va); /* va: the reference */
    if (*d > cc->res->max_diff[j])
        cc->res->max_diff[j] = *d;
    return !(*d <= *tol);
}

static void note_first_cell(struct cell_compare *cc, size_t r, size_t j, const char *sa,
                            const char *sb, double d, double tol)
{
    struct figdiff_csv_result *res = cc->res;
    char ta[64], tb[64];
    res->first_row = r;
    res->first_line = cc->ref->line[r];
    res->first_col = j;
    res->first_diff = d;
    res->first_tol = tol;
    cell_text(ta, sizeof ta, sa);
    cell_text(tb, sizeof tb, sb);
    snprintf(cc->first, sizeof cc->first, "row %zu (line %zu), column \"%s\": reference %s, "
             "result %s", r, res->first_line, res->columns[j], ta, tb);
    if (!isnan(d))
        figdiff_appendf(cc->first, sizeof cc->first, ", |diff| %.6g > tolerance %.6g", d, tol);
}

static void compare_cell(struct cell_compare *cc, size_t r, size_t j)
{
    const char *sa = csv_at(cc->ref, r, j), *sb = csv_at(cc->new, r, j);
    double d = NAN, tol = NAN;
    if (!cell_differs(cc, j, sa, sb, &d, &tol))
        return;
    cc->res->bad_cells++;
    if (!cc->res->first_row)
        note_first_cell(cc, r, j, sa, sb, d, tol);
}

static void compare_row(struct cell_compare *cc, size_t r)
{
    struct figdiff_csv_result *res = cc->res;
    size_t wa = csv_width(cc->ref, r), wb = csv_width(cc->new, r);
    if (wa != res->ncols || wb != res->ncols) {
        res->bad_cells++;
        if (!res->first_row) {
            res->first_row = r;
            res->first_line = cc->ref->line[r];
            res->first_col = 0;
            snprintf(cc->first, sizeof cc->first,
                     "row %zu (line %zu) has %zu fields in the reference, %zu in the result, "
                     "the header %zu", r, res->first_line, wa, wb, res->ncols);
        }
    }
    size_t w = wa < wb ? wa : wb;
    if (w > res->ncols)
        w = res->ncols;
    for (size_t j = 0; j < w; j++)
        compare_cell(cc, r, j);
}

/* The message of a comparison that got to the cells: what differs, then the
 * largest difference of every column that has one. */
static void summarize(struct figdiff_csv_result *res, const char *first, size_t nrows)
{
    char *msg = res->message;
    size_t size = sizeof res->message;
    msg[0] = '\0';
    if (res->ref_rows != res->new_rows)
        figdiff_appendf(msg, size, "%zu data rows in the reference, %zu in the result; ",
                        res->ref_rows, res->new_rows);
    if (res->first_row)
        figdiff_appendf(msg, size, "%zu cell%s differ%s, first at %s; ", res->bad_cells,
                        res->bad_cells == 1 ? "" : "s", res->bad_cells == 1 ? "s" : "", first);
    else
        figdiff_appendf(msg, size, "%zu rows, %zu columns, ", nrows - 1, res->ncols);
    int any = 0;
    for (size_t j = 0; j < res->ncols; j++) {
        if (res->max_diff[j] > 0) {
            figdiff_appendf(msg, size, "%s\"%s\" %.3g", any ? ", " : "max |diff|: ",
                            res->columns[j], res->max_diff[j]);
            any = 1;
        }
    }
    if (!any)
        figdiff_appendf(msg, size, "numbers equal");
}

static enum figdiff_status compare_cells(struct figdiff_csv_result *res, const struct csv *ref,
                                         const struct csv *new, const double *atol, double rtol)
{
    struct cell_compare cc = {ref, new, atol, rtol, res, ""};
    size_t nrows = ref->nrow < new->nrow ? ref->nrow : new->nrow;
    for (size_t r = 1; r < nrows; r++)
        compare_row(&cc, r);
    summarize(res, cc.first, nrows);
    return (res->bad_cells || res->ref_rows != res->new_rows) ? FIGDIFF_FAIL : FIGDIFF_PASS;
}

enum figdiff_status figdiff_csv(const char *ref_csv, const char *new_csv,
                                const struct figdiff_options *opt,
                                struct figdiff_csv_result *res)
{
    struct figdiff_options defaults;
    struct csv ref, new;
    double *atol = NULL;

    opt = figdiff_options_or(opt, &defaults);
    memset(res, 0, sizeof *res);
    res->first_diff = res->first_tol = NAN;
    memset(&new, 0, sizeof new);
    res->status = csv_load(&ref, ref_csv, "reference", res->message, sizeof res->message);
    if (res->status == FIGDIFF_PASS)
        res->status = csv_load(&new, new_csv, "result", res->message, sizeof res->message);
    if (res->status == FIGDIFF_PASS)
        res->status = take_columns(res, &ref, &new, opt, &atol);
    if (res->status == FIGDIFF_PASS)
        res->status = compare_header(res, &ref, &new);
    if (res->status == FIGDIFF_PASS)
        res->status = compare_cells(res, &ref, &new, atol, opt->rtol);
    free(atol);
    csv_free(&ref);
    csv_free(&new);
    return res->status;
}
