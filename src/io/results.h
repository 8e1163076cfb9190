/* results.h — what `prv run` writes, each set whole or not at all:
 *
 *   NAME.csv           the transient on its output grid, one row per multiple
 *                      of dt_out from 0 to t_end, in bar, mm, m/s and L/min,
 *                      streamed to disk as the run goes;
 *   NAME.events.csv    every seat, stop, lift-off and input breakpoint: t [s],
 *                      event, poppet, the poppet's velocity before, and the
 *                      state after the event in the columns of NAME.csv;
 *   NAME.metrics.json  every measure of the run kind (analysis/measures.h),
 *                      null where a measure does not exist, CVODE's
 *                      statistics, and what produced it (io/provenance.h).
 *
 * A static case writes its curve as NAME.csv and its measures as
 * NAME.metrics.json; a sweep writes every member's set and NAME.metrics.csv,
 * the study's table: the swept key with its unit, then every transient
 * measure under its JSON key. Everything goes into an output set, so that a
 * command's files appear together or not at all. */
#ifndef PRV_RESULTS_H
#define PRV_RESULTS_H

#include <stdio.h>

#include <jansson.h>

#include "analysis/measures.h"
#include "analysis/study.h"
#include "util/outset.h"

#define RESULTS_NAME_MAX 320

/* The files of one transient while it runs, in an output set (util/outset.h):
 * the set's commit closes them and reports any write error. */
struct results_files {
    FILE *csv, *events, *json;
    char name[RESULTS_NAME_MAX]; /* NAME, copied: a study names a run in a local */
};

/* Adds NAME.csv, NAME.events.csv and NAME.metrics.json to the set and writes
 * the CSV headers. Returns 0, or -1 with a message (also for a NAME of
 * RESULTS_NAME_MAX bytes or more). Not thread-safe: open every member of a
 * sweep before it runs. */
int results_open(struct results_files *rf, struct outset *os, const char *name, char *err,
                 size_t errlen);
/* A sink that streams the run's rows and events into the files; a write
 * error stops the run. */
void results_sink(struct results_files *rf, struct sim_sink *sink);
/* Writes the metrics JSON of tr, with provenance (io/provenance.h; stolen,
 * may be NULL) last. Returns 0, or -1 with a message. */
int results_finish(struct results_files *rf, const char *name, const struct transient *tr,
                   json_t *provenance, char *err, size_t errlen);

/* The metrics JSON object of a run of kind `runs` (MEASURE_TRANSIENT or
 * MEASURE_STATIC): "case", every measure of that kind, "solver", and
 * "provenance" when given (stolen). */
json_t *results_metrics_json(const char *name, unsigned runs, const struct metrics *m,
                             const struct sim_stats *st, json_t *provenance);

/* A static case: NAME.csv (the curve) and NAME.metrics.json into the set,
 * with its provenance (stolen, may be NULL). */
int results_save_static(struct outset *os, const char *name, const struct study_static *st,
                        json_t *provenance, char *err, size_t errlen);

/* The measures' columns of a table: ",KEY" for every transient measure of
 * the table (analysis/measures.h), and a row's cells, ",VALUE" in the
 * measure's display unit, empty where it does not exist. */
void results_measure_header(FILE *fp);
void results_measure_cells(FILE *fp, const struct metrics *m);

/* A sweep's table NAME.metrics.csv: column `key_header` (e.g. "h [mm]")
 * with the members' values (display unit), then every transient measure. */
int results_save_sweep_table(struct outset *os, const char *name, const char *key_header,
                             const double *values, const struct study_sweep *sw, char *err,
                             size_t errlen);

#endif
