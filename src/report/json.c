/* json.c — a metrics JSON object, parsed by jansson, flattened into dotted
 * keys in the file's order (jansson keeps the order of an object's keys). */
#include "report/json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "report/buf.h"
#include "util/error.h"

static int add_entry(struct report_json *j, const char *key, struct report_json_entry e)
{
    if (j->n == j->cap) {
        size_t cap = j->cap ? 2 * j->cap : 32;
        struct report_json_entry *v = realloc(j->entries, cap * sizeof *v);
        if (!v)
            return -1;
        j->entries = v;
        j->cap = cap;
    }
    e.key = strdup(key);
    if (!e.key)
        return -1;
    j->entries[j->n++] = e;
    return 0;
}

/* One value that is not an object as the entry KEY. */
static int add_value(struct report_json *j, const char *key, const json_t *v, char *err,
                     size_t errlen)
{
    struct report_json_entry e = {NULL, RJ_NULL, NAN, NULL};
    switch (json_typeof(v)) {
    case JSON_NULL:
        break;
    case JSON_TRUE:
    case JSON_FALSE:
        e.type = RJ_BOOL;
        e.number = json_is_true(v);
        break;
    case JSON_INTEGER:
    case JSON_REAL:
        e.type = RJ_NUMBER;
        e.number = json_number_value(v);
        break;
    case JSON_STRING:
        e.type = RJ_STRING;
        if (!(e.string = strdup(json_string_value(v))))
            return err_set(err, errlen, "out of memory");
        break;
    default:
        return err_set(err, errlen, "'%s': not a JSON value", key);
    }
    if (add_entry(j, key, e) != 0) {
        free(e.string);
        return err_set(err, errlen, "out of memory");
    }
    return 0;
}

static int flatten(struct report_json *j, const char *prefix, json_t *v, char *err,
                   size_t errlen);

/* Member NAME of a container under PREFIX as "PREFIX.NAME". */
static int flatten_member(struct report_json *j, const char *prefix, const char *name,
                          json_t *v, char *err, size_t errlen)
{
    struct report_buf key;
    report_buf_init(&key);
    report_buf_printf(&key, "%s%s%s", prefix, prefix[0] ? "." : "", name);
    int rc = key.failed ? err_set(err, errlen, "out of memory") : flatten(j, key.s, v, err, errlen);
    report_buf_free(&key);
    return rc;
}

/* V under KEY ("" at the top): an object's members as "KEY.NAME", an array's
 * elements as "KEY.0", "KEY.1", ... (the provenance's files), recursively. */
static int flatten(struct report_json *j, const char *key, json_t *v, char *err, size_t errlen)
{
    if (json_is_object(v)) {
        const char *name;
        json_t *m;
        json_object_foreach(v, name, m)
            if (flatten_member(j, key, name, m, err, errlen) != 0)
                return -1;
        return 0;
    }
    if (json_is_array(v)) {
        size_t i;
        json_t *m;
        json_array_foreach(v, i, m) {
            char name[32];
            snprintf(name, sizeof name, "%zu", i);
            if (flatten_member(j, key, name, m, err, errlen) != 0)
                return -1;
        }
        return 0;
    }
    return add_value(j, key, v, err, errlen);
}

static int by_key(const void *a, const void *b)
{
    return strcmp((*(const struct report_json_entry *const *)a)->key,
                  (*(const struct report_json_entry *const *)b)->key);
}

/* jansson refuses a key twice in one object, but two members can still
 * flatten to one dotted key ({"o": {"k": 1}, "o.k": 2}, {"a": [1], "a.0": 2},
 * or an object named "" whose members land beside it): refused too, as a
 * key given twice. */
static int check_unique(const struct report_json *j, char *err, size_t errlen)
{
    const struct report_json_entry **v = malloc((j->n ? j->n : 1) * sizeof *v);
    if (!v)
        return err_set(err, errlen, "out of memory");
    for (size_t i = 0; i < j->n; i++)
        v[i] = &j->entries[i];
    qsort(v, j->n, sizeof *v, by_key);
    int rc = 0;
    for (size_t i = 1; i < j->n && rc == 0; i++)
        if (!strcmp(v[i - 1]->key, v[i]->key))
            rc = err_set(err, errlen, "'%s' is given twice (a nested key reads as 'OUTER.KEY', "
                         "an array's element as 'ARRAY.N')", v[i]->key);
    free(v);
    return rc;
}

int report_json_parse(const char *text, const char *source, struct report_json *j, char *err,
                      size_t errlen)
{
    memset(j, 0, sizeof *j);
    json_error_t je;
    json_t *root = json_loads(text, JSON_REJECT_DUPLICATES, &je);
    if (!root) {
        if (source)
            return err_set(err, errlen, "%s:%d:%d: %s", source, je.line, je.column, je.text);
        return err_set(err, errlen, "line %d, column %d: %s", je.line, je.column, je.text);
    }
    int rc = json_is_object(root)
                 ? flatten(j, "", root, err, errlen)
                 : err_set(err, errlen, "expected an object {...} of metrics");
    if (rc == 0)
        rc = check_unique(j, err, errlen);
    if (rc != 0 && source)
        err_prefix(err, errlen, "%s: ", source);
    json_decref(root);
    if (rc != 0)
        report_json_free(j);
    return rc;
}

int report_json_load(const char *path, struct report_json *j, char *err, size_t errlen)
{
    memset(j, 0, sizeof *j);
    char *text = report_read_file(path, NULL, err, errlen);
    if (!text)
        return -1;
    int rc = report_json_parse(text, path, j, err, errlen);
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
