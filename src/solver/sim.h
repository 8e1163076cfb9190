/* sim.h — the transient on CVODE: stiff BDF, Newton iteration, dense linear
 * solver, analytic Jacobian, seat and stop events by rootfinding with a
 * re-initialisation at each (docs/model.md §Seats and stops, (E1)–(E5)).
 *
 * CVODE's step is set by its error test alone; nothing about the output
 * grid limits it. The run hands out what it computes to sinks as it goes:
 *
 *   step   every accepted step, as its interpolating polynomial (CVODE's
 *          dense output) over the part of the step that belongs to the
 *          solution: the measures read peaks, crossings and means off it;
 *   row    the output grid, t_k = k·dt_out exactly, k = 0 .. t_end/dt_out,
 *          interpolated from the step that holds t_k (positions shown
 *          within their strokes, the flows beside them);
 *   event  every seat, stop and lift-off, and every input breakpoint, with
 *          the state the integration restarts from.
 *
 * Input breakpoints (model/input.h) are stop times of the integrator: a
 * breakpoint that falls on an output time to within rounding is one stop.
 * Nothing of the run is held in memory but the current step, so a run of
 * any length runs in bounded memory; a consumer that wants the trace keeps
 * it (solver/trace.h has a sink for that). */
#ifndef PRV_SIM_H
#define PRV_SIM_H

#include <stddef.h>

#include "model/valve.h"
#include "solver/trace.h"

/* CVODE's BDF runs at order 5 at most. */
#define SIM_MAX_ORDER 5

struct sim_stats {
    long steps, rhs_evals, jac_evals, lin_rhs_evals;
    long err_test_fails, conv_fails, root_evals;
    long events, reinits, rows;
};

enum sim_event_kind {
    EV_LIFT_OFF, EV_SEAT, EV_STOP, EV_LEAVE_STOP, EV_BOUNCE, EV_BREAKPOINT
};

struct sim_event {
    double t;
    int poppet;               /* 0: main, 1: pilot, -1: none (a breakpoint) */
    enum sim_event_kind kind;
    double v_before;          /* m/s, the poppet's velocity just before */
    double row[TR_NCOL];      /* SI, the state after the event, as a trace row */
};

/* One accepted step of the solution: s_i(t) = Σ_k c[k][i] (t − t_n)^k for t in
 * [t_lo, t_hi], the Taylor form of CVODE's Nordsieck array at t_n. t_hi < t_n
 * where a root cut the step short. */
struct sim_step {
    double t_lo, t_hi, t_n;
    int order;
    double c[SIM_MAX_ORDER + 1][VALVE_NSTATE];
    struct valve_modes modes; /* the poppet modes the step was taken in */
};

/* State i of a step at time t. */
double sim_step_value(const struct sim_step *st, int i, double t);

/* What a run hands out. Each callback may be NULL; one that returns nonzero
 * stops the run, with the message it wrote into err. */
struct sim_sink {
    void *ctx;
    int (*step)(void *ctx, const struct sim_step *st, char *err, size_t errlen);
    int (*row)(void *ctx, const double row[TR_NCOL], char *err, size_t errlen);
    int (*event)(void *ctx, const struct sim_event *ev, char *err, size_t errlen);
};

/* Fills sink so that a run's rows are appended to tr (solver/trace.h). */
void sim_trace_sink(struct trace *tr, struct sim_sink *sink);

struct sim_result {
    struct sim_stats stats;
    double t_crack_pilot, t_crack_main; /* first lift-off, NAN if none */
    double row_crack_pilot[TR_NCOL];    /* the state at those instants */
    double row_crack_main[TR_NCOL];
    double s_final[VALVE_NSTATE];
    struct valve_modes modes_final;
    /* m: the most any integrated opening went below 0 or past its stroke at an
     * output time or event before it was shown at the stop (rootfinding's
     * tolerance) */
    double stroke_excess;
};

void sim_result_init(struct sim_result *r);

/* Runs the transient from the rest state (docs/model.md §Start and input, (I1)),
 * handing steps, rows and events to the n_sinks sinks in that order.
 * Returns 0, or -1 with err holding the time and CVODE's own message (or a
 * sink's message). */
int sim_run(const struct valve_model *vm, const struct input_params *in,
            const struct solver_params *sp, const struct sim_sink *sinks, size_t n_sinks,
            struct sim_result *res, char *err, size_t errlen);

/* CVODE with its vectors, dense solver and root functions, made once and
 * re-initialised for each run (a study runs thousands on one thread). */
struct sim_workspace;
struct sim_workspace *sim_workspace_new(char *err, size_t errlen);
void sim_workspace_free(struct sim_workspace *ws);
/* sim_run in a workspace; one workspace serves one run at a time. A NULL
 * ws is sim_run: a workspace made for this run alone. */
int sim_run_in(struct sim_workspace *ws, const struct valve_model *vm,
               const struct input_params *in, const struct solver_params *sp,
               const struct sim_sink *sinks, size_t n_sinks, struct sim_result *res, char *err,
               size_t errlen);

/* The number of output rows of a run: t_end/dt_out + 1, the grid t_k = k·dt_out
 * up to t_end (a last multiple within rounding of t_end counts). */
long sim_row_count(const struct solver_params *sp);

/* The name of an event kind as the events file writes it ("seat", ...). */
const char *sim_event_name(enum sim_event_kind kind);

/* Applies the event rules (E4), (E5) of docs/model.md §Seats and stops to the poppets
 * whose guards fired (fired[VALVE_NGUARD] nonzero), updating state and modes.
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

/* A trace row of state s at time t: positions within their strokes, flows
 * at the input flow Q1. */
void sim_make_row(const struct valve_model *vm, double t, const double s[VALVE_NSTATE],
                  double Q1, double row[TR_NCOL]);

/* Marks the trace columns the valve's variant does not have (psc of a
 * direct-acting valve, pdc without a damping spool). */
void sim_mark_absent(const struct valve_model *vm, unsigned char absent[TR_NCOL]);

/* The version string of the SUNDIALS headers prvsim was built with. */
const char *sim_sundials_version(void);

#endif
