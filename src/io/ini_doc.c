/* ini_doc.c — physical lines in, short lines to inih, entries out.
 *
 * The reader hands inih exactly one line per physical line: a comment, a
 * blank line or a line already joined to the value above becomes an empty
 * line, so inih's own line count (its syntax-error line) is the file's. */
#include "io/ini_doc.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "io/textfile.h"

#define REF_MARK '\x01'   /* control characters never reach us from a file */
#define INLINE_NAME_MAX 40 /* longer keys and sections go by reference: inih
                              keeps 50 bytes of a section name */

/* A value being joined from its lines. */
struct joined {
    char *text;
    size_t len, cap;
    struct ini_part *parts;
    size_t n_parts, cap_parts;
};

struct reader {
    struct ini_doc *doc;
    struct textfile tf;
    char *err;
    size_t errlen;
    int failed;          /* our own error is in err */
    int error_line;      /* and names this line */
    int blank_lines;     /* lines read ahead for a value, still owed to inih */
    const char *section; /* the current section, interned */
    const char *key;     /* the key line handed over last, interned */
    struct joined value; /* and its value */
    int value_line;
    int first_bad_line;  /* first line with no '=' or ':' (inih's error) */
    int first_bad_indented;
};

/* ---- Storage ---------------------------------------------------------------- */

static int grow(void **items, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap : 16;
    while (n < need) {
        if (n > SIZE_MAX / 2 / size)
            return -1;
        n *= 2;
    }
    void *p = realloc(*items, n * size);
    if (!p)
        return -1;
    *items = p;
    *cap = n;
    return 0;
}

/* Keeps OWNED (malloc'd) in the doc; returns its index, or -1. */
static long keep_text(struct ini_doc *doc, char *owned)
{
    if (!owned || grow((void **)&doc->texts, &doc->cap_texts, doc->n_texts + 1,
                       sizeof *doc->texts) != 0) {
        free(owned);
        return -1;
    }
    doc->texts[doc->n_texts] = owned;
    return (long)doc->n_texts++;
}

static int append(struct joined *j, const char *s, int line)
{
    size_t n = strlen(s);
    if (grow((void **)&j->parts, &j->cap_parts, j->n_parts + 1, sizeof *j->parts) != 0 ||
        grow((void **)&j->text, &j->cap, j->len + n + 2, 1) != 0)
        return -1;
    if (j->n_parts) /* one blank between a line and its continuation */
        j->text[j->len++] = ' ';
    j->parts[j->n_parts++] = (struct ini_part){j->len, line};
    memcpy(j->text + j->len, s, n + 1);
    j->len += n;
    return 0;
}

/* ---- Lines ------------------------------------------------------------------ */

static int is_blank(char c)
{
    return c == ' ' || c == '\t';
}

static void trim_end(char *s)
{
    size_t n = strlen(s);
    while (n && is_blank(s[n - 1]))
        s[--n] = '\0';
}

/* Cuts LINE at its comment, drops the blanks around what is left, and
 * returns it ("" for a blank or comment line). */
static char *strip(char *line)
{
    char *s = line;
    while (is_blank(*s))
        s++;
    if (*s == ';' || *s == '#')
        *s = '\0';
    for (char *p = s; *p; p++)
        if (*p == ';' && p > s && is_blank(p[-1])) {
            *p = '\0';
            break;
        }
    trim_end(s);
    return s;
}

/* A section header or "name =": what a continuation line must not be. */
static const char *starts_entry(const char *s)
{
    if (*s == '[')
        return "section";
    if (!isalpha((unsigned char)*s) && *s != '_')
        return NULL;
    while (isalnum((unsigned char)*s) || *s == '_' || *s == '.')
        s++;
    while (is_blank(*s))
        s++;
    return (*s == '=' || *s == ':') ? "key" : NULL;
}

static int fail(struct reader *r, int line, const char *fmt, ...) PRV_PRINTF(3, 4);

static int fail(struct reader *r, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    err_vset(r->err, r->errlen, fmt, ap);
    va_end(ap);
    r->failed = 1;
    r->error_line = line;
    return -1;
}

/* textfile_next's message is in err already. */
static int read_failed(struct reader *r)
{
    r->failed = 1;
    r->error_line = r->tf.line + 1;
    return -1;
}

static int out_of_memory(struct reader *r)
{
    return fail(r, r->tf.line, "out of memory reading %s", r->doc->path);
}

/* Writes TEXT and a line end into inih's buffer of num bytes. */
static char *hand(char *str, int num, const char *text)
{
    size_t n = strlen(text);
    if (n + 2 > (size_t)num)
        n = (size_t)num - 2;
    memcpy(str, text, n);
    str[n] = '\n';
    str[n + 1] = '\0';
    return str;
}

/* ---- Continuation ------------------------------------------------------------ */

static char last_char(const struct joined *j)
{
    return j->len ? j->text[j->len - 1] : '\0';
}

/* The value ends with ',' or ';': joins the next line that holds text. */
static int continue_value(struct reader *r, const char *key)
{
    char mark = last_char(&r->value);
    int mark_line = r->tf.line;
    char name[160]; /* for messages: "[section] key" */
    if (r->section[0])
        snprintf(name, sizeof name, "[%.60s] %.80s", r->section, key);
    else
        snprintf(name, sizeof name, "%.80s", key);
    for (;;) {
        char *next;
        int rc = textfile_next(&r->tf, &next, r->err, r->errlen);
        if (rc < 0)
            return read_failed(r);
        if (rc == 0)
            return fail(r, mark_line, "%s:%d: %s: the value ends with '%c' and so "
                        "continues, but the file ends: remove the '%c'", r->doc->path,
                        mark_line, name, mark, mark);
        r->blank_lines++;
        char *s = strip(next);
        if (!*s)
            continue;
        const char *what = starts_entry(s);
        if (what)
            return fail(r, r->tf.line, "%s:%d: %s: line %d ends with '%c', so the value "
                        "continues here, but this line starts a %s: remove the '%c' at the "
                        "end of line %d", r->doc->path, r->tf.line, name, mark_line, mark,
                        what, mark, mark_line);
        return append(&r->value, s, r->tf.line) != 0 ? out_of_memory(r) : 0;
    }
}

/* ---- What inih is handed ------------------------------------------------------ */

static char *hand_section(struct reader *r, char *text, char *str, int num)
{
    char *close = strchr(text, ']');
    if (!close) { /* inih reports it */
        if (!r->first_bad_line)
            r->first_bad_line = r->tf.line;
        return hand(str, num, "[");
    }
    if (close[1]) {
        const char *rest = close + 1;
        while (is_blank(*rest))
            rest++;
        fail(r, r->tf.line, "%s:%d: '%.100s' after '[%.*s]': a section line holds only "
             "'[NAME]'", r->doc->path, r->tf.line, rest, (int)(close - text - 1), text + 1);
        return NULL;
    }
    *close = '\0';
    long id = keep_text(r->doc, strdup(text + 1));
    if (id < 0)
        return out_of_memory(r), NULL;
    r->section = r->doc->texts[id];
    char line[64];
    if (strlen(text + 1) > INLINE_NAME_MAX)
        snprintf(line, sizeof line, "[%c%ld]", REF_MARK, id);
    else
        snprintf(line, sizeof line, "[%s]", text + 1);
    return hand(str, num, line);
}

static char *hand_entry(struct reader *r, char *text, int indented, char *str, int num)
{
    size_t sep = strcspn(text, "=:");
    if (!text[sep]) { /* no '=': inih reports the syntax error */
        if (!r->first_bad_line) {
            r->first_bad_line = r->tf.line;
            r->first_bad_indented = indented;
        }
        return hand(str, num, text);
    }
    char sep_char = text[sep];
    text[sep] = '\0';
    trim_end(text);
    if (!text[0]) {
        fail(r, r->tf.line, "%s:%d: a key is missing before '%c'", r->doc->path, r->tf.line,
             sep_char);
        return NULL;
    }
    char *value = text + sep + 1;
    while (is_blank(*value))
        value++;
    /* The key and the value leave the line buffer before it is reused. */
    long key_id = keep_text(r->doc, strdup(text));
    r->value.len = r->value.n_parts = 0;
    r->value_line = r->tf.line;
    if (key_id < 0 || append(&r->value, value, r->tf.line) != 0)
        return out_of_memory(r), NULL;
    const char *key = r->key = r->doc->texts[key_id];
    while (last_char(&r->value) == ',' || last_char(&r->value) == ';')
        if (continue_value(r, key) != 0)
            return NULL;
    long value_id = keep_text(r->doc, strdup(r->value.text));
    if (value_id < 0)
        return out_of_memory(r), NULL;
    char line[INLINE_NAME_MAX + 64];
    if (strlen(key) > INLINE_NAME_MAX)
        snprintf(line, sizeof line, "%c%ld=%c%ld", REF_MARK, key_id, REF_MARK, value_id);
    else
        snprintf(line, sizeof line, "%s=%c%ld", key, REF_MARK, value_id);
    return hand(str, num, line);
}

/* inih's reader: one physical line per call. */
static char *feed(char *str, int num, void *stream)
{
    struct reader *r = stream;
    if (r->failed)
        return NULL;
    if (num < INLINE_NAME_MAX + 48) {
        fail(r, 0, "%s: inih's line buffer (%d bytes) is too small", r->doc->path, num);
        return NULL;
    }
    if (r->blank_lines > 0) {
        r->blank_lines--;
        return hand(str, num, "");
    }
    char *line;
    int rc = textfile_next(&r->tf, &line, r->err, r->errlen);
    if (rc < 0)
        read_failed(r);
    if (rc <= 0)
        return NULL;
    int indented = is_blank(line[0]);
    char *text = strip(line);
    if (!*text)
        return hand(str, num, "");
    if (*text == '[')
        return hand_section(r, text, str, num);
    return hand_entry(r, text, indented, str, num);
}

/* ---- The handler ---------------------------------------------------------------- */

static const char *resolve(const struct ini_doc *doc, const char *s)
{
    if (s[0] != REF_MARK)
        return NULL;
    unsigned long id = strtoul(s + 1, NULL, 10);
    return id < doc->n_texts ? doc->texts[id] : NULL;
}

static const char *intern(struct reader *r, const char *s, const char *last)
{
    const char *ref = resolve(r->doc, s);
    if (ref)
        return ref;
    if (last && !strcmp(last, s))
        return last;
    long id = keep_text(r->doc, strdup(s));
    return id < 0 ? NULL : r->doc->texts[id];
}

static int take_entry(void *user, const char *section, const char *name, const char *value)
{
    struct reader *r = user;
    struct ini_doc *doc = r->doc;
    const char *sec = intern(r, section, r->section);
    const char *key = intern(r, name, r->key);
    const char *val = resolve(doc, value);
    struct joined *j = &r->value;
    if (!sec || !key || !val ||
        grow((void **)&doc->entries, &doc->cap_entries, doc->n + 1, sizeof *doc->entries) ||
        grow((void **)&doc->parts, &doc->cap_parts, doc->n_parts + j->n_parts,
             sizeof *doc->parts)) {
        out_of_memory(r);
        return 1; /* our own error, reported over inih's */
    }
    memcpy(doc->parts + doc->n_parts, j->parts, j->n_parts * sizeof *j->parts);
    doc->entries[doc->n++] = (struct ini_entry){sec, key, val, r->value_line, NULL, j->n_parts};
    doc->n_parts += j->n_parts;
    return 1;
}

/* ---- Checks ---------------------------------------------------------------------- */

static int entry_order(const void *a, const void *b)
{
    const struct ini_entry *x = *(const struct ini_entry *const *)a;
    const struct ini_entry *y = *(const struct ini_entry *const *)b;
    int c = strcmp(x->section, y->section);
    if (!c)
        c = strcmp(x->key, y->key);
    return c ? c : (x->line > y->line) - (x->line < y->line);
}

/* A key given twice in a section: the earliest second one is reported. */
static int check_duplicates(const struct ini_doc *doc, char *err, size_t errlen)
{
    if (doc->n < 2)
        return 0;
    const struct ini_entry **sorted = malloc(doc->n * sizeof *sorted);
    if (!sorted)
        return err_set(err, errlen, "out of memory reading %s", doc->path);
    for (size_t k = 0; k < doc->n; k++)
        sorted[k] = &doc->entries[k];
    qsort(sorted, doc->n, sizeof *sorted, entry_order);
    const struct ini_entry *first = NULL, *again = NULL;
    for (size_t k = 1; k < doc->n; k++)
        if (!strcmp(sorted[k]->section, sorted[k - 1]->section) &&
            !strcmp(sorted[k]->key, sorted[k - 1]->key) &&
            (!again || sorted[k]->line < again->line)) {
            first = sorted[k - 1];
            again = sorted[k];
        }
    free(sorted);
    if (!again)
        return 0;
    return ini_entry_fail(doc, again, 0, err, errlen, "duplicate key (first set on line %d)",
                          first->line);
}

static void link_parts(struct ini_doc *doc)
{
    size_t at = 0;
    for (size_t k = 0; k < doc->n; k++) {
        doc->entries[k].parts = doc->parts + at;
        at += doc->entries[k].n_parts;
    }
}

/* ---- Entry points ------------------------------------------------------------------ */

static int syntax_error(const struct reader *r, int line, char *err, size_t errlen)
{
    int indented = line == r->first_bad_line && r->first_bad_indented;
    return err_set(err, errlen, "%s:%d: syntax error: expected '[section]' or 'key = value'%s",
                   r->doc->path, line,
                   indented ? " (an indented line does not continue the line above: a value "
                              "continues on the next line only after a trailing ',' or ';')"
                            : "");
}

int ini_doc_read(struct ini_doc *doc, const char *path, char *err, size_t errlen)
{
    memset(doc, 0, sizeof *doc);
    doc->path = strdup(path);
    if (!doc->path)
        return err_set(err, errlen, "out of memory");
    struct reader r = {.doc = doc, .err = err, .errlen = errlen, .section = ""};
    if (textfile_open(&r.tf, doc->path, err, errlen) != 0)
        return INI_DOC_CANNOT_OPEN;
    int rc = ini_parse_stream(feed, &r, take_entry, &r);
    textfile_close(&r.tf);
    free(r.value.text);
    free(r.value.parts);
    link_parts(doc);
    if (rc > 0 && (!r.failed || rc < r.error_line))
        return syntax_error(&r, rc, err, errlen);
    if (r.failed)
        return -1;
    if (rc != 0)
        return err_set(err, errlen, "%s: inih failed (%d)", doc->path, rc);
    return check_duplicates(doc, err, errlen);
}

void ini_doc_free(struct ini_doc *doc)
{
    for (size_t k = 0; k < doc->n_texts; k++)
        free(doc->texts[k]);
    free(doc->texts);
    free(doc->entries);
    free(doc->parts);
    free(doc->path);
    memset(doc, 0, sizeof *doc);
}

const struct ini_entry *ini_doc_find(const struct ini_doc *doc, const char *section,
                                     const char *key)
{
    for (size_t k = 0; k < doc->n; k++)
        if (!strcmp(doc->entries[k].section, section) && !strcmp(doc->entries[k].key, key))
            return &doc->entries[k];
    return NULL;
}

int ini_entry_line(const struct ini_entry *e, size_t offset)
{
    int line = e->line;
    for (size_t k = 0; k < e->n_parts && e->parts[k].offset <= offset; k++)
        line = e->parts[k].line;
    return line;
}

int ini_entry_fail(const struct ini_doc *doc, const struct ini_entry *e, size_t offset,
                   char *err, size_t errlen, const char *fmt, ...)
{
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int line = ini_entry_line(e, offset);
    if (e->section[0])
        return err_set(err, errlen, "%s:%d: [%s] %s: %s", doc->path, line, e->section, e->key,
                       msg);
    return err_set(err, errlen, "%s:%d: %s: %s", doc->path, line, e->key, msg);
}
