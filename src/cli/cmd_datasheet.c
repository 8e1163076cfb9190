/* cmd_datasheet.c — `prv datasheet FILE.ini [--set KEY=VALUE ...] [-o DIR]
 * [--figures FIGDIR]`: the datasheet of a valve file, or of a case file's
 * valve with the case's overrides, DIR/datasheet.pdf and
 * DIR/datasheet-<chart>.{png,svg,csv} (default DIR: out/datasheet-NAME);
 * with --figures also FIGDIR/datasheet-NAME-<chart>.*, the names the report
 * and the figure check use. A file with a [case] section is a case file
 * (case_load); any other is a valve file (case_load_valve_sets). --set applies
 * to either, last, as for `prv run`. The PDF and every chart are written,
 * or none is. Exit codes (util/exitcode.h): 1 bad input, 2 solver failure,
 * 4 an output that could not be written; help: commands.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/datasheet.h"
#include "cli/commands.h"
#include "io/case.h"
#include "io/textfile.h"
#include "render/datasheet_doc.h"
#include "util/error.h"
#include "util/outset.h"

struct sheet_args {
    const char *file, *dir, *fig_dir;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
};

static int parse_args(int argc, char **argv, struct sheet_args *sa)
{
    memset(sa, 0, sizeof *sa);
    for (int i = 1; i < argc; i++) {
        int has_value = i + 1 < argc;
        if ((!strcmp(argv[i], "-o") || !strcmp(argv[i], "--out")) && has_value) {
            sa->dir = argv[++i];
        } else if (!strcmp(argv[i], "--figures") && has_value) {
            sa->fig_dir = argv[++i];
        } else if (!strcmp(argv[i], "--set") && has_value) {
            if (cli_add_set("datasheet", sa->sets, &sa->n_sets, argv[++i]) != 0)
                return -1;
        } else if (argv[i][0] == '-' || sa->file) {
            cli_usage_error("datasheet", "unexpected argument '%s'", argv[i]);
            return -1;
        } else {
            sa->file = argv[i];
        }
    }
    if (!sa->file) {
        cli_usage_error("datasheet", "no valve or case file given");
        return -1;
    }
    return 0;
}

/* 1 when PATH has a "[case]" section header line, 0 when not, -1 when it
 * cannot be read (the loader then says why). */
static int is_case_file(const char *path)
{
    struct textfile tf; /* regular files only: a FIFO would block fopen */
    if (textfile_open(&tf, path, NULL, 0) != 0)
        return -1;
    char *line;
    int found = 0;
    while (!found && textfile_next(&tf, &line, NULL, 0) > 0) {
        const char *p = line + strspn(line, " \t");
        found = strncmp(p, "[case]", 6) == 0;
    }
    textfile_close(&tf);
    return found;
}

static int load(const struct sheet_args *sa, struct case_def *cd, char *err, size_t errlen)
{
    if (is_case_file(sa->file) == 1)
        return case_load(sa->file, sa->sets, sa->n_sets, cd, err, errlen);
    return case_load_valve_sets(sa->file, sa->sets, sa->n_sets, cd, err, errlen);
}

/* The datasheet of cd's valve: of one valve, so a sweep is refused, and a
 * message about a key starts with where the key was set ("FILE:LINE:
 * [datasheet] Q_ref: "). */
static enum transient_status compute(const struct case_def *cd, struct datasheet *ds, char *err,
                                     size_t errlen)
{
    char where[CASE_PATH_MAX + 32], msg[2048];
    const struct param_def *key = cd->sweep.def;
    enum transient_status st = TRANSIENT_BAD_INPUT;
    if (key)
        snprintf(msg, sizeof msg, "a datasheet is of one valve: list one value, not a sweep");
    else
        st = datasheet_compute(&cd->params, cd->name, ds, &key, msg, sizeof msg);
    if (st == TRANSIENT_OK)
        return st;
    if (st != TRANSIENT_BAD_INPUT || !key)
        return err_set(err, errlen, "%s", msg), st;
    case_param_where(cd, key, where, sizeof where);
    return err_set(err, errlen, "%s: [%s] %s: %s", where, key->section, key->name, msg), st;
}

/* Computes, then writes into the sets; the exit code of the first thing
 * that failed. */
static int write_datasheet(const struct case_def *cd, struct outset *sheet, struct outset *charts,
                           char *err, size_t errlen)
{
    struct datasheet *ds = malloc(sizeof *ds);
    if (!ds)
        return err_set(err, errlen, "out of memory"), PRV_EXIT_IO;
    int rc = cli_exit_status(compute(cd, ds, err, errlen));
    if (rc == 0) {
        char stem[300];
        snprintf(stem, sizeof stem, "datasheet-%s", cd->name);
        if (dsdoc_write(sheet, cd, ds, err, errlen) != 0 ||
            (charts && dsdoc_write_charts(charts, stem, ds, err, errlen) != 0))
            rc = PRV_EXIT_IO;
        datasheet_free(ds);
    }
    free(ds);
    return rc;
}

/* DIR's set and FIGDIR's (when given), opened before the work and
 * committed together: the PDF and every chart appear, or nothing does. */
static int make_datasheet(const struct case_def *cd, const char *dir, const char *fig_dir,
                          char *err, size_t errlen)
{
    struct cli_outsets out;
    if (cli_outsets_open(&out, dir, fig_dir, err, errlen) != 0)
        return PRV_EXIT_IO;
    int rc = write_datasheet(cd, &out.data, out.fig, err, errlen);
    return cli_outsets_finish(&out, rc, err, errlen);
}

int cmd_datasheet(int argc, char **argv)
{
    struct sheet_args sa;
    if (parse_args(argc, argv, &sa) != 0)
        return PRV_EXIT_USAGE;
    const char *dir = sa.dir;
    char err[1024], default_dir[1200];
    struct case_def *cd = malloc(sizeof *cd);
    if (!cd)
        return fprintf(stderr, "prv: out of memory\n"), PRV_EXIT_IO;
    int rc = PRV_EXIT_USAGE;
    if (load(&sa, cd, err, sizeof err) == 0) {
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
    case_free(cd);
    free(cd);
    return rc;
}
