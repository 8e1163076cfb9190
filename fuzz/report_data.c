/* report_data.c — made-up metrics, study tables and figures for the
 * report's readers (report_data.h). */
#include "report_data.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "fuzz.h"
#include "io/case.h"
#include "io/results.h"
#include "io/study_file.h"
#include "io/study_table.h"
#include "report/buf.h"
#include "report/claims.h"
#include "util/outset.h"

static void fail(const char *what, const char *why)
{
    fprintf(stderr, "fuzz: cannot make %s: %s\n", what, why);
    abort();
}

/* Calls FN with the path of every NAME*SUFFIX in the folder DIR. */
static void each_file(const char *dir, const char *suffix, void (*fn)(const char *path))
{
    DIR *d = opendir(dir);
    size_t m = strlen(suffix);
    for (struct dirent *de; d && (de = readdir(d));) {
        size_t n = strlen(de->d_name);
        char path[FUZZ_PATH_MAX + 300];
        if (n <= m || strcmp(de->d_name + n - m, suffix) != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        fn(path);
    }
    if (d)
        closedir(d);
}

static void write_metrics(const char *name)
{
    struct metrics m;
    struct sim_stats st = {100, 200, 10, 20, 1, 0, 5, 3, 1, 5001};
    char path[FUZZ_PATH_MAX + 300], data[FUZZ_PATH_MAX];
    fuzz_metrics(&m, 1.0);
    fuzz_tmp_path(data, "data");
    snprintf(path, sizeof path, "%s/%s.metrics.json", data, name);
    json_t *obj = results_metrics_json(name, MEASURE_TRANSIENT | MEASURE_STATIC, &m, &st, NULL);
    if (!obj || json_dump_file(obj, path, JSON_INDENT(2) | JSON_PRESERVE_ORDER) != 0)
        fail(path, "jansson");
    json_decref(obj);
}

/* A case's metrics, and each sweep member's. */
static void case_metrics(const char *path)
{
    struct case_def *cd = malloc(sizeof *cd);
    char err[2048], member[512];
    if (!cd)
        fail(path, "out of memory");
    if (case_load(path, NULL, 0, cd, err, sizeof err) == 0) {
        write_metrics(cd->name);
        for (int i = 0; i < cd->sweep.n; i++) {
            case_member_name(cd, i, member, sizeof member);
            write_metrics(member);
        }
        case_free(cd);
    }
    free(cd);
}

/* Runs of a sampled design kept: the claims read a study's whole table for
 * each test, and 1000 runs at each of four outer points make 900 kB. */
#define SAMPLED_RUNS 40

/* A study's table and summary: its design, every run ok. */
static void study_data(const char *path)
{
    struct study_file *sf = malloc(sizeof *sf);
    struct study_result res;
    struct outset os;
    char err[2048], data[FUZZ_PATH_MAX];
    fuzz_tmp_path(data, "data");
    if (!sf)
        fail(path, "out of memory");
    int loaded = study_file_load(path, NULL, 0, sf, err, sizeof err) == 0;
    if (loaded && sf->def.spec.kind != DESIGN_GRID && sf->def.spec.runs > SAMPLED_RUNS)
        sf->def.spec.runs = SAMPLED_RUNS;
    if (loaded && study_plan(&sf->def, &res, err, sizeof err) == 0) {
        res.outcomes = calloc(res.design.n_runs ? res.design.n_runs : 1, sizeof *res.outcomes);
        if (!res.outcomes)
            fail(path, "out of memory");
        for (size_t k = 0; k < res.design.n_runs; k++)
            fuzz_metrics(&res.outcomes[k].metrics, 1.0 + 0.01 * (double)(k % 11));
        if (outset_open(&os, data, err, sizeof err) != 0 ||
            study_table_write(&os, &sf->def, &res, NULL, err, sizeof err) != 0 ||
            outset_commit(&os, err, sizeof err) != 0)
            fail(path, err);
        study_result_free(&res);
    }
    study_file_free(sf);
    free(sf);
}

static void stand_in(const char *path)
{
    static const char svg[] = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"8\" "
                              "height=\"8\"><rect width=\"4\" height=\"4\"/></svg>\n";
    char out[FUZZ_PATH_MAX + 300], figures[FUZZ_PATH_MAX];
    fuzz_tmp_path(figures, "figures");
    snprintf(out, sizeof out, "%s/%s", figures, strrchr(path, '/') + 1);
    fuzz_write(out, (const uint8_t *)svg, sizeof svg - 1);
}

void fuzz_report_data(char *data_dir, char *figures_dir)
{
    char ready[FUZZ_PATH_MAX], dir[FUZZ_PATH_MAX];
    fuzz_tmp_path(data_dir, "data");
    fuzz_tmp_path(figures_dir, "figures");
    fuzz_tmp_path(ready, "data/.ready");
    if (access(ready, F_OK) == 0)
        return;
    fuzz_root_path(dir, "cases");
    each_file(dir, ".ini", case_metrics);
    fuzz_root_path(dir, "cases/studies");
    each_file(dir, ".ini", study_data);
    fuzz_root_path(dir, "figures");
    each_file(dir, ".svg", stand_in);
    fuzz_write(ready, (const uint8_t *)"", 0);
}

int fuzz_claims_table(const char *body, struct report_inputs *in, struct report_err *e)
{
    char data_dir[FUZZ_PATH_MAX], figures_dir[FUZZ_PATH_MAX], out_dir[FUZZ_PATH_MAX];
    char source_dir[FUZZ_PATH_MAX], err[1024];
    fuzz_report_data(data_dir, figures_dir);
    fuzz_tmp_path(out_dir, "out");
    fuzz_tmp_path(source_dir, "report");
    report_inputs_init(in, data_dir, figures_dir);
    struct report_block b;
    struct report_buf html;
    struct outset os;
    if (outset_open(&os, out_dir, err, sizeof err) != 0)
        fail(out_dir, err);
    if (report_block_parse(&b, "claims", body, 1, "name|caption|file|csv", 0, e) != 0)
        fail("the claims block", e->msg);
    report_buf_init(&html);
    int rc = report_claims_html(&b, source_dir, in, &os, &html, e);
    report_block_free(&b);
    report_buf_free(&html);
    outset_abort(&os);
    return rc;
}
