/* cmd_run.c — `prv run CASE [-o DIR] [--set KEY=VALUE]...` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/study.h"
#include "analysis/transient.h"
#include "cli/commands.h"
#include "io/results.h"
#include "render/case_figures.h"

#define MAX_SETS 64

struct run_args {
    const char *case_path;
    const char *out_dir;
    struct casefig_out figures; /* dir NULL: no figures */
    const char *sets[MAX_SETS];
    int n_sets;
};

static int parse_run_args(int argc, char **argv, struct run_args *ra)
{
    memset(ra, 0, sizeof *ra);
    ra->out_dir = "out";
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if ((!strcmp(a, "-o") || !strcmp(a, "--out")) && i + 1 < argc) {
            ra->out_dir = argv[++i];
        } else if (!strcmp(a, "--figures") && i + 1 < argc) {
            ra->figures.dir = argv[++i];
        } else if (!strcmp(a, "--pdf")) {
            ra->figures.pdf = 1;
        } else if (!strcmp(a, "--dpi") && i + 1 < argc) {
            char *end;
            ra->figures.dpi = strtod(argv[++i], &end);
            if (*end || !(ra->figures.dpi >= 30 && ra->figures.dpi <= 1200)) {
                fprintf(stderr, "prv run: --dpi expects a resolution from 30 to 1200, got '%s'\n",
                        argv[i]);
                return -1;
            }
        } else if (!strcmp(a, "--set") && i + 1 < argc) {
            if (ra->n_sets == MAX_SETS) {
                fprintf(stderr, "prv run: more than %d --set options\n", MAX_SETS);
                return -1;
            }
            ra->sets[ra->n_sets++] = argv[++i];
        } else if (!strncmp(a, "--set=", 6) && ra->n_sets < MAX_SETS) {
            ra->sets[ra->n_sets++] = a + 6;
        } else if (a[0] == '-' || ra->case_path) {
            fprintf(stderr, "prv run: unexpected argument '%s'\n"
                    "usage: prv run CASE [-o DIR] [--figures DIR [--pdf] [--dpi N]] [--set KEY=VALUE]...\n", a);
            return -1;
        } else {
            ra->case_path = a;
        }
    }
    if (!ra->case_path) {
        fprintf(stderr, "usage: prv run CASE [-o DIR] [--figures DIR [--pdf] [--dpi N]] [--set KEY=VALUE]...\n");
        return -1;
    }
    return 0;
}

static int run_transient(const struct run_args *ra, const struct case_def *cd, char *err,
                         size_t errlen)
{
    struct transient tr;
    int rc = (int)transient_run(cd, &tr, err, errlen);
    if (rc == 0 && results_save(ra->out_dir, cd, &tr, err, errlen) != 0)
        rc = 1;
    if (rc == 0 && ra->figures.dir && casefig_transient(&ra->figures, cd, &tr, err, errlen) != 0)
        rc = 1;
    transient_free(&tr);
    return rc;
}

static int run_static(const struct run_args *ra, const struct case_def *cd, char *err,
                      size_t errlen)
{
    struct study_static st;
    int rc = (int)study_static_run(cd, &st, err, errlen);
    if (rc == 0 && results_save_static(ra->out_dir, cd, &st, err, errlen) != 0)
        rc = 1;
    if (rc == 0 && ra->figures.dir && casefig_static(&ra->figures, cd, &st, err, errlen) != 0)
        rc = 1;
    study_static_free(&st);
    return rc;
}

static int run_sweep(const struct run_args *ra, const struct case_def *cd, char *err,
                     size_t errlen)
{
    struct study_sweep sw;
    int rc = (int)study_sweep_run(cd, &sw, err, errlen);
    if (rc == 0 && results_save_sweep(ra->out_dir, cd, &sw, err, errlen) != 0)
        rc = 1;
    if (rc == 0 && ra->figures.dir && casefig_sweep(&ra->figures, cd, &sw, err, errlen) != 0)
        rc = 1;
    study_sweep_free(&sw);
    return rc;
}

int cmd_run(int argc, char **argv)
{
    struct run_args ra;
    if (parse_run_args(argc, argv, &ra) != 0)
        return 1;
    char err[1024];
    struct case_def *cd = malloc(sizeof *cd);
    if (!cd)
        return fprintf(stderr, "prv: out of memory\n"), 2;
    int rc = 1;
    if (case_load(ra.case_path, ra.sets, ra.n_sets, cd, err, sizeof err) == 0) {
        if (cd->run == RUN_STATIC)
            rc = run_static(&ra, cd, err, sizeof err);
        else if (cd->sweep.def)
            rc = run_sweep(&ra, cd, err, sizeof err);
        else
            rc = run_transient(&ra, cd, err, sizeof err);
    }
    if (rc != 0)
        fprintf(stderr, "prv: %s\n", err);
    free(cd);
    return rc;
}
