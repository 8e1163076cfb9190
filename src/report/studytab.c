/* studytab.c — reading a study's table for the report. */
#include "report/studytab.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/error.h"

/* The next field of a CSV line at *p: quoted ("" for a quote) or not. A
 * field ends with its line, as count_fields counts them (io/study_table.c
 * writes a line break inside a field as a blank), so it is allocated for
 * the rest of the line, not of the file. */
static char *next_field(const char **p)
{
    const char *s = *p;
    size_t cap = strcspn(s, "\n") + 1, n = 0;
    char *out = malloc(cap);
    if (!out)
        return NULL;
    if (*s == '"') {
        for (s++; *s && *s != '\n' && !(*s == '"' && s[1] != '"'); s++) {
            if (*s == '"')
                s++;
            out[n++] = *s;
        }
        if (*s == '"')
            s++;
    } else {
        while (*s && *s != ',' && *s != '\n' && *s != '\r')
            out[n++] = *s++;
    }
    out[n] = '\0';
    if (*s == ',')
        s++;
    *p = s;
    return out;
}

static int count_fields(const char *line)
{
    int n = 1, quoted = 0;
    for (const char *p = line; *p && *p != '\n'; p++) {
        if (*p == '"')
            quoted = !quoted;
        else if (*p == ',' && !quoted)
            n++;
    }
    return n;
}

static int parse_header(const char *text, struct studytab *st, char *err, size_t errlen)
{
    st->n_cols = (size_t)count_fields(text);
    st->cols = calloc(st->n_cols, sizeof *st->cols);
    if (!st->cols)
        return err_set(err, errlen, "out of memory");
    const char *p = text;
    for (size_t c = 0; c < st->n_cols; c++)
        if (!(st->cols[c] = next_field(&p)))
            return err_set(err, errlen, "out of memory");
    if (st->n_cols < 2 || strcmp(st->cols[0], "run") || strcmp(st->cols[st->n_cols - 1], "status"))
        return err_set(err, errlen, "%s.study.csv: not a study table (run ... status)",
                       st->name);
    return 0;
}

int studytab_parse(const char *text, const char *name, struct studytab *st, char *err,
                   size_t errlen)
{
    memset(st, 0, sizeof *st);
    st->name = strdup(name);
    if (!st->name || parse_header(text, st, err, errlen) != 0)
        return -1;
    size_t lines = 0;
    for (const char *p = strchr(text, '\n'); p && p[1]; p = strchr(p + 1, '\n'))
        lines++;
    st->cells = malloc((lines ? lines : 1) * st->n_cols * sizeof *st->cells);
    st->status = calloc(lines ? lines : 1, sizeof *st->status);
    st->words = calloc((lines ? lines : 1) * st->n_cols, sizeof *st->words);
    if (!st->cells || !st->status || !st->words)
        return err_set(err, errlen, "out of memory");
    for (const char *p = strchr(text, '\n'); p && p[1]; p = strchr(p, '\n')) {
        p++;
        if (count_fields(p) != (int)st->n_cols)
            return err_set(err, errlen, "%s.study.csv: row %zu has not %zu fields", name,
                           st->n_rows + 1, st->n_cols);
        double *row = &st->cells[st->n_rows * st->n_cols];
        for (size_t c = 0; c < st->n_cols; c++) {
            char *f = next_field(&p);
            if (!f)
                return err_set(err, errlen, "out of memory");
            char *end = f;
            row[c] = c + 1 < st->n_cols && *f ? strtod(f, &end) : NAN;
            if (c + 1 == st->n_cols)
                st->status[st->n_rows] = f;
            else if (*f && *end != '\0')
                st->words[st->n_rows * st->n_cols + c] = f; /* a choice: its word */
            else
                free(f);
        }
        st->n_rows++;
    }
    return 0;
}

void studytab_free(struct studytab *st)
{
    for (size_t c = 0; st->cols && c < st->n_cols; c++)
        free(st->cols[c]);
    for (size_t r = 0; st->status && r < st->n_rows; r++)
        free(st->status[r]);
    for (size_t k = 0; st->words && k < st->n_rows * st->n_cols; k++)
        free(st->words[k]);
    free(st->words);
    free(st->cols);
    free(st->cells);
    free(st->status);
    free(st->name);
    memset(st, 0, sizeof *st);
}

int studytab_col(const struct studytab *st, const char *key)
{
    size_t n = strlen(key);
    for (size_t c = 0; c < st->n_cols; c++)
        if (!strncmp(st->cols[c], key, n) && (st->cols[c][n] == '\0' || st->cols[c][n] == ' '))
            return (int)c;
    return -1;
}

int studytab_row_has(const struct studytab *st, size_t r, int c, double v)
{
    double cell = st->cells[r * st->n_cols + (size_t)c];
    return fabs(cell - v) <= 1e-9 * fmax(fabs(v), 1.0);
}

int studytab_row_is(const struct studytab *st, size_t r, int c, const char *word)
{
    const char *cell = st->words[r * st->n_cols + (size_t)c];
    return cell && !strcmp(cell, word);
}

void studytab_col_unit(const struct studytab *st, int c, char *unit, size_t unitlen)
{
    const char *open = strchr(st->cols[c], '[');
    const char *close = open ? strchr(open, ']') : NULL;
    if (open && close)
        snprintf(unit, unitlen, "%.*s", (int)(close - open - 1), open + 1);
    else
        snprintf(unit, unitlen, "%s", "");
}
