/* results.h — what `prv run` writes: NAME.csv (the sampled transient, in
 * bar, mm, m/s and L/min) and NAME.metrics.json (the measures, with null for
 * a measure that does not exist, and CVODE's statistics). */
#ifndef PRV_RESULTS_H
#define PRV_RESULTS_H

#include <stdio.h>

#include "analysis/transient.h"

void results_write_csv(FILE *fp, const struct trace *tr);
void results_write_json(FILE *fp, const struct case_def *cd, const struct transient *tr);

/* Writes DIR/NAME.csv and DIR/NAME.metrics.json, each whole or not at all.
 * Returns 0, or -1 with a message. */
int results_save(const char *dir, const struct case_def *cd, const struct transient *tr,
                 char *err, size_t errlen);

#endif
