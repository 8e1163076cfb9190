/* static_curve.h — the static pressure–flow characteristic (paper Fig. 15
 * and 16): steady states from pilot cracking (zero flow) to the rated flow,
 * with the pilot and main cracking points and the pressure override
 * (pressure at rated flow minus the pilot cracking pressure). */
#ifndef PRV_STATIC_CURVE_H
#define PRV_STATIC_CURVE_H

#include <stddef.h>

#include "analysis/steady.h"

struct static_curve {
    size_t n;
    struct steady_point *pts;   /* flow rising from 0 to Q_rated */
    double p_crack_pilot;       /* Pa, p1 where the pilot leaves its seat */
    double Q_crack_main, p_crack_main; /* where the main poppet leaves; NAN if never */
    double Q_rated, p_rated;    /* m³/s, Pa */
    double p_override;          /* Pa, p_rated − p_crack_pilot */
};

/* Flow of point i of n from 0 to Q_rated: a quarter of the points up to a
 * bend Q_bend where the curve is steep (the main stage's cracking), the
 * rest from there on; evenly spaced when Q_bend is NAN or n < 8. */
double static_curve_flow(size_t i, size_t n, double Q_bend, double Q_rated);

/* n_points ≥ 2 flows from 0 to Q_rated (static_curve_flow, bent at the main
 * stage's cracking). Returns 0 or -1 with a message. */
int static_curve_compute(const struct valve_model *vm, double Q_rated, size_t n_points,
                         struct static_curve *c, char *err, size_t errlen);
void static_curve_free(struct static_curve *c);

#endif
