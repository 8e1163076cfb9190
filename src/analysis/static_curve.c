/* static_curve.c — steady states along the flow, and the cracking points. */
#include "analysis/static_curve.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "analysis/roots.h"
#include "util/error.h"

/* Net opening force on a main poppet held at its seat, at the steady state
 * of flow Q: it crosses zero where the main stage cracks. */
struct main_crack_problem {
    const struct valve_model *vm;
    int failed;
    char why[512];   /* when it failed: the steady solver's message */
};

static double main_seat_force(double Q, void *params)
{
    struct main_crack_problem *mp = params;
    const struct valve_model *vm = mp->vm;
    struct steady_point pt;
    if (steady_solve(vm, Q, &pt, mp->why, sizeof mp->why) != 0) {
        mp->failed = 1;
        return 0.0;
    }
    double s[VALVE_NSTATE];
    steady_state_vector(&pt, s);
    s[S_Y] = 0.0; /* held at the seat */
    return valve_force_main(vm, s);
}

static int find_main_crack(const struct valve_model *vm, double Q_rated, double *Q_crack,
                           char *err, size_t errlen)
{
    static const char what[] = "could not locate the main stage's cracking flow";
    struct main_crack_problem mp = {.vm = vm};
    *Q_crack = NAN;
    if (!vm->has_main || main_seat_force(Q_rated, &mp) <= 0.0 || mp.failed)
        return mp.failed ? err_set(err, errlen, "%s: %s", what, mp.why) : 0;
    gsl_function f = {main_seat_force, &mp};
    int status = roots_brent(&f, 0.0, Q_rated, 1e-12, 1e-10, 200, Q_crack);
    if (status == GSL_ENOMEM)
        return err_set(err, errlen, "%s: out of memory", what);
    if (mp.failed)
        return err_set(err, errlen, "%s: %s", what, mp.why);
    if (status != GSL_SUCCESS)
        return err_set(err, errlen, "%s: %s", what, gsl_strerror(status));
    return 0;
}

double static_curve_flow(size_t i, size_t n, double Q_bend, double Q_rated)
{
    if (isnan(Q_bend) || n < 8)
        return Q_rated * (double)i / (double)(n - 1);
    size_t n_low = n / 4;
    if (i <= n_low)
        return Q_bend * (double)i / (double)n_low;
    return Q_bend + (Q_rated - Q_bend) * (double)(i - n_low) / (double)(n - 1 - n_low);
}

int static_curve_compute(const struct valve_model *vm, double Q_rated, size_t n_points,
                         struct static_curve *c, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    if (n_points < 2)
        n_points = 2;
    c->p_crack_main = NAN;
    if (find_main_crack(vm, Q_rated, &c->Q_crack_main, err, errlen) != 0)
        return -1;
    c->pts = calloc(n_points, sizeof *c->pts);
    if (!c->pts)
        return err_set(err, errlen, "out of memory");
    c->n = n_points;
    for (size_t i = 0; i < n_points; i++)
        if (steady_solve(vm, static_curve_flow(i, n_points, c->Q_crack_main, Q_rated), &c->pts[i], err,
                         errlen) != 0)
            return -1;
    c->p_crack_pilot = c->pts[0].p1;
    c->Q_rated = Q_rated;
    c->p_rated = c->pts[n_points - 1].p1;
    c->p_override = c->p_rated - c->p_crack_pilot;
    if (!isnan(c->Q_crack_main)) {
        struct steady_point pt;
        if (steady_solve(vm, c->Q_crack_main, &pt, err, errlen) != 0)
            return -1;
        c->p_crack_main = pt.p1;
    }
    return 0;
}

void static_curve_free(struct static_curve *c)
{
    free(c->pts);
    memset(c, 0, sizeof *c);
}
