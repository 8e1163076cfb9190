/* cmd_study.c — `prv study FILE -o DIR [-j N] [--figures DIR]`: the runs of a
 * study file on every core, and across MPI ranks under mpirun or srun.
 *
 * Rank 0 writes DIR/NAME.study.csv, DIR/NAME.summary.json and the figures,
 * all or nothing; with `traces = yes` every run's CSV, events and metrics go
 * to DIR/NAME.runs/, each run's set whole or not at all, written by the rank
 * that ran it (a folder every host sees, under MPI). Exit 0 when every run succeeded,
 * 2 when some failed (the table is complete; their status says why). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "analysis/parallel.h"
#include "cli/commands.h"
#include "io/provenance.h"
#include "io/results.h"
#include "io/study_file.h"
#include "io/study_table.h"
#include "render/case_figures.h"
#include "render/study_figures.h"
#include "util/cluster.h"
#include "util/error.h"
#include "util/outset.h"

struct study_args {
    const char *path, *out_dir, *figures_dir;
    int threads;                 /* 0: one per core */
    struct casefig_out figures;  /* its set while the study runs */
    const char *sets[CLI_MAX_SETS];
    int n_sets;
};

static int parse_int_arg(const char *text, int lo, int hi, int *out)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

static int parse_study_args(int argc, char **argv, struct study_args *sa)
{
    memset(sa, 0, sizeof *sa);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < argc;
        if ((!strcmp(a, "-o") || !strcmp(a, "--out")) && has_value) {
            sa->out_dir = argv[++i];
        } else if ((!strcmp(a, "-j") && has_value) || (!strncmp(a, "-j", 2) && a[2])) {
            const char *n = a[2] ? a + 2 : argv[++i]; /* -j 4 or, as make has it, -j4 */
            if (parse_int_arg(n, 1, 1024, &sa->threads) != 0)
                return cli_usage_error("study", "-j expects a number of threads from 1 to "
                                       "1024, got '%s'", n), -1;
        } else if (!strcmp(a, "--figures") && has_value) {
            sa->figures_dir = argv[++i];
        } else if (!strcmp(a, "--pdf")) {
            sa->figures.pdf = 1;
        } else if (!strcmp(a, "--dpi") && has_value) {
            int dpi;
            if (parse_int_arg(argv[++i], 30, 1200, &dpi) != 0)
                return cli_usage_error("study", "--dpi expects 30 to 1200, got '%s'", argv[i]),
                       -1;
            sa->figures.dpi = dpi;
        } else if (!strcmp(a, "--set") && has_value) {
            if (cli_add_set("study", sa->sets, &sa->n_sets, argv[++i]) != 0)
                return -1;
        } else if (a[0] == '-' || sa->path) {
            return cli_usage_error("study", "unexpected argument '%s'", a), -1;
        } else {
            sa->path = a;
        }
    }
    if (!sa->path || !sa->out_dir)
        return cli_usage_error("study", !sa->path ? "no study file given"
                                                  : "no results folder given (-o DIR)"), -1;
    return 0;
}

/* ---- Traces: each run's files in its own set ---------------------------------- */

struct trace_files {
    const struct study_file *sf;
    const struct study_def *sd;
    const struct design *design;
    struct provenance_varied varied; /* the study's keys, set by its file */
    const struct param_def *varied_keys[CASE_PARAMS_MAX];
    char varied_by[CASE_PATH_MAX + 8];
    json_t *prov_base;            /* what every run's provenance shares; NULL: unreadable */
    char dir[4096];
    struct outset *sets;          /* one per run */
    struct results_files *files;
    struct sim_sink *sinks;
};

static int trace_prepare(size_t k, struct transient_opts *opts, void *ctx, char *err,
                         size_t errlen)
{
    struct trace_files *tf = ctx;
    char name[320];
    snprintf(name, sizeof name, "%s-%06zu", tf->sd->name, k + 1);
    if (outset_open(&tf->sets[k], tf->dir, err, errlen) != 0)
        return -1;
    if (results_open(&tf->files[k], &tf->sets[k], name, err, errlen) != 0) {
        outset_abort(&tf->sets[k]);
        return -1;
    }
    results_sink(&tf->files[k], &tf->sinks[k]);
    opts->sinks = &tf->sinks[k];
    opts->n_sinks = 1;
    return 0;
}

/* Run k's values under their column headings, as the table gives them. */
static json_t *run_values(const struct trace_files *tf, size_t k)
{
    json_t *values = json_object();
    const struct design *d = tf->design;
    for (size_t j = 0; values && j < d->n_cols; j++) {
        const struct param_def *p = tf->varied_keys[j];
        char heading[128];
        study_key_heading(p, heading, sizeof heading);
        json_object_set_new(values, heading, json_real(param_display(p, d->x[k * d->n_cols + j])));
    }
    return values;
}

/* The provenance every run of the study shares, with the study file among
 * the files read: the files are read and checksummed once. */
static json_t *study_provenance_base(const struct study_file *sf, char *err, size_t errlen)
{
    json_t *base = provenance_base(&sf->case_def, err, errlen);
    if (base && provenance_add_file(base, sf->path, err, errlen) != 0) {
        json_decref(base);
        return NULL;
    }
    return base;
}

static json_t *run_provenance(const struct trace_files *tf, size_t k, char *err, size_t errlen)
{
    if (!tf->prov_base) /* a file could not be read: no run keeps its trace */
        return NULL;
    struct case_params cp;
    char name[320];
    study_run_params(tf->sd, tf->design, k, &cp, name, sizeof name);
    json_t *run = json_pack("{s:s, s:I, s:o}", "study", tf->sf->path, "run", (json_int_t)(k + 1),
                            "values", run_values(tf, k));
    return provenance_run(tf->prov_base, &tf->sf->case_def, &cp, run, &tf->varied, err, errlen);
}

static void trace_finish(size_t k, const struct transient *tr, const struct batch_outcome *out,
                         void *ctx)
{
    struct trace_files *tf = ctx;
    char err[512];
    if (!tf->sets[k].is_open)
        return;
    struct results_files *rf = &tf->files[k]; /* named by trace_prepare */
    json_t *prov = out->status == TRANSIENT_OK ? run_provenance(tf, k, err, sizeof err) : NULL;
    if (!prov || results_finish(rf, rf->name, tr, prov, err, sizeof err) != 0 ||
        outset_commit(&tf->sets[k], err, sizeof err) != 0)
        outset_abort(&tf->sets[k]);
}

/* The keys a study's runs are given (its [vary] and [grid]), in the
 * columns' order, set by the study file. */
static void varied_keys(struct trace_files *tf, const struct study_file *sf)
{
    const struct design_spec *spec = &sf->def.spec;
    size_t n = 0;
    for (size_t j = 0; j < spec->n_keys && n < CASE_PARAMS_MAX; j++)
        tf->varied_keys[n++] = spec->keys[j].param;
    for (size_t j = 0; j < spec->n_outer && n < CASE_PARAMS_MAX; j++)
        tf->varied_keys[n++] = spec->outer[j].param;
    snprintf(tf->varied_by, sizeof tf->varied_by, "study %s", sf->path);
    tf->varied = (struct provenance_varied){tf->varied_keys, n, tf->varied_by, 0};
}

static int traces_alloc(struct trace_files *tf, const struct study_file *sf,
                        const struct design *design, const char *out_dir, size_t n)
{
    const struct study_def *sd = &sf->def;
    tf->sf = sf;
    tf->sd = sd;
    tf->design = design;
    varied_keys(tf, sf);
    tf->prov_base = study_provenance_base(sf, NULL, 0);
    snprintf(tf->dir, sizeof tf->dir, "%s/%s.runs", out_dir, sd->name);
    tf->sets = calloc(n, sizeof *tf->sets);
    tf->files = calloc(n, sizeof *tf->files);
    tf->sinks = calloc(n, sizeof *tf->sinks);
    return tf->sets && tf->files && tf->sinks ? 0 : -1;
}

static void traces_free(struct trace_files *tf)
{
    free(tf->sets), free(tf->files), free(tf->sinks);
    json_decref(tf->prov_base);
}

/* ---- The study ------------------------------------------------------------------ */

static double seconds_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Rank 0's files: the table and summary, then the figures, committed
 * together. */
static int write_outputs(struct study_args *sa, const struct study_file *sf,
                         const struct study_result *res, char *err, size_t errlen)
{
    struct cli_outsets out;
    if (cli_outsets_open(&out, sa->out_dir, sa->figures_dir, err, errlen) != 0)
        return PRV_EXIT_IO;
    sa->figures.set = out.fig;
    struct trace_files keys = {0};
    varied_keys(&keys, sf);
    keys.varied.per_row = 1; /* the summary's: each row has its own */
    json_t *base = study_provenance_base(sf, err, errlen);
    json_t *prov = base ? provenance_run(base, &sf->case_def, &sf->def.base, NULL, &keys.varied,
                                         err, errlen)
                        : NULL;
    json_decref(base);
    int rc = prov ? study_table_write(&out.data, &sf->def, res, prov, err, errlen) : -1;
    if (rc == 0 && sa->figures.set)
        rc = studyfig_write(&sa->figures, &sf->def, res, sf->figures, sf->n_figures, err, errlen);
    sa->figures.set = NULL;
    return cli_outsets_finish(&out, rc, err, errlen) == 0 ? PRV_EXIT_OK : PRV_EXIT_IO;
}

static int run_study(struct study_args *sa, const struct cluster *cl, struct study_file *sf,
                     char *err, size_t errlen)
{
    struct trace_files tf = {0};
    struct study_hooks hooks = {.ctx = &tf, .prepare = trace_prepare, .finish = trace_finish};
    /* The design study_file_load built moves into the result, which frees it. */
    struct study_result res = {.design = sf->design};
    sf->design = (struct design){0};
    if (sf->def.traces && traces_alloc(&tf, sf, &res.design, sa->out_dir, res.design.n_runs) != 0) {
        traces_free(&tf);
        study_result_free(&res);
        return err_set(err, errlen, "out of memory"), PRV_EXIT_SOLVER;
    }
    double t0 = seconds_now();
    int rc = study_run(&sf->def, cl, sa->threads, sf->def.traces ? &hooks : NULL, &res, err,
                       errlen);
    traces_free(&tf);
    if (rc != 0) {
        study_result_free(&res);
        return PRV_EXIT_SOLVER;
    }
    double elapsed = seconds_now() - t0;
    if (cl->rank == 0) {
        rc = write_outputs(sa, sf, &res, err, errlen);
        if (rc == 0) {
            int threads = sa->threads ? sa->threads : parallel_cores();
            printf("study %s: %zu runs in %.2f s (%.0f runs/s; %d thread%s x %d rank%s), "
                   "%zu failed: %s/%s.study.csv\n", sf->def.name, res.design.n_runs, elapsed,
                   res.design.n_runs / elapsed, threads, threads == 1 ? "" : "s", cl->size,
                   cl->size == 1 ? "" : "s", res.n_failed, sa->out_dir, sf->def.name);
            if (res.n_failed)
                fprintf(stderr, "prv study: %zu of %zu runs failed; their status in the table "
                        "says why\n", res.n_failed, res.design.n_runs);
        }
        if (rc == 0 && res.n_failed)
            rc = PRV_EXIT_SOLVER;
    }
    study_result_free(&res);
    return rc;
}

int cmd_study(int argc, char **argv)
{
    struct cluster cl;
    char err[2048] = "";
    if (cluster_open(&cl, &argc, &argv, err, sizeof err) != 0) {
        fprintf(stderr, "prv study: %s\n", err);
        return PRV_EXIT_USAGE;
    }
    struct study_args sa;
    int rc = parse_study_args(argc, argv, &sa) != 0 ? PRV_EXIT_USAGE : PRV_EXIT_OK;
    struct study_file *sf = rc == 0 ? calloc(1, sizeof *sf) : NULL;
    if (rc == 0 && !sf)
        rc = (err_set(err, sizeof err, "out of memory"), PRV_EXIT_SOLVER);
    else if (rc == 0 && study_file_load(sa.path, sa.sets, sa.n_sets, sf, err, sizeof err) != 0)
        rc = PRV_EXIT_USAGE;
    else if (rc == 0)
        rc = run_study(&sa, &cl, sf, err, sizeof err);
    if (rc != 0 && err[0] && cl.rank == 0) /* rc 2 with no message: failed runs, said above */
        fprintf(stderr, "prv: %s\n", err);
    if (sf)
        study_file_free(sf);
    free(sf);
    cluster_close(&cl);
    return rc;
}
