/* bench_transient.c — `make bench`: the 100 bar transient, timed inside one
 * process, with the analytic Jacobian and with CVODE's difference quotients. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "analysis/transient.h"

#define REPEATS 21

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int bench(struct case_def *cd, const char *label)
{
    double times[REPEATS];
    struct sim_stats st = {0};
    char err[1024];
    /* One run first, untimed: page faults and caches are not the solver's. */
    struct transient warm;
    if (transient_run(cd, &warm, err, sizeof err) != TRANSIENT_OK) {
        fprintf(stderr, "bench: %s\n", err);
        return -1;
    }
    transient_free(&warm);
    for (int i = 0; i < REPEATS; i++) {
        struct transient tr;
        double t0 = now_s();
        if (transient_run(cd, &tr, err, sizeof err) != TRANSIENT_OK) {
            fprintf(stderr, "bench: %s\n", err);
            return -1;
        }
        times[i] = now_s() - t0;
        st = tr.sim.stats;
        transient_free(&tr);
    }
    qsort(times, REPEATS, sizeof times[0], by_value);
    printf("%-22s median %7.2f ms (min %.2f, max %.2f) over %d runs | steps %ld, "
           "RHS evals %ld (+%ld for difference quotients), Jacobians %ld, events %ld\n",
           label, times[REPEATS / 2] * 1e3, times[0] * 1e3, times[REPEATS - 1] * 1e3, REPEATS,
           st.steps, st.rhs_evals, st.lin_rhs_evals, st.jac_evals, st.events);
    return 0;
}

int main(void)
{
    gsl_set_error_handler_off();
    struct case_def *cd = malloc(sizeof *cd);
    char err[1024];
    if (!cd || case_load("cases/transient-100bar.ini", NULL, 0, cd, err, sizeof err) != 0) {
        fprintf(stderr, "bench: %s\n", cd ? err : "out of memory");
        return 1;
    }
    printf("prvsim benchmark: %s, t_end %.0f ms, rtol %.0e\n", cd->path,
           cd->params.solver.t_end * 1e3, cd->params.solver.rtol);
    int rc = bench(cd, "analytic Jacobian");
    cd->params.solver.jacobian = JACOBIAN_FD;
    rc |= bench(cd, "difference quotients");
    free(cd);
    return rc ? 1 : 0;
}
