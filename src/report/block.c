/* block.c — parsing of directive bodies. */
#include "report/block.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void report_fail(struct report_err *e, int line, const char *fmt, ...)
{
    e->line = line;
    va_list ap;
    va_start(ap, fmt);
    err_vset(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
}

char *report_trim(char *text)
{
    while (isspace((unsigned char)*text))
        text++;
    size_t n = strlen(text);
    while (n > 0 && isspace((unsigned char)text[n - 1]))
        text[--n] = '\0';
    return text;
}

static int allowed_key(const char *allowed, const char *key)
{
    size_t len = strlen(key);
    for (const char *p = allowed; *p;) {
        const char *bar = strchr(p, '|');
        size_t n = bar ? (size_t)(bar - p) : strlen(p);
        if (n == len && !strncmp(p, key, n))
            return 1;
        if (!bar)
            break;
        p = bar + 1;
    }
    return 0;
}

/* Appends " TEXT" to the last field's value. */
static int continue_field(struct report_block *b, const char *text, int line,
                          struct report_err *e)
{
    if (b->n_fields == 0) {
        report_fail(e, line, "prv %s: a continuation line needs a 'key: value' line before it",
                    b->type);
        return -1;
    }
    struct report_field *f = &b->fields[b->n_fields - 1];
    char *v = realloc(f->value, strlen(f->value) + strlen(text) + 2);
    if (!v) {
        report_fail(e, line, "out of memory");
        return -1;
    }
    strcat(strcat(v, " "), text);
    f->value = v;
    return 0;
}

static int add_row(struct report_block *b, const char *text, int line, struct report_err *e)
{
    if (b->n_rows == REPORT_BLOCK_ROWS) {
        report_fail(e, line, "prv %s: more than %d rows", b->type, REPORT_BLOCK_ROWS);
        return -1;
    }
    b->rows[b->n_rows] = strdup(text);
    if (!b->rows[b->n_rows]) {
        report_fail(e, line, "out of memory");
        return -1;
    }
    b->row_lines[b->n_rows++] = line;
    return 0;
}

static int add_field(struct report_block *b, char *text, int line, const char *allowed,
                     struct report_err *e)
{
    char *colon = strchr(text, ':');
    if (!colon) {
        report_fail(e, line, "prv %s: expected 'key: value', got '%s'", b->type, text);
        return -1;
    }
    *colon = '\0';
    char *key = report_trim(text), *value = report_trim(colon + 1);
    if (!allowed_key(allowed, key) || strlen(key) >= sizeof b->fields[0].key) {
        report_fail(e, line, "prv %s: unknown field '%s' (expected %s)", b->type, key, allowed);
        return -1;
    }
    if (report_block_get(b, key)) {
        report_fail(e, line, "prv %s: field '%s' given twice", b->type, key);
        return -1;
    }
    if (b->n_fields == REPORT_BLOCK_FIELDS) {
        report_fail(e, line, "prv %s: too many fields", b->type);
        return -1;
    }
    struct report_field *f = &b->fields[b->n_fields++];
    snprintf(f->key, sizeof f->key, "%s", key);
    f->value = strdup(value);
    f->line = line;
    return f->value ? 0 : (report_fail(e, line, "out of memory"), -1);
}

static int parse_line(struct report_block *b, char *raw, int line, const char *allowed,
                      int takes_rows, struct report_err *e)
{
    int indented = isspace((unsigned char)raw[0]);
    char *text = report_trim(raw);
    if (!*text)
        return 0;
    if (takes_rows && strchr(text, '|'))
        return add_row(b, text, line, e);
    if (indented)
        return continue_field(b, text, line, e);
    return add_field(b, text, line, allowed, e);
}

int report_block_parse(struct report_block *b, const char *type, const char *body,
                       int fence_line, const char *allowed, int takes_rows,
                       struct report_err *e)
{
    memset(b, 0, sizeof *b);
    snprintf(b->type, sizeof b->type, "%s", type);
    b->line = fence_line;
    char *copy = strdup(body ? body : "");
    if (!copy) {
        report_fail(e, fence_line, "out of memory");
        return -1;
    }
    int line = fence_line + 1, rc = 0;
    for (char *p = copy; rc == 0 && p && *p; line++) {
        char *nl = strchr(p, '\n');
        if (nl)
            *nl = '\0';
        rc = parse_line(b, p, line, allowed, takes_rows, e);
        p = nl ? nl + 1 : NULL;
    }
    free(copy);
    return rc;
}

void report_block_free(struct report_block *b)
{
    for (int i = 0; i < b->n_fields; i++)
        free(b->fields[i].value);
    for (int i = 0; i < b->n_rows; i++)
        free(b->rows[i]);
    memset(b, 0, sizeof *b);
}

const struct report_field *report_block_get(const struct report_block *b, const char *key)
{
    for (int i = 0; i < b->n_fields; i++)
        if (!strcmp(b->fields[i].key, key))
            return &b->fields[i];
    return NULL;
}

const struct report_field *report_block_need(const struct report_block *b, const char *key,
                                             struct report_err *e)
{
    const struct report_field *f = report_block_get(b, key);
    if (!f || !f->value[0])
        report_fail(e, b->line, "prv %s: missing field '%s:'", b->type, key);
    return f && f->value[0] ? f : NULL;
}

int report_split_list(const char *text, char *store, char *items[REPORT_LIST_MAX])
{
    strcpy(store, text);
    int n = 0;
    for (char *p = store;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        char *item = report_trim(p);
        if (!*item || n == REPORT_LIST_MAX)
            return -1;
        items[n++] = item;
        if (!comma)
            return n;
        p = comma + 1;
    }
}
