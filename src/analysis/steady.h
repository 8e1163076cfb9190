/* steady.h — steady states of the valve, solved directly with GSL's Brent
 * root finder on the static equations (docs/model.md §Steady states: the
 * right-hand side at rest, velocities zero, Qsc = Qdc = 0, so psc = p2 and
 * pdc = p3).
 *
 * For a given p1 the pilot flow Qp solves Qp = Q4(p3(Qp)) (one root, (S3));
 * the main opening follows from its force balance (S2); the total Qp + Q5
 * rises with p1, and a second root finder matches it to the flow (S4).
 * Poppets that are seated or at a stop are handled by clipping each opening
 * to its stroke.
 *
 * Tank pressure (docs/model.md §Tank pressure): every pressure is gauge,
 * and the seats drain to a tank at p_T (valve_params.p_T, 0 by default). A
 * steady state at p_T is the one at p_T = 0 with every pressure raised by
 * p_T (B4). */
#ifndef PRV_STEADY_H
#define PRV_STEADY_H

#include <stddef.h>

#include "model/valve.h"

struct steady_point {
    double Q;                   /* m³/s, the flow through the valve */
    double p1, p2, psc, p3, pdc;/* Pa */
    double y, x;                /* m */
    double Q_pilot, Q_main;     /* m³/s: Q2 = Q3 = Q4, and Q5 */
};

/* Steady state at flow Q ≥ 0. At Q = 0 it is the state at pilot cracking. */
int steady_solve(const struct valve_model *vm, double Q, struct steady_point *pt,
                 char *err, size_t errlen);

/* Steady state at flow Q ≥ 0 with port X vented to the tank (the pilot line
 * chamber 2, the spring chamber and chamber 3 at p_T): the main stage opens
 * against its spring alone, and p1 is the lowest inlet pressure the valve
 * can hold at Q. At Q = 0, p1 = p_T. Fails for a direct-acting valve. */
int steady_solve_vented(const struct valve_model *vm, double Q, struct steady_point *pt,
                        char *err, size_t errlen);

/* p1 at which the pilot cracks, k_p x0 / A_p over the tank (docs/model.md
 * §Tank pressure (B4)). */
double steady_pilot_cracking_pressure(const struct valve_model *vm);

/* The full state vector of a steady point (velocities zero). */
void steady_state_vector(const struct steady_point *pt, double s[VALVE_NSTATE]);

/* Pilot precompression that makes the settled p1 at flow Q equal p_set
 * (docs/model.md §Steady states (S5)), with the tank at p->p_T. Fails with
 * a clear message when p_set is out of the spring's reach. */
int steady_x0_for_p_set(const struct valve_params *p, double dp_t, double Q,
                        double p_set, double *x0, char *err, size_t errlen);

/* The precompression of a setting: x0 itself, from p_crack, or from p_set
 * (docs/model.md §Pilot setting (X1)..(X3)).
 * p_crack and p_set are stated with the tank at 0 bar, as a catalogue states
 * them (and the paper's rig had it, assumption g); a tank pressure p_T adds
 * to them. */
int steady_resolve_x0(const struct valve_params *p, double dp_t, double Q,
                      double *x0, char *err, size_t errlen);

#endif
