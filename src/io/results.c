/* results.c — CSV and JSON of a transient. */
#include "io/results.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "io/atomic.h"

void results_write_csv(FILE *fp, const struct trace *tr)
{
    for (int c = 0; c < TR_NCOL; c++)
        fprintf(fp, "%s%s", c ? "," : "", trace_column_name((enum trace_col)c));
    fputc('\n', fp);
    for (size_t i = 0; i < tr->n; i++) {
        for (int c = 0; c < TR_NCOL; c++)
            fprintf(fp, "%s%.9g", c ? "," : "",
                    tr->col[c][i] * trace_column_scale((enum trace_col)c));
        fputc('\n', fp);
    }
}

/* A number, or null when the measure does not exist. */
static void json_number(FILE *fp, const char *key, double v, int last)
{
    if (isfinite(v))
        fprintf(fp, "  \"%s\": %.9g%s\n", key, v, last ? "" : ",");
    else
        fprintf(fp, "  \"%s\": null%s\n", key, last ? "" : ",");
}

static void json_solver(FILE *fp, const struct sim_stats *st)
{
    fprintf(fp, "  \"solver\": {\n");
    fprintf(fp, "    \"library\": \"SUNDIALS CVODE %s\",\n", sim_sundials_version());
    fprintf(fp, "    \"steps\": %ld,\n", st->steps);
    fprintf(fp, "    \"rhs_evals\": %ld,\n", st->rhs_evals);
    fprintf(fp, "    \"jac_evals\": %ld,\n", st->jac_evals);
    fprintf(fp, "    \"lin_rhs_evals\": %ld,\n", st->lin_rhs_evals);
    fprintf(fp, "    \"err_test_fails\": %ld,\n", st->err_test_fails);
    fprintf(fp, "    \"conv_fails\": %ld,\n", st->conv_fails);
    fprintf(fp, "    \"root_evals\": %ld,\n", st->root_evals);
    fprintf(fp, "    \"events\": %ld,\n", st->events);
    fprintf(fp, "    \"reinits\": %ld\n", st->reinits);
    fprintf(fp, "  }\n");
}

void results_write_json(FILE *fp, const struct case_def *cd, const struct transient *tr)
{
    const struct metrics *m = &tr->metrics;
    fprintf(fp, "{\n  \"case\": \"%s\",\n", cd->name);
    json_number(fp, "x0_mm", tr->x0 * 1e3, 0);
    json_number(fp, "pressure_increment_bar", m->p_increment * 1e-5, 0);
    json_number(fp, "p_settled_bar", m->p_settled * 1e-5, 0);
    json_number(fp, "p_peak_bar", m->p_peak * 1e-5, 0);
    json_number(fp, "overshoot_bar", m->overshoot * 1e-5, 0);
    json_number(fp, "overshoot_pct", m->overshoot_pct, 0);
    json_number(fp, "t_peak_ms", m->t_peak * 1e3, 0);
    json_number(fp, "period_ms", m->period * 1e3, 0);
    json_number(fp, "amplitude_ratio", m->amplitude_ratio, 0);
    json_number(fp, "zeta", m->zeta, 0);
    json_number(fp, "t_settle_ms", m->t_settle * 1e3, 0);
    json_number(fp, "p_crack_pilot_bar", m->p_crack_pilot * 1e-5, 0);
    json_number(fp, "p_crack_main_bar", m->p_crack_main * 1e-5, 0);
    json_number(fp, "y_settled_mm", m->y_settled * 1e3, 0);
    json_number(fp, "x_settled_mm", m->x_settled * 1e3, 0);
    json_solver(fp, &tr->sim.stats);
    fprintf(fp, "}\n");
}

int results_save(const char *dir, const struct case_def *cd, const struct transient *tr,
                 char *err, size_t errlen)
{
    char csv_path[2048], json_path[2048];
    snprintf(csv_path, sizeof csv_path, "%s/%s.csv", dir, cd->name);
    snprintf(json_path, sizeof json_path, "%s/%s.metrics.json", dir, cd->name);
    if (atomic_mkdirs(dir) != 0) {
        snprintf(err, errlen, "%s: cannot create: %s", dir, strerror(errno));
        return -1;
    }
    struct atomic_file csv, json;
    if (atomic_open(&csv, csv_path) != 0) {
        snprintf(err, errlen, "%s: %s", csv_path, strerror(errno));
        return -1;
    }
    if (atomic_open(&json, json_path) != 0) {
        snprintf(err, errlen, "%s: %s", json_path, strerror(errno));
        atomic_abort(&csv);
        return -1;
    }
    results_write_csv(csv.fp, &tr->sim.trace);
    results_write_json(json.fp, cd, tr);
    /* Both are complete before either is renamed into place. */
    if (ferror(csv.fp) || ferror(json.fp)) {
        atomic_abort(&csv);
        atomic_abort(&json);
        snprintf(err, errlen, "%s: write failed", dir);
        return -1;
    }
    if (atomic_commit(&csv) != 0 || atomic_commit(&json) != 0) {
        snprintf(err, errlen, "%s: cannot write results: %s", dir, strerror(errno));
        return -1;
    }
    return 0;
}
