/* fuzz_json.c — the JSON files the report reads: metrics (report/json.h)
 * and a study's summary (report/studysum.h).
 *
 * The input is parsed as a metrics file with and without a source name (the
 * two forms of the error message). json.h's contract is checked on what
 * parses, and a breach aborts (a finding): the flat list holds each dotted
 * key once, so that a {{NAME.KEY}} of the report has one value. Then it is
 * written as TMP/data/fuzz.summary.json and shown by a ```prv study block
 * (study: fuzz) beside the made-up data of report_data.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"
#include "report/json.h"
#include "report/studysum.h"
#include "report_data.h"

static int by_text(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static void check_keys(const struct report_json *j)
{
    const char **keys = malloc((j->n + 1) * sizeof *keys);
    if (!keys)
        return;
    for (size_t i = 0; i < j->n; i++)
        keys[i] = j->entries[i].key;
    qsort(keys, j->n, sizeof *keys, by_text);
    for (size_t i = 1; i < j->n; i++)
        if (!strcmp(keys[i - 1], keys[i]))
            fuzz_finding("fuzz_json: the key '%s' is in the list twice", keys[i]);
    free(keys);
}

static void parse(const char *text, const char *source)
{
    struct report_json j;
    char err[1024];
    if (report_json_parse(text, source, &j, err, sizeof err) == 0) {
        check_keys(&j);
        report_json_free(&j);
    }
}

/* The summary of the study "fuzz" as the report's table. */
static void summary(void)
{
    static const char body[] = "study: fuzz\nmeasures: zeta_lin, t_settle_ms, overshoot_pct\n";
    char data_dir[FUZZ_PATH_MAX], figures_dir[FUZZ_PATH_MAX];
    fuzz_report_data(data_dir, figures_dir);
    struct report_inputs in;
    struct report_block b;
    struct report_err e = {0, ""};
    struct report_buf html;
    report_inputs_init(&in, data_dir, figures_dir);
    report_buf_init(&html);
    if (report_block_parse(&b, "study", body, 1, "study|measures", 0, &e) == 0)
        report_study_html(&b, &in, &html, &e);
    report_block_free(&b);
    report_buf_free(&html);
    report_inputs_free(&in);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size), path[FUZZ_PATH_MAX];
    parse(text, "fuzz.metrics.json");
    parse(text, NULL);
    free(text);
    fuzz_tmp_path(path, "data/fuzz.summary.json");
    fuzz_write(path, data, size);
    summary();
    return 0;
}
