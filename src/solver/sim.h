/* sim.h — the transient on CVODE: stiff BDF, Newton iteration, dense linear
 * solver, analytic Jacobian, seat and stop events by rootfinding with a
 * re-initialisation at each (model.md "Seats and stops").
 *
 * Output is the uniform grid t = k·dt_out plus every event time. */
#ifndef PRV_SIM_H
#define PRV_SIM_H

#include "model/valve.h"
#include "solver/trace.h"

struct sim_stats {
    long steps, rhs_evals, jac_evals, lin_rhs_evals;
    long err_test_fails, conv_fails, root_evals;
    long events, reinits;
};

enum sim_event_kind { EV_LIFT_OFF, EV_SEAT, EV_STOP, EV_LEAVE_STOP, EV_BOUNCE };

struct sim_event {
    double t;
    int pilot;                /* 0: main poppet, 1: pilot poppet */
    enum sim_event_kind kind;
};

struct sim_result {
    struct trace trace;
    struct sim_stats stats;
    struct sim_event *events;
    size_t n_events, cap_events;
    double t_crack_pilot, t_crack_main; /* first lift-off, NAN if none */
    double s_final[VALVE_NSTATE];
    struct valve_modes modes_final;
    /* m: the most any integrated opening went below 0 or past its stroke at an
     * output time before it was shown at the stop (rootfinding's tolerance) */
    double stroke_excess;
};

void sim_result_init(struct sim_result *r);
void sim_result_free(struct sim_result *r);

/* Runs the transient from the rest state (model.md "Start and input").
 * Returns 0, or -1 with err holding the time and CVODE's own message. */
int sim_run(const struct valve_model *vm, const struct input_params *in,
            const struct solver_params *sp, struct sim_result *res,
            char *err, size_t errlen);

/* Applies the event rules of model.md "Seats and stops" to the poppets whose
 * guards fired (fired[VALVE_NGUARD] nonzero), updating state and modes.
 * Shared by CVODE's loop and the independent GSL integration of the tests.
 * Returns the number of transitions made, with kinds in kinds_out[2] per
 * poppet (-1 when none). */
int sim_apply_events(const struct valve_model *vm, const struct solver_params *sp,
                     const int fired[VALVE_NGUARD], double s[VALVE_NSTATE],
                     struct valve_modes *modes, int kinds_out[2]);

/* Puts every poppet at a boundary with zero velocity into the mode its net
 * force asks for (used at the start). */
void sim_settle_modes(const struct valve_model *vm, double s[VALVE_NSTATE],
                      struct valve_modes *modes);

/* The version string of the SUNDIALS headers prvsim was built with. */
const char *sim_sundials_version(void);

#endif
