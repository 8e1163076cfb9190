/* calibration_file.c — reading a calibration file (calibration_file.h). */
#include "io/calibration_file.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/case.h"
#include "io/ini_doc.h"
#include "util/error.h"
#include "util/path.h"

/* What a loaded calibration keeps for its runs: run i's case, whose tables
 * (a flow table) runs[i].params point into. */
struct calibration_store {
    struct case_def *cases[CAL_MAX_RUNS];
};

struct cal_reader {
    struct calibration *cal;
    const struct ini_doc *doc;
    char *err;
    size_t errlen;
};

static int reader_fail(const struct cal_reader *r, const struct ini_entry *e, size_t offset,
                       const char *fmt, ...) PRV_PRINTF(4, 5);

/* "FILE:LINE: [section] key: MESSAGE" */
static int reader_fail(const struct cal_reader *r, const struct ini_entry *e, size_t offset,
                       const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return ini_entry_fail(r->doc, e, offset, r->err, r->errlen, "%s", msg);
}

/* One bound "NUMBER UNIT" of parameter d; offset locates it for messages. */
static int read_bound(const struct cal_reader *r, const struct ini_entry *e,
                      const struct param_def *d, const char *text, size_t len, size_t offset,
                      double *si)
{
    char msg[512], *copy = strndup(text, len);
    if (!copy)
        return err_set(r->err, r->errlen, "out of memory");
    int rc = units_parse(copy, d->kind, si, msg, sizeof msg);
    free(copy);
    return rc == 0 ? 0 : reader_fail(r, e, offset, "%s", msg);
}

/* d_b = 0.4 mm .. 2.5 mm @ 2 mm */
static int read_param(const struct cal_reader *r, const struct ini_entry *e)
{
    struct calibration *cal = r->cal;
    const struct param_def *d = param_find(e->key);
    if (!d || d->kind == UK_CHOICE || d->kind == UK_TABLE || d->kind == UK_PRESSURE_LIST)
        return reader_fail(r, e, 0, "not a numeric parameter (see 'prv params')");
    if (cal->n_params == CAL_MAX_PARAMS)
        return reader_fail(r, e, 0, "more than %d parameters", CAL_MAX_PARAMS);
    const char *v = e->value, *dots = strstr(v, ".."), *at = strchr(v, '@');
    if (!dots || (at && at < dots))
        return reader_fail(r, e, 0, "expected 'LOW UNIT .. HIGH UNIT [@ START UNIT]', got "
                           "'%.200s'", v);
    struct cal_param *cp = &cal->params[cal->n_params];
    size_t hi_at = (size_t)(dots + 2 - v), hi_end = at ? (size_t)(at - v) : strlen(v);
    cp->start = NAN;
    if (read_bound(r, e, d, v, (size_t)(dots - v), 0, &cp->lo) != 0 ||
        read_bound(r, e, d, v + hi_at, hi_end - hi_at, hi_at, &cp->hi) != 0 ||
        (at && read_bound(r, e, d, at + 1, strlen(at + 1), hi_end + 1, &cp->start) != 0))
        return -1;
    char range[96];
    param_format_range(d, range, sizeof range);
    if (!(cp->lo < cp->hi) || !param_in_range(d, cp->lo) || !param_in_range(d, cp->hi))
        return reader_fail(r, e, 0, "the bounds must rise and lie in the parameter's range "
                           "%s", range);
    if (!isnan(cp->start) && (cp->start < cp->lo || cp->start > cp->hi))
        return reader_fail(r, e, hi_end + 1, "the start value lies outside the bounds");
    cp->def = d;
    cal->n_params++;
    return 0;
}

/* Every operand of a target names a run of the file and a known measure. */
static int operand_ok(const struct calibration *cal, const struct claim_operand *op)
{
    return op->is_number || (cal_find_run(cal, op->name) >= 0 && cal_known_measure(op->key));
}

static int read_target(const struct cal_reader *r, const struct ini_entry *e)
{
    struct calibration *cal = r->cal;
    if (cal->n_targets == CAL_MAX_TARGETS)
        return reader_fail(r, e, 0, "more than %d targets", CAL_MAX_TARGETS);
    struct cal_target *t = &cal->targets[cal->n_targets];
    memset(t, 0, sizeof *t);
    char msg[512];
    if (claim_parse(e->value, &t->claim, msg, sizeof msg) != 0)
        return reader_fail(r, e, 0, "%s", msg);
    int trend = t->claim.kind == CLAIM_GREATER || t->claim.kind == CLAIM_LESS;
    if (t->claim.lhs.is_number || !operand_ok(cal, &t->claim.lhs) ||
        (trend && !operand_ok(cal, &t->claim.rhs)))
        return reader_fail(r, e, 0, "an operand names no run of [runs] or no known measure");
    t->name = strdup(e->key);
    t->text = strdup(e->value);
    t->line = e->line;
    cal->n_targets++; /* calibration_file_free frees what was copied */
    return t->name && t->text ? 0 : err_set(r->err, r->errlen, "out of memory");
}

static int read_run(const struct cal_reader *r, const struct ini_entry *e)
{
    struct calibration *cal = r->cal;
    if (cal->n_runs == CAL_MAX_RUNS)
        return reader_fail(r, e, 0, "more than %d runs", CAL_MAX_RUNS);
    struct cal_run *run = &cal->runs[cal->n_runs++];
    run->name = strdup(e->key);
    run->overrides = strdup(e->value);
    run->line = e->line;
    return run->name && run->overrides ? 0 : err_set(r->err, r->errlen, "out of memory");
}

static int copy_path(const struct cal_reader *r, const struct ini_entry *e, char *out,
                     size_t outlen)
{
    if (!e->value[0])
        return reader_fail(r, e, 0, "empty: name a file");
    if (strlen(e->value) >= outlen)
        return reader_fail(r, e, 0, "the path is longer than %zu bytes", outlen - 1);
    memcpy(out, e->value, strlen(e->value) + 1);
    return 0;
}

static int read_setting(const struct cal_reader *r, const struct ini_entry *e)
{
    struct calibration *cal = r->cal;
    char msg[256];
    long count;
    if (!strcmp(e->key, "base"))
        return copy_path(r, e, cal->base_path, sizeof cal->base_path);
    if (!strcmp(e->key, "record"))
        return copy_path(r, e, cal->record_path, sizeof cal->record_path);
    if (!strcmp(e->key, "max_evals") || !strcmp(e->key, "sobol_points")) {
        int evals = !strcmp(e->key, "max_evals");
        if (units_parse_count(e->value, evals ? 1 : 0, 1000000, &count, msg, sizeof msg) != 0)
            return reader_fail(r, e, 0, "%s", msg);
        *(evals ? &cal->max_evals : &cal->sobol_points) = (int)count;
        return 0;
    }
    return reader_fail(r, e, 0, "unknown key: expected base, record, max_evals or "
                       "sobol_points");
}

/* [reasons] d_a = ...: why a parameter's bounds are what they are. */
static int read_reason(const struct cal_reader *r, const struct ini_entry *e)
{
    for (int i = 0; i < r->cal->n_params; i++) {
        struct cal_param *p = &r->cal->params[i];
        if (strcmp(p->def->name, e->key) != 0)
            continue;
        p->reason = strdup(e->value);
        return p->reason ? 0 : err_set(r->err, r->errlen, "out of memory");
    }
    return reader_fail(r, e, 0, "not a parameter of [parameters]");
}

/* Targets name runs, reasons parameters: they are read once every run and
 * parameter is known. */
static int read_entry(const struct cal_reader *r, const struct ini_entry *e, int targets)
{
    if (!strcmp(e->section, "targets"))
        return targets ? read_target(r, e) : 0;
    if (!strcmp(e->section, "reasons"))
        return targets ? read_reason(r, e) : 0;
    if (targets)
        return 0;
    if (!strcmp(e->section, "calibration"))
        return read_setting(r, e);
    if (!strcmp(e->section, "parameters"))
        return read_param(r, e);
    if (!strcmp(e->section, "runs"))
        return read_run(r, e);
    return reader_fail(r, e, 0, "unknown section: expected [calibration], [parameters], "
                       "[reasons], [runs] or [targets]");
}

static int check_complete(const struct calibration *cal, char *err, size_t errlen)
{
    const char *missing = !cal->base_path[0] ? "[calibration] base (the base case file)"
                          : !cal->n_params   ? "[parameters] (what to vary)"
                          : !cal->n_runs     ? "[runs] (the runs of the base case)"
                          : !cal->n_targets  ? "[targets] (what the runs should show)"
                                             : NULL;
    if (missing)
        return err_set(err, errlen, "%s: %s: missing", cal->path, missing);
    for (int i = 0; i < cal->n_params; i++)
        if (!cal->params[i].reason)
            return err_set(err, errlen, "%s: [reasons] %s: missing: say why its bounds are "
                           "what they are", cal->path, cal->params[i].def->name);
    return 0;
}

/* NAME beside the file PATH (util/path.h); "" when too long, which the
 * callers say in their own words. */
static void beside(const char *path, const char *name, char *out, size_t outlen)
{
    if (path_beside(path, name, out, outlen) != 0)
        out[0] = '\0';
}

/* Splits a run's overrides at blanks: "p_set=100bar V1=2L". */
static int split_words(char *text, char ***words, int *n)
{
    *n = 0;
    *words = NULL;
    int cap = 0;
    char *save = NULL;
    for (char *w = strtok_r(text, " \t", &save); w; w = strtok_r(NULL, " \t", &save)) {
        if (*n == cap) {
            char **grown = realloc(*words, (size_t)(cap = cap ? 2 * cap : 8) * sizeof *grown);
            if (!grown)
                return -1;
            *words = grown;
        }
        (*words)[(*n)++] = w;
    }
    return 0;
}

/* The base case with a run's overrides ("" for none), into a new *cd. */
static int load_case(const char *base, const char *overrides, struct case_def **cd, char *msg,
                     size_t msglen)
{
    char *text = strdup(overrides), **sets = NULL;
    int n_sets = 0;
    *cd = malloc(sizeof **cd);
    int rc = text && *cd && split_words(text, &sets, &n_sets) == 0
                 ? case_load(base, (const char *const *)sets, n_sets, *cd, msg, msglen)
                 : err_set(msg, msglen, "out of memory");
    if (rc != 0) {
        free(*cd);
        *cd = NULL;
    }
    free(sets);
    free(text);
    return rc;
}

static void unload_case(struct case_def *cd)
{
    if (cd)
        case_free(cd);
    free(cd);
}

/* The base case, checked as it stands, and each run's: a run's parameters
 * are its case's, whose tables the store keeps. */
static int load_runs(struct calibration *cal, const struct ini_doc *doc, char *err,
                     size_t errlen)
{
    char base[CASE_PATH_MAX], msg[1536];
    beside(cal->path, cal->base_path, base, sizeof base);
    const struct ini_entry *base_entry = ini_doc_find(doc, "calibration", "base");
    struct case_def *plain;
    if (!base[0] || load_case(base, "", &plain, msg, sizeof msg) != 0)
        return ini_entry_fail(doc, base_entry, 0, err, errlen, "%s",
                              base[0] ? msg : "the path is too long");
    snprintf(cal->base_name, sizeof cal->base_name, "%s", plain->name);
    unload_case(plain);
    for (int i = 0; i < cal->n_runs; i++) {
        struct case_def **cd = &cal->store->cases[i];
        if (load_case(base, cal->runs[i].overrides, cd, msg, sizeof msg) != 0)
            return err_set(err, errlen, "%s:%d: [runs] %s: %s", cal->path, cal->runs[i].line,
                           cal->runs[i].name, msg);
        cal->runs[i].params = (*cd)->params;
    }
    return 0;
}

int calibration_file_load(const char *path, struct calibration *cal, char *err,
                          size_t errlen)
{
    memset(cal, 0, sizeof *cal);
    if (strlen(path) >= sizeof cal->path)
        return err_set(err, errlen, "%.200s...: the path is too long", path);
    memcpy(cal->path, path, strlen(path) + 1);
    cal->max_evals = 200;
    cal->sobol_points = 64;
    cal->store = calloc(1, sizeof *cal->store);
    if (!cal->store)
        return err_set(err, errlen, "out of memory");
    struct ini_doc doc;
    int rc = ini_doc_read(&doc, path, err, errlen) != 0 ? -1 : 0;
    struct cal_reader r = {cal, &doc, err, errlen};
    for (int targets = 0; targets < 2; targets++)
        for (size_t k = 0; k < doc.n && rc == 0; k++)
            rc = read_entry(&r, &doc.entries[k], targets);
    if (rc == 0)
        rc = check_complete(cal, err, errlen);
    if (rc == 0)
        rc = load_runs(cal, &doc, err, errlen);
    ini_doc_free(&doc);
    if (rc != 0) {
        calibration_file_free(cal);
        return -1;
    }
    for (int i = 0; i < cal->n_params; i++) {
        struct cal_param *p = &cal->params[i];
        if (isnan(p->start)) /* no start given: the valve file's value */
            p->start = param_get(&cal->runs[0].params, p->def);
        p->best = p->start;
    }
    return 0;
}

void calibration_file_free(struct calibration *cal)
{
    for (int i = 0; i < cal->n_runs; i++) {
        if (cal->store)
            unload_case(cal->store->cases[i]);
        free(cal->runs[i].name);
        free(cal->runs[i].overrides);
    }
    free(cal->store);
    for (int i = 0; i < cal->n_targets; i++) {
        free(cal->targets[i].name);
        free(cal->targets[i].text);
    }
    for (int i = 0; i < cal->n_params; i++)
        free(cal->params[i].reason);
    memset(cal, 0, sizeof *cal);
}

void calibration_file_record_path(const struct calibration *cal, char *out, size_t outlen)
{
    beside(cal->path, cal->record_path, out, outlen);
}
