/* results.c — CSV and JSON of a run. */
#include "io/results.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "util/error.h"

/* ",VALUE" for every column after the time, in the CSV's units (pressures,
 * openings and flows to 9 digits), and the line end. */
static void write_cells(FILE *fp, const double row[TR_NCOL])
{
    for (int c = 1; c < TR_NCOL; c++)
        fprintf(fp, ",%.9g", row[c] * trace_column_scale((enum trace_col)c));
    fputc('\n', fp);
}

/* The time to 15 digits, so that every grid time k·dt_out reads back to
 * 1e-12 s up to t_end = 1000 s. */
static void write_row(FILE *fp, const double row[TR_NCOL])
{
    fprintf(fp, "%.15g", row[TR_T]);
    write_cells(fp, row);
}

static void write_header(FILE *fp, int from)
{
    for (int c = from; c < TR_NCOL; c++)
        fprintf(fp, "%s%s", c > from ? "," : "", trace_column_name((enum trace_col)c));
    fputc('\n', fp);
}

/* ---- One transient, streamed ------------------------------------------------ */

static int on_row(void *ctx, const double row[TR_NCOL], char *err, size_t errlen)
{
    struct results_files *rf = ctx;
    write_row(rf->csv, row);
    if (ferror(rf->csv))
        return err_set(err, errlen, "%s: %s", rf->name, strerror(errno));
    return 0;
}

static int on_event(void *ctx, const struct sim_event *ev, char *err, size_t errlen)
{
    struct results_files *rf = ctx;
    static const char *const poppets[] = {"main", "pilot"};
    FILE *fp = rf->events;
    fprintf(fp, "%.15g,%s,%s,", ev->t, sim_event_name(ev->kind),
            ev->poppet >= 0 ? poppets[ev->poppet] : "");
    if (isfinite(ev->v_before))
        fprintf(fp, "%.9g", ev->v_before);
    write_cells(fp, ev->row);
    if (ferror(fp))
        return err_set(err, errlen, "%s: events: %s", rf->name, strerror(errno));
    return 0;
}

void results_sink(struct results_files *rf, struct sim_sink *sink)
{
    *sink = (struct sim_sink){.ctx = rf, .row = on_row, .event = on_event};
}

/* NAME + suffix as a file of the set. */
static FILE *set_file(struct outset *os, const char *name, const char *suffix, char *err,
                      size_t errlen)
{
    char file[1024];
    if (snprintf(file, sizeof file, "%s%s", name, suffix) >= (int)sizeof file)
        return err_set(err, errlen, "%s%s: name too long", name, suffix), NULL;
    return outset_fopen(os, file, err, errlen);
}

int results_open(struct results_files *rf, struct outset *os, const char *name, char *err,
                 size_t errlen)
{
    memset(rf, 0, sizeof *rf);
    if (snprintf(rf->name, sizeof rf->name, "%s", name) >= (int)sizeof rf->name)
        return err_set(err, errlen, "%.200s...: name too long", name);
    if (!(rf->csv = set_file(os, name, ".csv", err, errlen)) ||
        !(rf->events = set_file(os, name, ".events.csv", err, errlen)) ||
        !(rf->json = set_file(os, name, ".metrics.json", err, errlen)))
        return -1;
    write_header(rf->csv, 0);
    fprintf(rf->events, "t [s],event,poppet,v_before [m/s],");
    write_header(rf->events, 1);
    return 0;
}

/* ---- JSON ------------------------------------------------------------------- */

/* A number, or null when the measure does not exist. */
static json_t *json_measure(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

static json_t *solver_json(const struct sim_stats *st)
{
    char library[64];
    snprintf(library, sizeof library, "SUNDIALS CVODE %s", sim_sundials_version());
    return json_pack("{s:s, s:I, s:I, s:I, s:I, s:I, s:I, s:I, s:I, s:I, s:I}",
                     "library", library, "steps", (json_int_t)st->steps,
                     "rhs_evals", (json_int_t)st->rhs_evals,
                     "jac_evals", (json_int_t)st->jac_evals,
                     "lin_rhs_evals", (json_int_t)st->lin_rhs_evals,
                     "err_test_fails", (json_int_t)st->err_test_fails,
                     "conv_fails", (json_int_t)st->conv_fails,
                     "root_evals", (json_int_t)st->root_evals,
                     "events", (json_int_t)st->events, "reinits", (json_int_t)st->reinits,
                     "rows", (json_int_t)st->rows);
}

json_t *results_metrics_json(const char *name, unsigned runs, const struct metrics *m,
                             const struct sim_stats *st, json_t *provenance)
{
    json_t *obj = json_object();
    if (!obj || json_object_set_new(obj, "case", json_string(name)) != 0) {
        json_decref(obj);
        json_decref(provenance);
        return NULL;
    }
    size_t n;
    const struct measure_def *defs = measure_table(&n);
    for (size_t i = 0; i < n; i++)
        if ((defs[i].runs & runs) &&
            json_object_set_new(obj, defs[i].key, json_measure(measure_display(&defs[i], m))) != 0) {
            json_decref(obj);
            json_decref(provenance);
            return NULL;
        }
    if (json_object_set_new(obj, "solver", solver_json(st)) != 0 ||
        (provenance && json_object_set_new(obj, "provenance", provenance) != 0)) {
        json_decref(obj);
        return NULL;
    }
    return obj;
}

/* Nine significant digits, keys in the table's order, two-space indent. */
static int dump_json(json_t *obj, FILE *fp)
{
    if (!obj)
        return -1;
    int rc = json_dumpf(obj, fp, JSON_INDENT(2) | JSON_REAL_PRECISION(9) | JSON_PRESERVE_ORDER);
    json_decref(obj);
    if (rc == 0)
        fputc('\n', fp);
    return rc;
}

int results_finish(struct results_files *rf, const char *name, const struct transient *tr,
                   json_t *provenance, char *err, size_t errlen)
{
    if (dump_json(results_metrics_json(name, MEASURE_TRANSIENT, &tr->metrics, &tr->sim.stats,
                                       provenance),
                  rf->json) != 0)
        return err_set(err, errlen, "%s.metrics.json: cannot write the metrics", name);
    return 0;
}

/* ---- Static cases ----------------------------------------------------------- */

int results_save_static(struct outset *os, const char *name, const struct study_static *st,
                        json_t *provenance, char *err, size_t errlen)
{
    FILE *csv = set_file(os, name, ".csv", err, errlen);
    FILE *json = csv ? set_file(os, name, ".metrics.json", err, errlen) : NULL;
    if (!json) {
        json_decref(provenance);
        return -1;
    }
    const struct static_curve *c = &st->curve;
    fprintf(csv, "Q [L/min],p1 [bar],p2 [bar],psc [bar],p3 [bar],y [mm],x [mm],"
                 "Q_pilot [L/min],Q_main [L/min]\n");
    static const enum trace_col units[] = {TR_Q1, TR_P1, TR_P2, TR_PSC, TR_P3, TR_Y, TR_X,
                                           TR_Q4, TR_Q5};
    for (size_t i = 0; i < c->n; i++) {
        const struct steady_point *pt = &c->pts[i];
        const double values[] = {pt->Q, pt->p1, pt->p2, pt->psc, pt->p3, pt->y, pt->x,
                                 pt->Q_pilot, pt->Q_main};
        for (size_t k = 0; k < sizeof values / sizeof values[0]; k++)
            fprintf(csv, "%s%.9g", k ? "," : "", values[k] * trace_column_scale(units[k]));
        fputc('\n', csv);
    }
    struct metrics m;
    study_static_metrics(st, &m);
    if (dump_json(results_metrics_json(name, MEASURE_STATIC, &m, &st->ramp.sim.stats, provenance),
                  json) != 0)
        return err_set(err, errlen, "%s.metrics.json: cannot write the metrics", name);
    return 0;
}

/* ---- Sweeps ----------------------------------------------------------------- */

void results_measure_header(FILE *fp)
{
    size_t n;
    const struct measure_def *defs = measure_table(&n);
    for (size_t k = 0; k < n; k++)
        if (defs[k].runs & MEASURE_TRANSIENT)
            fprintf(fp, ",%s", defs[k].key);
}

void results_measure_cells(FILE *fp, const struct metrics *m)
{
    size_t n;
    const struct measure_def *defs = measure_table(&n);
    for (size_t k = 0; k < n; k++) {
        if (!(defs[k].runs & MEASURE_TRANSIENT))
            continue;
        double v = measure_display(&defs[k], m);
        if (isfinite(v))
            fprintf(fp, ",%.9g", v);
        else
            fputc(',', fp);
    }
}

int results_save_sweep_table(struct outset *os, const char *name, const char *key_header,
                             const double *values, const struct study_sweep *sw, char *err,
                             size_t errlen)
{
    FILE *fp = set_file(os, name, ".metrics.csv", err, errlen);
    if (!fp)
        return -1;
    fprintf(fp, "%s", key_header);
    results_measure_header(fp);
    fputc('\n', fp);
    for (size_t i = 0; i < sw->n; i++) {
        fprintf(fp, "%.9g", values[i]);
        results_measure_cells(fp, &sw->runs[i].metrics);
        fputc('\n', fp);
    }
    return 0;
}
