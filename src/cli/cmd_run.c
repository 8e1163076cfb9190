/* cmd_run.c — `prv run CASE [-o DIR] [--set KEY=VALUE]...` (help: commands.c).
 * Exit codes (util/exitcode.h): 1 bad input, 2 solver failure, 4 an output
 * that could not be written. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/study.h"
#include "analysis/transient.h"
#include "cli/commands.h"
#include "io/case.h"
#include "io/provenance.h"
#include "io/results.h"
#include "io/study_table.h"
#include "render/case_figures.h"
#include "util/error.h"
#include "util/outset.h"

struct run_args {
    const char *case_path;
    const char *out_dir;
    const char *figures_dir;    /* NULL: no figures */
    struct casefig_out figures; /* set: the figure folder's, while the run goes */
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    const char *name;           /* --name: the outputs' name; NULL: the case file's */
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
            ra->figures_dir = argv[++i];
        } else if (!strcmp(a, "--name") && i + 1 < argc) {
            ra->name = argv[++i];
        } else if (!strcmp(a, "--pdf")) {
            ra->figures.pdf = 1;
        } else if (!strcmp(a, "--dpi") && i + 1 < argc) {
            char *end;
            ra->figures.dpi = strtod(argv[++i], &end);
            if (*end || !(ra->figures.dpi >= 30 && ra->figures.dpi <= 1200)) {
                cli_usage_error("run", "--dpi expects a resolution from 30 to 1200, got '%s'",
                                argv[i]);
                return -1;
            }
        } else if (!strcmp(a, "--set") && i + 1 < argc) {
            if (cli_add_set("run", ra->sets, &ra->n_sets, argv[++i]) != 0)
                return -1;
        } else if (!strncmp(a, "--set=", 6) && ra->n_sets < CLI_MAX_SETS) {
            ra->sets[ra->n_sets++] = a + 6;
        } else if (a[0] == '-' || ra->case_path) {
            cli_usage_error("run", "unexpected argument '%s'", a);
            return -1;
        } else {
            ra->case_path = a;
        }
    }
    if (!ra->case_path) {
        cli_usage_error("run", "no case file given");
        return -1;
    }
    return 0;
}

/* A setting the valve cannot meet names the file and line that set it.
 * Returns the exit code. */
static int run_failed(enum transient_status st, const struct case_def *cd, char *err,
                      size_t errlen)
{
    if (st == TRANSIENT_BAD_INPUT) {
        char where[CASE_PATH_MAX + 16];
        case_param_where(cd, param_find(param_setting_name(cd->params.valve.setting)), where,
                         sizeof where);
        err_prefix(err, errlen, "%s: ", where);
    }
    return cli_exit_status(st);
}

static int run_transient(const struct run_args *ra, struct outset *data,
                         const struct case_def *cd, char *err, size_t errlen)
{
    struct results_files rf;
    if (results_open(&rf, data, cd->name, err, errlen) != 0)
        return PRV_EXIT_IO;
    struct sim_sink sink;
    results_sink(&rf, &sink);
    struct transient_opts opts = {.keep_trace = ra->figures_dir != NULL, .sinks = &sink,
                                  .n_sinks = 1};
    struct transient tr;
    enum transient_status st = transient_run(&cd->params, cd->name, &opts, &tr, err, errlen);
    int rc = run_failed(st, cd, err, errlen);
    if (rc == 0 && ra->figures.set && casefig_transient(&ra->figures, cd, &tr, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    json_t *prov = rc == 0 ? provenance_json(cd, &cd->params, NULL, NULL, err, errlen) : NULL;
    if (rc == 0 && !prov)
        rc = PRV_EXIT_IO;
    if (rc == 0 && results_finish(&rf, cd->name, &tr, prov, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    transient_free(&tr);
    return rc;
}

static int run_static(const struct run_args *ra, struct outset *data, const struct case_def *cd,
                      char *err, size_t errlen)
{
    struct study_static st;
    int rc = run_failed(study_static_run(&cd->params, cd->name, &st, err, errlen), cd, err,
                        errlen);
    json_t *prov = rc == 0 ? provenance_json(cd, &cd->params, NULL, NULL, err, errlen) : NULL;
    if (rc == 0 && !prov)
        rc = PRV_EXIT_IO;
    if (rc == 0 && results_save_static(data, cd->name, &st, prov, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    if (rc == 0 && ra->figures.set && casefig_static(&ra->figures, cd, &st, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    study_static_free(&st);
    return rc;
}

/* A sweep's members, each streaming its own files into the one set. */
struct sweep_run {
    const struct run_args *ra;
    char (*names)[320];
    const char **name_ptrs;
    struct case_params *params;
    double *values;            /* the swept value of each member, display unit */
    struct results_files *files;
    struct sim_sink *sinks;
};

static int member_opts(size_t i, struct transient_opts *opts, void *ctx, char *err,
                       size_t errlen)
{
    (void)err, (void)errlen;
    struct sweep_run *sr = ctx;
    *opts = (struct transient_opts){.keep_trace = sr->ra->figures_dir != NULL,
                                    .sinks = &sr->sinks[i], .n_sinks = 1};
    return 0;
}

/* Every member's parameters, name and files, opened here, before the
 * members run side by side: the set is not for threads. */
static int sweep_prepare(struct sweep_run *sr, struct outset *data, const struct case_def *cd,
                         char *err, size_t errlen)
{
    size_t n = (size_t)cd->sweep.n;
    sr->names = calloc(n, sizeof *sr->names);
    sr->name_ptrs = calloc(n, sizeof *sr->name_ptrs);
    sr->params = calloc(n, sizeof *sr->params);
    sr->values = calloc(n, sizeof *sr->values);
    sr->files = calloc(n, sizeof *sr->files);
    sr->sinks = calloc(n, sizeof *sr->sinks);
    if (!sr->names || !sr->name_ptrs || !sr->params || !sr->values || !sr->files || !sr->sinks)
        return err_set(err, errlen, "out of memory");
    for (size_t i = 0; i < n; i++) {
        sr->params[i] = cd->params;
        param_set(&sr->params[i], cd->sweep.def, cd->sweep.values[i]);
        case_member_name(cd, (int)i, sr->names[i], sizeof sr->names[i]);
        sr->name_ptrs[i] = sr->names[i];
        sr->values[i] = param_display(cd->sweep.def, cd->sweep.values[i]);
        if (results_open(&sr->files[i], data, sr->names[i], err, errlen) != 0)
            return -1;
        results_sink(&sr->files[i], &sr->sinks[i]);
    }
    return 0;
}

static void sweep_release(struct sweep_run *sr)
{
    free(sr->names), free(sr->name_ptrs), free(sr->params), free(sr->values);
    free(sr->files), free(sr->sinks);
}

static int finish_sweep(struct outset *data, const struct case_def *cd, struct sweep_run *sr,
                        const struct study_sweep *sw, char *err, size_t errlen)
{
    const struct param_def *d = cd->sweep.def;
    char header[128];
    study_key_heading(d, header, sizeof header);
    if (results_save_sweep_table(data, cd->name, header, sr->values, sw, err, errlen) != 0)
        return -1;
    json_t *base = provenance_base(cd, err, errlen); /* the files, read once for every member */
    int rc = base ? 0 : -1;
    for (size_t i = 0; rc == 0 && i < sw->n; i++) {
        json_t *member = json_pack("{s:s, s:s}", "sweep", d->name, "value",
                                   cd->sweep.labels[i]);
        json_t *prov = provenance_run(base, cd, &sr->params[i], member, NULL, err, errlen);
        if (!prov || results_finish(&sr->files[i], sr->names[i], &sw->runs[i], prov, err,
                                    errlen) != 0)
            rc = -1;
    }
    json_decref(base);
    return rc;
}

static int run_sweep(const struct run_args *ra, struct outset *data, const struct case_def *cd,
                     char *err, size_t errlen)
{
    struct sweep_run sr = {.ra = ra};
    if (sweep_prepare(&sr, data, cd, err, errlen) != 0) {
        sweep_release(&sr);
        return PRV_EXIT_IO;
    }
    struct study_sweep sw = {.n = (size_t)cd->sweep.n, .names = sr.name_ptrs, .params = sr.params};
    int rc = run_failed(study_sweep_run(&sw, member_opts, &sr, err, errlen), cd, err, errlen);
    if (rc == 0 && ra->figures.set && casefig_sweep(&ra->figures, cd, &sw, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    if (rc == 0 && finish_sweep(data, cd, &sr, &sw, err, errlen) != 0)
        rc = PRV_EXIT_IO;
    study_sweep_free(&sw);
    sweep_release(&sr);
    return rc;
}

/* The case's run. Its data folder's set and its figure folder's set are
 * opened before it and committed together after it: every file appears,
 * or none. */
static int run_case(struct run_args *ra, const struct case_def *cd, char *err, size_t errlen)
{
    struct cli_outsets out;
    if (cli_outsets_open(&out, ra->out_dir, ra->figures_dir, err, errlen) != 0)
        return PRV_EXIT_IO;
    ra->figures.set = out.fig;
    int rc;
    if (cd->run == RUN_STATIC)
        rc = run_static(ra, &out.data, cd, err, errlen);
    else if (cd->sweep.def)
        rc = run_sweep(ra, &out.data, cd, err, errlen);
    else
        rc = run_transient(ra, &out.data, cd, err, errlen);
    ra->figures.set = NULL;
    return cli_outsets_finish(&out, rc, err, errlen);
}

int cmd_run(int argc, char **argv)
{
    struct run_args ra;
    if (parse_run_args(argc, argv, &ra) != 0)
        return PRV_EXIT_USAGE;
    char err[1024];
    struct case_def *cd = malloc(sizeof *cd);
    if (!cd)
        return fprintf(stderr, "prv: out of memory\n"), PRV_EXIT_IO;
    int rc = PRV_EXIT_USAGE;
    if (case_load(ra.case_path, ra.sets, ra.n_sets, cd, err, sizeof err) == 0 &&
        (!ra.name || case_rename(cd, ra.name, err, sizeof err) == 0))
        rc = run_case(&ra, cd, err, sizeof err);
    if (rc != 0)
        fprintf(stderr, "prv: %s\n", err);
    case_free(cd);
    free(cd);
    return rc;
}
