/* cmd_params.c — `prv params`: the parameter table, from the one table. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"
#include "model/params.h"

static void format_default(const struct param_def *d, char *out, size_t outlen)
{
    if (d->kind == UK_CHOICE) {
        param_choice_word(d, (int)d->def, out, outlen);
        return;
    }
    if (d->kind == UK_TABLE || d->kind == UK_PRESSURE_LIST) {
        snprintf(out, outlen, "-");
        return;
    }
    snprintf(out, outlen, "%.6g%s%s", param_display(d, d->def), d->unit ? " " : "",
             d->unit ? d->unit : "");
}

static void format_range(const struct param_def *d, char *out, size_t outlen)
{
    if (d->kind == UK_CHOICE) {
        snprintf(out, outlen, "%s", d->choices);
        return;
    }
    if (d->kind == UK_TABLE) {
        snprintf(out, outlen, "TIME FLOW; ...");
        return;
    }
    if (d->kind == UK_PRESSURE_LIST) {
        snprintf(out, outlen, "P, P, ... (up to %d)", DATASHEET_MAX_SETTINGS);
        return;
    }
    snprintf(out, outlen, "%s%.4g .. %.4g", d->min_open ? "(" : "[",
             param_display(d, d->min), param_display(d, d->max));
}

int cmd_params(int argc, char **argv)
{
    (void)argv;
    if (argc > 1) {
        fprintf(stderr, "usage: prv params\n");
        return 1;
    }
    size_t n;
    const struct param_def *t = param_table(&n);
    printf("%-9s %-14s %-18s %-30s %-6s %s\n", "section", "key", "default", "range",
           "source", "description");
    for (size_t i = 0; i < n; i++) {
        char def[64], range[64];
        format_default(&t[i], def, sizeof def);
        format_range(&t[i], range, sizeof range);
        printf("%-9s %-14s %-18s %-30s %-6s %s\n", t[i].section, t[i].name, def, range,
               t[i].source, t[i].desc);
    }
    printf("\nsources: T1 = the paper's Table 1, S = the paper's text, A = assumed "
           "(see model.md), N = numerical setting of prvsim\n");
    return 0;
}
