/* fuzz_claims.c — the report's claims file (report/claims.h).
 *
 * The input is a claims file, written as TMP/report/fuzz-claims.ini and
 * read twice: by report_claims_read, and through the block of a report,
 * ```prv claims with file: fuzz-claims.ini and csv: claims.csv, whose tests
 * are evaluated on the made-up metrics and study tables of report_data.h
 * (the CSV goes into an output set that is aborted). claims.h's contract is
 * checked, and a breach aborts (a finding): a file that reads gives as many
 * claims, each with an id, a claim and a test, and a table that is built
 * gives every claim a verdict for {{verdict:ID}}. */
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"
#include "report/claims.h"
#include "report/inputs.h"
#include "report_data.h"

/* The table of the block; every claim of rc then has its verdict. */
static void table(const struct report_claims *rc, int read_ok)
{
    struct report_inputs in;
    struct report_err e = {0, ""};
    int built = fuzz_claims_table("file: fuzz-claims.ini\ncsv: claims.csv\nname: claims\n", &in,
                                  &e) == 0;
    if (built && !read_ok)
        fuzz_finding("fuzz_claims: a table was built from a file that does not read: '%s'",
                     e.msg);
    for (size_t i = 0; built && i < report_claims_count(rc); i++) {
        const char *id = report_claims_get(rc, i, "id");
        if (!report_inputs_verdict(&in, id))
            fuzz_finding("fuzz_claims: no verdict for claim '%s'", id ? id : "(none)");
    }
    report_inputs_free(&in);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[FUZZ_PATH_MAX], err[2048];
    fuzz_tmp_path(path, "report/fuzz-claims.ini");
    fuzz_write(path, data, size);
    struct report_claims rc;
    int read_ok = report_claims_read(path, &rc, err, sizeof err) == 0;
    for (size_t i = 0; read_ok && i < report_claims_count(&rc); i++) {
        const char *id = report_claims_get(&rc, i, "id");
        if (!id || !report_claims_get(&rc, i, "claim") || !report_claims_get(&rc, i, "test"))
            fuzz_finding("fuzz_claims: a claim read without its id, claim or test: '%s'",
                         id ? id : "(none)");
    }
    table(&rc, read_ok);
    report_claims_free(&rc);
    return 0;
}
