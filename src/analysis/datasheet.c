/* datasheet.c — the computations behind `prv datasheet` (datasheet.h). */
#include "analysis/datasheet.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/parallel.h"
#include "util/error.h"

#define DEFAULT_SETTINGS 5

int datasheet_settings(const struct datasheet_params *dp,
                       double out[DATASHEET_MAX_SETTINGS])
{
    if (dp->n_settings > 0) {
        memcpy(out, dp->settings, (size_t)dp->n_settings * sizeof out[0]);
        return dp->n_settings;
    }
    for (int i = 0; i < DEFAULT_SETTINGS; i++)
        out[i] = dp->p_max * (i + 1) / DEFAULT_SETTINGS;
    return DEFAULT_SETTINGS;
}

/* ---- Settings -------------------------------------------------------------- */

/* The valve's parameters with the pilot set by one setting of the
 * datasheet's kind. */
static struct valve_params with_setting(const struct case_params *cp, double p_setting)
{
    struct valve_params vp = cp->valve;
    if (cp->datasheet.setting == DS_SETTING_P_SET) {
        vp.setting = SETTING_P_SET;
        vp.p_set = p_setting;
    } else {
        vp.setting = SETTING_P_CRACK;
        vp.p_crack = p_setting;
    }
    return vp;
}

/* The setting, of the datasheet's kind, that pilot precompression x0 gives:
 * k_p x0 / A_p (docs/model.md §Pilot setting (X2)), or p1 at Q_ref (X3);
 * with the tank at 0 bar (docs/model.md §Tank pressure (B5)). */
static int setting_of_x0(const struct case_params *cp, double x0, double *p_setting,
                         char *err, size_t errlen)
{
    struct valve_params vp = cp->valve;
    vp.p_T = 0.0;
    struct valve_model vm;
    valve_init(&vm, &vp, x0, cp->solver.dp_t);
    if (cp->datasheet.setting != DS_SETTING_P_SET) {
        *p_setting = vp.k_p * x0 / vm.A_p;
        return 0;
    }
    struct steady_point pt;
    if (steady_solve(&vm, cp->datasheet.Q_ref, &pt, err, errlen) != 0)
        return -1;
    *p_setting = pt.p1;
    return 0;
}

int datasheet_setting_x0(const struct case_params *cp, double p_setting, double *x0,
                         char *err, size_t errlen)
{
    const struct valve_params *p = &cp->valve;
    /* The tolerance keeps a setting written as "315 bar" equal to p_max. */
    if (p_setting > cp->datasheet.p_max * (1.0 + 1e-12))
        return err_set(err, errlen, "setting %.4g bar is above the valve's maximum setting "
                       "p_max = %.4g bar", p_setting * UNITS_TO_BAR,
                       cp->datasheet.p_max * UNITS_TO_BAR);
    struct valve_params vp = with_setting(cp, p_setting);
    char msg[512];
    if (steady_resolve_x0(&vp, cp->solver.dp_t, cp->datasheet.Q_ref, x0, msg, sizeof msg) != 0)
        return err_set(err, errlen, "setting %.4g bar: %s", p_setting * UNITS_TO_BAR, msg);
    if (*x0 > p->x0_max * (1.0 + 1e-12)) {
        double reach;
        if (setting_of_x0(cp, p->x0_max, &reach, msg, sizeof msg) != 0)
            return err_set(err, errlen, "setting %.4g bar: %s", p_setting * UNITS_TO_BAR, msg);
        return err_set(err, errlen, "setting %.4g bar needs a pilot spring precompression "
                       "x0 = %.4g mm, beyond the spring's range x0_max = %.4g mm (the highest "
                       "setting it reaches is %.4g bar)", p_setting * UNITS_TO_BAR,
                       *x0 * UNITS_TO_MM, p->x0_max * UNITS_TO_MM, reach * UNITS_TO_BAR);
    }
    return 0;
}

void datasheet_step_params_x0(const struct case_params *valve, double x0, double Q,
                              struct case_params *out)
{
    *out = *valve;
    out->valve.setting = SETTING_X0;
    out->valve.x0 = x0;
    out->input.profile = INPUT_STEP;
    out->input.Q1 = Q;
    out->input.t_step = 0.0;
}

void datasheet_step_params(const struct case_params *valve, double p_crack, double Q,
                           struct case_params *out)
{
    struct valve_model vm;
    valve_init(&vm, &valve->valve, 0.0, valve->solver.dp_t);
    datasheet_step_params_x0(valve, p_crack * vm.A_p / valve->valve.k_p, Q, out);
    out->valve.setting = SETTING_P_CRACK;
    out->valve.p_crack = p_crack;
}

/* ---- Step responses, one job per setting ---------------------------------- */

struct step_jobs {
    const struct case_params *valve;
    const char *name;
    struct datasheet *ds;
    enum transient_status status[DATASHEET_MAX_SETTINGS];
    char err[DATASHEET_MAX_SETTINGS][768];
};

static void step_job(size_t i, void *ctx)
{
    struct step_jobs *jobs = ctx;
    struct datasheet_setting *set = &jobs->ds->set[i];
    struct case_params step;
    datasheet_step_params_x0(jobs->valve, set->x0, jobs->ds->Q_rated, &step);
    struct transient_opts opts = {.keep_trace = 1};
    jobs->status[i] = transient_run(&step, jobs->name, &opts, &set->step, jobs->err[i],
                                    sizeof jobs->err[i]);
}

static enum transient_status run_steps(const struct case_params *cp, const char *name,
                                       struct datasheet *ds, char *err, size_t errlen)
{
    struct step_jobs *jobs = calloc(1, sizeof *jobs);
    if (!jobs)
        return err_set(err, errlen, "out of memory"), TRANSIENT_SOLVER;
    jobs->valve = cp;
    jobs->name = name;
    jobs->ds = ds;
    parallel_for((size_t)ds->n_settings, step_job, jobs);
    enum transient_status st = TRANSIENT_OK;
    for (int i = 0; i < ds->n_settings && st == TRANSIENT_OK; i++)
        if (jobs->status[i] != TRANSIENT_OK) {
            st = jobs->status[i];
            err_set(err, errlen, "step response at setting %.4g bar: %s",
                    ds->set[i].p_setting * UNITS_TO_BAR, jobs->err[i]);
        }
    free(jobs);
    return st;
}

/* ---- Static curves and the stability map ----------------------------------- */

static int setting_statics(const struct case_params *cp, const struct datasheet *ds,
                           struct datasheet_setting *set, char *err, size_t errlen)
{
    struct valve_model vm;
    struct steady_point ref;
    valve_init(&vm, &cp->valve, set->x0, cp->solver.dp_t);
    if (static_curve_compute(&vm, ds->Q_rated, DATASHEET_N_CURVE, &set->curve, err,
                             errlen) != 0 ||
        steady_solve(&vm, ds->Q_ref, &ref, err, errlen) != 0)
        return err_prefix(err, errlen, "static curve at setting %.4g bar: ",
                          set->p_setting * UNITS_TO_BAR);
    set->p_ref = ref.p1;
    for (int k = 0; k < DATASHEET_N_FLOWS; k++)
        if (stability_at_flow(&vm, ds->flows[k], &set->stab[k], err, errlen) != 0)
            return err_prefix(err, errlen, "stability at setting %.4g bar, %.4g L/min: ",
                              set->p_setting * UNITS_TO_BAR, ds->flows[k] * UNITS_TO_LPM);
    return 0;
}

/* The two lowest curves: the pilot spring relaxed (x0 = 0) and port X
 * vented. The vented curve bends where orifice 7's drop reaches the main
 * stage's opening pressure, at Q = G_a k_m y0 / A_m:
 * docs/model.md §Tank pressure (B6). */
static int minimum_pressure(const struct case_params *cp, struct datasheet *ds, char *err,
                            size_t errlen)
{
    struct valve_model vm;
    valve_init(&vm, &cp->valve, 0.0, cp->solver.dp_t);
    if (static_curve_compute(&vm, ds->Q_rated, DATASHEET_N_CURVE, &ds->minimum, err,
                             errlen) != 0)
        return err_prefix(err, errlen, "minimum settable pressure (x0 = 0): ");
    ds->has_vented = vm.has_main;
    double Q_bend = vm.has_main ? vm.G_a * cp->valve.k_m * cp->valve.y0 / vm.A_m : 0.0;
    if (!(Q_bend > 0.0 && Q_bend < ds->Q_rated))
        Q_bend = NAN; /* no bend inside the range: evenly spaced */
    for (size_t i = 0; ds->has_vented && i < DATASHEET_N_CURVE; i++)
        if (steady_solve_vented(&vm, static_curve_flow(i, DATASHEET_N_CURVE, Q_bend, ds->Q_rated),
                                &ds->vented[i], err, errlen) != 0)
            return err_prefix(err, errlen, "pilot vented: ");
    return 0;
}

/* x0 of the top of the range: p_max, or the spring's reach if lower. */
static double range_top(const struct case_params *cp, double p_max)
{
    double x0;
    char msg[512];
    if (datasheet_setting_x0(cp, p_max, &x0, msg, sizeof msg) != 0)
        return cp->valve.x0_max;
    return fmin(x0, cp->valve.x0_max);
}

/* The cracking points across the valve's range, evenly in x0 from 0 to its
 * top: each setting needs only the curve's two ends, the cracking flow of
 * the main stage is solved for inside static_curve_compute. */
static int crack_sweep(const struct case_params *cp, struct datasheet *ds, char *err,
                       size_t errlen)
{
    double x0_top = range_top(cp, ds->p_max);
    for (int i = 0; i < DATASHEET_N_SWEEP; i++) {
        struct datasheet_crack *c = &ds->sweep[i];
        struct static_curve curve;
        struct valve_model vm;
        double x0 = x0_top * i / (DATASHEET_N_SWEEP - 1);
        valve_init(&vm, &cp->valve, x0, cp->solver.dp_t);
        if (setting_of_x0(cp, x0, &c->p_setting, err, errlen) != 0 ||
            static_curve_compute(&vm, ds->Q_rated, 2, &curve, err, errlen) != 0)
            return err_prefix(err, errlen, "cracking points at x0 = %.4g mm: ", x0 * UNITS_TO_MM);
        c->p_crack_pilot = curve.p_crack_pilot;
        c->p_crack_main = curve.p_crack_main;
        c->Q_crack_main = curve.Q_crack_main;
        c->p_rated = curve.p_rated;
        c->p_override = curve.p_override;
        static_curve_free(&curve);
    }
    return 0;
}

/* One setting, the middle one, at each tank pressure of the chart: the
 * spring stays as set (with the tank at 0 bar), the tank's pressure adds. */
static int tank_curves(const struct case_params *cp, struct datasheet *ds, char *err,
                       size_t errlen)
{
    static const double p_T[DATASHEET_N_TANK] = DATASHEET_TANK_PRESSURES;
    ds->tank_setting = ds->n_settings / 2;
    for (int j = 0; j < DATASHEET_N_TANK; j++) {
        struct valve_params vp = cp->valve;
        struct valve_model vm;
        vp.p_T = ds->tank_p_T[j] = p_T[j];
        valve_init(&vm, &vp, ds->set[ds->tank_setting].x0, cp->solver.dp_t);
        if (static_curve_compute(&vm, ds->Q_rated, DATASHEET_N_CURVE, &ds->tank[j], err,
                                 errlen) != 0)
            return err_prefix(err, errlen, "tank pressure %.4g bar: ", p_T[j] * UNITS_TO_BAR);
    }
    return 0;
}

/* Settings read and checked; the flows of the map laid out. On bad input
 * *key names the parameter at fault. */
static int plan(const struct case_params *cp, struct datasheet *ds,
                const struct param_def **key, char *err, size_t errlen)
{
    const struct datasheet_params *dp = &cp->datasheet;
    double settings[DATASHEET_MAX_SETTINGS];
    if (dp->setting == DS_SETTING_P_SET && dp->Q_ref > dp->Q_rated) {
        *key = param_find("Q_ref");
        return err_set(err, errlen, "%.4g L/min is above the rated flow Q_rated = %.4g "
                       "L/min: a set pressure is quoted inside the flow range",
                       dp->Q_ref * UNITS_TO_LPM, dp->Q_rated * UNITS_TO_LPM);
    }
    ds->setting_kind = dp->setting;
    ds->Q_ref = dp->Q_ref;
    ds->Q_rated = dp->Q_rated;
    ds->p_max = dp->p_max;
    ds->p_T = cp->valve.p_T;
    if (setting_of_x0(cp, cp->valve.x0_max, &ds->p_reach, err, errlen) != 0)
        return err_prefix(err, errlen, "the pilot spring's reach (x0_max): ");
    ds->n_settings = datasheet_settings(dp, settings);
    for (int i = 0; i < ds->n_settings; i++) {
        ds->set[i].p_setting = settings[i];
        if (datasheet_setting_x0(cp, settings[i], &ds->set[i].x0, err, errlen) != 0) {
            *key = param_find("settings");
            return -1;
        }
    }
    for (int k = 0; k < DATASHEET_N_FLOWS; k++)
        ds->flows[k] = ds->Q_rated * (k + 1) / DATASHEET_N_FLOWS;
    return 0;
}

enum transient_status datasheet_compute(const struct case_params *cp, const char *name,
                                        struct datasheet *ds, const struct param_def **key,
                                        char *err, size_t errlen)
{
    memset(ds, 0, sizeof *ds);
    *key = NULL;
    for (int i = 0; i < DATASHEET_MAX_SETTINGS; i++)
        sim_result_init(&ds->set[i].step.sim);
    if (plan(cp, ds, key, err, errlen) != 0)
        return TRANSIENT_BAD_INPUT;
    enum transient_status st = TRANSIENT_OK;
    if (minimum_pressure(cp, ds, err, errlen) != 0 || crack_sweep(cp, ds, err, errlen) != 0 ||
        tank_curves(cp, ds, err, errlen) != 0)
        st = TRANSIENT_SOLVER;
    for (int i = 0; i < ds->n_settings && st == TRANSIENT_OK; i++)
        if (setting_statics(cp, ds, &ds->set[i], err, errlen) != 0)
            st = TRANSIENT_SOLVER;
    if (st == TRANSIENT_OK)
        st = run_steps(cp, name, ds, err, errlen);
    if (st != TRANSIENT_OK)
        datasheet_free(ds);
    return st;
}

void datasheet_free(struct datasheet *ds)
{
    for (int i = 0; i < DATASHEET_MAX_SETTINGS; i++) {
        static_curve_free(&ds->set[i].curve);
        transient_free(&ds->set[i].step);
    }
    for (int j = 0; j < DATASHEET_N_TANK; j++)
        static_curve_free(&ds->tank[j]);
    static_curve_free(&ds->minimum);
}
