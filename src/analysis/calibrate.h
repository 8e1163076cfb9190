/* calibrate.h — fitting the assumed (A) parameters to the paper's stated
 * numbers (docs/model.md §What the paper reports) with GSL's Nelder–Mead simplex.
 *
 * A calibration is the parameters to vary with their bounds, a set of runs
 * (a base case with overrides), and targets on the runs' measures; a
 * calibration file describes one (io/calibration_file.h reads it into
 * struct calibration). Targets are claims (analysis/claim.h) whose
 * operands are RUN.MEASURE. Each parameter is mapped onto its bounds by a
 * tanh transform, so the simplex never leaves them. */
#ifndef PRV_CALIBRATE_H
#define PRV_CALIBRATE_H

#include <stdio.h>

#include "analysis/claim.h"
#include "analysis/metrics.h"
#include "model/params.h"

#define CAL_MAX_PARAMS 12
#define CAL_MAX_RUNS 16
#define CAL_MAX_TARGETS 32
#define CAL_PATH_MAX 1024

struct cal_target {
    char *name;           /* its key */
    char *text;           /* as written, for the record */
    int line;             /* where it is written */
    struct claim claim;   /* operands name a run and one of its measures */
};

struct cal_param {
    const struct param_def *def;
    double lo, hi;        /* SI */
    double start, best;   /* SI */
    char *reason;         /* [reasons]: why the bounds are what they are */
};

struct cal_run {
    char *name;           /* its key */
    char *overrides;      /* --set words separated by blanks: "p_set=100bar V1=2L" */
    int line;             /* where it is written */
    struct case_params params; /* the base case with the overrides */
};

/* What the loader keeps alive for the runs (io/calibration_file.c). */
struct calibration_store;

struct calibration {
    char path[CAL_PATH_MAX];        /* the calibration file */
    char base_path[CAL_PATH_MAX];   /* [calibration] base, as written */
    char record_path[CAL_PATH_MAX]; /* [calibration] record, as written */
    char base_name[256];  /* the base case's name, which its runs' messages carry */
    int max_evals;        /* of the simplex stage */
    int sobol_points;     /* of the global stage */
    struct cal_param params[CAL_MAX_PARAMS];
    int n_params;
    struct cal_run runs[CAL_MAX_RUNS];
    int n_runs;
    struct cal_target targets[CAL_MAX_TARGETS];
    int n_targets;
    struct calibration_store *store;
};

/* The measures of one run that targets can name (analysis/measures.h). */
struct cal_measures {
    int ok;               /* 0 when the run failed */
    struct metrics m;
    char why[512];        /* when it failed: the run's message */
};

/* A fitted value this share of its range from a bound is at the bound. */
#define CAL_BOUND_SHARE 0.01
/* The identifiability probe: each value moved by this share each way. */
#define CAL_PROBE_SHARE 0.10
#define CAL_IDENTIFIED_RISE 0.1 /* objective rise that says a value is determined */

/* -1 when p's fitted value is at its lower bound, +1 at its upper, else 0. */
int cal_bound_hit(const struct cal_param *p);

/* The index of the run called name, or -1. */
int cal_find_run(const struct calibration *cal, const char *name);
/* 1 when a target may name measure key (a transient's, analysis/measures.h). */
int cal_known_measure(const char *key);

/* Runs every run with the parameters at values[] (SI), in parallel threads.
 * A run that fails has out[i].ok = 0 and says why in out[i].why. */
void cal_evaluate(const struct calibration *cal, const double values[],
                  struct cal_measures out[]);

/* Objective of measures (sum of squared scaled misfits); met[] per target. */
double cal_objective(const struct calibration *cal, const struct cal_measures m[], int met[]);

/* The minimisation, printing progress to log. Fills params[].best and
 * returns the number of evaluations, or -1 with err ("interrupted" after
 * Ctrl-C, util/interrupt.h). */
int cal_minimise(struct calibration *cal, FILE *log, double *objective,
                 char *err, size_t errlen);

/* Writes the record to fp: objective, parameters, each target against the
 * model with the values as params[].best. Returns 0, or -1 with err before
 * anything is written when a run fails with those values (the first, and
 * why), or interrupted. */
int cal_write_record(const struct calibration *cal, double objective, int evals, FILE *fp,
                     char *err, size_t errlen);

#endif
