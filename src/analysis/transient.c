/* transient.c — a case's parameters to its measures. */
#include "analysis/transient.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/stability.h"
#include "analysis/steady.h"
#include "model/input.h"
#include "util/error.h"

#define MAX_SINKS 8

enum transient_status transient_model(const struct case_params *cp, struct valve_model *vm,
                                      char *err, size_t errlen)
{
    char msg[512];
    double x0;
    const char *key = param_setting_name(cp->valve.setting);
    /* The set pressure is the settled p1 at the case's final flow. */
    if (steady_resolve_x0(&cp->valve, cp->solver.dp_t, cp->input.Q1, &x0, msg,
                          sizeof msg) != 0) {
        err_set(err, errlen, "[setting] %s: %s", key, msg);
        return TRANSIENT_BAD_INPUT;
    }
    if (x0 > cp->valve.x0_max) {
        err_set(err, errlen, "[setting] %s: the setting needs a pilot spring precompression "
                "x0 = %.4g mm, beyond the spring's range x0_max = %.4g mm", key, x0 * UNITS_TO_MM,
                cp->valve.x0_max * UNITS_TO_MM);
        return TRANSIENT_BAD_INPUT;
    }
    valve_init(vm, &cp->valve, x0, cp->solver.dp_t);
    return TRANSIENT_OK;
}

/* The valve at the run's final flow: static p1, override, least-damped mode.
 * A steady state the solver cannot find leaves them absent. */
static void static_figures(const struct case_params *cp, const struct valve_model *vm,
                           struct metrics *m)
{
    struct steady_point pt;
    struct stability st;
    char err[256];
    double Q_final = input_flow(&cp->input, cp->solver.t_end);
    m->x0 = vm->x0;
    /* A piston A_s pushing oil through the clearance G_h acts as a damper
     * A_s² / G_h on the pilot, in parallel with b_p: docs/model.md §Motion
     * (M6), (M7). */
    m->b_spool = vm->has_spool && vm->G_h > 0 ? vm->A_s * vm->A_s / vm->G_h : NAN;
    m->zeta_pilot = vm->p.b_p / (2.0 * sqrt(vm->p.k_p * vm->p.m_p));
    if (steady_solve(vm, Q_final, &pt, err, sizeof err) != 0)
        return;
    m->p_static = pt.p1;
    m->override = pt.p1 - steady_pilot_cracking_pressure(vm); /* (D11), (B4) */
    if (stability_at(vm, &pt, &st, err, sizeof err) == 0) {
        m->zeta_lin = st.zeta;
        m->f_lin = st.freq;
    }
}

/* The sinks of a run: the measures, the kept trace, the caller's. */
static size_t gather_sinks(struct transient *tr, struct metrics_acc *acc,
                           const struct transient_opts *opts, struct sim_sink sinks[MAX_SINKS])
{
    size_t n = 0;
    metrics_acc_sink(acc, &sinks[n++]);
    if (opts && opts->keep_trace) {
        sim_mark_absent(&tr->vm, tr->trace.absent);
        sim_trace_sink(&tr->trace, &sinks[n++]);
    }
    for (size_t i = 0; opts && i < opts->n_sinks && n < MAX_SINKS; i++)
        sinks[n++] = opts->sinks[i];
    return n;
}

/* The run again, exactly as before (CVODE is deterministic), keeping the
 * settling opening over [t_lo, t_hi] only: the stretch that holds the last
 * exit from the band of a run that settled long before its end. */
static int settle_again(const struct case_params *cp, const char *name,
                        const struct valve_model *vm, struct sim_workspace *ws, int settle,
                        const struct metrics_acc *first, double t_lo, double t_hi,
                        struct metrics *m, char *err, size_t errlen)
{
    struct metrics_acc *win = metrics_acc_new_window(cp->solver.t_end, settle, t_lo, t_hi);
    if (!win)
        return err_set(err, errlen, "%s: out of memory", name);
    struct sim_sink sink;
    struct sim_result res;
    metrics_acc_sink(win, &sink);
    int rc = sim_run_in(ws, vm, &cp->input, &cp->solver, &sink, 1, &res, err, errlen);
    if (rc == 0)
        metrics_acc_settle_from(first, win, m);
    else
        err_prefix(err, errlen, "case %s: second pass: ", name);
    metrics_acc_free(win);
    return rc;
}

enum transient_status transient_run(const struct case_params *cp, const char *name,
                                    const struct transient_opts *opts, struct transient *tr,
                                    char *err, size_t errlen)
{
    memset(tr, 0, sizeof *tr);
    sim_result_init(&tr->sim);
    trace_init(&tr->trace);
    metrics_clear(&tr->metrics);
    enum transient_status st = transient_model(cp, &tr->vm, err, errlen);
    if (st != TRANSIENT_OK)
        return st;
    int settle = tr->vm.has_main ? S_Y : S_X;
    struct metrics_acc *acc = metrics_acc_new(cp->solver.t_end, settle);
    if (!acc)
        return err_set(err, errlen, "%s: out of memory", name), TRANSIENT_SOLVER;
    if (opts && opts->records_kept)
        metrics_acc_keep(acc, opts->records_kept);
    struct sim_sink sinks[MAX_SINKS];
    size_t n_sinks = gather_sinks(tr, acc, opts, sinks);
    struct sim_workspace *ws = opts ? opts->ws : NULL;
    int rc = sim_run_in(ws, &tr->vm, &cp->input, &cp->solver, sinks, n_sinks, &tr->sim, err,
                        errlen);
    if (rc != 0) {
        metrics_acc_free(acc);
        err_prefix(err, errlen, "case %s: ", name);
        return TRANSIENT_SOLVER;
    }
    int second_pass = metrics_acc_finish(acc, &tr->sim, &tr->metrics);
    double t_lo = 0.0, t_hi = 0.0;
    if (second_pass)
        metrics_acc_window(acc, &tr->metrics, &t_lo, &t_hi);
    int rc2 = second_pass ? settle_again(cp, name, &tr->vm, ws, settle, acc, t_lo, t_hi,
                                         &tr->metrics, err, errlen)
                          : 0;
    metrics_acc_free(acc);
    if (rc2 != 0)
        return TRANSIENT_SOLVER;
    static_figures(cp, &tr->vm, &tr->metrics);
    return TRANSIENT_OK;
}

void transient_free(struct transient *tr)
{
    trace_free(&tr->trace);
}
