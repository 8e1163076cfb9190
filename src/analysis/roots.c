/* roots.c — GSL's Brent solver on a bracketing interval, for roots.h. */
#include "analysis/roots.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

int roots_brent(gsl_function *f, double lo, double hi, double epsabs, double epsrel,
                int max_iter, double *root)
{
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s)
        return GSL_ENOMEM;
    int status = gsl_root_fsolver_set(s, f, lo, hi);
    for (int iter = 0; status == GSL_SUCCESS || status == GSL_CONTINUE; iter++) {
        if (iter == max_iter) {
            status = GSL_EMAXITER;
            break;
        }
        status = gsl_root_fsolver_iterate(s);
        if (status != GSL_SUCCESS)
            break;
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                        gsl_root_fsolver_x_upper(s), epsabs, epsrel);
        if (status == GSL_SUCCESS)
            break;
    }
    *root = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    return status;
}
