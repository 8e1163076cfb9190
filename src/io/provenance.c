/* provenance.c — what produced a result (provenance.h). */
#include "io/provenance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/digest.h"
#include "util/error.h"
#include "util/version.h"

static json_t *prv_json(void)
{
    return json_pack("{s:s, s:s}", "version", PRV_VERSION, "commit", prv_commit());
}

static json_t *libraries_json(void)
{
    struct prv_library lib[PRV_N_LIBRARIES];
    prv_libraries(lib);
    json_t *obj = json_object();
    for (int i = 0; obj && i < PRV_N_LIBRARIES; i++)
        json_object_set_new(obj, lib[i].name, json_string(lib[i].version));
    return obj;
}

int provenance_add_file(json_t *prov, const char *path, char *err, size_t errlen)
{
    char sha[DIGEST_HEX_LEN];
    json_t *files = json_object_get(prov, "files");
    if (digest_sha256_file(path, sha, err, errlen) != 0)
        return -1;
    if (!json_is_array(files) ||
        json_array_append_new(files, json_pack("{s:s, s:s}", "path", path, "sha256", sha)) != 0)
        return err_set(err, errlen, "out of memory");
    return 0;
}

static json_t *overrides_json(const struct case_def *cd)
{
    const char *const *sets;
    size_t n = case_overrides(cd, &sets);
    json_t *arr = json_array();
    for (size_t i = 0; arr && i < n; i++)
        json_array_append_new(arr, json_string(sets[i]));
    return arr;
}

static int is_varied(const struct provenance_varied *v, const struct param_def *d)
{
    for (size_t i = 0; v && i < v->n_keys; i++)
        if (v->keys[i] == d)
            return 1;
    return 0;
}

/* "FILE:LINE", "--set", "default", or who varied it. */
static void where_set(const struct case_def *cd, size_t index, const struct param_def *d,
                      const struct provenance_varied *v, char *out, size_t outlen)
{
    const struct param_origin *o = &cd->origin[index];
    if (is_varied(v, d))
        snprintf(out, outlen, "%s", v->by);
    else if (o->file && o->line > 0)
        snprintf(out, outlen, "%s:%d", o->file, o->line);
    else
        snprintf(out, outlen, "%s", o->file ? o->file : "default");
}

/* A pilot setting other than the one in force: the pilot is set by one of
 * x0, p_crack and p_set, and the others are not used (x0_mm of the metrics
 * is the precompression solved for). */
static const char *unused_setting(const struct case_params *cp, const struct param_def *d)
{
    const char *used = param_setting_name(cp->valve.setting);
    for (int k = SETTING_X0; k <= SETTING_P_SET; k++)
        if (!strcmp(d->name, param_setting_name(k)) && strcmp(d->name, used))
            return used;
    return NULL;
}

/* v to the fewest digits that read back as v: "9.24", not 9.2400000000000002. */
static void shortest(double v, char *out, size_t outlen)
{
    for (int digits = 6; digits <= 17; digits++) {
        snprintf(out, outlen, "%.*g", digits, v);
        if (strtod(out, NULL) == v)
            return;
    }
}

/* A flow table or a list of pressures as a case file writes it, to the
 * last digit: "0 ms 0 L/min; 20 ms 9.24 L/min", "100 bar, 200 bar"; "none"
 * when empty. Malloc'd. */
static char *list_text(const struct case_params *cp, const struct param_def *d)
{
    int n = d->kind == UK_TABLE ? cp->input.n_table : cp->datasheet.n_settings;
    size_t cap = 64 + (size_t)(n > 0 ? n : 0) * 64, used = 0;
    char *text = malloc(cap);
    if (!text)
        return NULL;
    text[0] = '\0';
    if (n <= 0)
        snprintf(text, cap, "none");
    /* The units of t_end (ms) and Q1 (L/min) for a table, p_max's (bar) for
     * the list of settings. */
    const struct param_def *t = param_find("t_end"), *q = param_find("Q1");
    const struct param_def *p = param_find("p_max");
    for (int i = 0; i < n; i++) {
        char a[32], b[32];
        if (d->kind == UK_TABLE) {
            shortest(param_display(t, cp->input.table_t[i]), a, sizeof a);
            shortest(param_display(q, cp->input.table_Q[i]), b, sizeof b);
            used += (size_t)snprintf(text + used, cap - used, "%s%s %s %s %s", i ? "; " : "", a,
                                     t->unit, b, q->unit);
        } else {
            shortest(param_display(p, cp->datasheet.settings[i]), a, sizeof a);
            used += (size_t)snprintf(text + used, cap - used, "%s%s %s", i ? ", " : "", a,
                                     p->unit);
        }
    }
    return text;
}

static json_t *parameter_json(const struct case_params *cp, const struct param_def *d,
                              const char *where)
{
    const char *used = unused_setting(cp, d);
    if (used) {
        char why[96];
        snprintf(why, sizeof why, "not used: the pilot is set by %s", used);
        return json_pack("{s:n, s:s}", "value", "set", why);
    }
    if (d->kind == UK_TABLE || d->kind == UK_PRESSURE_LIST) {
        char *text = list_text(cp, d);
        json_t *obj = text ? json_pack("{s:s, s:s}", "value", text, "set", where) : NULL;
        free(text);
        return obj;
    }
    if (d->kind == UK_CHOICE) {
        char text[256];
        param_format_value(cp, d, text, sizeof text);
        return json_pack("{s:s, s:s}", "value", text, "set", where);
    }
    double si = param_get(cp, d);
    json_t *obj = json_object();
    if (!obj)
        return NULL;
    json_object_set_new(obj, "si", isfinite(si) ? json_real(si) : json_null());
    json_object_set_new(obj, "value",
                        isfinite(si) ? json_real(param_display(d, si)) : json_null());
    if (d->unit)
        json_object_set_new(obj, "unit", json_string(d->unit));
    json_object_set_new(obj, "set", json_string(where));
    return obj;
}

static json_t *parameters_json(const struct case_def *cd, const struct case_params *cp,
                               const struct provenance_varied *v)
{
    size_t n;
    const struct param_def *defs = param_table(&n);
    json_t *obj = json_object();
    for (size_t i = 0; obj && i < n && i < CASE_PARAMS_MAX; i++) {
        char where[CASE_PATH_MAX + 16];
        where_set(cd, i, &defs[i], v, where, sizeof where);
        json_t *p = v && v->per_row && is_varied(v, &defs[i])
                        ? json_pack("{s:n, s:s+}", "value", "set", where, " (each row's value)")
                        : parameter_json(cp, &defs[i], where);
        if (!p || json_object_set_new(obj, defs[i].name, p) != 0) {
            json_decref(obj);
            return NULL;
        }
    }
    return obj;
}

json_t *provenance_base(const struct case_def *cd, char *err, size_t errlen)
{
    json_t *prov = json_pack("{s:o, s:o, s:s, s:s, s:[], s:o}", "prv", prv_json(), "libraries",
                             libraries_json(), "case", cd->path, "valve", cd->valve_path,
                             "files", "overrides", overrides_json(cd));
    if (!prov)
        return err_set(err, errlen, "out of memory"), NULL;
    const char *const *files;
    size_t n = case_files_read(cd, &files);
    for (size_t i = 0; i < n; i++)
        if (provenance_add_file(prov, files[i], err, errlen) != 0) {
            json_decref(prov);
            return NULL;
        }
    return prov;
}

/* prov (stolen) with "run" (stolen, may be NULL) and "parameters" after
 * what it holds. */
static json_t *add_run(json_t *prov, const struct case_def *cd, const struct case_params *cp,
                       json_t *run, const struct provenance_varied *varied, char *err,
                       size_t errlen)
{
    if (!prov) {
        json_decref(run);
        return NULL;
    }
    if (run)
        json_object_set_new(prov, "run", run);
    json_t *params = parameters_json(cd, cp, varied);
    if (!params || json_object_set_new(prov, "parameters", params) != 0) {
        json_decref(prov);
        return err_set(err, errlen, "out of memory"), NULL;
    }
    return prov;
}

json_t *provenance_run(const json_t *base, const struct case_def *cd, const struct case_params *cp,
                       json_t *run, const struct provenance_varied *varied, char *err,
                       size_t errlen)
{
    json_t *prov = json_deep_copy(base);
    if (!prov)
        err_set(err, errlen, "out of memory");
    return add_run(prov, cd, cp, run, varied, err, errlen);
}

json_t *provenance_json(const struct case_def *cd, const struct case_params *cp, json_t *run,
                        const struct provenance_varied *varied, char *err, size_t errlen)
{
    return add_run(provenance_base(cd, err, errlen), cd, cp, run, varied, err, errlen);
}
