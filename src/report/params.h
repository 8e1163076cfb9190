/* params.h — the parameter table of the report (```prv params).
 *
 *   ```prv params
 *   valve: valves/paper.ini      (optional; relative to --cases DIR)
 *   ```
 *
 * One row per entry of param_table() (model/params.h), in its order: section,
 * key, the value the valve file gives (else prvsim's default) with its unit,
 * the allowed range, the description, the source (T1, S, A, N; "A,
 * calibrated" for the keys of the valve's [valve] calibrated list), and where
 * the value was set (FILE:LINE, or "default"). The valve file is recorded as
 * an input. */
#ifndef PRV_REPORT_PARAMS_H
#define PRV_REPORT_PARAMS_H

#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"

int report_params_html(const struct report_block *b, const char *cases_dir,
                       struct report_inputs *in, struct report_buf *out, struct report_err *e);

#endif
