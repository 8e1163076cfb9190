/* cmd_run.c — `prv run CASE [-o DIR] [--set KEY=VALUE]...` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/transient.h"
#include "cli/commands.h"
#include "io/results.h"

#define MAX_SETS 64

struct run_args {
    const char *case_path;
    const char *out_dir;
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
                    "usage: prv run CASE [-o DIR] [--set KEY=VALUE]...\n", a);
            return -1;
        } else {
            ra->case_path = a;
        }
    }
    if (!ra->case_path) {
        fprintf(stderr, "usage: prv run CASE [-o DIR] [--set KEY=VALUE]...\n");
        return -1;
    }
    return 0;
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
    if (case_load(ra.case_path, ra.sets, ra.n_sets, cd, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", err);
        free(cd);
        return 1;
    }
    struct transient tr;
    enum transient_status st = transient_run(cd, &tr, err, sizeof err);
    int rc = (int)st;
    if (st != TRANSIENT_OK) {
        fprintf(stderr, "prv: %s\n", err);
    } else if (results_save(ra.out_dir, cd, &tr, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", err);
        rc = 1;
    }
    transient_free(&tr);
    free(cd);
    return rc;
}
