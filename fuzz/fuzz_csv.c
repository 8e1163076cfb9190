/* fuzz_csv.c — figdiff's CSV comparison (figdiff/figdiff.h).
 *
 * The input is a figure's CSV, written as TMP/out/fuzz.csv and compared:
 * with itself; with a copy whose every field ending in a digit has that
 * digit moved by one (a small change in some cells, a large one in others:
 * both sides of the tolerances), under the tolerances `make check` uses;
 * and with a committed figure's CSV, figures/datasheet-paper-minimum.csv.
 * Beyond not crashing, a file compared with itself must show no numeric
 * difference in any column, and a breach aborts (a finding). (It may still
 * fail: a row with more or fewer fields than the header is malformed.) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figdiff/figdiff.h"
#include "fuzz.h"

/* As the Makefile's FIG_TOLERANCES. */
static const struct figdiff_atol_entry tolerances[] = {
    {"[bar]", 1e-3}, {"[mm]", 1e-4}, {"[L/min]", 1e-3}, {"[m/s]", 1e-4},
    {"[ms]", 1e-6},  {"[%]", 1e-3},  {NULL, 0},
};

/* The last digit of each field one up (9 becomes 0). */
static void nudge(uint8_t *text, size_t size)
{
    for (size_t i = 0; i < size; i++) {
        int ends_field = i + 1 == size || text[i + 1] == ',' || text[i + 1] == '\n' ||
                         text[i + 1] == '\r';
        if (ends_field && text[i] >= '0' && text[i] <= '9')
            text[i] = text[i] == '9' ? '0' : (uint8_t)(text[i] + 1);
    }
}

static void compare(const char *ref, const char *in, const struct figdiff_options *opt,
                    int itself)
{
    struct figdiff_csv_result res;
    figdiff_csv(ref, in, opt, &res);
    for (size_t j = 0; itself && res.max_diff && j < res.ncols; j++)
        if (res.max_diff[j] != 0)
            fuzz_finding("fuzz_csv: a number differs from itself: %s", res.message);
    figdiff_csv_result_free(&res);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char in[FUZZ_PATH_MAX], nudged[FUZZ_PATH_MAX], ref[FUZZ_PATH_MAX];
    fuzz_tmp_path(in, "out/fuzz.csv");
    fuzz_tmp_path(nudged, "out/fuzz-nudged.csv");
    fuzz_root_path(ref, "figures/datasheet-paper-minimum.csv");
    fuzz_write(in, data, size);
    fuzz_write_changed(nudged, data, size, nudge);
    struct figdiff_options opt;
    figdiff_options_init(&opt);
    compare(in, in, &opt, 1);
    opt.rtol = 1e-4;
    opt.atol_for = figdiff_atol_table;
    opt.atol_ctx = (void *)tolerances;
    compare(in, in, &opt, 1);
    compare(in, nudged, &opt, 0);
    compare(ref, in, &opt, 0);
    return 0;
}
