/* report_data.h — made-up inputs for the report's readers (fuzz_report,
 * fuzz_claims, fuzz_json), so that the names and keys of report/report.md
 * and report/claims.ini resolve without running a case.
 *
 * Made once, at the first call, in the temporary folder (fuzz.h):
 *
 *   TMP/data/NAME.metrics.json   one per case of cases/ and per member of
 *                                its sweep (io/results.h, from fuzz_metrics)
 *   TMP/data/NAME.study.csv      one per study of cases/studies/: its design
 *   TMP/data/NAME.summary.json   built (a sampled one with 40 runs), every
 *                                run "ok" with made-up measures
 *                                (io/study_table.h)
 *   TMP/figures/NAME.svg         a small SVG for each of figures/ (the report
 *                                embeds a figure's bytes whole: the committed
 *                                ones, 100 kB and more each, would make an
 *                                input with every figure take a second)
 *
 * A case or study that does not load is left out. */
#ifndef PRV_FUZZ_REPORT_DATA_H
#define PRV_FUZZ_REPORT_DATA_H

#include "report/block.h"
#include "report/inputs.h"

/* Makes the files (once) and gives the two folders (FUZZ_PATH_MAX bytes
 * each). */
void fuzz_report_data(char *data_dir, char *figures_dir);

/* The table of a ```prv claims block whose body is BODY (its file: relative
 * to TMP/report), on the made-up data, into `in` (report_inputs_init'ed
 * here; the caller reads its verdicts and frees it); the CSV goes into an
 * output set of TMP/out that is aborted. Returns report_claims_html's
 * result, with the message in e. */
int fuzz_claims_table(const char *body, struct report_inputs *in, struct report_err *e);

#endif
