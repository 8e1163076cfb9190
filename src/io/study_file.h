/* study_file.h — reading a study file (`prv study FILE.ini`).
 *
 *   [study]
 *   case = ../transient-100bar.ini   ; the case it varies, relative to this file
 *   design = monte-carlo             ; grid | monte-carlo | lhs | sobol
 *   runs = 1000                      ; monte-carlo, lhs, sobol
 *   seed = 7                         ; monte-carlo, lhs (default 1)
 *   traces = no                      ; yes: each run's CSV, events and metrics too
 *   figures = zeta, t_settle_ms      ; measures drawn (default: zeta, overshoot_bar,
 *                                    ; t_settle_ms)
 *   [vary]                           ; the design's keys, any numeric parameter
 *   h = normal 0.05 mm sd 0.004 mm   ; truncated to the parameter's range
 *   d_a = uniform 0.58 mm 0.62 mm
 *   V1 = range 1.4 L 1.6 L 5         ; grid: range LO HI N, logrange LO HI N,
 *   b_p = 160 N.s/m, 50 N.s/m        ;       or a list of values
 *   [grid]                           ; outer keys: every run of the design at each
 *   p_set = 100 bar, 192 bar         ; of their combinations (lists or ranges)
 *   [spec]                           ; what a run must meet, for the yield
 *   overshoot_bar <= 3               ; a measure key, <= or >=, a value in the
 *   t_settle_ms <= 150 ms            ; key's unit (the unit may be written)
 *
 * The file is read with io/ini_doc (lines of any length, a value ending in
 * ',' continues on the next line). Every value carries its unit where its
 * parameter has one. Errors name FILE:LINE: [section] key and what was
 * expected; nothing runs on a bad file: an unknown key, a distribution
 * without units, sd ≤ 0, lo ≥ hi, runs ≤ 0, a truncation that leaves no
 * probability inside the parameter's range, a key given in [vary] and
 * [grid], a key the case's runs ignore (the [static] and [datasheet]
 * sections, t_ramp without a ramp, a table key without a table, the spool
 * of a valve without one, a pilot setting the case does not use). */
#ifndef PRV_STUDY_FILE_H
#define PRV_STUDY_FILE_H

#include <stddef.h>

#include "analysis/measures.h"
#include "analysis/study.h"
#include "io/case.h"

#define STUDY_MAX_FIGURES 16

struct study_file {
    char path[CASE_PATH_MAX];
    struct case_def case_def;       /* the case it varies */
    struct study_def def;           /* ready for study_run(); points into what follows */
    struct design design;           /* def's runs, built once here, owned */
    struct design_key *keys, *outer;
    size_t n_keys, n_outer;
    double **levels;                /* the value lists of the keys, owned */
    size_t n_levels;
    struct summary_cond *conds;
    const struct measure_def *figures[STUDY_MAX_FIGURES];
    size_t n_figures;
};

/* Reads PATH and the case it names (with the --set overrides in sets, which
 * apply to that case), and builds the design. Returns 0, or -1 with a
 * message. study_file_free() must be called either way. */
int study_file_load(const char *path, const char *const *sets, int n_sets,
                    struct study_file *sf, char *err, size_t errlen);
void study_file_free(struct study_file *sf);

#endif
