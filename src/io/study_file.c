/* study_file.c — study files, read with io/ini_doc and checked against the
 * parameter and measure tables. */
#include "io/study_file.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/ini_doc.h"
#include "model/units.h"
#include "util/error.h"
#include "util/path.h"
#include "util/text.h"

#define MAX_WORDS 16
#define DEFAULT_SEED 1

/* What the loader works on: the file, the study being filled, the error. */
struct reader {
    const struct ini_doc *doc;
    struct study_file *sf;
    char *err;
    size_t errlen;
};

static int fail(struct reader *r, const struct ini_entry *e, const char *fmt, const char *msg)
{
    return ini_entry_fail(r->doc, e, 0, r->err, r->errlen, fmt, msg);
}

/* ---- Words and values ----------------------------------------------------------- */

struct words {
    char buf[1024];
    char *w[MAX_WORDS];
    int n;
};

static int split_words(const char *text, struct words *ws)
{
    snprintf(ws->buf, sizeof ws->buf, "%s", text);
    ws->n = 0;
    char *save = NULL;
    for (char *t = strtok_r(ws->buf, " \t", &save); t; t = strtok_r(NULL, " \t", &save)) {
        if (ws->n == MAX_WORDS)
            return -1;
        ws->w[ws->n++] = t;
    }
    return strlen(text) < sizeof ws->buf ? 0 : -1;
}

static int is_number(const char *word)
{
    char *end;
    strtod(word, &end);
    return end != word && *end == '\0';
}

/* The value starting at word *i: a number and the unit after it, if the
 * next word is not a number itself. */
static int take_value(const struct words *ws, int *i, const struct param_def *d, double *si,
                      char *msg, size_t msglen)
{
    if (*i >= ws->n)
        return err_set(msg, msglen, "a value is missing: expected %s",
                       units_kind_describe(d->kind));
    char text[256];
    snprintf(text, sizeof text, "%s", ws->w[(*i)++]);
    if (*i < ws->n && !is_number(ws->w[*i]) && strcmp(ws->w[*i], "sd") != 0) {
        size_t n = strlen(text);
        snprintf(text + n, sizeof text - n, " %s", ws->w[(*i)++]);
    }
    return units_parse(text, d->kind, si, msg, msglen);
}

/* One value of a list: a number with its unit, or a choice's word. */
static int list_value(const char *text, const struct param_def *d, double *si, char *msg,
                      size_t msglen)
{
    while (isspace((unsigned char)*text))
        text++;
    if (d->kind == UK_CHOICE) {
        char copy[256];
        snprintf(copy, sizeof copy, "%s", text);
        const char *word = text_trim(copy);
        int index = param_choice_index(d, word);
        if (index < 0)
            return err_set(msg, msglen, "'%s' is not one of %s", word, d->choices);
        *si = index;
        return 0;
    }
    return units_parse(text, d->kind, si, msg, msglen);
}

/* ---- [vary] and [grid] ---------------------------------------------------------- */

/* "V1, V2, V3": the levels of a key, stored in the study file. */
static int parse_list(struct reader *r, const struct ini_entry *e, const struct param_def *d,
                      struct design_levels *lv)
{
    struct study_file *sf = r->sf;
    size_t cap = 1;
    for (const char *p = e->value; *p; p++)
        cap += *p == ',';
    double *values = malloc(cap * sizeof *values);
    double **grown = realloc(sf->levels, (sf->n_levels + 1) * sizeof *grown);
    if (!values || !grown) {
        free(values);
        if (grown)
            sf->levels = grown;
        return err_set(r->err, r->errlen, "out of memory");
    }
    sf->levels = grown;
    sf->levels[sf->n_levels++] = values;
    size_t n = 0;
    const char *start = e->value;
    for (;;) {
        const char *comma = strchr(start, ',');
        char item[256], msg[512];
        size_t len = comma ? (size_t)(comma - start) : strlen(start);
        snprintf(item, sizeof item, "%.*s", (int)len, start);
        if (list_value(item, d, &values[n], msg, sizeof msg) != 0)
            return ini_entry_fail(r->doc, e, (size_t)(start - e->value), r->err, r->errlen,
                                  "%s", msg);
        n++;
        if (!comma)
            break;
        start = comma + 1;
    }
    *lv = (struct design_levels){.kind = LEVELS_LIST, .values = values, .n = (long)n};
    return 0;
}

/* "range LO HI N" or "logrange LO HI N". */
static int parse_range(struct reader *r, const struct ini_entry *e, const struct param_def *d,
                       const struct words *ws, struct design_levels *lv)
{
    char msg[512];
    int i = 1;
    long n = 0;
    lv->kind = strcmp(ws->w[0], "logrange") == 0 ? LEVELS_LOG : LEVELS_LINEAR;
    if (take_value(ws, &i, d, &lv->lo, msg, sizeof msg) != 0 ||
        take_value(ws, &i, d, &lv->hi, msg, sizeof msg) != 0)
        return fail(r, e, "%s", msg);
    if (i != ws->n - 1 || units_parse_count(ws->w[i], 2, DESIGN_MAX_RUNS, &n, msg, sizeof msg) != 0)
        return fail(r, e, "%s", i == ws->n - 1 ? msg
                                               : "expected 'range LO HI N' with N points, "
                                                 "e.g. 'range 0.02 mm 0.1 mm 17'");
    lv->n = n;
    return 0;
}

/* "normal MEAN sd SD" or "uniform LO HI". */
static int parse_dist(struct reader *r, const struct ini_entry *e, const struct param_def *d,
                      const struct words *ws, struct design_dist *dist)
{
    char msg[512];
    int i = 1;
    if (!strcmp(ws->w[0], "normal")) {
        dist->kind = DIST_NORMAL;
        if (take_value(ws, &i, d, &dist->mean, msg, sizeof msg) != 0)
            return fail(r, e, "%s", msg);
        if (i >= ws->n || strcmp(ws->w[i], "sd") != 0)
            return fail(r, e, "%s", "expected 'normal MEAN sd SD', e.g. 'normal 0.05 mm sd "
                                    "0.004 mm'");
        i++;
        if (take_value(ws, &i, d, &dist->sd, msg, sizeof msg) != 0)
            return fail(r, e, "%s", msg);
    } else {
        dist->kind = DIST_UNIFORM;
        if (take_value(ws, &i, d, &dist->lo, msg, sizeof msg) != 0 ||
            take_value(ws, &i, d, &dist->hi, msg, sizeof msg) != 0)
            return fail(r, e, "%s", msg);
    }
    if (i != ws->n)
        return fail(r, e, "%s", "unexpected words after the distribution");
    return 0;
}

/* Keys a transient of this case does not read: varying them would change
 * nothing. NULL when the key is read. */
static const char *ignored_by_case(const struct param_def *d, const struct case_params *cp)
{
    if (!strcmp(d->section, "static") || !strcmp(d->section, "datasheet"))
        return "is not used by a transient";
    if (!strcmp(d->name, "t_ramp") && cp->input.profile != INPUT_RAMP)
        return "is used by a ramp only, and the case's profile is not a ramp";
    if ((!strcmp(d->name, "table") || !strcmp(d->name, "table_file")) &&
        cp->input.profile != INPUT_TABLE)
        return "is used by a table profile only";
    if (cp->input.profile == INPUT_TABLE && !strcmp(d->name, "Q1"))
        return "is not used with a table profile (the table gives the flow)";
    int spool = !strcmp(d->section, "spool") || !strcmp(d->name, "Vdc");
    if (spool && cp->valve.variant != VARIANT_TWO_STAGE)
        return "belongs to the damping spool, which this valve has not";
    if (!strcmp(d->section, "setting") &&
        strcmp(d->name, param_setting_name(cp->valve.setting)) != 0)
        return "is not how the case sets the pilot: vary the setting key the case uses";
    return NULL;
}

static int read_key(struct reader *r, const struct ini_entry *e, int outer)
{
    struct study_file *sf = r->sf;
    const struct param_def *d = param_find(e->key);
    if (!d)
        return fail(r, e, "%s", "unknown key (see 'prv params' for the keys)");
    if (d->kind == UK_TABLE || d->kind == UK_PRESSURE_LIST)
        return fail(r, e, "%s", "a table or a list cannot be varied");
    const char *why = ignored_by_case(d, &sf->case_def.params);
    if (why)
        return ini_entry_fail(r->doc, e, 0, r->err, r->errlen, "%s %s", d->name, why);
    for (size_t i = 0; i < sf->n_keys; i++)
        if (sf->keys[i].param == d)
            return fail(r, e, "%s", "is varied in [vary] already");
    for (size_t i = 0; i < sf->n_outer; i++)
        if (sf->outer[i].param == d)
            return fail(r, e, "%s", "is in [grid] already");
    struct words ws;
    if (split_words(e->value, &ws) != 0 || ws.n == 0)
        return fail(r, e, "%s", "expected a distribution, a range or a list of values");
    struct design_key k = {.param = d};
    int rc;
    if (!strcmp(ws.w[0], "normal") || !strcmp(ws.w[0], "uniform"))
        rc = outer ? fail(r, e, "%s", "[grid] takes lists or ranges, not distributions")
                   : parse_dist(r, e, d, &ws, &k.dist);
    else if (!strcmp(ws.w[0], "range") || !strcmp(ws.w[0], "logrange"))
        rc = parse_range(r, e, d, &ws, &k.levels);
    else
        rc = parse_list(r, e, d, &k.levels);
    if (rc != 0)
        return -1;
    char msg[512];
    if (design_key_check(&k, sf->def.spec.kind, outer, msg, sizeof msg) != 0)
        return fail(r, e, "%s", msg);
    struct design_key **list = outer ? &sf->outer : &sf->keys;
    size_t *n = outer ? &sf->n_outer : &sf->n_keys;
    struct design_key *grown = realloc(*list, (*n + 1) * sizeof *grown);
    if (!grown)
        return err_set(r->err, r->errlen, "out of memory");
    *list = grown;
    grown[(*n)++] = k;
    return 0;
}

/* ---- [spec] --------------------------------------------------------------------- */

/* "overshoot_bar <= 3": ini_doc splits at '=', leaving the operator's first
 * character at the end of the key. */
static int read_cond(struct reader *r, const struct ini_entry *e, struct summary_cond *c)
{
    char key[SUMMARY_KEY_MAX + 2], msg[512];
    snprintf(key, sizeof key, "%s", e->key);
    size_t n = strlen(key);
    char op_char = n ? key[n - 1] : '\0';
    if (op_char != '<' && op_char != '>')
        return fail(r, e, "%s", "expected 'MEASURE <= VALUE' or 'MEASURE >= VALUE'");
    key[n - 1] = '\0';
    const char *name = text_trim(key);
    const struct measure_def *m = measure_find(name);
    if (!m)
        return fail(r, e, "%s", "not a measure: the keys are those of NAME.metrics.json");
    double value;
    char *end;
    value = strtod(e->value, &end);
    if (end == e->value)
        return fail(r, e, "%s", "expected a number after the operator");
    while (isspace((unsigned char)*end))
        end++;
    if (*end) {
        /* a unit written out must be the measure's own kind */
        double si;
        if (m->kind == UK_NONE || units_parse(e->value, m->kind, &si, msg, sizeof msg) != 0)
            return fail(r, e, "%s", m->kind == UK_NONE ? "this measure takes a plain number"
                                                       : msg);
        value = measure_to_display(m, si);
    }
    enum summary_op op = op_char == '<' ? SUMMARY_LE : SUMMARY_GE;
    if (summary_cond_set(c, name, op, value, msg, sizeof msg) != 0)
        return fail(r, e, "%s", msg);
    return 0;
}

static int read_spec(struct reader *r)
{
    size_t n = 0;
    for (size_t i = 0; i < r->doc->n; i++)
        n += !strcmp(r->doc->entries[i].section, "spec");
    r->sf->conds = calloc(n ? n : 1, sizeof *r->sf->conds);
    if (!r->sf->conds)
        return err_set(r->err, r->errlen, "out of memory");
    for (size_t i = 0; i < r->doc->n; i++) {
        const struct ini_entry *e = &r->doc->entries[i];
        if (!strcmp(e->section, "spec") &&
            read_cond(r, e, &r->sf->conds[r->sf->def.n_conds++]) != 0)
            return -1;
    }
    r->sf->def.conds = r->sf->conds;
    return 0;
}

/* ---- [study] -------------------------------------------------------------------- */

static int yes_no(struct reader *r, const struct ini_entry *e, int *out)
{
    if (!strcmp(e->value, "yes") || !strcmp(e->value, "no")) {
        *out = e->value[0] == 'y';
        return 0;
    }
    return fail(r, e, "%s", "expected yes or no");
}

static int read_figures(struct reader *r, const struct ini_entry *e)
{
    struct study_file *sf = r->sf;
    char list[1024];
    snprintf(list, sizeof list, "%s", e->value);
    char *save = NULL;
    for (char *k = strtok_r(list, ", \t", &save); k; k = strtok_r(NULL, ", \t", &save)) {
        const struct measure_def *m = measure_find(k);
        if (!m || !(m->runs & MEASURE_TRANSIENT))
            return ini_entry_fail(r->doc, e, 0, r->err, r->errlen,
                                  "'%s' is not a measure of a transient", k);
        if (sf->n_figures == STUDY_MAX_FIGURES)
            return fail(r, e, "%s", "too many measures to draw");
        sf->figures[sf->n_figures++] = m;
    }
    return 0;
}

/* The case named by `case`, relative to the study file. */
static int load_case(struct reader *r, const struct ini_entry *e, const char *const *sets,
                     int n_sets)
{
    char path[CASE_PATH_MAX + 1100];
    path_beside(r->sf->path, e->value, path, sizeof path);
    char msg[2048];
    if (case_load(path, sets, n_sets, &r->sf->case_def, msg, sizeof msg) != 0)
        return fail(r, e, "%s", msg);
    if (r->sf->case_def.run != RUN_TRANSIENT)
        return fail(r, e, "%s", "a study runs transients: the case is a static one");
    if (r->sf->case_def.sweep.def)
        return fail(r, e, "%s", "the case sweeps a key already: give the study one value "
                                "and vary the key here");
    r->sf->def.base = r->sf->case_def.params;
    return 0;
}

static int read_study_section(struct reader *r, const char *const *sets, int n_sets)
{
    struct study_def *sd = &r->sf->def;
    const struct ini_entry *case_key = NULL, *design = NULL, *runs = NULL;
    sd->spec.seed = DEFAULT_SEED;
    for (size_t i = 0; i < r->doc->n; i++) {
        const struct ini_entry *e = &r->doc->entries[i];
        char msg[512];
        long v;
        if (strcmp(e->section, "study") != 0)
            continue;
        if (!strcmp(e->key, "case")) {
            case_key = e;
        } else if (!strcmp(e->key, "design")) {
            design = e;
            if (design_kind_parse(e->value, &sd->spec.kind, msg, sizeof msg) != 0)
                return fail(r, e, "%s", msg);
        } else if (!strcmp(e->key, "runs")) {
            runs = e;
            if (units_parse_count(e->value, 1, DESIGN_MAX_RUNS, &v, msg, sizeof msg) != 0)
                return fail(r, e, "%s", msg);
            sd->spec.runs = v;
        } else if (!strcmp(e->key, "seed")) {
            if (units_parse_count(e->value, 0, 4294967295L, &v, msg, sizeof msg) != 0)
                return fail(r, e, "%s", msg);
            sd->spec.seed = (unsigned long)v;
        } else if (!strcmp(e->key, "traces")) {
            if (yes_no(r, e, &sd->traces) != 0)
                return -1;
        } else if (!strcmp(e->key, "figures")) {
            if (read_figures(r, e) != 0)
                return -1;
        } else {
            return fail(r, e, "%s", "unknown key: expected case, design, runs, seed, traces "
                                    "or figures");
        }
    }
    if (!case_key || !design)
        return err_set(r->err, r->errlen, "%s: [study] needs 'case = FILE' and 'design = "
                       "grid|monte-carlo|lhs|sobol'", r->sf->path);
    if (sd->spec.kind == DESIGN_GRID && runs)
        return fail(r, runs, "%s", "a grid design runs every combination of its values: "
                                   "give no runs");
    if (sd->spec.kind != DESIGN_GRID && !runs)
        return err_set(r->err, r->errlen, "%s: [study] runs: missing: a %s design needs the "
                       "number of runs", r->sf->path, design_kind_name(sd->spec.kind));
    return load_case(r, case_key, sets, n_sets);
}

static int check_sections(struct reader *r)
{
    static const char *const known[] = {"study", "vary", "grid", "spec"};
    for (size_t i = 0; i < r->doc->n; i++) {
        const struct ini_entry *e = &r->doc->entries[i];
        int ok = 0;
        for (size_t k = 0; k < sizeof known / sizeof known[0]; k++)
            ok |= !strcmp(e->section, known[k]);
        if (!ok)
            return fail(r, e, "%s", "unknown section: expected [study], [vary], [grid] or [spec]");
    }
    return 0;
}

static void default_figures(struct study_file *sf)
{
    static const char *const keys[] = {"zeta", "overshoot_bar", "t_settle_ms"};
    if (sf->n_figures)
        return;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        sf->figures[sf->n_figures++] = measure_find(keys[i]);
}

int study_file_load(const char *path, const char *const *sets, int n_sets,
                    struct study_file *sf, char *err, size_t errlen)
{
    memset(sf, 0, sizeof *sf);
    snprintf(sf->path, sizeof sf->path, "%s", path);
    struct ini_doc doc;
    int rc = ini_doc_read(&doc, path, err, errlen);
    struct reader r = {&doc, sf, err, errlen};
    if (rc == 0)
        rc = check_sections(&r);
    if (rc == 0)
        rc = read_study_section(&r, sets, n_sets);
    for (size_t i = 0; rc == 0 && i < doc.n; i++) {
        const struct ini_entry *e = &doc.entries[i];
        int outer = !strcmp(e->section, "grid");
        if (outer || !strcmp(e->section, "vary"))
            rc = read_key(&r, e, outer);
    }
    if (rc == 0 && sf->n_keys == 0)
        rc = err_set(err, errlen, "%s: [vary] is empty: name at least one key to vary", path);
    if (rc == 0)
        rc = read_spec(&r);
    ini_doc_free(&doc);
    if (rc != 0)
        return -1;
    path_stem(path, sf->def.name, sizeof sf->def.name);
    sf->def.spec.keys = sf->keys;
    sf->def.spec.n_keys = sf->n_keys;
    sf->def.spec.outer = sf->outer;
    sf->def.spec.n_outer = sf->n_outer;
    default_figures(sf);
    /* A truncation without mass, too many runs: the design says so now, not
     * after the case has been loaded on every rank. */
    if (design_build(&sf->def.spec, &sf->design, err, errlen) != 0)
        return err_prefix(err, errlen, "%s: ", path);
    return 0;
}

void study_file_free(struct study_file *sf)
{
    case_free(&sf->case_def);
    for (size_t i = 0; i < sf->n_levels; i++)
        free(sf->levels[i]);
    free(sf->levels);
    free(sf->keys);
    free(sf->outer);
    free(sf->conds);
    design_free(&sf->design);
    memset(sf, 0, sizeof *sf);
}
