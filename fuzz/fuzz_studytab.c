/* fuzz_studytab.c — a study's table as the report reads it
 * (report/studytab.h).
 *
 * The input is a NAME.study.csv. It is parsed (studytab_parse) and every
 * column and cell read back as the claims read them; then it is written as
 * TMP/data/fuzz.study.csv and a fixed claims file tests it (min, max and
 * spread over its columns, with where conditions), beside the made-up data
 * of report_data.h. studytab.h's contract is checked, and a breach aborts
 * (a finding): a column's key finds a column, a number of a cell is found
 * in its row. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "report/inputs.h"
#include "report/studytab.h"
#include "report_data.h"

static const char claims[] =
    "[optimum]\nstatement = T\nclaim = c\npaper = p\nbasis = predicted\n"
    "test = min fuzz.t_settle_ms over h where p_set = 100, max fuzz.zeta_lin over h,\n"
    "       min fuzz.overshoot_bar over b_p where variant = no-spool and p_set = 192\n"
    "[spread]\nstatement = T\nclaim = c\npaper = p\nbasis = predicted\n"
    "test = spread fuzz.zeta_lin >= 25 where p_set = 100 and b_p = 160,\n"
    "       spread fuzz.t_settle_ms >= 1\n";

static void read_back(const struct studytab *st)
{
    char key[1024], unit[64];
    for (size_t c = 0; c < st->n_cols; c++) {
        snprintf(key, sizeof key, "%s", st->cols[c]);
        char *blank = strchr(key, ' ');
        if (blank)
            *blank = '\0';
        int found = studytab_col(st, key);
        if (key[0] && (found < 0 || (size_t)found > c))
            fuzz_finding("fuzz_studytab: no column for the key of '%s'", st->cols[c]);
        studytab_col_unit(st, (int)c, unit, sizeof unit);
    }
    for (size_t r = 0; r < st->n_rows; r++)
        for (size_t c = 0; c + 1 < st->n_cols; c++) {
            double v = st->cells[r * st->n_cols + c];
            if (isfinite(v) && !studytab_row_has(st, r, (int)c, v))
                fuzz_finding("fuzz_studytab: a cell not found in its row, column '%s'",
                             st->cols[c]);
            const char *word = st->words[r * st->n_cols + c];
            if (word && !studytab_row_is(st, r, (int)c, word))
                fuzz_finding("fuzz_studytab: a word not found in its row: '%s'", word);
        }
}

/* The fixed claims on the input as the study "fuzz". */
static void test_claims(void)
{
    char path[FUZZ_PATH_MAX];
    fuzz_tmp_path(path, "report/fuzz-study-claims.ini");
    fuzz_write(path, (const uint8_t *)claims, sizeof claims - 1);
    struct report_inputs in;
    struct report_err e = {0, ""};
    fuzz_claims_table("file: fuzz-study-claims.ini\n", &in, &e);
    report_inputs_free(&in);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size), err[1024], path[FUZZ_PATH_MAX];
    struct studytab st;
    if (studytab_parse(text, "fuzz", &st, err, sizeof err) == 0)
        read_back(&st);
    studytab_free(&st);
    free(text);
    fuzz_tmp_path(path, "data/fuzz.study.csv");
    fuzz_write(path, data, size);
    test_claims();
    return 0;
}
