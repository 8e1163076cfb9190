/* transient.c — a case from its parameters to its measures. */
#include "analysis/transient.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/steady.h"
#include "model/input.h"

enum transient_status transient_model(const struct case_def *cd, struct valve_model *vm,
                                      char *err, size_t errlen)
{
    const struct case_params *cp = &cd->params;
    char msg[512];
    double x0;
    /* The set pressure is the settled p1 at the case's final flow. */
    if (steady_resolve_x0(&cp->valve, cp->solver.dp_t, cp->input.Q1, &x0, msg,
                          sizeof msg) != 0) {
        snprintf(err, errlen, "%s: [setting]: %s", cd->path, msg);
        return TRANSIENT_BAD_INPUT;
    }
    if (x0 > cp->valve.x0_max) {
        snprintf(err, errlen, "%s: [setting]: the setting needs a pilot spring precompression "
                 "x0 = %.4g mm, beyond the spring's range x0_max = %.4g mm", cd->path, x0 * 1e3,
                 cp->valve.x0_max * 1e3);
        return TRANSIENT_BAD_INPUT;
    }
    valve_init(vm, &cp->valve, x0, cp->solver.dp_t);
    return TRANSIENT_OK;
}

static void static_figures(const struct case_def *cd, struct transient *tr)
{
    const struct valve_model *vm = &tr->vm;
    struct steady_point pt;
    char err[256];
    double Q_final = input_flow(&cd->params.input, cd->params.solver.t_end);
    tr->p_static = steady_solve(vm, Q_final, &pt, err, sizeof err) == 0 ? pt.p1 : NAN;
    tr->p_override = tr->p_static - vm->p.k_p * vm->x0 / vm->A_p;
    tr->main_opening = vm->has_main ? vm->p.k_m * vm->p.y0 / vm->A_m : NAN;
}

enum transient_status transient_run(const struct case_def *cd, struct transient *tr,
                                    char *err, size_t errlen)
{
    memset(tr, 0, sizeof *tr);
    sim_result_init(&tr->sim);
    enum transient_status st = transient_model(cd, &tr->vm, err, errlen);
    if (st != TRANSIENT_OK)
        return st;
    tr->x0 = tr->vm.x0;
    char msg[768];
    if (sim_run(&tr->vm, &cd->params.input, &cd->params.solver, &tr->sim, msg,
                sizeof msg) != 0) {
        snprintf(err, errlen, "case %s: %s", cd->name, msg);
        return TRANSIENT_SOLVER;
    }
    enum trace_col settle = tr->vm.has_main ? TR_Y : TR_X;
    metrics_compute(&tr->sim.trace, settle, tr->sim.t_crack_pilot, tr->sim.t_crack_main,
                    &tr->metrics);
    static_figures(cd, tr);
    return TRANSIENT_OK;
}

void transient_free(struct transient *tr)
{
    sim_result_free(&tr->sim);
}
