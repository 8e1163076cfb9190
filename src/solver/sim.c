/* sim.c — the valve's transient on CVODE.
 *
 * Written to the SUNDIALS 6 API; the few calls that changed in SUNDIALS 7
 * (the context's communicator and error handlers) are behind
 * SUNDIALS_VERSION_MAJOR. */
#include "solver/sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "model/input.h"

#define MAX_EVENTS 200000L
#define MAX_BREAKPOINTS (INPUT_TABLE_MAX + 2)

/* What CVODE's callbacks see. */
struct sim_ctx {
    const struct valve_model *vm;
    const struct input_params *in;
    struct valve_modes modes;
    char cvode_msg[512];
};

struct cvode_run {
    SUNContext sunctx;
    void *mem;
    N_Vector state, atol;
    SUNMatrix jac;
    SUNLinearSolver linsol;
};

const char *sim_sundials_version(void) { return SUNDIALS_VERSION; }

/* ---- CVODE callbacks ------------------------------------------------------ */

static int rhs_fn(sunrealtype t, N_Vector s, N_Vector ds, void *user)
{
    struct sim_ctx *ud = user;
    valve_rhs(ud->vm, &ud->modes, input_flow(ud->in, t), N_VGetArrayPointer(s),
              N_VGetArrayPointer(ds));
    return 0;
}

static int jac_fn(sunrealtype t, N_Vector s, N_Vector fs, SUNMatrix J, void *user,
                  N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    (void)t, (void)fs, (void)tmp1, (void)tmp2, (void)tmp3;
    struct sim_ctx *ud = user;
    double jac[VALVE_NSTATE][VALVE_NSTATE];
    valve_jacobian(ud->vm, &ud->modes, N_VGetArrayPointer(s), jac);
    for (int i = 0; i < VALVE_NSTATE; i++)
        for (int j = 0; j < VALVE_NSTATE; j++)
            SM_ELEMENT_D(J, i, j) = jac[i][j];
    return 0;
}

static int guard_fn(sunrealtype t, N_Vector s, sunrealtype *g, void *user)
{
    (void)t;
    struct sim_ctx *ud = user;
    valve_guards(ud->vm, &ud->modes, N_VGetArrayPointer(s), g);
    return 0;
}

#if SUNDIALS_VERSION_MAJOR >= 7
static void error_fn(int line, const char *func, const char *file, const char *msg,
                     SUNErrCode code, void *user, SUNContext sunctx)
{
    (void)line, (void)file, (void)code, (void)sunctx;
    struct sim_ctx *ud = user;
    snprintf(ud->cvode_msg, sizeof ud->cvode_msg, "%s: %s", func, msg);
}
#else
static void error_fn(int code, const char *module, const char *function, char *msg,
                     void *user)
{
    (void)code, (void)module;
    struct sim_ctx *ud = user;
    snprintf(ud->cvode_msg, sizeof ud->cvode_msg, "%s: %s", function, msg);
}
#endif

/* ---- Set-up and tear-down ------------------------------------------------- */

/* CVODE's name of a return flag; CVodeGetReturnFlagName allocates it. */
static void flag_name(int flag, char *out, size_t outlen)
{
    char *name = CVodeGetReturnFlagName(flag);
    snprintf(out, outlen, "%s", name ? name : "unknown flag");
    free(name);
}

static int sun_fail(int flag, const char *call, char *err, size_t errlen)
{
    if (flag >= 0)
        return 0;
    char name[64];
    flag_name(flag, name, sizeof name);
    snprintf(err, errlen, "%s failed: %s", call, name);
    return -1;
}

static void fill_atol(N_Vector atol, const struct solver_params *sp)
{
    double *a = N_VGetArrayPointer(atol);
    a[S_P1] = a[S_P2] = a[S_PSC] = a[S_P3] = a[S_PDC] = sp->atol_p;
    a[S_Y] = a[S_X] = sp->atol_x;
    a[S_VY] = a[S_VX] = sp->atol_v;
}

static void cvode_teardown(struct cvode_run *cv)
{
    if (cv->mem)
        CVodeFree(&cv->mem);
    if (cv->linsol)
        SUNLinSolFree(cv->linsol);
    if (cv->jac)
        SUNMatDestroy(cv->jac);
    if (cv->state)
        N_VDestroy(cv->state);
    if (cv->atol)
        N_VDestroy(cv->atol);
    if (cv->sunctx)
        SUNContext_Free(&cv->sunctx);
    memset(cv, 0, sizeof *cv);
}

static int cvode_context(struct cvode_run *cv, struct sim_ctx *ud, char *err, size_t errlen)
{
#if SUNDIALS_VERSION_MAJOR >= 7
    if (SUNContext_Create(SUN_COMM_NULL, &cv->sunctx) != 0)
        return snprintf(err, errlen, "SUNContext_Create failed"), -1;
    SUNContext_ClearErrHandlers(cv->sunctx);
    SUNContext_PushErrHandler(cv->sunctx, error_fn, ud);
#else
    (void)ud;
    if (SUNContext_Create(NULL, &cv->sunctx) != 0)
        return snprintf(err, errlen, "SUNContext_Create failed"), -1;
#endif
    return 0;
}

static int cvode_setup(struct cvode_run *cv, struct sim_ctx *ud, const double s0[VALVE_NSTATE],
                       const struct solver_params *sp, char *err, size_t errlen)
{
    memset(cv, 0, sizeof *cv);
    if (cvode_context(cv, ud, err, errlen) != 0)
        return -1;
    cv->state = N_VNew_Serial(VALVE_NSTATE, cv->sunctx);
    cv->atol = N_VNew_Serial(VALVE_NSTATE, cv->sunctx);
    cv->mem = CVodeCreate(CV_BDF, cv->sunctx);
    if (!cv->state || !cv->atol || !cv->mem)
        return snprintf(err, errlen, "out of memory creating CVODE"), -1;
    memcpy(N_VGetArrayPointer(cv->state), s0, VALVE_NSTATE * sizeof s0[0]);
    fill_atol(cv->atol, sp);
#if SUNDIALS_VERSION_MAJOR < 7
    if (sun_fail(CVodeSetErrHandlerFn(cv->mem, error_fn, ud), "CVodeSetErrHandlerFn", err, errlen))
        return -1;
#endif
    if (sun_fail(CVodeInit(cv->mem, rhs_fn, 0.0, cv->state), "CVodeInit", err, errlen) ||
        sun_fail(CVodeSVtolerances(cv->mem, sp->rtol, cv->atol), "CVodeSVtolerances", err, errlen) ||
        sun_fail(CVodeSetUserData(cv->mem, ud), "CVodeSetUserData", err, errlen) ||
        sun_fail(CVodeSetMaxNumSteps(cv->mem, (long)sp->max_steps), "CVodeSetMaxNumSteps", err, errlen) ||
        sun_fail(CVodeSetMaxStep(cv->mem, sp->dt_out), "CVodeSetMaxStep", err, errlen) ||
        sun_fail(CVodeRootInit(cv->mem, VALVE_NGUARD, guard_fn), "CVodeRootInit", err, errlen) ||
        sun_fail(CVodeSetNoInactiveRootWarn(cv->mem), "CVodeSetNoInactiveRootWarn", err, errlen))
        return -1;
    cv->jac = SUNDenseMatrix(VALVE_NSTATE, VALVE_NSTATE, cv->sunctx);
    cv->linsol = cv->jac ? SUNLinSol_Dense(cv->state, cv->jac, cv->sunctx) : NULL;
    if (!cv->linsol)
        return snprintf(err, errlen, "out of memory creating the dense solver"), -1;
    if (sun_fail(CVodeSetLinearSolver(cv->mem, cv->linsol, cv->jac), "CVodeSetLinearSolver", err, errlen))
        return -1;
    if (sp->jacobian == JACOBIAN_ANALYTIC &&
        sun_fail(CVodeSetJacFn(cv->mem, jac_fn), "CVodeSetJacFn", err, errlen))
        return -1;
    return 0;
}

/* CVODE's counters restart at every re-initialisation: add them up first. */
static void stats_accumulate(void *mem, struct sim_stats *st)
{
    long v;
    if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) st->steps += v;
    if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) st->rhs_evals += v;
    if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) st->jac_evals += v;
    if (CVodeGetNumLinRhsEvals(mem, &v) == CV_SUCCESS) st->lin_rhs_evals += v;
    if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) st->err_test_fails += v;
    if (CVodeGetNumNonlinSolvConvFails(mem, &v) == CV_SUCCESS) st->conv_fails += v;
    if (CVodeGetNumGEvals(mem, &v) == CV_SUCCESS) st->root_evals += v;
}

/* ---- Events --------------------------------------------------------------- */

struct poppet_ref {
    double *pos, *vel;
    double pos_max;
    enum poppet_mode *mode;
};

/* An impact at a seat (at_top = 0) or a stroke end (at_top = 1). */
static int poppet_impact(struct poppet_ref pp, int at_top, double force,
                         const struct solver_params *sp)
{
    double v_in = *pp.vel;
    *pp.pos = at_top ? pp.pos_max : 0.0;
    if (sp->restitution > 0.0 && fabs(v_in) >= sp->v_impact_min) {
        *pp.vel = -sp->restitution * v_in;
        *pp.mode = POPPET_FREE;
        return EV_BOUNCE;
    }
    *pp.vel = 0.0;
    int held = at_top ? force >= 0.0 : force <= 0.0;
    *pp.mode = held ? (at_top ? POPPET_AT_STOP : POPPET_SEATED) : POPPET_FREE;
    return at_top ? EV_STOP : EV_SEAT;
}

static int poppet_event(struct poppet_ref pp, int fired_low, int fired_high, double force,
                        const struct solver_params *sp)
{
    switch (*pp.mode) {
    case POPPET_FREE:
        if (fired_low)
            return poppet_impact(pp, 0, force, sp);
        if (fired_high)
            return poppet_impact(pp, 1, force, sp);
        return -1;
    case POPPET_SEATED:
        if (!fired_low)
            return -1;
        *pp.mode = POPPET_FREE;
        *pp.vel = 0.0;
        return EV_LIFT_OFF;
    case POPPET_AT_STOP:
        if (!fired_high)
            return -1;
        *pp.mode = POPPET_FREE;
        *pp.vel = 0.0;
        return EV_LEAVE_STOP;
    }
    return -1;
}

static void clamp(double *v, double lo, double hi)
{
    if (*v < lo) *v = lo;
    if (*v > hi) *v = hi;
}

/* How far the integrated openings stand below 0 or past their strokes. */
static double stroke_excess(const struct valve_model *vm, const double s[VALVE_NSTATE])
{
    return fmax(fmax(-s[S_Y], s[S_Y] - vm->p.y_max), fmax(-s[S_X], s[S_X] - vm->p.x_max));
}

int sim_apply_events(const struct valve_model *vm, const struct solver_params *sp,
                     const int fired[VALVE_NGUARD], double s[VALVE_NSTATE],
                     struct valve_modes *modes, int kinds_out[2])
{
    struct poppet_ref main_ref = {&s[S_Y], &s[S_VY], vm->p.y_max, &modes->main};
    struct poppet_ref pilot_ref = {&s[S_X], &s[S_VX], vm->p.x_max, &modes->pilot};
    clamp(&s[S_Y], 0.0, vm->p.y_max);
    clamp(&s[S_X], 0.0, vm->p.x_max);
    kinds_out[0] = poppet_event(main_ref, fired[G_MAIN_LOW], fired[G_MAIN_HIGH],
                                valve_force_main(vm, s), sp);
    kinds_out[1] = poppet_event(pilot_ref, fired[G_PILOT_LOW], fired[G_PILOT_HIGH],
                                valve_force_pilot(vm, s), sp);
    return (kinds_out[0] >= 0) + (kinds_out[1] >= 0);
}

void sim_settle_modes(const struct valve_model *vm, double s[VALVE_NSTATE],
                      struct valve_modes *modes)
{
    if (vm->has_main && modes->main == POPPET_SEATED && valve_force_main(vm, s) > 0.0)
        modes->main = POPPET_FREE;
    if (modes->pilot == POPPET_SEATED && valve_force_pilot(vm, s) > 0.0)
        modes->pilot = POPPET_FREE;
}

/* ---- Result --------------------------------------------------------------- */

void sim_result_init(struct sim_result *r)
{
    memset(r, 0, sizeof *r);
    trace_init(&r->trace);
    r->t_crack_pilot = r->t_crack_main = NAN;
}

void sim_result_free(struct sim_result *r)
{
    trace_free(&r->trace);
    free(r->events);
    sim_result_init(r);
}

static int record_event(struct sim_result *r, double t, int pilot, int kind)
{
    if (r->n_events == r->cap_events) {
        size_t cap = r->cap_events ? 2 * r->cap_events : 64;
        struct sim_event *grown = realloc(r->events, cap * sizeof *grown);
        if (!grown)
            return -1;
        r->events = grown;
        r->cap_events = cap;
    }
    r->events[r->n_events++] = (struct sim_event){t, pilot, (enum sim_event_kind)kind};
    double *t_crack = pilot ? &r->t_crack_pilot : &r->t_crack_main;
    if (kind == EV_LIFT_OFF && isnan(*t_crack))
        *t_crack = t;
    return 0;
}

/* One output row: state (positions within their strokes) and the flows. */
static int record_row(struct sim_result *r, const struct valve_model *vm,
                      const struct input_params *in, double t,
                      const double s_in[VALVE_NSTATE], int is_event)
{
    double s[VALVE_NSTATE];
    memcpy(s, s_in, sizeof s);
    /* Rootfinding places a contact within its tolerance; show it at the seat,
     * and keep the largest such excess for the tests. */
    r->stroke_excess = fmax(r->stroke_excess, stroke_excess(vm, s));
    clamp(&s[S_Y], 0.0, vm->p.y_max);
    clamp(&s[S_X], 0.0, vm->p.x_max);
    struct valve_flows q;
    valve_flows(vm, s, input_flow(in, t), &q);
    double row[TR_NCOL] = {
        t, s[S_P1], s[S_P2], s[S_PSC], s[S_P3], s[S_PDC],
        s[S_Y], s[S_VY], s[S_X], s[S_VX],
        q.Q1, q.Q2, q.Q3, q.Q4, q.Q5, q.Qsc, q.Qdc,
    };
    return trace_append(&r->trace, row, is_event);
}

static void mark_absent_columns(const struct valve_model *vm, struct trace *tr)
{
    static const enum trace_col main_stage_only[] = {TR_P2, TR_PSC, TR_P3, TR_Y, TR_VY,
                                                     TR_Q2, TR_Q3, TR_Q5, TR_QSC};
    if (!vm->has_main)
        for (size_t i = 0; i < sizeof main_stage_only / sizeof main_stage_only[0]; i++)
            tr->absent[main_stage_only[i]] = 1;
    if (!vm->has_spool)
        tr->absent[TR_PDC] = tr->absent[TR_QDC] = 1;
}

/* ---- The integration loop ------------------------------------------------- */

struct loop {
    struct cvode_run cv;
    struct sim_ctx ud;
    const struct solver_params *sp;
    struct sim_result *res;
    double breakpoints[MAX_BREAKPOINTS];
    size_t n_bp, next_bp;
};

static double next_stop(const struct loop *lp)
{
    return lp->next_bp < lp->n_bp ? lp->breakpoints[lp->next_bp] : lp->sp->t_end;
}

static int restart(struct loop *lp, double t, char *err, size_t errlen)
{
    stats_accumulate(lp->cv.mem, &lp->res->stats);
    lp->res->stats.reinits++;
    if (sun_fail(CVodeReInit(lp->cv.mem, t, lp->cv.state), "CVodeReInit", err, errlen))
        return -1;
    return sun_fail(CVodeSetStopTime(lp->cv.mem, next_stop(lp)), "CVodeSetStopTime", err, errlen);
}

static int handle_root(struct loop *lp, double t, char *err, size_t errlen)
{
    int roots[VALVE_NGUARD], kinds[2];
    if (sun_fail(CVodeGetRootInfo(lp->cv.mem, roots), "CVodeGetRootInfo", err, errlen))
        return -1;
    double *s = N_VGetArrayPointer(lp->cv.state);
    const struct valve_model *vm = lp->ud.vm;
    lp->res->stroke_excess = fmax(lp->res->stroke_excess, stroke_excess(vm, s));
    sim_apply_events(vm, lp->sp, roots, s, &lp->ud.modes, kinds);
    for (int pilot = 0; pilot < 2; pilot++)
        if (kinds[pilot] >= 0 && record_event(lp->res, t, pilot, kinds[pilot]) != 0)
            return snprintf(err, errlen, "out of memory"), -1;
    if (++lp->res->stats.events > MAX_EVENTS) {
        snprintf(err, errlen, "more than %ld seat events by t = %.6g s: the poppet chatters",
                 MAX_EVENTS, t);
        return -1;
    }
    if (record_row(lp->res, lp->ud.vm, lp->ud.in, t, s, 1) != 0)
        return snprintf(err, errlen, "out of memory"), -1;
    return restart(lp, t, err, errlen);
}

static int cvode_failed(struct loop *lp, int flag, double t, char *err, size_t errlen)
{
    char name[64];
    flag_name(flag, name, sizeof name);
    snprintf(err, errlen, "CVODE failed at t = %.9g s: %s%s%s", t, name,
             lp->ud.cvode_msg[0] ? ": " : "", lp->ud.cvode_msg);
    return -1;
}

static int integrate(struct loop *lp, char *err, size_t errlen)
{
    const struct solver_params *sp = lp->sp;
    long n_out = (long)ceil(sp->t_end / sp->dt_out - 1e-9);
    double t = 0.0;
    double *s = N_VGetArrayPointer(lp->cv.state);
    if (sun_fail(CVodeSetStopTime(lp->cv.mem, next_stop(lp)), "CVodeSetStopTime", err, errlen))
        return -1;
    for (long k = 1; k <= n_out;) {
        double tout = fmin(k * sp->dt_out, sp->t_end);
        double target = fmin(tout, next_stop(lp));
        int flag = CVode(lp->cv.mem, target, lp->cv.state, &t, CV_NORMAL);
        if (flag < 0)
            return cvode_failed(lp, flag, t, err, errlen);
        if (flag == CV_ROOT_RETURN) {
            if (handle_root(lp, t, err, errlen) != 0)
                return -1;
            continue;
        }
        if (lp->next_bp < lp->n_bp && t >= lp->breakpoints[lp->next_bp]) {
            lp->next_bp++;
            if (restart(lp, t, err, errlen) != 0)
                return -1;
        }
        if (t >= tout) {
            if (record_row(lp->res, lp->ud.vm, lp->ud.in, tout, s, 0) != 0)
                return snprintf(err, errlen, "out of memory"), -1;
            k++;
        }
    }
    return 0;
}

int sim_run(const struct valve_model *vm, const struct input_params *in,
            const struct solver_params *sp, struct sim_result *res,
            char *err, size_t errlen)
{
    struct loop lp = {.sp = sp, .res = res};
    lp.ud = (struct sim_ctx){.vm = vm, .in = in,
                             .modes = {POPPET_SEATED, POPPET_SEATED}};
    lp.n_bp = input_breakpoints(in, sp->t_end, lp.breakpoints, MAX_BREAKPOINTS);
    double s0[VALVE_NSTATE] = {0};
    sim_settle_modes(vm, s0, &lp.ud.modes);

    sim_result_init(res);
    mark_absent_columns(vm, &res->trace);
    int rc = cvode_setup(&lp.cv, &lp.ud, s0, sp, err, errlen);
    if (rc == 0 && record_row(res, vm, in, 0.0, s0, 0) != 0)
        rc = (snprintf(err, errlen, "out of memory"), -1);
    if (rc == 0)
        rc = integrate(&lp, err, errlen);
    if (lp.cv.mem)
        stats_accumulate(lp.cv.mem, &res->stats);
    if (rc == 0) {
        memcpy(res->s_final, N_VGetArrayPointer(lp.cv.state), sizeof res->s_final);
        res->modes_final = lp.ud.modes;
    }
    cvode_teardown(&lp.cv);
    if (rc != 0)
        sim_result_free(res);
    return rc;
}
