/* flow_table.c — flow tables: growable points, the CSV form, the checks. */
#include "io/flow_table.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/textfile.h"
#include "util/error.h"
#include "util/text.h"

int flow_table_push(struct flow_table *ft, double t, double Q, int line)
{
    if (ft->n == ft->cap) {
        size_t cap = ft->cap ? 2 * ft->cap : 16;
        if (cap > SIZE_MAX / sizeof(double))
            return -1;
        double *nt = realloc(ft->t, cap * sizeof *nt);
        if (nt)
            ft->t = nt;
        double *nq = realloc(ft->Q, cap * sizeof *nq);
        if (nq)
            ft->Q = nq;
        int *nl = realloc(ft->line, cap * sizeof *nl);
        if (nl)
            ft->line = nl;
        if (!nt || !nq || !nl)
            return -1;
        ft->cap = cap;
    }
    ft->t[ft->n] = t;
    ft->Q[ft->n] = Q;
    ft->line[ft->n] = line;
    ft->n++;
    return 0;
}

void flow_table_free(struct flow_table *ft)
{
    free(ft->t);
    free(ft->Q);
    free(ft->line);
    memset(ft, 0, sizeof *ft);
}

int flow_table_check(const struct flow_table *ft, const struct param_def *q_def, size_t *bad,
                     char *msg, size_t msglen)
{
    for (size_t i = 0; i < ft->n; i++) {
        *bad = i;
        if (!(ft->t[i] >= 0.0))
            return err_set(msg, msglen, "time %.6g ms is before 0", ft->t[i] * UNITS_TO_MS);
        if (i > 0 && !(ft->t[i] > ft->t[i - 1]))
            return err_set(msg, msglen, "time %.6g ms is not after the point before it "
                           "(%.6g ms): times must increase", ft->t[i] * UNITS_TO_MS,
                           ft->t[i - 1] * UNITS_TO_MS);
        if (!param_in_range(q_def, ft->Q[i])) {
            char range[96];
            param_format_range(q_def, range, sizeof range);
            return err_set(msg, msglen, "flow %.6g L/min is out of range: expected %s "
                           "(the range of %s)", ft->Q[i] * UNITS_TO_LPM, range, q_def->name);
        }
    }
    return 0;
}

/* ---- The CSV form --------------------------------------------------------- */

/* "NAME [UNIT]" for the column NAME of KIND: the unit's SI factor, or 0. */
static double column_factor(char *field, const char *name, enum unit_kind kind)
{
    char *s = text_trim(field);
    size_t n = strlen(name);
    if (strncmp(s, name, n) != 0)
        return 0.0;
    s = text_trim(s + n);
    size_t len = strlen(s);
    if (len < 3 || s[0] != '[' || s[len - 1] != ']')
        return 0.0;
    s[len - 1] = '\0';
    return units_factor(kind, text_trim(s + 1));
}

/* Splits LINE at its one comma into two fields; 0 when it has not exactly one. */
static int two_fields(char *line, char **a, char **b)
{
    char *comma = strchr(line, ',');
    if (!comma || strchr(comma + 1, ','))
        return 0;
    *comma = '\0';
    *a = line;
    *b = comma + 1;
    return 1;
}

static int read_number(char *field, double *v)
{
    char *s = text_trim(field), *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno != ERANGE && isfinite(*v);
}

static int read_header(const char *path, int line_no, char *line, double *t_factor,
                       double *q_factor, char *err, size_t errlen)
{
    char copy[128];
    snprintf(copy, sizeof copy, "%s", line);
    char *a, *b;
    if (two_fields(line, &a, &b)) {
        *t_factor = column_factor(a, "t", UK_TIME);
        *q_factor = column_factor(b, "Q1", UK_FLOW);
        if (*t_factor > 0.0 && *q_factor > 0.0)
            return 0;
    }
    return err_set(err, errlen, "%s:%d: expected the header 't [UNIT],Q1 [UNIT]' with a time "
                   "and a flow unit, e.g. 't [s],Q1 [L/min]', got '%s'", path, line_no,
                   text_trim(copy));
}

static int read_row(const char *path, int line_no, char *line, double t_factor,
                    double q_factor, struct flow_table *ft, char *err, size_t errlen)
{
    char copy[128];
    snprintf(copy, sizeof copy, "%s", line);
    char *a, *b;
    double t, Q;
    if (!two_fields(line, &a, &b) || !read_number(a, &t) || !read_number(b, &Q))
        return err_set(err, errlen, "%s:%d: expected two numbers 'TIME,FLOW' in the header's "
                       "units, got '%s'", path, line_no, text_trim(copy));
    t *= t_factor;
    Q *= q_factor;
    if (!isfinite(t) || !isfinite(Q))
        return err_set(err, errlen, "%s:%d: '%s' is too large", path, line_no,
                       text_trim(copy));
    if (flow_table_push(ft, t, Q, line_no) != 0)
        return err_set(err, errlen, "%s: out of memory", path);
    return 0;
}

int flow_table_read_csv(const char *path, struct flow_table *ft, char *err, size_t errlen)
{
    struct textfile tf;
    if (textfile_open(&tf, path, err, errlen) != 0)
        return -1;
    double t_factor = 0.0, q_factor = 0.0;
    char *line;
    int rc;
    while ((rc = textfile_next(&tf, &line, err, errlen)) > 0) {
        if (!*text_trim(line))
            continue;
        rc = t_factor > 0.0 ? read_row(path, tf.line, line, t_factor, q_factor, ft, err, errlen)
                            : read_header(path, tf.line, line, &t_factor, &q_factor, err, errlen);
        if (rc != 0)
            break;
    }
    textfile_close(&tf);
    if (rc == 0 && t_factor == 0.0)
        rc = err_set(err, errlen, "%s: empty: expected the header 't [UNIT],Q1 [UNIT]' and "
                     "rows 'TIME,FLOW'", path);
    return rc;
}
