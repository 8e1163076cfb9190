/* transient.h — one transient case, end to end: the pilot setting solved for
 * x0, the model built, the run on CVODE, the step-response measures. */
#ifndef PRV_TRANSIENT_H
#define PRV_TRANSIENT_H

#include "analysis/metrics.h"
#include "io/case.h"
#include "solver/sim.h"

struct transient {
    double x0;              /* m, resolved pilot precompression */
    struct valve_model vm;
    struct sim_result sim;
    struct metrics metrics;
    /* Static figures of the same valve at the run's final flow: */
    double p_static;      /* Pa, steady p1 */
    double p_override;    /* Pa, p_static − pilot cracking pressure k_p x0 / A_p */
    double main_opening;  /* Pa, k_m y0 / A_m: what opens the main stage; NAN if none */
};

enum transient_status { TRANSIENT_OK = 0, TRANSIENT_BAD_INPUT = 1, TRANSIENT_SOLVER = 2 };

/* Runs the case. On failure err holds the case name and the reason, and the
 * return value says whether the input or the solver failed. */
enum transient_status transient_run(const struct case_def *cd, struct transient *tr,
                                    char *err, size_t errlen);
void transient_free(struct transient *tr);

/* Builds the model of a case (x0 solved from the setting) without running it. */
enum transient_status transient_model(const struct case_def *cd, struct valve_model *vm,
                                      char *err, size_t errlen);

#endif
