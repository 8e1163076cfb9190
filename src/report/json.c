/* json.c — recursive-descent reader of a JSON object into dotted keys. */
#include "report/json.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/buf.h"

#define MAX_DEPTH 8

struct reader {
    const char *s, *p;
    struct report_json *j;
    char *err;
    size_t errlen;
};

static int line_of(const struct reader *r)
{
    int line = 1;
    for (const char *q = r->s; q < r->p; q++)
        line += *q == '\n';
    return line;
}

static int fail(struct reader *r, const char *what)
{
    snprintf(r->err, r->errlen, "line %d: %s", line_of(r), what);
    return -1;
}

static void skip_ws(struct reader *r)
{
    while (isspace((unsigned char)*r->p))
        r->p++;
}

static int add_entry(struct reader *r, const char *key, struct report_json_entry e)
{
    struct report_json *j = r->j;
    if (j->n == j->cap) {
        size_t cap = j->cap ? 2 * j->cap : 32;
        struct report_json_entry *v = realloc(j->entries, cap * sizeof *v);
        if (!v)
            return fail(r, "out of memory");
        j->entries = v;
        j->cap = cap;
    }
    e.key = malloc(strlen(key) + 1);
    if (!e.key)
        return fail(r, "out of memory");
    strcpy(e.key, key);
    j->entries[j->n++] = e;
    return 0;
}

/* A string: escapes are kept simple (\" \\ \/ \n \t; \u is taken as '?'). */
static int read_string(struct reader *r, struct report_buf *out)
{
    if (*r->p != '"')
        return fail(r, "expected a string");
    r->p++;
    while (*r->p && *r->p != '"') {
        char c = *r->p++;
        if (c == '\\') {
            char e = *r->p++;
            if (e == 'u') {
                for (int i = 0; i < 4 && isxdigit((unsigned char)*r->p); i++)
                    r->p++;
                c = '?';
            } else {
                c = e == 'n' ? '\n' : e == 't' ? '\t' : e;
            }
            if (!e)
                return fail(r, "unterminated string");
        }
        report_buf_addn(out, &c, 1);
    }
    if (*r->p != '"')
        return fail(r, "unterminated string");
    r->p++;
    return out->failed ? fail(r, "out of memory") : 0;
}

static int read_value(struct reader *r, const char *key, int depth);

static int read_object(struct reader *r, const char *prefix, int depth)
{
    if (depth > MAX_DEPTH)
        return fail(r, "objects nested too deeply");
    r->p++; /* '{' */
    skip_ws(r);
    if (*r->p == '}') {
        r->p++;
        return 0;
    }
    for (;;) {
        skip_ws(r);
        struct report_buf key;
        report_buf_init(&key);
        if (prefix[0])
            report_buf_printf(&key, "%s.", prefix);
        int rc = read_string(r, &key);
        if (rc == 0) {
            skip_ws(r);
            rc = *r->p == ':' ? (r->p++, read_value(r, key.s, depth)) : fail(r, "expected ':'");
        }
        report_buf_free(&key);
        if (rc != 0)
            return -1;
        skip_ws(r);
        if (*r->p == ',') {
            r->p++;
            continue;
        }
        if (*r->p == '}') {
            r->p++;
            return 0;
        }
        return fail(r, "expected ',' or '}'");
    }
}

static int read_literal(struct reader *r, const char *key)
{
    struct report_json_entry e = {NULL, RJ_NULL, NAN, NULL};
    if (!strncmp(r->p, "null", 4)) {
        r->p += 4;
    } else if (!strncmp(r->p, "true", 4)) {
        e.type = RJ_BOOL, e.number = 1, r->p += 4;
    } else if (!strncmp(r->p, "false", 5)) {
        e.type = RJ_BOOL, e.number = 0, r->p += 5;
    } else {
        char *end;
        errno = 0;
        e.number = strtod(r->p, &end);
        if (end == r->p || errno == ERANGE)
            return fail(r, "expected a number, a string, null, true, false or an object");
        e.type = RJ_NUMBER;
        r->p = end;
    }
    return add_entry(r, key, e);
}

static int read_value(struct reader *r, const char *key, int depth)
{
    skip_ws(r);
    if (*r->p == '{')
        return read_object(r, key, depth + 1);
    if (*r->p == '[')
        return fail(r, "arrays are not part of the metrics format");
    if (*r->p == '"') {
        struct report_buf s;
        report_buf_init(&s);
        if (read_string(r, &s) != 0) {
            report_buf_free(&s);
            return -1;
        }
        struct report_json_entry e = {NULL, RJ_STRING, NAN, report_buf_take(&s)};
        if (!e.string)
            return fail(r, "out of memory");
        if (add_entry(r, key, e) != 0) {
            free(e.string);
            return -1;
        }
        return 0;
    }
    return read_literal(r, key);
}

int report_json_parse(const char *text, struct report_json *j, char *err, size_t errlen)
{
    memset(j, 0, sizeof *j);
    struct reader r = {text, text, j, err, errlen};
    skip_ws(&r);
    int rc = *r.p == '{' ? read_object(&r, "", 0) : fail(&r, "expected '{'");
    if (rc == 0) {
        skip_ws(&r);
        if (*r.p)
            rc = fail(&r, "text after the object");
    }
    if (rc != 0)
        report_json_free(j);
    return rc;
}

int report_json_load(const char *path, struct report_json *j, char *err, size_t errlen)
{
    memset(j, 0, sizeof *j);
    char *text = report_read_file(path, NULL);
    if (!text) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    char msg[256];
    int rc = report_json_parse(text, j, msg, sizeof msg);
    if (rc != 0)
        snprintf(err, errlen, "%s: %s", path, msg);
    free(text);
    return rc;
}

void report_json_free(struct report_json *j)
{
    for (size_t i = 0; i < j->n; i++) {
        free(j->entries[i].key);
        free(j->entries[i].string);
    }
    free(j->entries);
    memset(j, 0, sizeof *j);
}

const struct report_json_entry *report_json_find(const struct report_json *j, const char *key)
{
    for (size_t i = 0; i < j->n; i++)
        if (!strcmp(j->entries[i].key, key))
            return &j->entries[i];
    return NULL;
}
