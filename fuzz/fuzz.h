/* fuzz.h — what the fuzz targets share (`make fuzz`).
 *
 * Each fuzz/fuzz_NAME.c is a libFuzzer program: LLVMFuzzerTestOneInput()
 * hands one input to one of prvsim's readers and releases everything the
 * reader allocated (LeakSanitizer checks every input). prvsim's loaders
 * take paths, so a target writes its input into a file of one temporary
 * folder, made at the first input and removed at exit, and nowhere else:
 *
 *   TMP/cases/     the repository's cases/ tree: its folders made, its
 *                  files linked. An input written here (TMP/cases/fuzz.ini,
 *                  TMP/cases/valves/fuzz.ini) names the other files as a
 *                  file of cases/ does (valve = valves/paper.ini, base =
 *                  ../valves/paper.ini, base = ../transient-100bar.ini), so
 *                  the seeds from cases/ load whole.
 *   TMP/data/      made-up metrics, study tables and figures
 *   TMP/figures/   (report_data.h).
 *   TMP/report/    claims files (fuzz_claims.c, fuzz_studytab.c).
 *   TMP/out/       what a reader writes (figdiff's difference images, a
 *                  claims table's CSV).
 *
 * The folder is made in $TMPDIR (make fuzz: build/fuzz/tmp), or /tmp. The
 * repository is $PRV_FUZZ_ROOT, or the current folder; a target stops at
 * once when it holds no cases/. A failure of the harness itself (the folder
 * cannot be made, a file cannot be written) prints why and aborts: it is not
 * a finding. */
#ifndef PRV_FUZZ_H
#define PRV_FUZZ_H

#include <stddef.h>
#include <stdint.h>

#include "analysis/metrics.h"
#include "io/case.h"
#include "util/error.h"

#define FUZZ_PATH_MAX 4096

/* ROOT/REL, a file of the repository, as an absolute path in out
 * (FUZZ_PATH_MAX bytes). */
void fuzz_root_path(char *out, const char *rel);

/* TMP/REL, a file of the temporary folder, in out (FUZZ_PATH_MAX bytes).
 * TMP holds cases/ (with cases/studies/), data/, figures/, report/ and out/
 * from the start. */
void fuzz_tmp_path(char *out, const char *rel);

/* libFuzzer's entry point, which every target defines. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Writes SIZE bytes of DATA to PATH, replacing it. */
void fuzz_write(const char *path, const uint8_t *data, size_t size);

/* The same, DATA changed by CHANGE on the way (a copy: DATA is libFuzzer's). */
void fuzz_write_changed(const char *path, const uint8_t *data, size_t size,
                        void (*change)(uint8_t *bytes, size_t size));

/* DATA as a NUL-terminated string (malloc'd): a NUL inside ends it, as it
 * would in an argument. */
char *fuzz_text(const uint8_t *data, size_t size);

/* Splits TEXT in place at each newline into at most MAX words; returns the
 * count. Empty lines are kept: "" is an argument too. */
int fuzz_lines(char *text, char **words, int max);

/* Measures for a reader that needs a run's (targets, report tables): every
 * measure of analysis/measures.h a distinct small value times SCALE, every
 * fifth absent (NAN), the same each time. */
void fuzz_metrics(struct metrics *m, double scale);

/* A finding: prints FMT with its arguments (printf's; the message starts
 * with the target's name, "fuzz_NAME: ") and a newline on stderr, and
 * aborts, which libFuzzer keeps as a crash with its input. */
_Noreturn void fuzz_finding(const char *fmt, ...) PRV_PRINTF(1, 2);

/* The contract of io/case.h on parameters that loaded (from FILE): every
 * number in its parameter's range, the cross rules (h < d_s/2 and d_s < d_p
 * with a spool, t_end/1e7 <= dt_out <= t_end), a table's times rising
 * within [0, t_end] and its flows in Q1's range. A breach prints what and
 * aborts: a finding. fuzz_check_case checks a case and each run of its
 * sweep. */
void fuzz_check_params(const char *file, const struct case_params *cp);
void fuzz_check_case(const struct case_def *cd);

#endif
