/* test_events.c — seats and stops (docs/model.md §Seats and stops): the impact
 * rules one by one, and a ringing valve whose poppets strike their seats,
 * with and without restitution. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "analysis/transient.h"
#include "io/case.h"
#include "harness.h"
#include "load.h"

static void paper_model(struct valve_model *vm, struct solver_params *sp)
{
    struct case_params cp;
    params_defaults(&cp);
    valve_init(vm, &cp.valve, 2e-3, 1e3);
    *sp = cp.solver;
}

static void test_impact_rules(struct tally *t)
{
    struct valve_model vm;
    struct solver_params sp;
    paper_model(&vm, &sp);
    int fired[VALVE_NGUARD] = {0}, kinds[2];
    double s[VALVE_NSTATE] = {0};
    struct valve_modes modes = {POPPET_FREE, POPPET_FREE};

    /* inelastic by default: a poppet striking its seat stops there */
    s[S_Y] = -1e-13, s[S_VY] = -0.05, fired[G_MAIN_LOW] = 1;
    sim_apply_events(&vm, &sp, fired, s, &modes, kinds);
    CHECK(t, kinds[0] == EV_SEAT && modes.main == POPPET_SEATED, "seated, kind %d", kinds[0]);
    CHECK(t, s[S_Y] == 0.0 && s[S_VY] == 0.0, "held at the seat: y %g v %g", s[S_Y], s[S_VY]);
    CHECK(t, kinds[1] == -1 && modes.pilot == POPPET_FREE, "the other poppet is untouched");

    /* with restitution e the velocity reverses, scaled by e */
    sp.restitution = 0.4;
    modes.main = POPPET_FREE;
    s[S_Y] = 0.0, s[S_VY] = -0.05;
    sim_apply_events(&vm, &sp, fired, s, &modes, kinds);
    CHECK(t, kinds[0] == EV_BOUNCE && modes.main == POPPET_FREE, "bounce, kind %d", kinds[0]);
    CHECK_NEAR(t, s[S_VY], 0.02, 1e-15, "rebound velocity = -e v");

    /* below the smallest impact speed a bounce is inelastic */
    s[S_VY] = -0.5 * sp.v_impact_min;
    sim_apply_events(&vm, &sp, fired, s, &modes, kinds);
    CHECK(t, kinds[0] == EV_SEAT && s[S_VY] == 0.0, "slow impact is inelastic");

    /* the stroke end: the pilot stops at x_max while its force opens it */
    sp.restitution = 0.0;
    memset(fired, 0, sizeof fired);
    fired[G_PILOT_HIGH] = 1;
    s[S_P3] = s[S_PDC] = 400e5; /* far above cracking: the force holds it open */
    s[S_X] = vm.p.x_max + 1e-13, s[S_VX] = 0.3;
    sim_apply_events(&vm, &sp, fired, s, &modes, kinds);
    CHECK(t, kinds[1] == EV_STOP && modes.pilot == POPPET_AT_STOP && s[S_X] == vm.p.x_max,
          "pilot at its stop");
    /* a seated poppet whose guard fires lifts off with zero velocity */
    memset(fired, 0, sizeof fired);
    fired[G_MAIN_LOW] = 1;
    modes.main = POPPET_SEATED;
    sim_apply_events(&vm, &sp, fired, s, &modes, kinds);
    CHECK(t, kinds[0] == EV_LIFT_OFF && modes.main == POPPET_FREE && s[S_VY] == 0.0, "lift-off");
}

/* Counts the events of one kind and poppet that a run hands out. */
struct event_count {
    enum sim_event_kind kind;
    int poppet, n;
};

static int count_event(void *ctx, const struct sim_event *ev, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    struct event_count *c = ctx;
    c->n += ev->kind == c->kind && ev->poppet == c->poppet;
    return 0;
}

/* The starting values (docs/model.md §Parameters, the defaults) ring for the
 * whole run and the main poppet strikes its seat every cycle: a run with
 * impacts to test. */
static void test_ringing_valve(struct tally *t, double restitution)
{
    const char *sets[] = {"d_a=1.0mm", "d_b=2.0mm", "d_sc=1.2mm", "y0=10mm", "l_s=5mm",
                          "Vsc=6cm3", "V3=0.5cm3", "t_end=200ms"};
    struct case_def *cd = malloc(sizeof *cd);
    char err[1024];
    CHECK(t, case_load("cases/transient-100bar.ini", sets, 8, cd, err, sizeof err) == 0, "%s", err);
    cd->params.solver.restitution = restitution;
    struct event_count seat = {EV_SEAT, 0, 0}, bounce = {EV_BOUNCE, 0, 0};
    struct sim_sink sinks[2] = {{.ctx = &seat, .event = count_event},
                                {.ctx = &bounce, .event = count_event}};
    struct transient_opts opts = {.keep_trace = 1, .sinks = sinks, .n_sinks = 2};
    struct transient tr;
    CHECK(t, transient_run(&cd->params, cd->name, &opts, &tr, err, sizeof err) == TRANSIENT_OK,
          "%s", err);
    int seats = seat.n, bounces = bounce.n;
    CHECK(t, seats + bounces > 3, "e = %.1f: the main poppet strikes its seat (%d + %d)",
          restitution, seats, bounces);
    if (restitution > 0)
        CHECK(t, bounces > 0, "e = %.1f: some impacts rebound", restitution);
    else
        CHECK(t, bounces == 0, "inelastic: no rebounds");
    CHECK(t, tr.sim.stroke_excess < 1e-9, "e = %.1f: beyond a stop by %.3g m", restitution,
          tr.sim.stroke_excess);
    /* every seat event leaves the poppet on the seat in the output */
    const struct trace *tc = &tr.trace;
    int bad = 0;
    for (size_t i = 0; i < tc->n; i++)
        bad += tc->col[TR_Y][i] < 0.0 || tc->col[TR_Y][i] > cd->params.valve.y_max;
    CHECK(t, bad == 0, "%d rows outside the stroke", bad);
    transient_free(&tr);
    unload(cd);
}

int main(void)
{
    struct tally t = {0};
    gsl_set_error_handler_off();
    test_impact_rules(&t);
    test_ringing_valve(&t, 0.0);
    test_ringing_valve(&t, 0.5);
    return tally_report(&t, "events");
}
