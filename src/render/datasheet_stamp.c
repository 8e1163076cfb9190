/* datasheet_stamp.c — the date and the commit of a datasheet
 * (datasheet_stamp.h). */
#include "render/datasheet_stamp.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/epoch.h"
#include "util/error.h"
#include "util/git.h"
#include "util/outset.h"

/* When FILE last changed: its last commit, or its modification time when
 * git does not track it or it has uncommitted changes. *committed says
 * which. Returns -1 when neither is known. */
static long long file_date(const char *file, int *committed)
{
    char dir[CASE_PATH_MAX], out[64];
    const char *base;
    if (outset_split(file, dir, sizeof dir, &base, NULL, 0) != 0)
        base = NULL; /* not a file's path: no git */
    const char *status_args[] = {"status", "--porcelain", "--", base, NULL};
    const char *log_args[] = {"log", "-1", "--format=%ct", "--", base, NULL};
    if (base && git_lines(dir, status_args, out, sizeof out) == 0 &&
        git_lines(dir, log_args, out, sizeof out) == 1 && isdigit((unsigned char)out[0])) {
        *committed = 1;
        return strtoll(out, NULL, 10);
    }
    struct stat sb;
    *committed = 0;
    return stat(file, &sb) == 0 ? (long long)sb.st_mtime : -1;
}

#define MAX_FILES 16

/* The distinct files cd's values came from: the case file, the valve file
 * and every file origin[] names (a valve file's base files among them). */
static int input_files(const struct case_def *cd, const char *files[MAX_FILES])
{
    size_t n_params;
    param_table(&n_params);
    int n = 0;
    for (size_t i = 0; i < n_params + 2; i++) {
        const char *file = i == n_params ? cd->path
                           : i == n_params + 1 ? cd->valve_path
                           : cd->origin[i].line > 0 ? cd->origin[i].file : NULL;
        int known = !file || !file[0];
        for (int k = 0; k < n && !known; k++)
            known = strcmp(files[k], file) == 0;
        if (!known && n < MAX_FILES)
            files[n++] = file;
    }
    return n;
}

/* The newest date of those files; *all_committed: every one from git. */
static long long data_date(const struct case_def *cd, int *all_committed)
{
    const char *files[MAX_FILES];
    int n = input_files(cd, files);
    long long newest = -1;
    *all_committed = 1;
    for (int k = 0; k < n; k++) {
        int committed;
        long long when = file_date(files[k], &committed);
        if (when < 0)
            continue;
        *all_committed &= committed;
        if (when > newest)
            newest = when;
    }
    return newest;
}

/* The checkout that holds the running program, and its HEAD. */
static void program_commit(char *out, size_t outlen)
{
    char exe[CASE_PATH_MAX], dir[CASE_PATH_MAX], head[64], first[256];
    const char *base;
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    snprintf(out, outlen, "unknown");
    if (n <= 0)
        return;
    exe[n] = '\0';
    const char *head_args[] = {"rev-parse", "HEAD", NULL};
    const char *status_args[] = {"status", "--porcelain", "--untracked-files=no", NULL};
    if (outset_split(exe, dir, sizeof dir, &base, NULL, 0) != 0 ||
        git_lines(dir, head_args, head, sizeof head) != 1 || strlen(head) < 12)
        return;
    int changed = git_lines(dir, status_args, first, sizeof first);
    snprintf(out, outlen, "%.12s%s", head, changed > 0 ? " + changes" : "");
}

int dsdoc_stamp_make(const struct case_def *cd, struct dsdoc_stamp *st, char *err,
                     size_t errlen)
{
    memset(st, 0, sizeof *st);
    const char *env = getenv("SOURCE_DATE_EPOCH");
    long long secs;
    if (env && env[0]) { /* set and empty counts as unset, as for prv report */
        if (epoch_parse(env, &secs, err, errlen) != 0)
            return -1;
        st->basis = "SOURCE_DATE_EPOCH";
    } else {
        int committed;
        secs = data_date(cd, &committed);
        st->basis = committed ? "the files' last commit" : "the files' last change";
        if (secs < 0)
            return err_set(err, errlen, "%s: no date: the file cannot be read", cd->path);
    }
    st->when = (time_t)secs;
    struct tm utc;
    if (!gmtime_r(&st->when, &utc))
        return err_set(err, errlen, "date %lld is out of range", secs);
    strftime(st->date, sizeof st->date, "%Y-%m-%d", &utc);
    strftime(st->iso, sizeof st->iso, "%Y-%m-%dT%H:%M:%SZ", &utc);
    program_commit(st->commit, sizeof st->commit);
    return 0;
}
