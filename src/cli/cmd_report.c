/* cmd_report.c — `prv report SOURCE.md --data DIR --figures DIR [--cases DIR] -o OUT.html` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "report/report.h"

int cmd_report(int argc, char **argv);

static const char report_usage[] =
    "usage: prv report SOURCE.md --data DIR --figures DIR [--cases DIR] -o OUT.html\n"
    "  --data DIR     the metrics NAME.metrics.json of every case (prv run -o DIR)\n"
    "  --figures DIR  the figures NAME.svg\n"
    "  --cases DIR    the case and valve files (default: cases)\n"
    "  -o OUT.html    the report, written whole or not at all\n"
    "SOURCE_DATE_EPOCH, when set, is the date shown; nothing else depends on the clock.\n";

static int option_value(int argc, char **argv, int *i, const char **out)
{
    if (*i + 1 >= argc) {
        fprintf(stderr, "prv report: %s needs a value\n%s", argv[*i], report_usage);
        return -1;
    }
    *out = argv[++*i];
    return 0;
}

static int parse_report_args(int argc, char **argv, struct report_opts *o)
{
    memset(o, 0, sizeof *o);
    o->cases_dir = "cases";
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int rc = 0;
        if (!strcmp(a, "--data"))
            rc = option_value(argc, argv, &i, &o->data_dir);
        else if (!strcmp(a, "--figures"))
            rc = option_value(argc, argv, &i, &o->figures_dir);
        else if (!strcmp(a, "--cases"))
            rc = option_value(argc, argv, &i, &o->cases_dir);
        else if (!strcmp(a, "-o") || !strcmp(a, "--out"))
            rc = option_value(argc, argv, &i, &o->out);
        else if (!strcmp(a, "-h") || !strcmp(a, "--help"))
            return fputs(report_usage, stdout), 1;
        else if (a[0] == '-' || o->source)
            return fprintf(stderr, "prv report: unexpected argument '%s'\n%s", a, report_usage), -1;
        else
            o->source = a;
        if (rc != 0)
            return -1;
    }
    if (!o->source || !o->data_dir || !o->figures_dir || !o->out) {
        fputs(report_usage, stderr);
        return -1;
    }
    return 0;
}

int cmd_report(int argc, char **argv)
{
    struct report_opts o;
    int rc = parse_report_args(argc, argv, &o);
    if (rc != 0)
        return rc > 0 ? 0 : 1;
    /* The command as it reproduces the report; -o is left out: where the
     * report is written does not change what it says. */
    char command[8192];
    snprintf(command, sizeof command, "prv report %s --data %s --figures %s --cases %s",
             o.source, o.data_dir, o.figures_dir, o.cases_dir);
    o.command = command;
    o.epoch = getenv("SOURCE_DATE_EPOCH");
    o.prv_version = PRV_VERSION;
    char err[4096];
    if (report_build(&o, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", err);
        return 1;
    }
    return 0;
}
