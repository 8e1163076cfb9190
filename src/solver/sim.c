/* sim.c — the valve's transient on CVODE.
 *
 * CVODE runs in CV_ONE_STEP mode: each call is one step chosen by its error
 * test, and the loop hands each step out as its interpolating polynomial
 * before it emits the output rows that the step covers. Input breakpoints are
 * CVodeSetStopTime stops; seat and stop contacts are roots of the guard
 * functions (docs/model.md §Seats and stops, (E1)–(E3)), after which the rules
 * are applied and CVODE is re-initialised.
 *
 * No maximum step is set. A contact that the error test could step over
 * would need a poppet to cross its seat and come back within one step; the
 * guards are positions, which CVODE resolves to atol_x (1e-10 m) at every
 * step, and the convergence test of `make bench` (rtol down to 1e-11, where
 * the steps are several times shorter) finds the same events.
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
#include "util/error.h"
#include "util/interrupt.h"

#define MAX_EVENTS 200000L
/* Two times closer than this are one instant: a breakpoint on an output
 * time, or a root next to a breakpoint. Far above the rounding of a time of
 * up to 1000 s (2e-13 s), far below any time the model resolves. */
#define TIME_FUZZ 1e-12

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
    N_Vector state, atol, dky;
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
    return err_set(err, errlen, "%s failed: %s", call, name);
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
    if (cv->dky)
        N_VDestroy(cv->dky);
    if (cv->sunctx)
        SUNContext_Free(&cv->sunctx);
    memset(cv, 0, sizeof *cv);
}

static int cvode_context(struct cvode_run *cv, struct sim_ctx *ud, char *err, size_t errlen)
{
#if SUNDIALS_VERSION_MAJOR >= 7
    if (SUNContext_Create(SUN_COMM_NULL, &cv->sunctx) != 0)
        return err_set(err, errlen, "SUNContext_Create failed");
    SUNContext_ClearErrHandlers(cv->sunctx);
    SUNContext_PushErrHandler(cv->sunctx, error_fn, ud);
#else
    (void)ud;
    if (SUNContext_Create(NULL, &cv->sunctx) != 0)
        return err_set(err, errlen, "SUNContext_Create failed");
#endif
    return 0;
}

struct sim_workspace {
    struct cvode_run cv;
    struct sim_ctx ud;  /* CVODE's user data: it stays at this address */
};

void sim_workspace_free(struct sim_workspace *ws)
{
    if (!ws)
        return;
    cvode_teardown(&ws->cv);
    free(ws);
}

/* CVODE, its vectors, the dense solver and the root functions: made once,
 * re-initialised for every run. */
struct sim_workspace *sim_workspace_new(char *err, size_t errlen)
{
    struct sim_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) {
        err_set(err, errlen, "out of memory creating CVODE");
        return NULL;
    }
    struct cvode_run *cv = &ws->cv;
    if (cvode_context(cv, &ws->ud, err, errlen) != 0)
        goto fail;
    cv->state = N_VNew_Serial(VALVE_NSTATE, cv->sunctx);
    cv->atol = N_VNew_Serial(VALVE_NSTATE, cv->sunctx);
    cv->dky = N_VNew_Serial(VALVE_NSTATE, cv->sunctx);
    cv->mem = CVodeCreate(CV_BDF, cv->sunctx);
    if (!cv->state || !cv->atol || !cv->dky || !cv->mem) {
        err_set(err, errlen, "out of memory creating CVODE");
        goto fail;
    }
    N_VConst(0.0, cv->state);
#if SUNDIALS_VERSION_MAJOR < 7
    if (sun_fail(CVodeSetErrHandlerFn(cv->mem, error_fn, &ws->ud), "CVodeSetErrHandlerFn", err,
                 errlen))
        goto fail;
#endif
    if (sun_fail(CVodeInit(cv->mem, rhs_fn, 0.0, cv->state), "CVodeInit", err, errlen) ||
        sun_fail(CVodeSetUserData(cv->mem, &ws->ud), "CVodeSetUserData", err, errlen) ||
        sun_fail(CVodeRootInit(cv->mem, VALVE_NGUARD, guard_fn), "CVodeRootInit", err, errlen) ||
        sun_fail(CVodeSetNoInactiveRootWarn(cv->mem), "CVodeSetNoInactiveRootWarn", err, errlen))
        goto fail;
    cv->jac = SUNDenseMatrix(VALVE_NSTATE, VALVE_NSTATE, cv->sunctx);
    cv->linsol = cv->jac ? SUNLinSol_Dense(cv->state, cv->jac, cv->sunctx) : NULL;
    if (!cv->linsol) {
        err_set(err, errlen, "out of memory creating the dense solver");
        goto fail;
    }
    if (sun_fail(CVodeSetLinearSolver(cv->mem, cv->linsol, cv->jac), "CVodeSetLinearSolver",
                 err, errlen))
        goto fail;
    return ws;
fail:
    sim_workspace_free(ws);
    return NULL;
}

/* A run's start: the state s0 at t = 0, its tolerances and Jacobian. */
static int cvode_start(struct cvode_run *cv, const double s0[VALVE_NSTATE],
                       const struct solver_params *sp, char *err, size_t errlen)
{
    memcpy(N_VGetArrayPointer(cv->state), s0, VALVE_NSTATE * sizeof s0[0]);
    fill_atol(cv->atol, sp);
    if (sun_fail(CVodeReInit(cv->mem, 0.0, cv->state), "CVodeReInit", err, errlen) ||
        sun_fail(CVodeSVtolerances(cv->mem, sp->rtol, cv->atol), "CVodeSVtolerances", err, errlen))
        return -1;
    return sun_fail(CVodeSetJacFn(cv->mem, sp->jacobian == JACOBIAN_ANALYTIC ? jac_fn : NULL),
                    "CVodeSetJacFn", err, errlen);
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

/* ---- Steps ---------------------------------------------------------------- */

double sim_step_value(const struct sim_step *st, int i, double t)
{
    double dt = t - st->t_n, v = 0.0;
    for (int k = st->order; k >= 0; k--)
        v = v * dt + st->c[k][i];
    return v;
}

/* The step CVODE just took, as Taylor coefficients c_k = y^(k)(t_n) / k!. */
static int capture_step(struct cvode_run *cv, const struct valve_modes *modes, double t_lo,
                        double t_hi, struct sim_step *st, char *err, size_t errlen)
{
    int order;
    double t_n;
    if (sun_fail(CVodeGetLastOrder(cv->mem, &order), "CVodeGetLastOrder", err, errlen) ||
        sun_fail(CVodeGetCurrentTime(cv->mem, &t_n), "CVodeGetCurrentTime", err, errlen))
        return -1;
    if (order > SIM_MAX_ORDER)
        order = SIM_MAX_ORDER;
    st->t_lo = t_lo;
    st->t_hi = t_hi;
    st->t_n = t_n;
    st->order = order;
    st->modes = *modes;
    double factorial = 1.0;
    const double *d = N_VGetArrayPointer(cv->dky);
    for (int k = 0; k <= order; k++) {
        if (k > 0)
            factorial *= k;
        if (sun_fail(CVodeGetDky(cv->mem, t_n, k, cv->dky), "CVodeGetDky", err, errlen))
            return -1;
        for (int i = 0; i < VALVE_NSTATE; i++)
            st->c[k][i] = d[i] / factorial;
    }
    return 0;
}

/* ---- Events --------------------------------------------------------------- */

struct poppet_ref {
    double *pos, *vel;
    double pos_max;
    enum poppet_mode *mode;
};

/* An impact at a seat (at_top = 0) or a stroke end (at_top = 1), (E2). */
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

/* A held poppet leaves its seat or stop, (E1). */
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

const char *sim_event_name(enum sim_event_kind kind)
{
    static const char *const names[] = {
        [EV_LIFT_OFF] = "lift-off", [EV_SEAT] = "seat", [EV_STOP] = "stop",
        [EV_LEAVE_STOP] = "leave-stop", [EV_BOUNCE] = "bounce", [EV_BREAKPOINT] = "breakpoint",
    };
    return (unsigned)kind < sizeof names / sizeof names[0] ? names[kind] : "unknown";
}

/* ---- Rows ----------------------------------------------------------------- */

void sim_make_row(const struct valve_model *vm, double t, const double s_in[VALVE_NSTATE],
                  double Q1, double row[TR_NCOL])
{
    double s[VALVE_NSTATE];
    memcpy(s, s_in, sizeof s);
    /* Rootfinding places a contact within its tolerance; show it at the seat. */
    clamp(&s[S_Y], 0.0, vm->p.y_max);
    clamp(&s[S_X], 0.0, vm->p.x_max);
    struct valve_flows q;
    valve_flows(vm, s, Q1, &q);
    const double values[TR_NCOL] = {
        t, s[S_P1], s[S_P2], s[S_PSC], s[S_P3], s[S_PDC],
        s[S_Y], s[S_VY], s[S_X], s[S_VX],
        q.Q1, q.Q2, q.Q3, q.Q4, q.Q5, q.Qsc, q.Qdc,
    };
    memcpy(row, values, sizeof values);
}

void sim_mark_absent(const struct valve_model *vm, unsigned char absent[TR_NCOL])
{
    static const enum trace_col main_stage_only[] = {TR_P2, TR_PSC, TR_P3, TR_Y, TR_VY,
                                                     TR_Q2, TR_Q3, TR_Q5, TR_QSC};
    if (!vm->has_main)
        for (size_t i = 0; i < sizeof main_stage_only / sizeof main_stage_only[0]; i++)
            absent[main_stage_only[i]] = 1;
    if (!vm->has_spool)
        absent[TR_PDC] = absent[TR_QDC] = 1;
}

long sim_row_count(const struct solver_params *sp)
{
    return (long)floor(sp->t_end / sp->dt_out * (1.0 + 1e-12)) + 1;
}

/* ---- Result --------------------------------------------------------------- */

void sim_result_init(struct sim_result *r)
{
    memset(r, 0, sizeof *r);
    r->t_crack_pilot = r->t_crack_main = NAN;
}

/* ---- A trace as a sink ------------------------------------------------------ */

static int append_row(void *ctx, const double row[TR_NCOL], char *err, size_t errlen)
{
    if (trace_append(ctx, row) != 0)
        return err_set(err, errlen, "out of memory keeping the trace");
    return 0;
}

void sim_trace_sink(struct trace *tr, struct sim_sink *sink)
{
    *sink = (struct sim_sink){.ctx = tr, .row = append_row};
}

/* ---- The integration loop ------------------------------------------------- */

struct loop {
    struct cvode_run *cv;
    struct sim_ctx *ud;
    const struct solver_params *sp;
    const struct sim_sink *sinks;
    size_t n_sinks;
    struct sim_result *res;
    double *breakpoints;      /* ascending, none within TIME_FUZZ of another */
    size_t n_bp, next_bp;
    long next_row, n_rows;    /* the grid: rows k < next_row are out */
    int wants_rows;           /* 1: a sink takes rows; 0: the grid is skipped */
    double t;                 /* where the solution stands */
    struct sim_step step;
};

static double next_stop(const struct loop *lp)
{
    return lp->next_bp < lp->n_bp ? lp->breakpoints[lp->next_bp] : lp->sp->t_end;
}

static double row_time(const struct loop *lp, long k)
{
    return (double)k * lp->sp->dt_out;
}

static int emit_row(struct loop *lp, double t, const double s[VALVE_NSTATE], char *err,
                    size_t errlen)
{
    if (!lp->wants_rows)
        return 0;
    double row[TR_NCOL];
    const struct valve_model *vm = lp->ud->vm;
    lp->res->stroke_excess = fmax(lp->res->stroke_excess, stroke_excess(vm, s));
    sim_make_row(vm, t, s, input_flow(lp->ud->in, t), row);
    lp->res->stats.rows++;
    for (size_t i = 0; i < lp->n_sinks; i++)
        if (lp->sinks[i].row && lp->sinks[i].row(lp->sinks[i].ctx, row, err, errlen) != 0)
            return -1;
    return 0;
}

/* Rows of the grid up to t_upto from the current step's polynomial; rows
 * within TIME_FUZZ of t_upto are left for the state at t_upto itself. */
static int emit_rows_before(struct loop *lp, double t_upto, char *err, size_t errlen)
{
    for (; lp->wants_rows && lp->next_row < lp->n_rows; lp->next_row++) {
        double t = row_time(lp, lp->next_row);
        if (t > t_upto - TIME_FUZZ)
            break;
        double s[VALVE_NSTATE];
        for (int i = 0; i < VALVE_NSTATE; i++)
            s[i] = sim_step_value(&lp->step, i, t);
        if (emit_row(lp, t, s, err, errlen) != 0)
            return -1;
    }
    return 0;
}

/* A row that falls on the instant t (within rounding) shows the state s there. */
static int emit_row_at(struct loop *lp, double t, const double s[VALVE_NSTATE], char *err,
                       size_t errlen)
{
    if (lp->next_row < lp->n_rows && fabs(row_time(lp, lp->next_row) - t) <= TIME_FUZZ) {
        if (emit_row(lp, row_time(lp, lp->next_row), s, err, errlen) != 0)
            return -1;
        lp->next_row++;
    }
    return 0;
}

static int hand_out_step(struct loop *lp, char *err, size_t errlen)
{
    for (size_t i = 0; i < lp->n_sinks; i++)
        if (lp->sinks[i].step && lp->sinks[i].step(lp->sinks[i].ctx, &lp->step, err, errlen) != 0)
            return -1;
    return 0;
}

static int hand_out_event(struct loop *lp, struct sim_event *ev, const double s[VALVE_NSTATE],
                          char *err, size_t errlen)
{
    sim_make_row(lp->ud->vm, ev->t, s, input_flow(lp->ud->in, ev->t), ev->row);
    if (ev->kind == EV_LIFT_OFF && ev->poppet >= 0) {
        double *t_crack = ev->poppet ? &lp->res->t_crack_pilot : &lp->res->t_crack_main;
        double *row = ev->poppet ? lp->res->row_crack_pilot : lp->res->row_crack_main;
        if (isnan(*t_crack)) {
            *t_crack = ev->t;
            memcpy(row, ev->row, sizeof ev->row);
        }
    }
    for (size_t i = 0; i < lp->n_sinks; i++)
        if (lp->sinks[i].event && lp->sinks[i].event(lp->sinks[i].ctx, ev, err, errlen) != 0)
            return -1;
    return 0;
}

/* CVODE starts afresh at t from the current state; the next stop follows. */
static int restart(struct loop *lp, double t, char *err, size_t errlen)
{
    stats_accumulate(lp->cv->mem, &lp->res->stats);
    lp->res->stats.reinits++;
    if (sun_fail(CVodeReInit(lp->cv->mem, t, lp->cv->state), "CVodeReInit", err, errlen))
        return -1;
    return sun_fail(CVodeSetStopTime(lp->cv->mem, next_stop(lp)), "CVodeSetStopTime", err, errlen);
}

static int handle_root(struct loop *lp, char *err, size_t errlen)
{
    int roots[VALVE_NGUARD], kinds[2];
    if (sun_fail(CVodeGetRootInfo(lp->cv->mem, roots), "CVodeGetRootInfo", err, errlen))
        return -1;
    double *s = N_VGetArrayPointer(lp->cv->state);
    const struct valve_model *vm = lp->ud->vm;
    /* (advance() has taken the stroke excess of this state already) */
    double v_before[2] = {s[S_VY], s[S_VX]};
    sim_apply_events(vm, lp->sp, roots, s, &lp->ud->modes, kinds);
    for (int poppet = 0; poppet < 2; poppet++) {
        if (kinds[poppet] < 0)
            continue;
        struct sim_event ev = {.t = lp->t, .poppet = poppet,
                               .kind = (enum sim_event_kind)kinds[poppet],
                               .v_before = v_before[poppet]};
        if (hand_out_event(lp, &ev, s, err, errlen) != 0)
            return -1;
    }
    if (++lp->res->stats.events > MAX_EVENTS)
        return err_set(err, errlen, "more than %ld seat events by t = %.6g s: the poppet "
                       "chatters", MAX_EVENTS, lp->t);
    if (emit_row_at(lp, lp->t, s, err, errlen) != 0)
        return -1;
    return restart(lp, lp->t, err, errlen);
}

/* The integration has reached a breakpoint of the input: the flow's value or
 * slope jumps, so CVODE restarts there. */
static int handle_breakpoint(struct loop *lp, char *err, size_t errlen)
{
    double *s = N_VGetArrayPointer(lp->cv->state);
    lp->next_bp++;
    struct sim_event ev = {.t = lp->t, .poppet = -1, .kind = EV_BREAKPOINT, .v_before = NAN};
    if (hand_out_event(lp, &ev, s, err, errlen) != 0 ||
        emit_row_at(lp, lp->t, s, err, errlen) != 0)
        return -1;
    return restart(lp, lp->t, err, errlen);
}

static int cvode_failed(struct loop *lp, int flag, double t, char *err, size_t errlen)
{
    char name[64];
    flag_name(flag, name, sizeof name);
    return err_set(err, errlen, "CVODE failed at t = %.9g s: %s%s%s", t, name,
                   lp->ud->cvode_msg[0] ? ": " : "", lp->ud->cvode_msg);
}

/* One CVODE step (or the rest of it up to a root or a stop), handed out. */
static int advance(struct loop *lp, char *err, size_t errlen)
{
    double t_lo = lp->t, t;
    int flag = CVode(lp->cv->mem, next_stop(lp), lp->cv->state, &t, CV_ONE_STEP);
    if (flag < 0)
        return cvode_failed(lp, flag, t, err, errlen);
    if (capture_step(lp->cv, &lp->ud->modes, t_lo, t, &lp->step, err, errlen) != 0 ||
        hand_out_step(lp, err, errlen) != 0 || emit_rows_before(lp, t, err, errlen) != 0)
        return -1;
    /* How far a poppet has run past a stop, at every step's end: the grid
     * rows show it too, but a run without rows has none. */
    lp->res->stroke_excess =
        fmax(lp->res->stroke_excess, stroke_excess(lp->ud->vm, N_VGetArrayPointer(lp->cv->state)));
    lp->t = t;
    if (flag == CV_ROOT_RETURN && handle_root(lp, err, errlen) != 0)
        return -1;
    /* A stop reached, or a root that fell on the next stop: one instant. */
    while (lp->next_bp < lp->n_bp && lp->breakpoints[lp->next_bp] <= t + TIME_FUZZ)
        if (handle_breakpoint(lp, err, errlen) != 0)
            return -1;
    return 0;
}

/* The input's breakpoints inside (0, t_end), one per instant. */
static int plan_stops(struct loop *lp, const struct input_params *in, char *err, size_t errlen)
{
    size_t cap = input_breakpoint_count(in);
    lp->breakpoints = malloc((cap ? cap : 1) * sizeof lp->breakpoints[0]);
    if (!lp->breakpoints)
        return err_set(err, errlen, "out of memory");
    size_t n = input_breakpoints(in, lp->sp->t_end, lp->breakpoints, cap);
    lp->n_bp = 0;
    for (size_t i = 0; i < n; i++) {
        double t = lp->breakpoints[i];
        if (t <= TIME_FUZZ || t >= lp->sp->t_end - TIME_FUZZ)
            continue;
        if (lp->n_bp > 0 && t - lp->breakpoints[lp->n_bp - 1] <= TIME_FUZZ)
            continue;
        lp->breakpoints[lp->n_bp++] = t;
    }
    return 0;
}

static int integrate(struct loop *lp, const double s0[VALVE_NSTATE], char *err, size_t errlen)
{
    const struct solver_params *sp = lp->sp;
    if (emit_row_at(lp, 0.0, s0, err, errlen) != 0 ||
        sun_fail(CVodeSetStopTime(lp->cv->mem, next_stop(lp)), "CVodeSetStopTime", err, errlen))
        return -1;
    long steps = 0;
    while (lp->t < sp->t_end - TIME_FUZZ) {
        if (prv_interrupted())
            return err_set(err, errlen, "interrupted at t = %.6g s", lp->t);
        if (++steps > (long)sp->max_steps)
            return err_set(err, errlen, "CVODE took max_steps = %.0f steps by t = %.9g s "
                           "without reaching t_end", sp->max_steps, lp->t);
        if (advance(lp, err, errlen) != 0)
            return -1;
    }
    /* A last grid time within rounding of t_end shows the final state. */
    return emit_row_at(lp, lp->t, N_VGetArrayPointer(lp->cv->state), err, errlen);
}

int sim_run_in(struct sim_workspace *ws, const struct valve_model *vm,
               const struct input_params *in, const struct solver_params *sp,
               const struct sim_sink *sinks, size_t n_sinks, struct sim_result *res, char *err,
               size_t errlen)
{
    if (!ws)
        return sim_run(vm, in, sp, sinks, n_sinks, res, err, errlen);
    struct loop lp = {.cv = &ws->cv, .ud = &ws->ud, .sp = sp, .sinks = sinks,
                      .n_sinks = n_sinks, .res = res};
    ws->ud = (struct sim_ctx){.vm = vm, .in = in, .modes = {POPPET_SEATED, POPPET_SEATED}};
    lp.n_rows = sim_row_count(sp);
    /* Rows cost an interpolation and the flows each; only a sink's row
     * callback (a CSV, a kept trace) wants them. */
    for (size_t i = 0; i < n_sinks; i++)
        lp.wants_rows |= sinks[i].row != NULL;
    double s0[VALVE_NSTATE] = {0};
    sim_settle_modes(vm, s0, &ws->ud.modes);

    sim_result_init(res);
    int rc = plan_stops(&lp, in, err, errlen);
    if (rc == 0)
        rc = cvode_start(&ws->cv, s0, sp, err, errlen);
    if (rc == 0)
        rc = integrate(&lp, s0, err, errlen);
    stats_accumulate(ws->cv.mem, &res->stats);
    if (rc == 0) {
        memcpy(res->s_final, N_VGetArrayPointer(ws->cv.state), sizeof res->s_final);
        res->modes_final = ws->ud.modes;
    }
    free(lp.breakpoints);
    return rc;
}

int sim_run(const struct valve_model *vm, const struct input_params *in,
            const struct solver_params *sp, const struct sim_sink *sinks, size_t n_sinks,
            struct sim_result *res, char *err, size_t errlen)
{
    sim_result_init(res);
    struct sim_workspace *ws = sim_workspace_new(err, errlen);
    if (!ws)
        return -1;
    int rc = sim_run_in(ws, vm, in, sp, sinks, n_sinks, res, err, errlen);
    sim_workspace_free(ws);
    return rc;
}
