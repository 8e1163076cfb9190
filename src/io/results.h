/* results.h — what `prv run` writes: NAME.csv (the sampled transient, in
 * bar, mm, m/s and L/min) and NAME.metrics.json (the measures, with null for
 * a measure that does not exist, and CVODE's statistics), and the same for
 * static cases and sweeps. */
#ifndef PRV_RESULTS_H
#define PRV_RESULTS_H

#include <stdio.h>

#include "analysis/study.h"
#include "analysis/transient.h"

void results_write_csv(FILE *fp, const struct trace *tr);
void results_write_json(FILE *fp, const struct case_def *cd, const struct transient *tr);

/* Writes DIR/NAME.csv and DIR/NAME.metrics.json, each whole or not at all.
 * Returns 0, or -1 with a message. */
int results_save(const char *dir, const struct case_def *cd, const struct transient *tr,
                 char *err, size_t errlen);

/* A static case: DIR/NAME.csv (the curve) and DIR/NAME.metrics.json
 * (cracking points, override, the ramp's deviation, its solver statistics). */
int results_save_static(const char *dir, const struct case_def *cd, const struct study_static *st,
                        char *err, size_t errlen);

/* A sweep: every member's CSV and metrics, and DIR/NAME.metrics.csv, the
 * study's table (swept value against Po, P1, T1, Td, rd, ζ, Ts). */
int results_save_sweep(const char *dir, const struct case_def *cd, const struct study_sweep *sw,
                       char *err, size_t errlen);

#endif
