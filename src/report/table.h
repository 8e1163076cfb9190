/* table.h — the tables of measures: ```prv table and ```prv solver.
 *
 *   ```prv table                      ```prv solver
 *   cases: a, b, c                    cases: a, b, c
 *   columns: t_settle_ms, zeta:%.3f   ```
 *   ```
 *
 * A table has one row per case and one column per key of the case's
 * metrics file, each headed by its name and unit (format.h). A column may
 * name its printf format after a colon. The solver table has one column per
 * numeric key of the metrics' "solver" object (CVODE's counters), in the
 * order of the first case's file, and names the solver library below. */
#ifndef PRV_REPORT_TABLE_H
#define PRV_REPORT_TABLE_H

#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"

/* Append the <table> for block B to OUT. Return 0, or -1 with the error. */
int report_table_html(const struct report_block *b, struct report_inputs *in,
                      struct report_buf *out, struct report_err *e);
int report_solver_html(const struct report_block *b, struct report_inputs *in,
                       struct report_buf *out, struct report_err *e);

#endif
