/* roots.h — a root of a function that changes sign on an interval, by GSL's
 * Brent solver, as the analyses (steady states, static curves, the measures'
 * instants) look for one. */
#ifndef PRV_ROOTS_H
#define PRV_ROOTS_H

#include <gsl/gsl_math.h>

/* The root of f in [lo, hi], where f(lo) and f(hi) differ in sign, to
 * gsl_root_test_interval(epsabs, epsrel), in at most max_iter iterations.
 * Returns GSL_SUCCESS, or GSL's status: GSL_EMAXITER when the iterations run
 * out, GSL_ENOMEM, or what gsl_root_fsolver_set or _iterate returned.
 * *root is the solver's last estimate whenever the solver could be set up
 * (on GSL_ENOMEM it is left as it was). */
int roots_brent(gsl_function *f, double lo, double hi, double epsabs, double epsrel,
                int max_iter, double *root);

#endif
