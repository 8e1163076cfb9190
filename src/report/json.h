/* json.h — prvsim's metrics JSON, read with jansson.
 *
 * Reads one JSON object (as written by `prv run`, src/io/results.c) into a
 * flat list of keys: nested objects become dotted paths ("solver.steps"),
 * an array's elements their indices ("provenance.files.0.sha256"). Values
 * are numbers, null (read as NaN), strings or booleans; a key given twice is
 * rejected, also as a dotted path ({"o": {"k": 1}, "o.k": 2}).
 * Keys keep the file's order. */
#ifndef PRV_REPORT_JSON_H
#define PRV_REPORT_JSON_H

#include <stddef.h>

enum report_json_type { RJ_NUMBER, RJ_NULL, RJ_STRING, RJ_BOOL };

struct report_json_entry {
    char *key;            /* dotted path */
    enum report_json_type type;
    double number;        /* RJ_NUMBER, RJ_BOOL (0/1); NaN for RJ_NULL */
    char *string;         /* RJ_STRING */
};

struct report_json {
    struct report_json_entry *entries;
    size_t n, cap;
};

/* Parses TEXT, read from SOURCE (a file name, or NULL). Returns 0, or -1
 * with "SOURCE:LINE:COLUMN: what was wrong" (jansson's line, column and
 * text) or, without a source, "line LINE, column COLUMN: ..." in err. */
int report_json_parse(const char *text, const char *source, struct report_json *j, char *err,
                      size_t errlen);
/* Reads and parses PATH; errors name the file. */
int report_json_load(const char *path, struct report_json *j, char *err, size_t errlen);
void report_json_free(struct report_json *j);

/* The entry for KEY, or NULL. */
const struct report_json_entry *report_json_find(const struct report_json *j, const char *key);

#endif
