/* claims.h — the paper against the model (```prv claims).
 *
 * Each row of the block is "STATEMENT | PAPER | EXPR": the paper's
 * statement, its number in words, and a claim expression (analysis/claim.h)
 * on the metrics of the cases. EXPR may give alternatives "E1 ?? E2": E2 is
 * used only when a key of E1 is not in the metrics files at all (a null
 * value is not absent: it makes the claim not met). A last alternative
 * "absent" lets the row stand when no alternative's keys exist: it shows as
 * not computed and not reproduced, never as agreeing. The table shows the
 * statement, the paper, the model's value(s), the test, and whether they
 * agree; rows that do not agree are marked, and a summary line counts them.
 * An unknown case or key, or a bad expression, is an error on its line. */
#ifndef PRV_REPORT_CLAIMS_H
#define PRV_REPORT_CLAIMS_H

#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"

int report_claims_html(const struct report_block *b, struct report_inputs *in,
                       struct report_buf *out, struct report_err *e);

#endif
