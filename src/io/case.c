/* case.c — reading case and valve files with inih, checked against the
 * parameter table. */
#include "io/case.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#define MAX_ENTRIES 256

struct ini_entry {
    char section[64], key[64], value[256];
    int line;
};

struct ini_doc {
    const char *path;
    struct ini_entry entries[MAX_ENTRIES];
    size_t n;
    int overflow;
};

/* inih reads through this so that each key knows its line. */
struct line_reader {
    FILE *fp;
    int line;
};

static char *read_counted_line(char *str, int num, void *stream)
{
    struct line_reader *lr = stream;
    char *got = fgets(str, num, lr->fp);
    if (got)
        lr->line++;
    return got;
}

struct parse_ctx {
    struct ini_doc *doc;
    struct line_reader *reader;
};

static void copy_str(char *dst, size_t dstlen, const char *src)
{
    snprintf(dst, dstlen, "%s", src);
}

static int collect_entry(void *user, const char *section, const char *key, const char *value)
{
    struct parse_ctx *pc = user;
    struct ini_doc *doc = pc->doc;
    if (doc->n == MAX_ENTRIES) {
        doc->overflow = pc->reader->line;
        return 0;
    }
    struct ini_entry *e = &doc->entries[doc->n++];
    copy_str(e->section, sizeof e->section, section);
    copy_str(e->key, sizeof e->key, key);
    copy_str(e->value, sizeof e->value, value);
    e->line = pc->reader->line;
    return 1;
}

static int doc_read(struct ini_doc *doc, const char *path, char *err, size_t errlen)
{
    memset(doc, 0, sizeof *doc);
    doc->path = path;
    struct line_reader lr = {fopen(path, "r"), 0};
    if (!lr.fp) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    struct parse_ctx pc = {doc, &lr};
    int rc = ini_parse_stream(read_counted_line, &lr, collect_entry, &pc);
    fclose(lr.fp);
    if (doc->overflow) {
        snprintf(err, errlen, "%s:%d: more than %d keys", path, doc->overflow, MAX_ENTRIES);
        return -1;
    }
    if (rc != 0) {
        snprintf(err, errlen, "%s:%d: syntax error: expected '[section]' or 'key = value'",
                 path, rc);
        return -1;
    }
    return 0;
}

/* ---- Values ---------------------------------------------------------------- */

static void describe_range(const struct param_def *d, char *out, size_t outlen)
{
    const char *unit = d->unit ? d->unit : "";
    const char *space = d->unit ? " " : "";
    snprintf(out, outlen, "%s %.6g%s%s and <= %.6g%s%s", d->min_open ? ">" : ">=",
             param_display(d, d->min), space, unit, param_display(d, d->max), space, unit);
}

static int parse_choice(const struct param_def *d, const char *value, double *si,
                        char *msg, size_t msglen)
{
    int index = param_choice_index(d, value);
    if (index < 0) {
        char words[128];
        copy_str(words, sizeof words, d->choices);
        for (char *p = words; *p; p++)
            if (*p == '|')
                *p = '/';
        snprintf(msg, msglen, "expected one of %s, got '%s'", words, value);
        return -1;
    }
    *si = index;
    return 0;
}

/* "0 ms 0 L/min; 20 ms 9.24 L/min": each pair is a time and a flow. */
static int parse_table(struct input_params *in, const char *value, char *msg, size_t msglen)
{
    char buf[256];
    copy_str(buf, sizeof buf, value);
    in->n_table = 0;
    char *save = NULL;
    for (char *pair = strtok_r(buf, ";", &save); pair; pair = strtok_r(NULL, ";", &save)) {
        char t_text[64], t_unit[16], q_text[64], q_unit[16];
        if (sscanf(pair, "%63s %15s %63s %15s", t_text, t_unit, q_text, q_unit) != 4) {
            snprintf(msg, msglen, "expected 'TIME UNIT FLOW UNIT' pairs separated by ';', "
                     "got '%s'", pair);
            return -1;
        }
        if (in->n_table == INPUT_TABLE_MAX) {
            snprintf(msg, msglen, "more than %d table points", INPUT_TABLE_MAX);
            return -1;
        }
        char t_full[96], q_full[96];
        snprintf(t_full, sizeof t_full, "%s %s", t_text, t_unit);
        snprintf(q_full, sizeof q_full, "%s %s", q_text, q_unit);
        int i = in->n_table;
        if (units_parse(t_full, UK_TIME, &in->table_t[i], msg, msglen) != 0 ||
            units_parse(q_full, UK_FLOW, &in->table_Q[i], msg, msglen) != 0)
            return -1;
        if (i > 0 && in->table_t[i] <= in->table_t[i - 1]) {
            snprintf(msg, msglen, "table times must increase: '%s'", pair);
            return -1;
        }
        in->n_table++;
    }
    if (in->n_table < 2) {
        snprintf(msg, msglen, "a table needs at least two points");
        return -1;
    }
    return 0;
}

/* "50 bar, 100 bar, 150 bar" */
static int parse_pressure_list(const struct param_def *d, struct datasheet_params *ds,
                               const char *value, char *msg, size_t msglen)
{
    char buf[256];
    copy_str(buf, sizeof buf, value);
    ds->n_settings = 0;
    char *save = NULL;
    for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
        if (ds->n_settings == DATASHEET_MAX_SETTINGS) {
            snprintf(msg, msglen, "more than %d settings", DATASHEET_MAX_SETTINGS);
            return -1;
        }
        double *p = &ds->settings[ds->n_settings];
        if (units_parse(item, UK_PRESSURE, p, msg, msglen) != 0)
            return -1;
        if (!(*p > 0.0) || *p > d->max) {
            snprintf(msg, msglen, "'%s' is out of range: expected a pressure > 0 bar", item);
            return -1;
        }
        ds->n_settings++;
    }
    return 0;
}

static int in_range(const struct param_def *d, double si)
{
    if (d->min_open ? !(si > d->min) : !(si >= d->min))
        return 0;
    return si <= d->max;
}

static int parse_value(struct case_def *cd, const struct param_def *d, const char *value,
                       char *msg, size_t msglen)
{
    double si;
    if (d->kind == UK_TABLE)
        return parse_table(&cd->params.input, value, msg, msglen);
    if (d->kind == UK_PRESSURE_LIST)
        return parse_pressure_list(d, &cd->params.datasheet, value, msg, msglen);
    if (d->kind == UK_CHOICE) {
        if (parse_choice(d, value, &si, msg, msglen) != 0)
            return -1;
    } else {
        if (units_parse(value, d->kind, &si, msg, msglen) != 0)
            return -1;
        if (!in_range(d, si)) {
            char range[128];
            describe_range(d, range, sizeof range);
            snprintf(msg, msglen, "'%s' is out of range: expected %s", value, range);
            return -1;
        }
    }
    param_set(&cd->params, d, si);
    return 0;
}

/* "0.04 mm, 0.05 mm, 0.06 mm": each value checked like a single one. */
static int parse_sweep(struct case_def *cd, const struct param_def *d, const char *value,
                       char *msg, size_t msglen)
{
    if (cd->sweep.def) {
        snprintf(msg, msglen, "a case sweeps one key; '%s' is swept already", cd->sweep.def->name);
        return -1;
    }
    if (d->kind == UK_CHOICE || d->kind == UK_TABLE) {
        snprintf(msg, msglen, "only a numeric key can be swept");
        return -1;
    }
    char buf[256];
    copy_str(buf, sizeof buf, value);
    struct case_sweep *sw = &cd->sweep;
    char *save = NULL;
    for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
        while (isspace((unsigned char)*item))
            item++;
        if (sw->n == CASE_SWEEP_MAX) {
            snprintf(msg, msglen, "more than %d sweep values", CASE_SWEEP_MAX);
            return -1;
        }
        if (parse_value(cd, d, item, msg, msglen) != 0)
            return -1;
        sw->values[sw->n] = param_get(&cd->params, d);
        copy_str(sw->labels[sw->n], sizeof sw->labels[0], item);
        size_t n = strlen(sw->labels[sw->n]);
        while (n && isspace((unsigned char)sw->labels[sw->n][n - 1]))
            sw->labels[sw->n][--n] = '\0';
        sw->n++;
    }
    if (sw->n < 2) {
        snprintf(msg, msglen, "a sweep needs at least two values");
        return -1;
    }
    sw->def = d;
    param_set(&cd->params, d, sw->values[0]);
    return 0;
}

void case_member_name(const struct case_def *cd, int i, char *out, size_t outlen)
{
    char label[32];
    size_t k = 0;
    for (const char *p = cd->sweep.labels[i]; *p && k + 1 < sizeof label; p++)
        if (!isspace((unsigned char)*p))
            label[k++] = *p;
    label[k] = '\0';
    snprintf(out, outlen, "%s-%s-%s", cd->name, cd->sweep.def->name, label);
}

/* ---- Applying a file ------------------------------------------------------- */

static int entry_error(char *err, size_t errlen, const char *file, int line,
                       const char *section, const char *key, const char *msg)
{
    if (line > 0)
        snprintf(err, errlen, "%s:%d: [%s] %s: %s", file, line, section, key, msg);
    else
        snprintf(err, errlen, "%s: [%s] %s: %s", file, section, key, msg);
    return -1;
}

static size_t param_index(const struct param_def *d)
{
    size_t count;
    return (size_t)(d - param_table(&count));
}

static int is_setting_key(const struct param_def *d)
{
    return strcmp(d->section, "setting") == 0;
}

/* State of one file being applied: which keys it set, and where. */
struct apply_state {
    const char *file;
    int allow_sweep;
    int seen_line[CASE_PARAMS_MAX];
    const struct param_def *setting_key;
    int setting_line;
};

static int apply_one(struct case_def *cd, struct apply_state *as, const char *section,
                     const char *key, const char *value, int line, char *err, size_t errlen)
{
    char msg[512];
    const struct param_def *d = param_find(key);
    if (!d)
        return entry_error(err, errlen, as->file, line, section, key,
                           "unknown key (see 'prv params' for the keys)");
    if (section && strcmp(section, d->section) != 0) {
        snprintf(msg, sizeof msg, "belongs in section [%s]", d->section);
        return entry_error(err, errlen, as->file, line, section, key, msg);
    }
    section = d->section;
    size_t i = param_index(d);
    if (as->seen_line[i]) {
        snprintf(msg, sizeof msg, "duplicate key (first set on line %d)", as->seen_line[i]);
        return entry_error(err, errlen, as->file, line, section, key, msg);
    }
    if (is_setting_key(d) && as->setting_key) {
        snprintf(msg, sizeof msg, "the setting is already given as %s on line %d: "
                 "give one of x0, p_crack, p_set", as->setting_key->name, as->setting_line);
        return entry_error(err, errlen, as->file, line, section, key, msg);
    }
    int is_list = as->allow_sweep && strchr(value, ',') && d->kind != UK_TABLE &&
                  d->kind != UK_PRESSURE_LIST;
    if ((is_list ? parse_sweep(cd, d, value, msg, sizeof msg)
                 : parse_value(cd, d, value, msg, sizeof msg)) != 0)
        return entry_error(err, errlen, as->file, line, section, key, msg);
    as->seen_line[i] = line > 0 ? line : -1;
    cd->origin[i] = (struct param_origin){as->file, line};
    if (is_setting_key(d)) {
        as->setting_key = d;
        as->setting_line = line;
        cd->params.valve.setting = strcmp(key, "x0") == 0        ? SETTING_X0
                                   : strcmp(key, "p_crack") == 0 ? SETTING_P_CRACK
                                                                 : SETTING_P_SET;
    }
    return 0;
}

/* [valve] calibrated = d_a d_b ...: names of parameters, nothing else. */
static int read_calibrated(struct case_def *cd, const struct ini_entry *e, const char *file,
                           char *err, size_t errlen)
{
    char names[256];
    copy_str(names, sizeof names, e->value);
    memset(cd->calibrated, 0, sizeof cd->calibrated);
    char *save = NULL;
    for (char *w = strtok_r(names, " ,\t", &save); w; w = strtok_r(NULL, " ,\t", &save)) {
        const struct param_def *d = param_find(w);
        if (!d) {
            char msg[128];
            snprintf(msg, sizeof msg, "'%s' is not a parameter", w);
            return entry_error(err, errlen, file, e->line, "valve", "calibrated", msg);
        }
        cd->calibrated[param_index(d)] = 1;
    }
    return 0;
}

static int apply_doc(struct case_def *cd, const struct ini_doc *doc, int is_case,
                     char *err, size_t errlen)
{
    struct apply_state as = {.file = doc->path, .allow_sweep = is_case};
    for (size_t k = 0; k < doc->n; k++) {
        const struct ini_entry *e = &doc->entries[k];
        if (strcmp(e->section, "case") == 0)
            continue; /* read by read_case_section */
        if (!strcmp(e->section, "valve") && !strcmp(e->key, "calibrated")) {
            if (read_calibrated(cd, e, doc->path, err, errlen) != 0)
                return -1;
            continue;
        }
        if (apply_one(cd, &as, e->section, e->key, e->value, e->line, err, errlen) != 0)
            return -1;
    }
    return 0;
}

/* The directory part of PATH, with a trailing slash, or "" */
static void dir_of(const char *path, char *out, size_t outlen)
{
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path + 1) : 0;
    if (n >= outlen)
        n = outlen - 1;
    memcpy(out, path, n);
    out[n] = '\0';
}

static int read_case_section(struct case_def *cd, const struct ini_doc *doc,
                             char *err, size_t errlen)
{
    int line_of[3] = {0, 0, 0};
    static const char *const keys[3] = {"valve", "run", "title"};
    for (size_t k = 0; k < doc->n; k++) {
        const struct ini_entry *e = &doc->entries[k];
        if (strcmp(e->section, "case") != 0)
            continue;
        int which = -1;
        for (int i = 0; i < 3; i++)
            if (strcmp(e->key, keys[i]) == 0)
                which = i;
        if (which < 0)
            return entry_error(err, errlen, doc->path, e->line, "case", e->key,
                               "unknown key: expected valve, run or title");
        if (line_of[which]) {
            char msg[96];
            snprintf(msg, sizeof msg, "duplicate key (first set on line %d)", line_of[which]);
            return entry_error(err, errlen, doc->path, e->line, "case", e->key, msg);
        }
        line_of[which] = e->line;
        if (which == 0) {
            char dir[CASE_PATH_MAX] = "";
            if (e->value[0] != '/') /* relative to the case file */
                dir_of(doc->path, dir, sizeof dir);
            snprintf(cd->valve_path, sizeof cd->valve_path, "%s%s", dir, e->value);
        } else if (which == 1) {
            if (!strcmp(e->value, "transient"))
                cd->run = RUN_TRANSIENT;
            else if (!strcmp(e->value, "static"))
                cd->run = RUN_STATIC;
            else
                return entry_error(err, errlen, doc->path, e->line, "case", "run",
                                   "expected 'transient' or 'static'");
        } else {
            copy_str(cd->title, sizeof cd->title, e->value);
        }
    }
    if (!line_of[0]) {
        snprintf(err, errlen, "%s: [case] valve: missing: name the valve file, "
                 "e.g. 'valve = valves/paper.ini'", doc->path);
        return -1;
    }
    return 0;
}

/* ---- Cross checks ---------------------------------------------------------- */

static int origin_error(const struct case_def *cd, const char *key, const char *msg,
                        char *err, size_t errlen)
{
    const struct param_def *d = param_find(key);
    const struct param_origin *o = &cd->origin[param_index(d)];
    const char *file = o->file ? o->file : cd->path;
    return entry_error(err, errlen, file, o->line, d->section, key, msg);
}

static int check_consistency(const struct case_def *cd, char *err, size_t errlen)
{
    const struct valve_params *v = &cd->params.valve;
    char msg[256];
    if (v->variant == VARIANT_TWO_STAGE && v->h >= v->d_s / 2) {
        snprintf(msg, sizeof msg, "%.4g mm must be less than d_s/2 = %.4g mm",
                 v->h * 1e3, v->d_s * 500);
        return origin_error(cd, "h", msg, err, errlen);
    }
    if (v->variant == VARIANT_TWO_STAGE && v->d_s >= v->d_p) {
        snprintf(msg, sizeof msg, "%.4g mm must be less than d_p = %.4g mm (A_s < A_p)",
                 v->d_s * 1e3, v->d_p * 1e3);
        return origin_error(cd, "d_s", msg, err, errlen);
    }
    if (cd->run == RUN_STATIC && cd->sweep.def)
        return origin_error(cd, cd->sweep.def->name,
                            "a static case solves one curve and does not sweep: list one value",
                            err, errlen);
    const struct solver_params *s = &cd->params.solver;
    if (s->dt_out > s->t_end) {
        snprintf(msg, sizeof msg, "%.4g ms is longer than t_end = %.4g ms",
                 s->dt_out * 1e3, s->t_end * 1e3);
        return origin_error(cd, "dt_out", msg, err, errlen);
    }
    if (cd->params.input.profile == INPUT_TABLE && cd->params.input.n_table < 2)
        return origin_error(cd, "profile", "'table' needs a [input] table = ... key",
                            err, errlen);
    return 0;
}

/* ---- Entry points ---------------------------------------------------------- */

static int apply_sets(struct case_def *cd, const char *const *sets, int n_sets,
                      char *err, size_t errlen)
{
    struct apply_state as = {.file = "--set"};
    for (int i = 0; i < n_sets; i++) {
        char key[96];
        const char *eq = strchr(sets[i], '=');
        if (!eq || eq == sets[i] || (size_t)(eq - sets[i]) >= sizeof key) {
            snprintf(err, errlen, "--set %s: expected KEY=VALUE, e.g. --set h=0.04mm", sets[i]);
            return -1;
        }
        memcpy(key, sets[i], (size_t)(eq - sets[i]));
        key[eq - sets[i]] = '\0';
        char *name = strchr(key, '.');
        const char *section = NULL;
        if (name) {
            *name++ = '\0';
            section = key;
        } else {
            name = key;
        }
        if (apply_one(cd, &as, section, name, eq + 1, 0, err, errlen) != 0)
            return -1;
    }
    return 0;
}

static void set_name(struct case_def *cd, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    copy_str(cd->name, sizeof cd->name, base);
    size_t n = strlen(cd->name);
    if (n > 4 && strcmp(cd->name + n - 4, ".ini") == 0)
        cd->name[n - 4] = '\0';
}

static int load_valve_doc(struct case_def *cd, char *err, size_t errlen)
{
    struct ini_doc *valve_doc = malloc(sizeof *valve_doc);
    if (!valve_doc)
        return snprintf(err, errlen, "out of memory"), -1;
    int rc = doc_read(valve_doc, cd->valve_path, err, errlen);
    for (size_t k = 0; rc == 0 && k < valve_doc->n; k++)
        if (strcmp(valve_doc->entries[k].section, "case") == 0)
            rc = entry_error(err, errlen, cd->valve_path, valve_doc->entries[k].line, "case",
                             valve_doc->entries[k].key, "a valve file has no [case] section");
    if (rc == 0)
        rc = apply_doc(cd, valve_doc, 0, err, errlen);
    free(valve_doc);
    return rc;
}

int case_load(const char *path, const char *const *sets, int n_sets,
              struct case_def *cd, char *err, size_t errlen)
{
    memset(cd, 0, sizeof *cd);
    params_defaults(&cd->params);
    copy_str(cd->path, sizeof cd->path, path);
    set_name(cd, path);
    struct ini_doc *case_doc = malloc(sizeof *case_doc);
    if (!case_doc)
        return snprintf(err, errlen, "out of memory"), -1;
    case_doc->path = cd->path;
    int rc = doc_read(case_doc, cd->path, err, errlen);
    if (rc == 0)
        rc = read_case_section(cd, case_doc, err, errlen);
    if (rc == 0 && load_valve_doc(cd, err, errlen) != 0) {
        char inner[768];
        copy_str(inner, sizeof inner, err);
        rc = -1;
        if (strstr(inner, "cannot open")) {
            int line = 0;
            for (size_t k = 0; k < case_doc->n; k++)
                if (!strcmp(case_doc->entries[k].section, "case") &&
                    !strcmp(case_doc->entries[k].key, "valve"))
                    line = case_doc->entries[k].line;
            snprintf(err, errlen, "%s:%d: [case] valve: missing valve file (%s)",
                     cd->path, line, inner);
        }
    }
    if (rc == 0)
        rc = apply_doc(cd, case_doc, 1, err, errlen);
    free(case_doc);
    if (rc == 0)
        rc = apply_sets(cd, sets, n_sets, err, errlen);
    if (rc == 0)
        rc = check_consistency(cd, err, errlen);
    return rc;
}

int case_load_valve(const char *path, struct case_def *cd, char *err, size_t errlen)
{
    memset(cd, 0, sizeof *cd);
    params_defaults(&cd->params);
    copy_str(cd->path, sizeof cd->path, path);
    copy_str(cd->valve_path, sizeof cd->valve_path, path);
    set_name(cd, path);
    if (load_valve_doc(cd, err, errlen) != 0)
        return -1;
    return check_consistency(cd, err, errlen);
}
