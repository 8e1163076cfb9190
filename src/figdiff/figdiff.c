/* figdiff.c — the options of a figure comparison and the ready-made column
 * tolerance table (figdiff.h). The comparisons themselves: figdiff_png.c,
 * figdiff_csv.c, figdiff_dirs.c; the command: figdiff_cli.c. */
#include "figdiff/figdiff.h"

#include <math.h>
#include <string.h>

void figdiff_options_init(struct figdiff_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->rms_tol = 1.0;
    opt->rtol = 0.0;
    opt->atol_for = NULL;
    opt->atol_ctx = NULL;
}

/* 1 when column ends with the unit "[bar]" of entry name. */
static int unit_matches(const char *entry, const char *column)
{
    size_t ne = strlen(entry), nc = strlen(column);
    return entry[0] == '[' && nc >= ne && strcmp(column + nc - ne, entry) == 0;
}

double figdiff_atol_table(const char *column, void *ctx)
{
    const struct figdiff_atol_entry *e = ctx;
    double fallback = 0.0, by_unit = NAN;
    if (!e)
        return 0.0;
    for (; e->column; e++) {
        if (strcmp(e->column, column) == 0)
            return e->atol;
        if (unit_matches(e->column, column))
            by_unit = e->atol;
        if (strcmp(e->column, "*") == 0)
            fallback = e->atol;
    }
    return isnan(by_unit) ? fallback : by_unit;
}
