/* provenance.c — commit, library versions, checksums of every input. */
#include "report/provenance.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "util/digest.h"
#include "util/epoch.h"
#include "util/error.h"
#include "util/git.h"
#include "util/version.h"

#define MAX_INI 512

void report_git_query(const char *dir, struct report_git *g)
{
    static const char *const head_args[] = {"rev-parse", "HEAD", NULL};
    static const char *const status_args[] = {"status", "--porcelain", NULL};
    char first[256];
    memset(g, 0, sizeof *g);
    if (git_lines(dir, head_args, g->commit, sizeof g->commit) != 1 || strlen(g->commit) < 7)
        return;
    int n = git_lines(dir, status_args, first, sizeof first);
    if (n < 0)
        return;
    g->changed = n;
    g->available = 1;
}

int report_epoch_date(const char *epoch, char *out, size_t outlen, char *err, size_t errlen)
{
    if (!epoch || !*epoch) {
        snprintf(out, outlen, "unset");
        return 0;
    }
    long long secs;
    if (epoch_parse(epoch, &secs, err, errlen) != 0)
        return -1;
    time_t t = (time_t)secs;
    struct tm tm;
    if (!gmtime_r(&t, &tm))
        return err_set(err, errlen, "date %lld is out of range", secs);
    strftime(out, outlen, "%Y-%m-%d", &tm);
    return 0;
}

/* ---- Files -------------------------------------------------------------- */

struct path_list {
    char *paths[MAX_INI];
    int n;
    int overflow;
};

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && !strcmp(s + n - m, suffix);
}

static void find_ini(const char *dir, struct path_list *pl, int depth)
{
    DIR *d = opendir(dir);
    if (!d || depth > 16) {
        if (d)
            closedir(d);
        return;
    }
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        if (de->d_name[0] == '.')
            continue;
        char path[4096];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        if (stat(path, &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode)) {
            find_ini(path, pl, depth + 1);
        } else if (S_ISREG(st.st_mode) && ends_with(de->d_name, ".ini")) {
            if (pl->n == MAX_INI) {
                pl->overflow = 1;
                continue;
            }
            if ((pl->paths[pl->n] = strdup(path)) != NULL)
                pl->n++;
        }
    }
    closedir(d);
}

static int compare_paths(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int compare_files(const void *a, const void *b)
{
    return strcmp(((const struct report_input_file *)a)->path,
                  ((const struct report_input_file *)b)->path);
}

static void file_row(struct report_buf *out, const char *path, const char *sha, size_t size)
{
    report_buf_add(out, "<tr><td><code>");
    report_buf_html(out, path);
    report_buf_printf(out, "</code></td><td class=\"num\">%zu</td><td><code class=\"sha\">%s"
                           "</code></td></tr>\n", size, sha);
}

static const char file_head[] =
    "<table class=\"files\">\n<thead><tr><th>file</th><th class=\"num\">bytes</th>"
    "<th>SHA-256</th></tr></thead>\n<tbody>\n";

static int case_files(struct report_buf *out, const char *cases_dir, struct report_err *e)
{
    struct path_list pl = {{0}, 0, 0};
    find_ini(cases_dir, &pl, 0);
    qsort(pl.paths, (size_t)pl.n, sizeof pl.paths[0], compare_paths);
    report_buf_add(out, "<h4>Case and valve files</h4>\n");
    report_buf_printf(out, "<p>Every <code>*.ini</code> under <code>");
    report_buf_html(out, cases_dir);
    report_buf_printf(out, "</code>: %d file%s.</p>\n", pl.n, pl.n == 1 ? "" : "s");
    report_buf_add(out, file_head);
    int rc = 0;
    for (int i = 0; i < pl.n; i++) {
        size_t len;
        char msg[1024], *data = report_read_file(pl.paths[i], &len, msg, sizeof msg), sha[65];
        if (!data) {
            report_fail(e, 0, "%s", msg);
            rc = -1;
        } else {
            digest_sha256(data, len, sha);
            file_row(out, pl.paths[i], sha, len);
        }
        free(data);
        free(pl.paths[i]);
    }
    report_buf_add(out, "</tbody>\n</table>\n");
    if (pl.overflow)
        report_buf_printf(out, "<p><strong>Only the first %d files are listed.</strong></p>\n",
                          MAX_INI);
    return rc;
}

static void input_files(struct report_buf *out, struct report_inputs *in)
{
    struct report_input_file *files = malloc((in->n_files + 1) * sizeof *files);
    if (!files)
        return;
    memcpy(files, in->files, in->n_files * sizeof *files);
    qsort(files, in->n_files, sizeof *files, compare_files);
    report_buf_add(out, "<h4>Results, figures and documents read</h4>\n");
    report_buf_add(out, "<p>Every other file this build read: the report source, the metrics "
                        "of each case, each figure and each included document.</p>\n");
    report_buf_add(out, file_head);
    for (size_t i = 0; i < in->n_files; i++)
        if (!ends_with(files[i].path, ".ini"))
            file_row(out, files[i].path, files[i].sha256, files[i].size);
    report_buf_add(out, "</tbody>\n</table>\n");
    free(files);
}

/* ---- Sections ------------------------------------------------------------- */

static void kv_row(struct report_buf *out, const char *key, const char *value)
{
    report_buf_add(out, "<tr><th scope=\"row\">");
    report_buf_html(out, key);
    report_buf_add(out, "</th><td>");
    report_buf_html(out, value);
    report_buf_add(out, "</td></tr>\n");
}

static void build_rows(struct report_buf *out, const struct report_provenance *p)
{
    char text[512];
    kv_row(out, "command", p->command);
    snprintf(text, sizeof text, "prv %s", p->prv_version);
    kv_row(out, "program", text);
    if (!p->git.available)
        snprintf(text, sizeof text, "git unavailable (no git, or not a git work tree)");
    else if (p->git.changed == 0)
        snprintf(text, sizeof text, "%s, clean work tree", p->git.commit);
    else
        snprintf(text, sizeof text, "%s, with uncommitted changes (%d path%s in git status)",
                 p->git.commit, p->git.changed, p->git.changed == 1 ? "" : "s");
    kv_row(out, "git commit", text);
    snprintf(text, sizeof text, "%s%s%s", p->epoch ? p->epoch : "unset",
             p->epoch ? " = " : " (no date is shown)", p->epoch ? p->date : "");
    kv_row(out, "SOURCE_DATE_EPOCH", text);
}

static void version_rows(struct report_buf *out)
{
    struct prv_library lib[PRV_N_LIBRARIES];
    prv_libraries(lib);
    for (int i = 0; i < PRV_N_LIBRARIES; i++) {
        char value[96];
        snprintf(value, sizeof value, "%s%s", lib[i].version,
                 lib[i].build_time ? " (built against)" : "");
        kv_row(out, lib[i].name, value);
    }
}

int report_provenance_html(const struct report_provenance *p, struct report_inputs *in,
                           struct report_buf *out, struct report_err *e)
{
    report_buf_add(out, "<div class=\"provenance\">\n<table class=\"kv\">\n<tbody>\n");
    build_rows(out, p);
    report_buf_add(out, "</tbody>\n</table>\n<h4>Libraries (versions read at run time)</h4>\n"
                        "<table class=\"kv\">\n<tbody>\n");
    version_rows(out);
    report_buf_add(out, "</tbody>\n</table>\n");
    int rc = case_files(out, p->cases_dir, e);
    input_files(out, in);
    report_buf_add(out, "</div>\n");
    return rc;
}
