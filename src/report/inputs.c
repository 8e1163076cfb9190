/* inputs.c — reading metrics, figures and files for the report, recorded. */
#include "report/inputs.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/buf.h"
#include "util/digest.h"
#include "util/error.h"

void report_inputs_init(struct report_inputs *in, const char *data_dir, const char *figures_dir)
{
    memset(in, 0, sizeof *in);
    in->data_dir = data_dir;
    in->figures_dir = figures_dir;
}

void report_inputs_free(struct report_inputs *in)
{
    for (size_t i = 0; i < in->n_metrics; i++) {
        free(in->metrics[i].name);
        report_json_free(&in->metrics[i].json);
    }
    for (size_t i = 0; i < in->n_files; i++)
        free(in->files[i].path);
    for (size_t i = 0; i < in->n_verdicts; i++)
        free(in->verdicts[i].id);
    free(in->metrics);
    free(in->files);
    free(in->verdicts);
    memset(in, 0, sizeof *in);
}

int report_inputs_set_verdict(struct report_inputs *in, const char *id, const char *verdict)
{
    struct report_verdict *grown = realloc(in->verdicts, (in->n_verdicts + 1) * sizeof *grown);
    if (!grown)
        return -1;
    in->verdicts = grown;
    char *copy = strdup(id);
    if (!copy)
        return -1;
    in->verdicts[in->n_verdicts++] = (struct report_verdict){copy, verdict};
    return 0;
}

const char *report_inputs_verdict(const struct report_inputs *in, const char *id)
{
    for (size_t i = 0; i < in->n_verdicts; i++)
        if (!strcmp(in->verdicts[i].id, id))
            return in->verdicts[i].verdict;
    return NULL;
}

static void record(struct report_inputs *in, const char *path, const char *data, size_t len)
{
    for (size_t i = 0; i < in->n_files; i++)
        if (!strcmp(in->files[i].path, path))
            return;
    if (in->n_files == in->cap_files) {
        size_t cap = in->cap_files ? 2 * in->cap_files : 32;
        struct report_input_file *f = realloc(in->files, cap * sizeof *f);
        if (!f)
            return;
        in->files = f;
        in->cap_files = cap;
    }
    struct report_input_file *f = &in->files[in->n_files];
    f->path = strdup(path);
    if (!f->path)
        return;
    f->size = len;
    digest_sha256(data, len, f->sha256);
    in->n_files++;
}

char *report_inputs_read(struct report_inputs *in, const char *path, size_t *len,
                         char *err, size_t errlen)
{
    size_t n = 0;
    char *data = report_read_file(path, &n, err, errlen);
    if (!data)
        return NULL;
    record(in, path, data, n);
    if (len)
        *len = n;
    return data;
}

static int load_metrics(struct report_inputs *in, const char *name, char *err, size_t errlen)
{
    char path[4096], msg[4200];
    snprintf(path, sizeof path, "%s/%s.metrics.json", in->data_dir, name);
    char *text = report_inputs_read(in, path, NULL, msg, sizeof msg);
    if (!text)
        return err_set(err, errlen, "unknown case '%s': no metrics file (%s)", name, msg);
    struct report_json j;
    int rc = report_json_parse(text, path, &j, err, errlen);
    free(text);
    if (rc != 0)
        return -1;
    if (in->n_metrics == in->cap_metrics) {
        size_t cap = in->cap_metrics ? 2 * in->cap_metrics : 16;
        struct report_metrics *m = realloc(in->metrics, cap * sizeof *m);
        if (!m) {
            report_json_free(&j);
            return err_set(err, errlen, "out of memory");
        }
        in->metrics = m;
        in->cap_metrics = cap;
    }
    struct report_metrics *m = &in->metrics[in->n_metrics];
    m->name = strdup(name);
    if (!m->name) {
        report_json_free(&j);
        return err_set(err, errlen, "out of memory");
    }
    m->json = j;
    in->n_metrics++;
    return 0;
}

const struct report_json *report_inputs_metrics(struct report_inputs *in, const char *name,
                                                char *err, size_t errlen)
{
    for (size_t i = 0; i < in->n_metrics; i++)
        if (!strcmp(in->metrics[i].name, name))
            return &in->metrics[i].json;
    if (load_metrics(in, name, err, errlen) != 0)
        return NULL;
    return &in->metrics[in->n_metrics - 1].json;
}

int report_inputs_value(struct report_inputs *in, const char *name, const char *key,
                        double *v, char *err, size_t errlen)
{
    const struct report_json *j = report_inputs_metrics(in, name, err, errlen);
    if (!j)
        return -1;
    const struct report_json_entry *e = report_json_find(j, key);
    if (!e)
        return err_set(err, errlen, "unknown key '%s' in the metrics of case '%s'", key, name);
    if (e->type == RJ_STRING) {
        return err_set(err, errlen, "key '%s' of case '%s' is text, not a number", key, name);
    }
    *v = e->type == RJ_NULL ? NAN : e->number;
    return 0;
}

char *report_inputs_figure(struct report_inputs *in, const char *name, size_t *len,
                           char *err, size_t errlen)
{
    char path[4096], msg[4200];
    snprintf(path, sizeof path, "%s/%s.svg", in->figures_dir, name);
    char *data = report_inputs_read(in, path, len, msg, sizeof msg);
    if (!data)
        err_set(err, errlen, "unknown figure '%s' (%s)", name, msg);
    return data;
}
