/* cmd_datasheet.c — `prv datasheet VALVE.ini [-o DIR] [--figures FIGDIR]`:
 * the datasheet of a valve file, DIR/datasheet.pdf and
 * DIR/datasheet-<chart>.{png,svg,csv} (default DIR: out/datasheet-NAME);
 * with --figures also FIGDIR/datasheet-NAME-<chart>.*, the names the report
 * and the figure check use. Exit 0, 1 bad input, 2 solver failure. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/datasheet.h"
#include "cli/commands.h"
#include "io/case.h"
#include "render/datasheet_doc.h"

static const char usage[] = "usage: prv datasheet VALVE.ini [-o DIR] [--figures FIGDIR]\n";

struct sheet_args {
    const char *valve, *dir, *fig_dir;
};

static int parse_args(int argc, char **argv, struct sheet_args *sa)
{
    const char **valve = &sa->valve, **dir = &sa->dir;
    *valve = *dir = sa->fig_dir = NULL;
    for (int i = 1; i < argc; i++) {
        if ((!strcmp(argv[i], "-o") || !strcmp(argv[i], "--out")) && i + 1 < argc) {
            *dir = argv[++i];
        } else if (!strcmp(argv[i], "--figures") && i + 1 < argc) {
            sa->fig_dir = argv[++i];
        } else if (argv[i][0] == '-' || *valve) {
            fprintf(stderr, "prv datasheet: unexpected argument '%s'\n%s", argv[i], usage);
            return -1;
        } else {
            *valve = argv[i];
        }
    }
    if (!*valve) {
        fputs(usage, stderr);
        return -1;
    }
    return 0;
}

/* Computes, then writes; the exit code of the first thing that failed. */
static int make_datasheet(const struct case_def *cd, const char *dir, const char *fig_dir,
                          char *err, size_t errlen)
{
    struct datasheet *ds = malloc(sizeof *ds);
    if (!ds)
        return snprintf(err, errlen, "out of memory"), 2;
    int rc = (int)datasheet_compute(cd, ds, err, errlen);
    if (rc == 0) {
        char stem[300];
        snprintf(stem, sizeof stem, "datasheet-%s", cd->name);
        if (dsdoc_write(dir, cd, ds, err, errlen) != 0 ||
            (fig_dir && dsdoc_write_charts(fig_dir, stem, ds, err, errlen) != 0))
            rc = 1;
        datasheet_free(ds);
    }
    free(ds);
    return rc;
}

int cmd_datasheet(int argc, char **argv)
{
    struct sheet_args sa;
    if (parse_args(argc, argv, &sa) != 0)
        return 1;
    const char *dir = sa.dir;
    char err[1024], default_dir[1200];
    struct case_def *cd = malloc(sizeof *cd);
    if (!cd)
        return fprintf(stderr, "prv: out of memory\n"), 2;
    int rc = 1;
    if (case_load_valve(sa.valve, cd, err, sizeof err) == 0) {
        if (!dir) {
            snprintf(default_dir, sizeof default_dir, "out/datasheet-%s", cd->name);
            dir = default_dir;
        }
        rc = make_datasheet(cd, dir, sa.fig_dir, err, sizeof err);
        if (rc == 0)
            printf("datasheet: %s/datasheet.pdf\n", dir);
    }
    if (rc != 0)
        fprintf(stderr, "prv datasheet: %s\n", err);
    free(cd);
    return rc;
}
