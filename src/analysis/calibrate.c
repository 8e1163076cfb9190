/* calibrate.c — Nelder–Mead over bounded parameters against stated targets. */
#include "analysis/calibrate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_multimin.h>
#include <gsl/gsl_qrng.h>

#include "analysis/measures.h"
#include "analysis/parallel.h"
#include "analysis/transient.h"
#include "util/error.h"
#include "util/interrupt.h"


/* ---- Measures --------------------------------------------------------------- */

int cal_find_run(const struct calibration *cal, const char *name)
{
    for (int i = 0; i < cal->n_runs; i++)
        if (strcmp(cal->runs[i].name, name) == 0)
            return i;
    return -1;
}

int cal_known_measure(const char *key)
{
    const struct measure_def *d = measure_find(key);
    return d && (d->runs & MEASURE_TRANSIENT);
}

static double measure_value(const struct cal_measures *cm, const char *key)
{
    const struct measure_def *d = measure_find(key);
    if (!cm->ok || !d)
        return NAN;
    return measure_display(d, &cm->m);
}

struct lookup_ctx {
    const struct calibration *cal;
    const struct cal_measures *m;
};

static int lookup_measure(const char *name, const char *key, double *value, void *ctx)
{
    const struct lookup_ctx *lc = ctx;
    int run = cal_find_run(lc->cal, name);
    if (run < 0 || !cal_known_measure(key))
        return -1;
    *value = measure_value(&lc->m[run], key);
    return 0;
}

/* Checks target i on the measures m. */
static void target_result(const struct calibration *cal, int i, const struct cal_measures m[],
                          struct claim_result *res)
{
    struct lookup_ctx lc = {cal, m};
    char err[128];
    if (claim_eval(&cal->targets[i].claim, lookup_measure, &lc, res, err, sizeof err) != 0)
        *res = (struct claim_result){NAN, NAN, 0, CLAIM_NAN_MISFIT};
}

static void measure_run(const struct case_params *cp, const char *name,
                        struct cal_measures *out)
{
    struct transient tr;
    memset(out, 0, sizeof *out);
    if (transient_run(cp, name, NULL, &tr, out->why, sizeof out->why) == TRANSIENT_OK) {
        out->ok = 1;
        out->m = tr.metrics;
    }
    transient_free(&tr);
}

/* ---- Parallel evaluation ----------------------------------------------------- */

struct eval_job {
    const struct calibration *cal;
    const double *values;
    struct cal_measures *out;
};

static void eval_one(size_t i, void *ctx)
{
    struct eval_job *job = ctx;
    struct case_params cp = job->cal->runs[i].params;
    for (int k = 0; k < job->cal->n_params; k++)
        param_set(&cp, job->cal->params[k].def, job->values[k]);
    measure_run(&cp, job->cal->base_name, &job->out[i]);
}

void cal_evaluate(const struct calibration *cal, const double values[],
                  struct cal_measures out[])
{
    struct eval_job job = {cal, values, out};
    parallel_for((size_t)cal->n_runs, eval_one, &job);
}

/* ---- Objective -------------------------------------------------------------- */

double cal_objective(const struct calibration *cal, const struct cal_measures m[], int met[])
{
    double sum = 0.0;
    for (int i = 0; i < cal->n_targets; i++) {
        struct claim_result res;
        target_result(cal, i, m, &res);
        sum += res.misfit;
        if (met)
            met[i] = res.met;
    }
    return sum;
}

/* ---- Minimisation ----------------------------------------------------------- */

struct min_ctx {
    struct calibration *cal;
    FILE *log;
    int evals;
    double best_f;
};

static double to_value(const struct cal_param *p, double u)
{
    return p->lo + (p->hi - p->lo) * 0.5 * (1.0 + tanh(u));
}

static double to_u(const struct cal_param *p, double v)
{
    double w = 2.0 * (v - p->lo) / (p->hi - p->lo) - 1.0;
    if (w > 0.999) w = 0.999;
    if (w < -0.999) w = -0.999;
    return atanh(w);
}

static double objective_fn(const gsl_vector *u, void *params)
{
    struct min_ctx *mc = params;
    struct calibration *cal = mc->cal;
    if (prv_interrupted())
        return INFINITY; /* no more runs: cal_minimise stops at its next check */
    double values[CAL_MAX_PARAMS];
    for (int k = 0; k < cal->n_params; k++)
        values[k] = to_value(&cal->params[k], gsl_vector_get(u, (size_t)k));
    struct cal_measures m[CAL_MAX_RUNS];
    cal_evaluate(cal, values, m);
    double f = cal_objective(cal, m, NULL);
    mc->evals++;
    if (f < mc->best_f) {
        mc->best_f = f;
        for (int k = 0; k < cal->n_params; k++)
            cal->params[k].best = values[k];
        fprintf(mc->log, "  eval %3d  objective %.5g  ", mc->evals, f);
        for (int k = 0; k < cal->n_params; k++)
            fprintf(mc->log, " %s=%.5g%s", cal->params[k].def->name,
                    param_display(cal->params[k].def, values[k]),
                    cal->params[k].def->unit ? cal->params[k].def->unit : "");
        fputc('\n', mc->log);
        fflush(mc->log);
    }
    return f;
}

/* The start values and a Sobol sequence over the bounds: the simplex then
 * starts from the best of them. A local search from the A values alone stalls
 * where every run rings and no settling time exists. */
static void global_stage(struct min_ctx *mc, gsl_vector *u, int n_points)
{
    struct calibration *cal = mc->cal;
    size_t n = (size_t)cal->n_params;
    gsl_vector *trial = gsl_vector_alloc(n);
    gsl_qrng *q = gsl_qrng_alloc(gsl_qrng_sobol, (unsigned)n);
    double best = objective_fn(u, mc);
    for (int i = 0; trial && q && i < n_points && !prv_interrupted(); i++) {
        double unit[CAL_MAX_PARAMS];
        gsl_qrng_get(q, unit);
        for (size_t k = 0; k < n; k++) {
            const struct cal_param *p = &cal->params[k];
            gsl_vector_set(trial, k, to_u(p, p->lo + unit[k] * (p->hi - p->lo)));
        }
        double f = objective_fn(trial, mc);
        if (f < best) {
            best = f;
            gsl_vector_memcpy(u, trial);
        }
    }
    if (q)
        gsl_qrng_free(q);
    if (trial)
        gsl_vector_free(trial);
}

/* Four significant digits in the display unit: what goes into a valve file. */
static double round_for_file(const struct param_def *d, double si)
{
    double shown = param_display(d, si);
    if (shown == 0.0)
        return 0.0;
    double digits = pow(10.0, 3 - floor(log10(fabs(shown))));
    double factor = d->unit ? units_factor(d->kind, d->unit) : 1.0;
    return round(shown * digits) / digits * factor;
}

int cal_minimise(struct calibration *cal, FILE *log, double *objective,
                 char *err, size_t errlen)
{
    size_t n = (size_t)cal->n_params;
    struct min_ctx mc = {cal, log, 0, INFINITY};
    gsl_multimin_function fn = {objective_fn, n, &mc};
    gsl_vector *u = gsl_vector_alloc(n), *step = gsl_vector_alloc(n);
    gsl_multimin_fminimizer *s = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
    if (!u || !step || !s)
        return err_set(err, errlen, "out of memory");
    for (size_t k = 0; k < n; k++) {
        gsl_vector_set(u, k, to_u(&cal->params[k], cal->params[k].start));
        gsl_vector_set(step, k, 0.4);
    }
    fprintf(log, "  global stage: %d Sobol points over the bounds\n", cal->sobol_points);
    global_stage(&mc, u, cal->sobol_points);
    fprintf(log, "  local stage: Nelder-Mead simplex\n");
    int status = gsl_multimin_fminimizer_set(s, &fn, u, step);
    while (status == GSL_SUCCESS && mc.evals < cal->sobol_points + cal->max_evals &&
           !prv_interrupted()) {
        status = gsl_multimin_fminimizer_iterate(s);
        if (status != GSL_SUCCESS)
            break;
        status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-3);
        if (status == GSL_SUCCESS)
            break;
        status = GSL_SUCCESS;
    }
    gsl_multimin_fminimizer_free(s);
    gsl_vector_free(u);
    gsl_vector_free(step);
    if (prv_interrupted())
        return err_set(err, errlen, "interrupted after %d evaluations", mc.evals);
    *objective = mc.best_f;
    for (size_t k = 0; k < n; k++)
        cal->params[k].best = round_for_file(cal->params[k].def, cal->params[k].best);
    fprintf(log, "  %d evaluations, objective %.5g\n", mc.evals, mc.best_f);
    return mc.evals;
}

/* ---- Record ----------------------------------------------------------------- */

static void fmt_value(double v, char *out, size_t outlen)
{
    if (isnan(v))
        snprintf(out, outlen, "none");
    else
        snprintf(out, outlen, "%.4g", v);
}

int cal_bound_hit(const struct cal_param *p)
{
    double margin = CAL_BOUND_SHARE * (p->hi - p->lo);
    if (p->best - p->lo <= margin)
        return -1;
    if (p->hi - p->best <= margin)
        return 1;
    return 0;
}

static void record_params(FILE *fp, const struct calibration *cal)
{
    fprintf(fp, "| parameter | start | calibrated | bounds | at a bound | why these bounds |\n"
                "|---|---|---|---|---|---|\n");
    for (int k = 0; k < cal->n_params; k++) {
        const struct cal_param *p = &cal->params[k];
        const char *unit = p->def->unit ? p->def->unit : "";
        int hit = cal_bound_hit(p);
        fprintf(fp, "| %s | %.4g %s | %.4g %s | %.4g .. %.4g %s | %s | %s |\n", p->def->name,
                param_display(p->def, p->start), unit, param_display(p->def, p->best), unit,
                param_display(p->def, p->lo), param_display(p->def, p->hi), unit,
                hit < 0 ? "**lower**" : hit > 0 ? "**upper**" : "no", p->reason);
    }
}

/* The fitted values within 1 % of their range from a bound, said plainly. */
static void record_bound_hits(FILE *fp, const struct calibration *cal)
{
    int hits = 0;
    for (int k = 0; k < cal->n_params; k++)
        hits += cal_bound_hit(&cal->params[k]) != 0;
    if (!hits) {
        fprintf(fp, "\nNo fitted value ends within %.0f %% of its range from a bound.\n",
                100 * CAL_BOUND_SHARE);
        return;
    }
    fprintf(fp, "\n%d of %d fitted values end within %.0f %% of their range from a bound: the "
            "targets want them outside the box of plausible values, and the fit is held by the "
            "bound, not by the targets:\n\n", hits, cal->n_params, 100 * CAL_BOUND_SHARE);
    for (int k = 0; k < cal->n_params; k++) {
        const struct cal_param *p = &cal->params[k];
        int hit = cal_bound_hit(p);
        if (hit)
            fprintf(fp, "- %s = %.4g %s, at its %s bound %.4g %s\n", p->def->name,
                    param_display(p->def, p->best), p->def->unit ? p->def->unit : "",
                    hit < 0 ? "lower" : "upper", param_display(p->def, hit < 0 ? p->lo : p->hi),
                    p->def->unit ? p->def->unit : "");
    }
}

/* The objective with one fitted value moved 10 % each way, the others held:
 * a value the targets determine raises the objective; a flat one is not
 * identified by them. */
static void record_identifiability(FILE *fp, const struct calibration *cal, double f_best)
{
    double values[CAL_MAX_PARAMS];
    fprintf(fp, "\n## Identifiability\n\nThe objective with each fitted value moved by "
            "%.0f %%, the others at their fitted values (%.4g at the fit). A parameter is "
            "identified when one of the two moves raises the objective by more than %.2g "
            "(a tenth of one target's squared tolerance); otherwise the targets do not "
            "determine it.\n\n| parameter | −%.0f %% | fit | +%.0f %% | identified |\n"
            "|---|---|---|---|---|\n", 100 * CAL_PROBE_SHARE, f_best, CAL_IDENTIFIED_RISE,
            100 * CAL_PROBE_SHARE, 100 * CAL_PROBE_SHARE);
    for (int k = 0; k < cal->n_params && !prv_interrupted(); k++) {
        double f[2];
        for (int side = 0; side < 2; side++) {
            for (int j = 0; j < cal->n_params; j++)
                values[j] = cal->params[j].best;
            values[k] *= side ? 1.0 + CAL_PROBE_SHARE : 1.0 - CAL_PROBE_SHARE;
            struct cal_measures m[CAL_MAX_RUNS];
            cal_evaluate(cal, values, m);
            f[side] = cal_objective(cal, m, NULL);
        }
        int identified = fmax(f[0], f[1]) - f_best > CAL_IDENTIFIED_RISE;
        fprintf(fp, "| %s | %.4g | %.4g | %.4g | %s |\n", cal->params[k].def->name, f[0], f_best,
                f[1], identified ? "yes" : "**no**");
    }
}

static void record_targets(FILE *fp, const struct calibration *cal,
                           const struct cal_measures m[], const int met[])
{
    fprintf(fp, "| target | statement | model | met |\n|---|---|---|---|\n");
    for (int i = 0; i < cal->n_targets; i++) {
        const struct cal_target *t = &cal->targets[i];
        struct claim_result res;
        target_result(cal, i, m, &res);
        char lhs[32], rhs[32];
        fmt_value(res.a, lhs, sizeof lhs);
        fmt_value(res.b, rhs, sizeof rhs);
        int trend = t->claim.kind == CLAIM_GREATER || t->claim.kind == CLAIM_LESS;
        if (trend)
            fprintf(fp, "| %s | `%s` | %s vs %s | %s |\n", t->name, t->text, lhs, rhs,
                    met[i] ? "yes" : "**no**");
        else
            fprintf(fp, "| %s | `%s` | %s | %s |\n", t->name, t->text, lhs,
                    met[i] ? "yes" : "**no**");
    }
}

int cal_write_record(const struct calibration *cal, double objective, int evals, FILE *fp,
                     char *err, size_t errlen)
{
    double values[CAL_MAX_PARAMS];
    for (int k = 0; k < cal->n_params; k++)
        values[k] = cal->params[k].best;
    struct cal_measures m[CAL_MAX_RUNS];
    int met[CAL_MAX_TARGETS];
    cal_evaluate(cal, values, m);
    /* The fit only charges a failed run a penalty, so a fit whose runs never
     * succeed still ends; such values are no calibration, and no record. */
    for (int i = 0; i < cal->n_runs; i++)
        if (!m[i].ok)
            return err_set(err, errlen, "%s: run %s (the base case %s with %s) fails with the "
                           "calibrated values: %s", cal->path, cal->runs[i].name,
                           cal->base_path, cal->runs[i].overrides, m[i].why);
    if (prv_interrupted())
        return err_set(err, errlen, "interrupted");
    double f = cal_objective(cal, m, met);
    int n_met = 0;
    for (int i = 0; i < cal->n_targets; i++)
        n_met += met[i];
    fprintf(fp, "# Calibration record\n\nWritten by `prv calibrate %s`: GSL Nelder–Mead "
            "simplex (nmsimplex2) started from the best of %d Sobol points, %d evaluations in all. Objective: %.5g with the values "
            "rounded to four digits as they stand in the valve file (search best %.5g); "
            "%d of %d targets met.\n\n", cal->path, cal->sobol_points, evals, f, objective, n_met, cal->n_targets);
    fprintf(fp, "## Parameters\n\n");
    record_params(fp, cal);
    record_bound_hits(fp, cal);
    fprintf(fp, "\n## Targets\n\nEach target against the model with the calibrated values. "
            "A target that is not met is not reproduced by the model.\n\n");
    record_targets(fp, cal, m, met);
    record_identifiability(fp, cal, f);
    if (prv_interrupted())
        return err_set(err, errlen, "interrupted");
    return 0;
}
