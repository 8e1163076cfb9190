/* provenance.h — what produced a result, as the "provenance" member of its
 * metrics JSON or study summary:
 *
 *   "prv":        {"version", "commit"} of bin/prv
 *   "libraries":  {"SUNDIALS": "6.4.1", "GSL": ..., ...} (util/version.h)
 *   "case", "valve": the case file and its valve file, as named
 *   "files":      [{"path", "sha256"}] every file the case read: the case,
 *                 the valve and the files it extends, a flow table file
 *                 (and a study's own file, provenance_add_file)
 *   "overrides":  the --set arguments, as given, in order ([] without)
 *   "run":        what made this run one of several (a sweep's key and
 *                 value, a study's run number and values), or absent
 *   "parameters": every parameter of the table (model/params.h) as the run
 *                 used it: {"si": SI value, "value": in its display unit,
 *                 "unit": that unit, "set": where it was set} — "FILE:LINE",
 *                 "--set", "default", or what varied it; a choice, a table
 *                 or a list gives "value" as text and no "si".
 *
 * A run's JSON alone then says what produced it: with the same commit and
 * files of the same checksums, `prv run CASE --set ...` repeats it. */
#ifndef PRV_PROVENANCE_H
#define PRV_PROVENANCE_H

#include <stddef.h>

#include <jansson.h>

#include "io/case.h"

/* Keys a run was given beyond its case, and who gave them: a study's keys,
 * set by its file. NULL: none. */
struct provenance_varied {
    const struct param_def *const *keys;
    size_t n_keys;
    const char *by;    /* "set" for these keys, e.g. "study cases/studies/x.ini" */
    int per_row;       /* 1: no value here (a study's summary: each row has its own) */
};

/* The provenance of a run of cd with the parameters cp. run (may be NULL)
 * becomes "run" and is stolen. Returns a new object, or NULL with a message
 * (a file that cannot be read, out of memory). */
json_t *provenance_json(const struct case_def *cd, const struct case_params *cp, json_t *run,
                        const struct provenance_varied *varied, char *err, size_t errlen);

/* The same for many runs of cd (a sweep's members, a study's traces): what
 * they share, "prv" to "overrides" with every file read and checksummed,
 * once (provenance_base, a new object, or NULL with a message; more files
 * may be added to it), then each run's from a copy of it (provenance_run,
 * NULL only when out of memory), as provenance_json would give it. */
json_t *provenance_base(const struct case_def *cd, char *err, size_t errlen);
json_t *provenance_run(const json_t *base, const struct case_def *cd, const struct case_params *cp,
                       json_t *run, const struct provenance_varied *varied, char *err,
                       size_t errlen);

/* Adds path with its checksum to "files". Returns 0, or -1 with a message. */
int provenance_add_file(json_t *prov, const char *path, char *err, size_t errlen);

#endif
