/* study_table.c — a study's table and summary. */
#include "io/study_table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "analysis/measures.h"
#include "io/results.h"
#include "util/error.h"

void study_key_heading(const struct param_def *d, char *out, size_t outlen)
{
    if (d->unit)
        snprintf(out, outlen, "%s [%s]", d->name, d->unit);
    else
        snprintf(out, outlen, "%s", d->name);
}

/* A CSV field: quoted, quotes doubled, line breaks as blanks. */
static void csv_text(FILE *fp, const char *text)
{
    fputc('"', fp);
    for (const char *p = text; *p; p++) {
        if (*p == '"')
            fputs("\"\"", fp);
        else
            fputc(*p == '\n' || *p == '\r' ? ' ' : *p, fp);
    }
    fputc('"', fp);
}

static const struct param_def *column_param(const struct study_def *sd, size_t j)
{
    return design_key_at(&sd->spec, j)->param;
}

/* A key's value in its display unit, a choice as its word. */
static void write_key_value(FILE *fp, const struct param_def *p, double si)
{
    if (p->kind == UK_CHOICE) {
        char word[64];
        param_choice_word(p, (int)lround(si), word, sizeof word);
        fprintf(fp, ",%s", word);
    } else {
        fprintf(fp, ",%.9g", param_display(p, si));
    }
}

static json_t *key_value_json(const struct param_def *p, double si)
{
    if (p->kind == UK_CHOICE) {
        char word[64];
        param_choice_word(p, (int)lround(si), word, sizeof word);
        return json_string(word);
    }
    return json_real(param_display(p, si));
}

static void write_table(FILE *fp, const struct study_def *sd, const struct study_result *res)
{
    const struct design *d = &res->design;
    fputs("run", fp);
    for (size_t j = 0; j < d->n_cols; j++) {
        char heading[128];
        study_key_heading(column_param(sd, j), heading, sizeof heading);
        fprintf(fp, ",%s", heading);
    }
    results_measure_header(fp);
    fputs(",status\n", fp);
    for (size_t k = 0; k < d->n_runs; k++) {
        const struct batch_outcome *o = &res->outcomes[k];
        fprintf(fp, "%zu", k + 1);
        for (size_t j = 0; j < d->n_cols; j++)
            write_key_value(fp, column_param(sd, j), d->x[k * d->n_cols + j]);
        results_measure_cells(fp, &o->metrics);
        fputc(',', fp);
        if (o->status == TRANSIENT_OK)
            fputs("ok", fp);
        else
            csv_text(fp, o->message);
        fputc('\n', fp);
    }
}

static json_t *json_number(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

/* The statistics of one measure over the runs of outer point g. */
static json_t *measure_stats(const struct study_result *res, size_t g,
                             const struct measure_def *def, char *err, size_t errlen)
{
    const struct design *d = &res->design;
    double *v = malloc((d->n_runs ? d->n_runs : 1) * sizeof *v);
    if (!v)
        return err_set(err, errlen, "out of memory"), NULL;
    size_t n = 0;
    for (size_t k = 0; k < d->n_runs; k++)
        if (d->outer[k] == g)
            v[n++] = measure_display(def, &res->outcomes[k].metrics);
    struct summary_stats st;
    int rc = summary_stats(v, 1, n, &st, err, errlen);
    free(v);
    if (rc != 0)
        return NULL;
    return json_pack("{s:I, s:o, s:o, s:o, s:o, s:o, s:o, s:o}", "count", (json_int_t)st.n,
                     "mean", json_number(st.mean), "sd", json_number(st.sd), "q05",
                     json_number(st.q05), "q50", json_number(st.q50), "q95", json_number(st.q95),
                     "min", json_number(st.min), "max", json_number(st.max));
}

static json_t *outer_point(const struct study_def *sd, const struct study_result *res, size_t g)
{
    json_t *obj = json_object();
    const struct design *d = &res->design;
    for (size_t k = 0; obj && k < d->n_runs; k++) {
        if (d->outer[k] != g)
            continue;
        for (size_t j = 0; j < sd->spec.n_outer; j++) {
            char heading[128];
            const struct param_def *p = sd->spec.outer[j].param;
            study_key_heading(p, heading, sizeof heading);
            json_object_set_new(obj, heading,
                                key_value_json(p, d->x[k * d->n_cols + sd->spec.n_keys + j]));
        }
        break;
    }
    return obj;
}

static json_t *group_json(const struct study_def *sd, const struct study_result *res, size_t g,
                          char *err, size_t errlen)
{
    const struct design *d = &res->design;
    size_t runs = 0, failed = 0, met = 0;
    for (size_t k = 0; k < d->n_runs; k++) {
        if (d->outer[k] != g)
            continue;
        runs++;
        failed += res->outcomes[k].status != TRANSIENT_OK;
        met += res->outcomes[k].status == TRANSIENT_OK &&
               summary_spec_met(sd->conds, sd->n_conds, &res->outcomes[k].metrics);
    }
    json_t *measures = json_object();
    size_t n_defs;
    const struct measure_def *defs = measure_table(&n_defs);
    for (size_t i = 0; measures && i < n_defs; i++) {
        if (!(defs[i].runs & MEASURE_TRANSIENT))
            continue;
        json_t *st = measure_stats(res, g, &defs[i], err, errlen);
        if (!st || json_object_set_new(measures, defs[i].key, st) != 0) {
            json_decref(measures);
            return NULL;
        }
    }
    json_t *group = json_pack("{s:o, s:I, s:I, s:o}", "outer", outer_point(sd, res, g), "runs",
                              (json_int_t)runs, "failed", (json_int_t)failed, "measures", measures);
    if (group && sd->n_conds > 0) {
        struct summary_yield y = summary_wilson(met, runs);
        json_object_set_new(group, "yield",
                            json_pack("{s:I, s:I, s:o, s:[o, o]}", "met", (json_int_t)y.k, "of",
                                      (json_int_t)y.n, "share", json_number(y.p), "wilson95",
                                      json_number(y.lo), json_number(y.hi)));
    }
    return group;
}

static json_t *summary_json(const struct study_def *sd, const struct study_result *res, char *err,
                            size_t errlen)
{
    json_t *spec = json_array(), *groups = json_array();
    for (size_t i = 0; spec && i < sd->n_conds; i++) {
        char text[128];
        summary_cond_format(&sd->conds[i], text, sizeof text);
        json_array_append_new(spec, json_string(text));
    }
    for (size_t g = 0; groups && g < res->design.n_outer_points; g++) {
        json_t *group = group_json(sd, res, g, err, errlen);
        if (!group) {
            json_decref(spec);
            json_decref(groups);
            return NULL;
        }
        json_array_append_new(groups, group);
    }
    return json_pack("{s:s, s:s, s:I, s:I, s:I, s:o, s:o}", "study", sd->name, "design",
                     design_kind_name(sd->spec.kind), "runs", (json_int_t)res->design.n_runs,
                     "failed", (json_int_t)res->n_failed, "seed", (json_int_t)sd->spec.seed,
                     "spec", spec, "groups", groups);
}

int study_table_write(struct outset *os, const struct study_def *sd,
                      const struct study_result *res, json_t *provenance, char *err,
                      size_t errlen)
{
    char name[600];
    snprintf(name, sizeof name, "%s.study.csv", sd->name);
    FILE *table = outset_fopen(os, name, err, errlen);
    if (!table) {
        json_decref(provenance);
        return -1;
    }
    write_table(table, sd, res);
    snprintf(name, sizeof name, "%s.summary.json", sd->name);
    FILE *summary = outset_fopen(os, name, err, errlen);
    json_t *js = summary ? summary_json(sd, res, err, errlen) : NULL;
    if (!js) {
        json_decref(provenance);
        return -1;
    }
    if (provenance && json_object_set_new(js, "provenance", provenance) != 0) {
        json_decref(js);
        return err_set(err, errlen, "out of memory");
    }
    int rc = json_dumpf(js, summary, JSON_INDENT(2) | JSON_REAL_PRECISION(9));
    json_decref(js);
    fputc('\n', summary);
    return rc == 0 ? 0 : err_set(err, errlen, "%s: cannot write the summary", name);
}
