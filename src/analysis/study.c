/* study.c — static cases and sweeps. */
#include "analysis/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/parallel.h"

/* ---- Static ----------------------------------------------------------------- */

double study_static_pressure(const struct static_curve *c, double Q)
{
    const struct steady_point *pts = c->pts;
    if (Q <= pts[0].Q)
        return pts[0].p1;
    for (size_t i = 1; i < c->n; i++)
        if (Q <= pts[i].Q) {
            double w = (Q - pts[i - 1].Q) / (pts[i].Q - pts[i - 1].Q);
            return pts[i - 1].p1 + w * (pts[i].p1 - pts[i - 1].p1);
        }
    return pts[c->n - 1].p1;
}

/* The rated flow held until the valve has settled, then ramped down to 5 %
 * of it. Downwards, because filling V1 from empty at a low flow takes many
 * seconds; the model has no friction, so it has no hysteresis either. */
static void ramp_case(const struct case_def *cd, struct case_def *ramp)
{
    *ramp = *cd;
    struct input_params *in = &ramp->params.input;
    double Q = cd->params.statics.Q_max;
    in->profile = INPUT_TABLE;
    in->n_table = 3;
    in->table_t[0] = 0.0, in->table_Q[0] = Q;
    in->table_t[1] = RAMP_HOLD, in->table_Q[1] = Q;
    in->table_t[2] = RAMP_HOLD + cd->params.statics.ramp_time, in->table_Q[2] = 0.05 * Q;
    ramp->params.solver.t_end = in->table_t[2];
    ramp->params.solver.dt_out = 1e-3;
}

static double ramp_deviation(const struct study_static *st)
{
    const struct trace *tr = &st->ramp.sim.trace;
    double worst = 0.0;
    for (size_t i = 0; i < tr->n; i++) {
        if (tr->col[TR_T][i] < RAMP_HOLD)
            continue;
        double Q_out = tr->col[TR_Q4][i] + tr->col[TR_Q5][i];
        worst = fmax(worst, fabs(tr->col[TR_P1][i] - study_static_pressure(&st->curve, Q_out)));
    }
    return worst;
}

enum transient_status study_static_run(const struct case_def *cd, struct study_static *st,
                                       char *err, size_t errlen)
{
    memset(st, 0, sizeof *st);
    sim_result_init(&st->ramp.sim);
    enum transient_status rc = transient_model(cd, &st->vm, err, errlen);
    if (rc != TRANSIENT_OK)
        return rc;
    char msg[512];
    if (static_curve_compute(&st->vm, cd->params.statics.Q_max,
                             (size_t)cd->params.statics.n_points, &st->curve, msg,
                             sizeof msg) != 0) {
        snprintf(err, errlen, "case %s: static curve: %s", cd->name, msg);
        return TRANSIENT_SOLVER;
    }
    struct case_def *ramp = malloc(sizeof *ramp);
    if (!ramp)
        return snprintf(err, errlen, "out of memory"), TRANSIENT_SOLVER;
    ramp_case(cd, ramp);
    /* The ramp keeps the x0 of the case's own setting. */
    ramp->params.valve.setting = SETTING_X0;
    ramp->params.valve.x0 = st->vm.x0;
    rc = transient_run(ramp, &st->ramp, err, errlen);
    free(ramp);
    if (rc == TRANSIENT_OK)
        st->ramp_deviation = ramp_deviation(st);
    return rc;
}

void study_static_free(struct study_static *st)
{
    static_curve_free(&st->curve);
    transient_free(&st->ramp);
}

/* ---- Sweeps ----------------------------------------------------------------- */

struct sweep_job {
    struct study_sweep *sw;
    enum transient_status status[CASE_SWEEP_MAX];
    char errs[CASE_SWEEP_MAX][1024];
};

static void sweep_one(size_t i, void *ctx)
{
    struct sweep_job *job = ctx;
    job->status[i] = transient_run(&job->sw->members[i], &job->sw->runs[i], job->errs[i],
                                   sizeof job->errs[i]);
}

enum transient_status study_sweep_run(const struct case_def *cd, struct study_sweep *sw,
                                      char *err, size_t errlen)
{
    memset(sw, 0, sizeof *sw);
    sw->n = cd->sweep.n;
    sw->members = calloc((size_t)sw->n, sizeof *sw->members);
    sw->runs = calloc((size_t)sw->n, sizeof *sw->runs);
    struct sweep_job *job = calloc(1, sizeof *job);
    if (!sw->members || !sw->runs || !job) {
        free(job);
        return snprintf(err, errlen, "out of memory"), TRANSIENT_SOLVER;
    }
    job->sw = sw;
    for (int i = 0; i < sw->n; i++) {
        sw->members[i] = *cd;
        param_set(&sw->members[i].params, cd->sweep.def, cd->sweep.values[i]);
        case_member_name(cd, i, sw->names[i], sizeof sw->names[i]);
        snprintf(sw->members[i].name, sizeof sw->members[i].name, "%s", sw->names[i]);
        sim_result_init(&sw->runs[i].sim);
    }
    parallel_for((size_t)sw->n, sweep_one, job);
    enum transient_status rc = TRANSIENT_OK;
    for (int i = 0; i < sw->n && rc == TRANSIENT_OK; i++)
        if (job->status[i] != TRANSIENT_OK) {
            rc = job->status[i];
            snprintf(err, errlen, "%s", job->errs[i]);
        }
    free(job);
    return rc;
}

void study_sweep_free(struct study_sweep *sw)
{
    for (int i = 0; i < sw->n && sw->runs; i++)
        transient_free(&sw->runs[i]);
    free(sw->runs);
    free(sw->members);
    memset(sw, 0, sizeof *sw);
}
