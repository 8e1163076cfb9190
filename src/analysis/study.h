/* study.h — the kinds of case beyond a single transient:
 *
 * - a static case: the static p–Q curve solved directly (static_curve.h),
 *   cross-checked by a slow flow ramp through the transient solver;
 * - a sweep: the same transient for each listed value of one parameter,
 *   run in parallel. */
#ifndef PRV_STUDY_H
#define PRV_STUDY_H

#include "analysis/static_curve.h"
#include "analysis/transient.h"

#define RAMP_HOLD 0.3 /* s at the rated flow before the ramp down starts */

struct study_static {
    struct valve_model vm;
    struct static_curve curve;
    struct transient ramp;    /* rated flow, held, then ramped down slowly */
    double ramp_deviation;    /* Pa: largest |p1 − static p1| on the ramp */
};

enum transient_status study_static_run(const struct case_def *cd, struct study_static *st,
                                       char *err, size_t errlen);
void study_static_free(struct study_static *st);

/* The static p1 at flow Q on the curve, by linear interpolation. */
double study_static_pressure(const struct static_curve *c, double Q);

struct study_sweep {
    int n;
    struct case_def *members;  /* n cases, each with its value set */
    struct transient *runs;
    char names[CASE_SWEEP_MAX][320];
};

/* Runs every member; the first failure (in member order) is reported. */
enum transient_status study_sweep_run(const struct case_def *cd, struct study_sweep *sw,
                                      char *err, size_t errlen);
void study_sweep_free(struct study_sweep *sw);

#endif
