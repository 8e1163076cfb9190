/* case.c — case and valve files: the entries of io/ini_doc.h checked
 * against the parameter table and applied in order: the valve file's base
 * chain from its root, the valve file, the case file, then --set. */
#include "io/case.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io/flow_table.h"
#include "io/ini_doc.h"
#include "util/error.h"
#include "util/path.h"
#include "util/text.h"

/* ---- What a loaded case owns ----------------------------------------------- */

struct case_store {
    char **files;              /* every file read, by the names origins use */
    size_t n_files, cap_files;
    struct flow_table table;   /* the table in force */
    const char *table_file;    /* where its points were written */
    int table_is_csv;          /* 1: read from table_file, 0: an [input] table */
    double *sweep_values;
    char **sweep_labels;
    size_t n_sweep;
    char **sets;               /* the --set overrides as given */
    size_t n_sets;
};

struct loader {
    struct case_def *cd;
    char *err;
    size_t errlen;
};

static int out_of_memory(struct loader *ld)
{
    return err_set(ld->err, ld->errlen, "out of memory");
}

/* A copy of PATH that lives as long as the case, or NULL. */
static const char *keep_file(struct case_def *cd, const char *path)
{
    struct case_store *st = cd->store;
    if (st->n_files == st->cap_files) {
        size_t cap = st->cap_files ? 2 * st->cap_files : 4;
        char **files = realloc(st->files, cap * sizeof *files);
        if (!files)
            return NULL;
        st->files = files;
        st->cap_files = cap;
    }
    char *copy = strdup(path);
    if (copy)
        st->files[st->n_files++] = copy;
    return copy;
}

/* NAME beside the file FROM (util/path.h), malloc'd: of any length. */
static char *beside(const char *from, const char *name)
{
    size_t len = strlen(from) + strlen(name) + 1;
    char *path = malloc(len);
    if (path)
        path_beside(from, name, path, len);
    return path;
}

/* ---- Where a value was written, and messages about it ---------------------- */

/* An entry of a file, or a --set override (no entry, no line). */
struct source {
    const char *file;              /* a kept file name, or "--set" */
    const struct ini_entry *entry; /* NULL on the command line */
    const char *section;           /* as written; NULL when --set names none */
    const char *key;
    const char *value;
};

static struct source source_of(const struct ini_entry *e, const char *file)
{
    return (struct source){file, e, e->section, e->key, e->value};
}

/* "FILE:LINE: [section] key: MESSAGE"; the parts that are unknown are left out. */
static int fail_at(struct loader *ld, const char *file, int line, const char *section,
                   const char *key, const char *fmt, ...) PRV_PRINTF(6, 7);

static int fail_at(struct loader *ld, const char *file, int line, const char *section,
                   const char *key, const char *fmt, ...)
{
    char msg[2048], at[32] = "", sec[96] = "", name[96] = "";
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line > 0)
        snprintf(at, sizeof at, ":%d", line);
    if (section && section[0])
        snprintf(sec, sizeof sec, "[%.80s] ", section);
    if (key)
        snprintf(name, sizeof name, "%.80s: ", key);
    return err_set(ld->err, ld->errlen, "%s%s: %s%s%s", file, at, sec, name, msg);
}

/* An error about the text at offset in the source's value. */
static int fail_src(struct loader *ld, const struct source *s, size_t offset, const char *fmt,
                    ...) PRV_PRINTF(4, 5);

static int fail_src(struct loader *ld, const struct source *s, size_t offset, const char *fmt,
                    ...)
{
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int line = s->entry ? ini_entry_line(s->entry, offset) : 0;
    return fail_at(ld, s->file, line, s->section, s->key, "%s", msg);
}

static size_t param_index(const struct param_def *d)
{
    size_t count;
    return (size_t)(d - param_table(&count));
}

static const struct param_def *table_def(void)
{
    return param_find("table");
}

/* ---- Values ------------------------------------------------------------------ */

static void describe_range(const struct param_def *d, char *out, size_t outlen)
{
    const char *unit = d->unit ? d->unit : "";
    const char *space = d->unit ? " " : "";
    snprintf(out, outlen, "%s %.6g%s%s and <= %.6g%s%s", d->min_open ? ">" : ">=",
             param_display(d, d->min), space, unit, param_display(d, d->max), space, unit);
}

static int parse_choice(struct loader *ld, const struct source *s, const struct param_def *d,
                        const char *text, size_t offset, double *si)
{
    int index = param_choice_index(d, text);
    if (index < 0) {
        char words[128];
        snprintf(words, sizeof words, "%s", d->choices);
        for (char *p = words; *p; p++)
            if (*p == '|')
                *p = '/';
        return fail_src(ld, s, offset, "expected one of %s, got '%.200s'", words, text);
    }
    *si = index;
    return 0;
}

/* One value of a numeric or choice parameter, checked against its range. */
static int parse_number(struct loader *ld, const struct source *s, const struct param_def *d,
                        const char *text, size_t offset, double *si)
{
    if (d->kind == UK_CHOICE)
        return parse_choice(ld, s, d, text, offset, si);
    char msg[1024];
    if (units_parse(text, d->kind, si, msg, sizeof msg) != 0)
        return fail_src(ld, s, offset, "%s", msg);
    if (!param_in_range(d, *si)) {
        char range[128];
        describe_range(d, range, sizeof range);
        return fail_src(ld, s, offset, "'%.200s' is out of range: expected %s", text, range);
    }
    if (param_is_count(d) && *si != floor(*si))
        return fail_src(ld, s, offset, "'%.200s' is not a whole number: %s is a count", text,
                        d->name);
    return 0;
}

/* Calls fn for each item of the source's value between the separators SEP,
 * without its blanks, with the offset where it starts. An empty item is an
 * error. */
typedef int (*item_fn)(struct loader *ld, const struct source *s, char *item, size_t offset,
                       void *ctx);

static int for_each_item(struct loader *ld, const struct source *s, char sep, item_fn fn,
                         void *ctx)
{
    char *buf = strdup(s->value);
    if (!buf)
        return out_of_memory(ld);
    int rc = 0;
    for (char *p = buf; rc == 0;) {
        char *end = strchr(p, sep);
        if (end)
            *end = '\0';
        char *item = text_trim(p);
        size_t offset = (size_t)(item - buf);
        if (!*item)
            rc = fail_src(ld, s, offset, "an empty item: two '%c' with nothing between, or "
                          "one at an end", sep);
        else
            rc = fn(ld, s, item, offset, ctx);
        if (!end)
            break;
        p = end + 1;
    }
    free(buf);
    return rc;
}

/* ---- Flow tables -------------------------------------------------------------- */

/* Reads "NUMBER UNIT" (or "NUMBERUNIT") of KIND from *p, moving *p past it. */
static int read_quantity(char **p, enum unit_kind kind, double *si, char *msg, size_t msglen)
{
    char *s = *p;
    while (isspace((unsigned char)*s))
        s++;
    char *end;
    strtod(s, &end);
    if (end == s) /* no number: the first word is quoted in the message */
        end = s;
    while (isspace((unsigned char)*end))
        end++;
    while (*end && !isspace((unsigned char)*end))
        end++;
    char keep = *end;
    *end = '\0';
    int rc = units_parse(s, kind, si, msg, msglen);
    *end = keep;
    *p = end;
    return rc;
}

static int table_point(struct loader *ld, const struct source *s, char *item, size_t offset,
                       void *ctx)
{
    struct flow_table *ft = ctx;
    char msg[1024];
    char *p = item;
    double t, Q;
    if (read_quantity(&p, UK_TIME, &t, msg, sizeof msg) != 0 ||
        read_quantity(&p, UK_FLOW, &Q, msg, sizeof msg) != 0)
        return fail_src(ld, s, offset, "%s (a point is 'TIME UNIT FLOW UNIT', e.g. "
                        "'20 ms 9.24 L/min'; points are separated by ';')", msg);
    while (isspace((unsigned char)*p))
        p++;
    if (*p)
        return fail_src(ld, s, offset, "'%.100s' after the flow of '%.100s': a point is "
                        "'TIME UNIT FLOW UNIT', points are separated by ';'", p, item);
    if (ft->n == INT_MAX)
        return fail_src(ld, s, offset, "too many points");
    int line = s->entry ? ini_entry_line(s->entry, offset) : 0;
    return flow_table_push(ft, t, Q, line) != 0 ? out_of_memory(ld) : 0;
}

/* The table becomes the case's: the input points at it. */
static void install_table(struct case_def *cd, struct flow_table *ft, const char *file,
                          int is_csv)
{
    struct case_store *st = cd->store;
    flow_table_free(&st->table);
    st->table = *ft;
    memset(ft, 0, sizeof *ft);
    st->table_file = file;
    st->table_is_csv = is_csv;
    cd->params.input.table_t = st->table.t;
    cd->params.input.table_Q = st->table.Q;
    cd->params.input.n_table = (int)st->table.n;
}

/* Two points at least, each checked; a bad point is named by its line in
 * the source (inline) or in the CSV file. */
static int check_table(struct loader *ld, const struct source *s, const struct flow_table *ft,
                       const char *csv)
{
    char msg[512];
    size_t bad;
    if (ft->n < 2)
        return csv ? fail_src(ld, s, 0, "%s: a table needs at least two points", csv)
                   : fail_src(ld, s, 0, "a table needs at least two points");
    if (flow_table_check(ft, param_find("Q1"), &bad, msg, sizeof msg) == 0)
        return 0;
    if (csv)
        return fail_src(ld, s, 0, "%s:%d: %s", csv, ft->line[bad], msg);
    return fail_at(ld, s->file, ft->line[bad], s->section, s->key, "point %zu: %s", bad + 1,
                   msg);
}

/* "0 ms 0 L/min; 20 ms 9.24 L/min": each pair is a time and a flow. */
static int parse_table(struct loader *ld, const struct source *s)
{
    struct flow_table ft = {0};
    int rc = for_each_item(ld, s, ';', table_point, &ft);
    if (rc == 0)
        rc = check_table(ld, s, &ft, NULL);
    if (rc == 0)
        install_table(ld->cd, &ft, s->file, 0);
    flow_table_free(&ft);
    return rc;
}

/* table_file = flow.csv, relative to the file that names it. */
static int read_table_file(struct loader *ld, const struct source *s)
{
    if (!s->value[0])
        return fail_src(ld, s, 0, "empty: name a CSV file, e.g. 'table_file = flow.csv'");
    char *path = s->entry ? beside(s->file, s->value) : strdup(s->value);
    const char *csv = path ? keep_file(ld->cd, path) : NULL;
    free(path);
    if (!csv)
        return out_of_memory(ld);
    struct flow_table ft = {0};
    char msg[1536];
    int rc = flow_table_read_csv(csv, &ft, msg, sizeof msg);
    if (rc != 0)
        rc = fail_src(ld, s, 0, "%s", msg);
    if (rc == 0)
        rc = check_table(ld, s, &ft, csv);
    if (rc == 0)
        install_table(ld->cd, &ft, csv, 1);
    flow_table_free(&ft);
    return rc;
}

/* ---- Lists -------------------------------------------------------------------- */

struct setting_list {
    const struct param_def *d;
    struct datasheet_params *ds;
};

static int setting_item(struct loader *ld, const struct source *s, char *item, size_t offset,
                        void *ctx)
{
    struct setting_list *sl = ctx;
    if (sl->ds->n_settings == DATASHEET_MAX_SETTINGS)
        return fail_src(ld, s, offset, "more than %d settings", DATASHEET_MAX_SETTINGS);
    double *p = &sl->ds->settings[sl->ds->n_settings];
    char msg[1024];
    if (units_parse(item, UK_PRESSURE, p, msg, sizeof msg) != 0)
        return fail_src(ld, s, offset, "%s", msg);
    if (!(*p > 0.0) || *p > sl->d->max)
        return fail_src(ld, s, offset, "'%.200s' is out of range: expected a pressure > 0 bar",
                        item);
    sl->ds->n_settings++;
    return 0;
}

/* "50 bar, 100 bar, 150 bar" */
static int parse_pressure_list(struct loader *ld, const struct source *s,
                               const struct param_def *d)
{
    struct setting_list sl = {d, &ld->cd->params.datasheet};
    sl.ds->n_settings = 0;
    return for_each_item(ld, s, ',', setting_item, &sl);
}

static int parse_value(struct loader *ld, const struct source *s, const struct param_def *d)
{
    if (d->kind == UK_TABLE)
        return parse_table(ld, s);
    if (d->kind == UK_PRESSURE_LIST)
        return parse_pressure_list(ld, s, d);
    double si;
    if (parse_number(ld, s, d, s->value, 0, &si) != 0)
        return -1;
    param_set(&ld->cd->params, d, si);
    return 0;
}

/* ---- Sweeps ------------------------------------------------------------------- */

/* The run name of one sweep value: "CASE-KEY-VALUE", the value without its
 * blanks, '/' written 'p' and '*' or '·' written '.' so that it is a file
 * name ("flows-Q1-9.24Lpmin", "damping-b_m-750N.spm"). malloc'd. */
static char *member_name(const char *case_name, const char *key, const char *label)
{
    size_t n = strlen(case_name) + strlen(key) + strlen(label) + 3;
    char *name = malloc(n);
    if (!name)
        return NULL;
    size_t k = (size_t)snprintf(name, n, "%s-%s-", case_name, key);
    for (const unsigned char *p = (const unsigned char *)label; *p; p++) {
        if (isspace(*p))
            continue;
        if (*p == 0xC2 && p[1] == 0xB7) { /* U+00B7 middle dot */
            name[k++] = '.';
            p++;
        } else {
            name[k++] = *p == '/' ? 'p' : *p == '*' ? '.' : (char)*p;
        }
    }
    name[k] = '\0';
    return name;
}

struct sweep_build {
    const struct param_def *d;
    double *values;
    char **labels;
    size_t *offsets;
    size_t n, cap;
};

static int sweep_item(struct loader *ld, const struct source *s, char *item, size_t offset,
                      void *ctx)
{
    struct sweep_build *sb = ctx;
    double si;
    if (parse_number(ld, s, sb->d, item, offset, &si) != 0)
        return -1;
    if (sb->n == sb->cap) {
        size_t cap = sb->cap ? 2 * sb->cap : 8;
        if (cap > INT_MAX)
            return fail_src(ld, s, offset, "too many values");
        double *v = realloc(sb->values, cap * sizeof *v);
        if (v)
            sb->values = v;
        char **l = realloc(sb->labels, cap * sizeof *l);
        if (l)
            sb->labels = l;
        size_t *o = realloc(sb->offsets, cap * sizeof *o);
        if (o)
            sb->offsets = o;
        if (!v || !l || !o)
            return out_of_memory(ld);
        sb->cap = cap;
    }
    sb->labels[sb->n] = strdup(item);
    if (!sb->labels[sb->n])
        return out_of_memory(ld);
    sb->values[sb->n] = si;
    sb->offsets[sb->n++] = offset;
    return 0;
}

struct named_member {
    char *name;
    size_t index;
};

static int by_name(const void *a, const void *b)
{
    const struct named_member *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    return c ? c : (x->index > y->index) - (x->index < y->index);
}

/* Every run name fits a case name and no two are the same. */
static int check_member_names(struct loader *ld, const struct source *s,
                              const struct sweep_build *sb)
{
    struct named_member *m = calloc(sb->n, sizeof *m);
    if (!m)
        return out_of_memory(ld);
    int rc = 0;
    for (size_t i = 0; i < sb->n && rc == 0; i++) {
        m[i] = (struct named_member){member_name(ld->cd->name, sb->d->name, sb->labels[i]), i};
        if (!m[i].name)
            rc = out_of_memory(ld);
        else if (strlen(m[i].name) >= sizeof ld->cd->name)
            rc = fail_src(ld, s, sb->offsets[i], "the run name '%.60s...' is longer than %zu "
                          "bytes: shorten the value or the case file's name", m[i].name,
                          sizeof ld->cd->name - 1);
    }
    if (rc == 0)
        qsort(m, sb->n, sizeof *m, by_name);
    for (size_t i = 1; i < sb->n && rc == 0; i++)
        if (!strcmp(m[i].name, m[i - 1].name))
            rc = fail_src(ld, s, sb->offsets[m[i].index], "'%.100s' and '%.100s' both name "
                          "the run '%.200s': give each value once", sb->labels[m[i - 1].index],
                          sb->labels[m[i].index], m[i].name);
    for (size_t i = 0; i < sb->n; i++)
        free(m[i].name);
    free(m);
    return rc;
}

/* "0.04 mm, 0.05 mm, 0.06 mm": each value checked like a single one. */
static int parse_sweep(struct loader *ld, const struct source *s, const struct param_def *d)
{
    struct case_def *cd = ld->cd;
    if (cd->sweep.def)
        return fail_src(ld, s, 0, "a case sweeps one key; '%s' is swept already",
                        cd->sweep.def->name);
    if (d->kind == UK_CHOICE || d->kind == UK_TABLE)
        return fail_src(ld, s, 0, "only a numeric key can be swept");
    struct sweep_build sb = {.d = d};
    int rc = for_each_item(ld, s, ',', sweep_item, &sb);
    if (rc == 0 && sb.n < 2)
        rc = fail_src(ld, s, 0, "a sweep needs at least two values");
    if (rc == 0)
        rc = check_member_names(ld, s, &sb);
    free(sb.offsets);
    if (rc != 0) {
        for (size_t i = 0; i < sb.n; i++)
            free(sb.labels[i]);
        free(sb.labels);
        free(sb.values);
        return -1;
    }
    struct case_store *st = cd->store;
    st->sweep_values = sb.values;
    st->sweep_labels = sb.labels;
    st->n_sweep = sb.n;
    cd->sweep = (struct case_sweep){d, (int)sb.n, sb.values, (const char *const *)sb.labels};
    param_set(&cd->params, d, sb.values[0]);
    return 0;
}

void case_member_name(const struct case_def *cd, int i, char *out, size_t outlen)
{
    char *name = member_name(cd->name, cd->sweep.def->name, cd->sweep.labels[i]);
    snprintf(out, outlen, "%s", name ? name : "");
    free(name);
}

/* ---- Applying a file ----------------------------------------------------------- */

enum file_kind { FILE_VALVE, FILE_CASE, FROM_COMMAND_LINE };

/* State of one file being applied: which keys it set, and where. */
struct apply_state {
    enum file_kind kind;
    int seen_line[CASE_PARAMS_MAX];       /* -1: set on the command line */
    unsigned char listed[CASE_PARAMS_MAX]; /* in this file's [valve] calibrated */
    size_t listed_at[CASE_PARAMS_MAX];    /* where in that value */
    const struct param_def *setting_key;
    int setting_line;
};

/* The checks before a parameter of this file is set. */
static int check_new_key(struct loader *ld, struct apply_state *as, struct source *s,
                         const struct param_def *d)
{
    if (s->section && strcmp(s->section, d->section) != 0)
        return fail_src(ld, s, 0, "belongs in section [%s]", d->section);
    s->section = d->section;
    int seen = as->seen_line[param_index(d)];
    if (seen < 0)
        return fail_src(ld, s, 0, "given twice on the command line");
    /* A key twice in one file is refused by ini_doc_read already; table and
     * table_file are two keys that set one parameter. */
    if (seen > 0 && d->kind == UK_TABLE)
        return fail_src(ld, s, 0, "the table is given on line %d already: give table or "
                        "table_file, not both", seen);
    if (strcmp(d->section, "setting") == 0 && as->setting_key) {
        char where[32] = "on the command line";
        if (as->setting_line > 0)
            snprintf(where, sizeof where, "on line %d", as->setting_line);
        return fail_src(ld, s, 0, "the setting is already given as %s %s: give one of x0, "
                        "p_crack, p_set", as->setting_key->name, where);
    }
    return 0;
}

/* The parameter d now holds the value of source s. */
static void record_origin(struct loader *ld, struct apply_state *as, const struct source *s,
                          const struct param_def *d)
{
    struct case_def *cd = ld->cd;
    size_t i = param_index(d);
    int line = s->entry ? s->entry->line : 0;
    as->seen_line[i] = line > 0 ? line : -1;
    cd->origin[i] = (struct param_origin){s->file, line};
    cd->calibrated[i] = as->listed[i];
    if (strcmp(d->section, "setting") == 0) {
        as->setting_key = d;
        as->setting_line = line;
        for (int k = SETTING_X0; k <= SETTING_P_SET; k++)
            if (!strcmp(d->name, param_setting_name(k)))
                cd->params.valve.setting = k;
    }
}

static int apply_param(struct loader *ld, struct apply_state *as, struct source *s)
{
    const struct param_def *d = param_find(s->key);
    if (!d)
        return fail_src(ld, s, 0, "unknown key (see 'prv params' for the keys)");
    if (check_new_key(ld, as, s, d) != 0)
        return -1;
    int is_list = strchr(s->value, ',') && d->kind != UK_TABLE && d->kind != UK_PRESSURE_LIST;
    if (is_list && as->kind != FILE_CASE)
        return fail_src(ld, s, 0, "a list of values makes a sweep, which only a case file "
                        "holds: give one value");
    if ((is_list ? parse_sweep(ld, s, d) : parse_value(ld, s, d)) != 0)
        return -1;
    record_origin(ld, as, s, d);
    return 0;
}

static int apply_table_file(struct loader *ld, struct apply_state *as, struct source *s)
{
    const struct param_def *d = table_def();
    if (check_new_key(ld, as, s, d) != 0 || read_table_file(ld, s) != 0)
        return -1;
    record_origin(ld, as, s, d);
    return 0;
}

/* A key that is not a parameter: [case] ..., [valve] base, calibrated,
 * [input] table_file. Returns 1 when s is one of them and was handled. */
static int apply_file_key(struct loader *ld, struct apply_state *as, struct source *s, int *rc)
{
    *rc = 0;
    int from_file = as->kind != FROM_COMMAND_LINE;
    if (from_file && s->section && !strcmp(s->section, "case")) {
        if (as->kind == FILE_VALVE) /* a case file's [case] was read first */
            *rc = fail_src(ld, s, 0, "a valve file has no [case] section");
        return 1;
    }
    if (from_file && (!strcmp(s->key, "base") || !strcmp(s->key, "calibrated"))) {
        if (strcmp(s->section, "valve") != 0)
            *rc = fail_src(ld, s, 0, "belongs in section [valve]");
        else if (!strcmp(s->key, "base") && as->kind == FILE_CASE)
            *rc = fail_src(ld, s, 0, "only a valve file extends another: a case file names "
                           "its valve file in [case] valve");
        return 1; /* base was followed and calibrated read before the entries */
    }
    if (!strcmp(s->key, "table_file")) {
        *rc = apply_table_file(ld, as, s);
        return 1;
    }
    return 0;
}

/* [valve] calibrated = d_a d_b ...: names of parameters this file sets. */
static int read_calibrated(struct loader *ld, struct apply_state *as, const struct source *s)
{
    char *names = strdup(s->value);
    if (!names)
        return out_of_memory(ld);
    int rc = 0;
    for (char *p = names; *p && rc == 0;) {
        size_t skip = strspn(p, " ,\t"), len = strcspn(p + skip, " ,\t");
        char *w = p + skip;
        p = w + len;
        if (!len)
            break;
        char keep = w[len];
        w[len] = '\0';
        const struct param_def *d = param_find(w);
        size_t offset = (size_t)(w - names);
        if (!d)
            rc = fail_src(ld, s, offset, "'%.100s' is not a parameter", w);
        else if (!as->listed[param_index(d)])
            as->listed_at[param_index(d)] = offset;
        if (d)
            as->listed[param_index(d)] = 1;
        w[len] = keep;
    }
    free(names);
    return rc;
}

/* A name in calibrated that this file does not set would mark a value that
 * comes from elsewhere. */
static int check_listed_set(struct loader *ld, const struct apply_state *as,
                            const struct source *s)
{
    size_t n;
    const struct param_def *t = param_table(&n);
    for (size_t i = 0; i < n; i++)
        if (as->listed[i] && as->seen_line[i] == 0)
            return fail_src(ld, s, as->listed_at[i], "'%s' is not set in this file: list "
                            "only the values this file sets", t[i].name);
    return 0;
}

static int apply_entry(struct loader *ld, struct apply_state *as, struct source *s)
{
    int rc;
    if (apply_file_key(ld, as, s, &rc))
        return rc;
    return apply_param(ld, as, s);
}

static int apply_doc(struct loader *ld, const struct ini_doc *doc, const char *file,
                     enum file_kind kind)
{
    struct apply_state *as = calloc(1, sizeof *as);
    if (!as)
        return out_of_memory(ld);
    as->kind = kind;
    const struct ini_entry *cal = ini_doc_find(doc, "valve", "calibrated");
    struct source cal_src = cal ? source_of(cal, file) : (struct source){0};
    int rc = cal ? read_calibrated(ld, as, &cal_src) : 0;
    for (size_t k = 0; k < doc->n && rc == 0; k++) {
        struct source s = source_of(&doc->entries[k], file);
        rc = apply_entry(ld, as, &s);
    }
    if (rc == 0 && cal)
        rc = check_listed_set(ld, as, &cal_src);
    free(as);
    return rc;
}

/* ---- A valve file and the files it extends ---------------------------------- */

struct chain_file {
    struct ini_doc doc;
    const char *name;  /* kept */
    dev_t dev;
    ino_t ino;
};

static int cycle_error(struct loader *ld, const struct source *by, const struct chain_file *c,
                       size_t n, size_t again)
{
    char files[1024] = "";
    size_t used = 0;
    for (size_t k = 0; k <= n && used < sizeof files; k++)
        used += (size_t)snprintf(files + used, sizeof files - used, "%s%s", k ? " -> " : "",
                                 c[k < n ? k : again].name);
    return fail_src(ld, by, 0, "%s is in the chain of base files already: %s is a cycle",
                    c[again].name, files);
}

/* Reads the file PATH names (the source BY names it: a [case] valve or a
 * [valve] base entry, or NULL) into c. */
static int read_chain_file(struct loader *ld, struct chain_file *c, const char *path,
                           const struct source *by)
{
    char msg[1536];
    c->name = keep_file(ld->cd, path);
    if (!c->name)
        return out_of_memory(ld);
    int rc = ini_doc_read(&c->doc, c->name, msg, sizeof msg);
    struct stat st;
    if (rc == 0 && stat(c->name, &st) != 0) {
        snprintf(msg, sizeof msg, "%s: cannot open: %s", c->name, strerror(errno));
        rc = INI_DOC_CANNOT_OPEN;
    }
    if (rc == INI_DOC_CANNOT_OPEN && by)
        return fail_src(ld, by, 0, "%s", msg);
    if (rc != 0)
        return err_set(ld->err, ld->errlen, "%s", msg);
    c->dev = st.st_dev;
    c->ino = st.st_ino;
    return 0;
}

/* The valve file PATH, then every file it extends ([valve] base), applied
 * from the last (the root) to PATH, so that each file's values override
 * those of the files it extends. */
static int load_valve_files(struct loader *ld, const char *path, const struct source *named_by)
{
    struct chain_file *chain = NULL;
    size_t n = 0, cap = 0;
    char *next = strdup(path);
    struct source by_base;
    const struct source *by = named_by;
    int rc = next ? 0 : out_of_memory(ld);
    while (next && rc == 0) {
        if (n == cap) {
            struct chain_file *grown = realloc(chain, (cap ? 2 * cap : 4) * sizeof *chain);
            if (!grown) {
                rc = out_of_memory(ld);
                break;
            }
            chain = grown;
            cap = cap ? 2 * cap : 4;
        }
        struct chain_file *c = &chain[n++];
        memset(c, 0, sizeof *c);
        rc = read_chain_file(ld, c, next, by);
        free(next);
        next = NULL;
        for (size_t k = 0; rc == 0 && k + 1 < n; k++)
            if (chain[k].dev == c->dev && chain[k].ino == c->ino)
                rc = cycle_error(ld, by, chain, n - 1, k);
        const struct ini_entry *base = rc == 0 ? ini_doc_find(&c->doc, "valve", "base") : NULL;
        if (!base)
            break;
        by_base = source_of(base, c->name);
        by = &by_base;
        if (!base->value[0])
            rc = fail_src(ld, by, 0, "empty: name the valve file this one extends, e.g. "
                          "'base = ../valves/paper.ini'");
        else if (!(next = beside(c->name, base->value)))
            rc = out_of_memory(ld);
    }
    free(next);
    for (size_t k = n; rc == 0 && k-- > 0;)
        rc = apply_doc(ld, &chain[k].doc, chain[k].name, FILE_VALVE);
    for (size_t k = 0; k < n; k++)
        ini_doc_free(&chain[k].doc);
    free(chain);
    return rc;
}

/* ---- The [case] section --------------------------------------------------------- */

static int read_case_key(struct loader *ld, const struct source *s)
{
    struct case_def *cd = ld->cd;
    if (!strcmp(s->key, "valve")) {
        if (!s->value[0])
            return fail_src(ld, s, 0, "empty: name the valve file, e.g. "
                            "'valve = valves/paper.ini'");
        char *path = beside(s->file, s->value);
        if (!path)
            return out_of_memory(ld);
        int fits = strlen(path) < sizeof cd->valve_path;
        if (fits)
            memcpy(cd->valve_path, path, strlen(path) + 1);
        free(path);
        return fits ? 0 : fail_src(ld, s, 0, "the path is longer than %zu bytes",
                                   sizeof cd->valve_path - 1);
    }
    if (!strcmp(s->key, "run")) {
        if (!strcmp(s->value, "transient"))
            cd->run = RUN_TRANSIENT;
        else if (!strcmp(s->value, "static"))
            cd->run = RUN_STATIC;
        else
            return fail_src(ld, s, 0, "expected 'transient' or 'static'");
        return 0;
    }
    if (!strcmp(s->key, "title")) {
        if (strlen(s->value) >= sizeof cd->title)
            return fail_src(ld, s, 0, "longer than %zu characters", sizeof cd->title - 1);
        memcpy(cd->title, s->value, strlen(s->value) + 1);
        return 0;
    }
    return fail_src(ld, s, 0, "unknown key: expected valve, run or title");
}

/* Reads [case]; *valve is its valve entry. */
static int read_case_section(struct loader *ld, const struct ini_doc *doc, const char *file,
                             const struct ini_entry **valve)
{
    *valve = NULL;
    for (size_t k = 0; k < doc->n; k++) {
        const struct ini_entry *e = &doc->entries[k];
        if (strcmp(e->section, "case") != 0)
            continue;
        struct source s = source_of(e, file);
        if (read_case_key(ld, &s) != 0)
            return -1;
        if (!strcmp(e->key, "valve"))
            *valve = e;
    }
    if (!*valve)
        return err_set(ld->err, ld->errlen, "%s: [case] valve: missing: name the valve file, "
                       "e.g. 'valve = valves/paper.ini'", file);
    return 0;
}

/* ---- Cross checks ------------------------------------------------------------------ */

void case_param_where(const struct case_def *cd, const struct param_def *d, char *out,
                      size_t outlen)
{
    const struct param_origin *o = &cd->origin[param_index(d)];
    if (o->file && o->line > 0)
        snprintf(out, outlen, "%s:%d", o->file, o->line);
    else
        snprintf(out, outlen, "%s", o->file ? o->file : cd->path);
}

static int origin_error(struct loader *ld, const char *key, const char *run, const char *fmt,
                        ...) PRV_PRINTF(4, 5);

/* An error at the line that set KEY; RUN names the sweep run it holds for. */
static int origin_error(struct loader *ld, const char *key, const char *run, const char *fmt,
                        ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const struct param_def *d = param_find(key);
    const struct param_origin *o = &ld->cd->origin[param_index(d)];
    return fail_at(ld, o->file ? o->file : ld->cd->path, o->line, d->section, key, "%s%s", msg,
                   run);
}

/* Every table time within [0, t_end]; the first beyond is named. */
static int check_table_end(struct loader *ld, const struct case_params *cp, const char *run)
{
    const struct case_store *st = ld->cd->store;
    const struct input_params *in = &cp->input;
    double t_end = cp->solver.t_end;
    for (int i = 0; i < in->n_table; i++) {
        if (in->table_t[i] <= t_end)
            continue;
        int line = st->table.line[i];
        if (st->table_is_csv)
            return origin_error(ld, "table", run, "%s:%d: the point at %.6g ms is after "
                                "t_end = %.6g ms: every point must lie in [0, t_end]",
                                st->table_file, line, in->table_t[i] * UNITS_TO_MS,
                                t_end * UNITS_TO_MS);
        return fail_at(ld, st->table_file, line, "input", "table", "the point at %.6g ms is "
                       "after t_end = %.6g ms: every point must lie in [0, t_end]%s",
                       in->table_t[i] * UNITS_TO_MS, t_end * UNITS_TO_MS, run);
    }
    return 0;
}

/* The rules of model/params.h; a table point after t_end is named by its
 * line. */
static int check_run(struct loader *ld, const struct case_params *cp, const char *run)
{
    const char *key;
    char msg[512];
    if (params_check(cp, &key, msg, sizeof msg) == 0)
        return 0;
    if (!strcmp(key, "table"))
        return check_table_end(ld, cp, run);
    return origin_error(ld, key, run, "%s", msg);
}

/* The rules for the case, and for each run of a sweep. */
static int check_case(struct loader *ld)
{
    const struct case_def *cd = ld->cd;
    const struct case_sweep *sw = &cd->sweep;
    if (!sw->def)
        return check_run(ld, &cd->params, "");
    if (cd->run == RUN_STATIC)
        return origin_error(ld, sw->def->name, "", "a static case solves one curve and does "
                            "not sweep: list one value");
    for (int i = 0; i < sw->n; i++) {
        struct case_params cp = cd->params;
        param_set(&cp, sw->def, sw->values[i]);
        char run[160];
        snprintf(run, sizeof run, " (in the run with %s = %.100s)", sw->def->name,
                 sw->labels[i]);
        if (check_run(ld, &cp, run) != 0)
            return -1;
    }
    return 0;
}

/* ---- Entry points ------------------------------------------------------------------- */

static int apply_set(struct loader *ld, struct apply_state *as, const char *set)
{
    const char *eq = strchr(set, '=');
    if (!eq || eq == set)
        return err_set(ld->err, ld->errlen, "--set %.200s: expected KEY=VALUE, e.g. "
                       "--set h=0.04mm", set);
    char *key = strndup(set, (size_t)(eq - set));
    char *value = strdup(eq + 1);
    int rc = key && value ? 0 : out_of_memory(ld);
    if (rc == 0) {
        char *dot = strchr(key, '.');
        if (dot)
            *dot = '\0';
        struct source s = {"--set", NULL, dot ? text_trim(key) : NULL,
                           text_trim(dot ? dot + 1 : key), text_trim(value)};
        rc = apply_entry(ld, as, &s);
    }
    free(key);
    free(value);
    return rc;
}

static int apply_sets(struct loader *ld, const char *const *sets, int n_sets)
{
    struct apply_state *as = calloc(1, sizeof *as);
    if (!as)
        return out_of_memory(ld);
    as->kind = FROM_COMMAND_LINE;
    int rc = 0;
    for (int i = 0; i < n_sets && rc == 0; i++)
        rc = apply_set(ld, as, sets[i]);
    free(as);
    return rc;
}

/* A fresh case at the defaults, named after PATH. */
static int case_begin(struct loader *ld, const char *path)
{
    struct case_def *cd = ld->cd;
    memset(cd, 0, sizeof *cd);
    params_defaults(&cd->params);
    if (strlen(path) >= sizeof cd->path)
        return err_set(ld->err, ld->errlen, "%.200s...: the path is longer than %zu bytes",
                       path, sizeof cd->path - 1);
    memcpy(cd->path, path, strlen(path) + 1);
    path_stem(path, cd->name, sizeof cd->name);
    cd->store = calloc(1, sizeof *cd->store);
    return cd->store ? 0 : out_of_memory(ld);
}

/* After the files (rc is how they went): the overrides, the checks, and on
 * any failure nothing kept. */
/* The overrides as given, for what the results record of their inputs. */
static int keep_sets(struct loader *ld, const char *const *sets, int n_sets)
{
    struct case_store *st = ld->cd->store;
    st->sets = n_sets > 0 ? calloc((size_t)n_sets, sizeof *st->sets) : NULL;
    if (n_sets > 0 && !st->sets)
        return out_of_memory(ld);
    for (int i = 0; i < n_sets; i++) {
        if (!(st->sets[i] = strdup(sets[i])))
            return out_of_memory(ld);
        st->n_sets++;
    }
    return 0;
}

static int case_end(struct loader *ld, int rc, const char *const *sets, int n_sets)
{
    if (rc == 0)
        rc = apply_sets(ld, sets, n_sets);
    if (rc == 0)
        rc = keep_sets(ld, sets, n_sets);
    if (rc == 0)
        rc = check_case(ld);
    if (rc != 0)
        case_free(ld->cd);
    return rc;
}

int case_load(const char *path, const char *const *sets, int n_sets,
              struct case_def *cd, char *err, size_t errlen)
{
    struct loader ld = {cd, err, errlen};
    int rc = case_begin(&ld, path);
    struct ini_doc doc = {0};
    const char *file = rc == 0 ? keep_file(cd, path) : NULL;
    if (rc == 0 && !file)
        rc = out_of_memory(&ld);
    if (rc == 0)
        rc = ini_doc_read(&doc, file, err, errlen) != 0 ? -1 : 0;
    const struct ini_entry *valve = NULL;
    if (rc == 0)
        rc = read_case_section(&ld, &doc, file, &valve);
    if (rc == 0) {
        struct source by = source_of(valve, file);
        rc = load_valve_files(&ld, cd->valve_path, &by);
    }
    if (rc == 0)
        rc = apply_doc(&ld, &doc, file, FILE_CASE);
    ini_doc_free(&doc);
    return case_end(&ld, rc, sets, n_sets);
}

int case_load_valve(const char *path, struct case_def *cd, char *err, size_t errlen)
{
    return case_load_valve_sets(path, NULL, 0, cd, err, errlen);
}

int case_load_valve_sets(const char *path, const char *const *sets, int n_sets,
                         struct case_def *cd, char *err, size_t errlen)
{
    struct loader ld = {cd, err, errlen};
    int rc = case_begin(&ld, path);
    if (rc == 0) {
        memcpy(cd->valve_path, cd->path, sizeof cd->valve_path);
        rc = load_valve_files(&ld, path, NULL);
    }
    return case_end(&ld, rc, sets, n_sets);
}

void case_free(struct case_def *cd)
{
    struct case_store *st = cd->store;
    if (!st)
        return;
    for (size_t i = 0; i < st->n_files; i++)
        free(st->files[i]);
    free(st->files);
    flow_table_free(&st->table);
    for (size_t i = 0; i < st->n_sweep; i++)
        free(st->sweep_labels[i]);
    free(st->sweep_labels);
    free(st->sweep_values);
    for (size_t i = 0; i < st->n_sets; i++)
        free(st->sets[i]);
    free(st->sets);
    free(st);
    cd->store = NULL;
    memset(cd->origin, 0, sizeof cd->origin);
    memset(&cd->sweep, 0, sizeof cd->sweep);
    cd->params.input.table_t = cd->params.input.table_Q = NULL;
    cd->params.input.n_table = 0;
}

size_t case_files_read(const struct case_def *cd, const char *const **files)
{
    *files = cd->store ? (const char *const *)cd->store->files : NULL;
    return cd->store ? cd->store->n_files : 0;
}

size_t case_overrides(const struct case_def *cd, const char *const **sets)
{
    *sets = cd->store ? (const char *const *)cd->store->sets : NULL;
    return cd->store ? cd->store->n_sets : 0;
}

int case_rename(struct case_def *cd, const char *name, char *err, size_t errlen)
{
    size_t n = strlen(name);
    if (n == 0 || n > 64 || strspn(name, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                          "0123456789._+-") != n || name[0] == '.' ||
        name[0] == '-')
        return err_set(err, errlen, "--name '%.80s': expected 1 to 64 letters, digits and "
                       "'.', '_', '+', '-', not starting with '.' or '-'", name);
    memcpy(cd->name, name, n + 1);
    return 0;
}
