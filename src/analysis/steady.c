/* steady.c — the static equations of docs/model.md §Steady states, solved
 * with GSL root finders. */
#include "analysis/steady.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "analysis/roots.h"
#include "util/error.h"

#define MAX_ITER 200 /* Brent's iterations */
#define P_CEILING 1e10 /* Pa: no valve of this kind holds 100 000 bar */

static double clip(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Pilot opening from its force balance at rest, with dp = p − p_T:
 * dp A_p = k_p (x0 + x) + C_fp dp x, docs/model.md §Steady states (S1);
 * p_T on its back: docs/model.md §Tank pressure (B3). */
static double pilot_opening(const struct valve_model *vm, double p_seat)
{
    double dp = p_seat - vm->p.p_T;
    double x = (dp * vm->A_p - vm->p.k_p * vm->x0) / (vm->p.k_p + vm->C_fp * dp);
    return clip(x, 0.0, vm->p.x_max);
}

/* Main opening from eq. 1.8 at rest with psc = p2:
 * docs/model.md §Steady states (S2); p_T on the annulus A_sc − A_m:
 * docs/model.md §Tank pressure (B2). */
static double main_opening(const struct valve_model *vm, double p1, double p2)
{
    const struct valve_params *p = &vm->p;
    double y = (p1 * vm->A_m - p2 * vm->A_sc + p->p_T * (vm->A_sc - vm->A_m) - p->k_m * p->y0)
               / (p->k_m + vm->C_fm * (p1 - p->p_T));
    return clip(y, 0.0, p->y_max);
}

static double seat_flow(const struct valve_model *vm, double area, double p)
{
    return vm->K_seat * area * valve_sqrt_smooth(p - vm->p.p_T, vm->dp_t);
}

static double pilot_seat_flow(const struct valve_model *vm, double p_seat)
{
    return seat_flow(vm, valve_area_pilot(vm, pilot_opening(vm, p_seat)), p_seat);
}

struct pilot_problem {
    const struct valve_model *vm;
    double p1, R_line; /* R_line = 1/G_a + 1/G_b */
};

static double pilot_residual(double Qp, void *params)
{
    const struct pilot_problem *pp = params;
    return pilot_seat_flow(pp->vm, pp->p1 - Qp * pp->R_line) - Qp;
}

/* Pilot flow of a two-stage valve at inlet pressure p1:
 * docs/model.md §Steady states (S3). */
static int pilot_flow(const struct valve_model *vm, double p1, double *Qp)
{
    struct pilot_problem pp = {vm, p1, 1.0 / vm->G_a + 1.0 / vm->G_b};
    double Q_hi = (p1 - vm->p.p_T) / pp.R_line;
    if (p1 <= vm->p.p_T || pilot_residual(0.0, &pp) <= 0.0) {
        *Qp = 0.0;
        return GSL_SUCCESS;
    }
    gsl_function f = {pilot_residual, &pp};
    return roots_brent(&f, 0.0, Q_hi, 1e-18, 1e-13, MAX_ITER, Qp);
}

/* Everything at rest for a given p1; its total flow is Q(p1) of
 * docs/model.md §Steady states (S4). */
static int state_at_p1(const struct valve_model *vm, double p1, struct steady_point *pt)
{
    memset(pt, 0, sizeof *pt);
    pt->p1 = p1;
    if (!vm->has_main) {
        pt->x = pilot_opening(vm, p1);
        pt->Q_pilot = pilot_seat_flow(vm, p1);
        pt->Q = pt->Q_pilot;
        return GSL_SUCCESS;
    }
    int status = pilot_flow(vm, p1, &pt->Q_pilot);
    pt->p2 = pt->psc = p1 - pt->Q_pilot / vm->G_a;
    pt->p3 = pt->pdc = pt->p2 - pt->Q_pilot / vm->G_b;
    pt->x = pilot_opening(vm, pt->p3);
    pt->y = main_opening(vm, p1, pt->p2);
    pt->Q_main = seat_flow(vm, valve_area_main(vm, pt->y), p1);
    pt->Q = pt->Q_pilot + pt->Q_main;
    return status;
}

/* Port X vented to the tank: chambers 2, SC, 3 and DC at p_T, the pilot
 * shut (its spring and the tank hold it), the pilot line passing
 * G_a (p1 − p_T) through orifice 7; the main stage opens against its
 * spring alone. */
static int vented_state_at_p1(const struct valve_model *vm, double p1, struct steady_point *pt)
{
    double p_T = vm->p.p_T;
    memset(pt, 0, sizeof *pt);
    pt->p1 = p1;
    pt->p2 = pt->psc = pt->p3 = pt->pdc = p_T;
    pt->Q_pilot = vm->G_a * (p1 - p_T);
    pt->y = main_opening(vm, p1, p_T);
    pt->Q_main = seat_flow(vm, valve_area_main(vm, pt->y), p1);
    pt->Q = pt->Q_pilot + pt->Q_main;
    return GSL_SUCCESS;
}

typedef int (*state_fn)(const struct valve_model *vm, double p1, struct steady_point *pt);

struct total_problem {
    const struct valve_model *vm;
    state_fn state;
    double Q;
    int status;
};

static double total_residual(double p1, void *params)
{
    struct total_problem *tp = params;
    struct steady_point pt;
    int status = tp->state(tp->vm, p1, &pt);
    if (status != GSL_SUCCESS)
        tp->status = status;
    return pt.Q - tp->Q;
}

/* docs/model.md §Tank pressure (B4): the pilot cracks k_p x0 / A_p over the tank. */
double steady_pilot_cracking_pressure(const struct valve_model *vm)
{
    return vm->p.k_p * vm->x0 / vm->A_p + vm->p.p_T;
}

/* The p1 in (p_T, ...) at which state() passes Q > 0, searched upwards from
 * p_start, and its state. */
static int solve_for_flow(const struct valve_model *vm, state_fn state, double Q,
                          double p_start, struct steady_point *pt, char *err, size_t errlen)
{
    struct total_problem tp = {vm, state, Q, GSL_SUCCESS};
    double p_lo = vm->p.p_T; /* no flow leaves the valve below the tank's pressure */
    double p_hi = fmax(p_start, p_lo + 1e5);
    while (total_residual(p_hi, &tp) < 0.0 && p_hi < P_CEILING)
        p_hi *= 2.0;
    if (p_hi >= P_CEILING)
        return err_set(err, errlen, "no steady state below %.3g bar passes %.4g L/min: "
                       "the valve is too small for the flow", P_CEILING * UNITS_TO_BAR,
                       Q * UNITS_TO_LPM);
    gsl_function f = {total_residual, &tp};
    double p1;
    int status = roots_brent(&f, p_lo, p_hi, 1e-6, 1e-13, MAX_ITER, &p1);
    if (status != GSL_SUCCESS || tp.status != GSL_SUCCESS)
        return err_set(err, errlen, "steady state at %.4g L/min: %s", Q * UNITS_TO_LPM,
                       gsl_strerror(status != GSL_SUCCESS ? status : tp.status));
    state(vm, p1, pt);
    pt->Q = Q;
    return 0;
}

int steady_solve(const struct valve_model *vm, double Q, struct steady_point *pt,
                 char *err, size_t errlen)
{
    double p_crack = steady_pilot_cracking_pressure(vm);
    if (Q <= 0.0) {
        state_at_p1(vm, p_crack, pt);
        return 0;
    }
    return solve_for_flow(vm, state_at_p1, Q, 2.0 * p_crack, pt, err, errlen);
}

int steady_solve_vented(const struct valve_model *vm, double Q, struct steady_point *pt,
                        char *err, size_t errlen)
{
    if (!vm->has_main)
        return err_set(err, errlen, "a direct-acting valve has no pilot to vent");
    if (Q <= 0.0) {
        vented_state_at_p1(vm, vm->p.p_T, pt);
        return 0;
    }
    double p_open = vm->p.p_T + vm->p.k_m * vm->p.y0 / vm->A_m;
    return solve_for_flow(vm, vented_state_at_p1, Q, 2.0 * p_open, pt, err, errlen);
}

void steady_state_vector(const struct steady_point *pt, double s[VALVE_NSTATE])
{
    memset(s, 0, VALVE_NSTATE * sizeof s[0]);
    s[S_P1] = pt->p1;
    s[S_P2] = pt->p2;
    s[S_PSC] = pt->psc;
    s[S_P3] = pt->p3;
    s[S_PDC] = pt->pdc;
    s[S_Y] = pt->y;
    s[S_X] = pt->x;
}

struct setting_problem {
    const struct valve_params *p;
    double dp_t, Q, p_set;
    int failed;
    char *err;
    size_t errlen;
};

static double setting_residual(double x0, void *params)
{
    struct setting_problem *sp = params;
    struct valve_model vm;
    struct steady_point pt;
    valve_init(&vm, sp->p, x0, sp->dp_t);
    if (steady_solve(&vm, sp->Q, &pt, sp->err, sp->errlen) != 0) {
        sp->failed = 1;
        return 0.0;
    }
    return pt.p1 - sp->p_set;
}

int steady_x0_for_p_set(const struct valve_params *p, double dp_t, double Q,
                        double p_set, double *x0, char *err, size_t errlen)
{
    struct valve_model vm;
    valve_init(&vm, p, 0.0, dp_t);
    /* Cracking at p_set already settles above p_set: the root lies below. */
    double x0_hi = (p_set - p->p_T) * vm.A_p / p->k_p;
    struct setting_problem sp = {p, dp_t, Q, p_set, 0, err, errlen};
    double r_lo = setting_residual(0.0, &sp);
    if (sp.failed)
        return -1;
    if (r_lo > 0.0)
        return err_set(err, errlen, "p_set = %.4g bar is below the lowest pressure this valve "
                       "holds at %.4g L/min (%.4g bar with no pilot spring precompression)",
                       p_set * UNITS_TO_BAR, Q * UNITS_TO_LPM, (r_lo + p_set) * UNITS_TO_BAR);
    double r_hi = setting_residual(x0_hi, &sp);
    if (sp.failed)
        return -1;
    if (r_hi < 0.0)
        return err_set(err, errlen, "p_set = %.4g bar is not reached at %.4g L/min with any "
                       "pilot precompression up to %.4g mm", p_set * UNITS_TO_BAR,
                       Q * UNITS_TO_LPM, x0_hi * UNITS_TO_MM);
    gsl_function f = {setting_residual, &sp};
    int status = roots_brent(&f, 0.0, x0_hi, 1e-15, 1e-12, MAX_ITER, x0);
    if (sp.failed)
        return -1;
    if (status != GSL_SUCCESS)
        return err_set(err, errlen, "solving p_set for x0: %s", gsl_strerror(status));
    return 0;
}

int steady_resolve_x0(const struct valve_params *p_case, double dp_t, double Q,
                      double *x0, char *err, size_t errlen)
{
    /* A setting is stated with the tank at 0 bar (steady.h): the spring it
     * gives is then run against the case's p_T. */
    struct valve_params at_zero_tank = *p_case;
    at_zero_tank.p_T = 0.0;
    const struct valve_params *p = &at_zero_tank;
    switch (p->setting) {
    case SETTING_X0:
        *x0 = p->x0;
        return 0;
    case SETTING_P_CRACK: {
        struct valve_model vm;
        valve_init(&vm, p, 0.0, dp_t);
        *x0 = p->p_crack * vm.A_p / p->k_p; /* docs/model.md §Pilot setting (X2) */
        return 0;
    }
    default:
        return steady_x0_for_p_set(p, dp_t, Q, p->p_set, x0, err, errlen);
    }
}
