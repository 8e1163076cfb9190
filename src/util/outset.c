/* outset.c — a temporary folder inside the output folder, then renames. */
#define _XOPEN_SOURCE 700 /* nftw */
#include "util/outset.h"

#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/atomic.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/wstream.h"

struct outset_file {
    char *name;      /* relative to the folder */
    char *target;    /* DIR/NAME */
    char *tmp_path;  /* TMP/NAME */
    int absent;      /* written by path, and nothing was */
    struct wstream ws;
};

/* The message in err and, when it is the set's first, kept for the commit. */
static int keep(struct outset *os, char *err, size_t errlen, const char *fmt, ...)
    PRV_PRINTF(4, 5);
static int keep(struct outset *os, char *err, size_t errlen, const char *fmt, ...)
{
    char msg[sizeof os->error];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (!os->error[0])
        snprintf(os->error, sizeof os->error, "%s", msg);
    return err_set(err, errlen, "%s", msg);
}

/* ---- Removing temporaries ------------------------------------------------- */

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)flag, (void)ftw;
    remove(path); /* best effort: what stays is removed by a later sweep */
    return 0;
}

static void remove_tree(const char *path)
{
    nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

/* The PID in ".prv-tmp.PID.REST", or 0 when NAME is not a temporary. */
static long temporary_pid(const char *name)
{
    size_t n = strlen(PRV_TMP_PREFIX);
    if (strncmp(name, PRV_TMP_PREFIX, n) != 0)
        return 0;
    char *end;
    long pid = strtol(name + n, &end, 10);
    return end != name + n && *end == '.' && pid > 0 ? pid : 0;
}

/* Removes what processes that are gone left in DIR. A PID that is alive
 * (EPERM: alive, someone else's) keeps its files: it may still be writing. */
static void sweep_stale(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        long pid = temporary_pid(de->d_name);
        if (pid == 0 || pid == (long)getpid())
            continue;
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue;
        char path[OUTSET_PATH_MAX + 256];
        if (snprintf(path, sizeof path, "%s/%s", dir, de->d_name) < (int)sizeof path)
            remove_tree(path);
    }
    closedir(d);
}

/* ---- Opening and adding names ------------------------------------------------ */

/* DIR with repeated and trailing slashes dropped ("out//a/" -> "out/a"). */
static int normalise_dir(const char *dir, char *out, size_t outlen)
{
    size_t n = 0;
    for (const char *p = dir; *p; p++) {
        if (*p == '/' && n > 0 && out[n - 1] == '/')
            continue;
        if (n + 1 >= outlen)
            return -1;
        out[n++] = *p;
    }
    while (n > 1 && out[n - 1] == '/')
        n--;
    out[n] = '\0';
    return n > 0 ? 0 : -1;
}

int outset_open(struct outset *os, const char *dir, char *err, size_t errlen)
{
    memset(os, 0, sizeof *os);
    if (normalise_dir(dir, os->dir, sizeof os->dir) != 0)
        return keep(os, err, errlen, "'%.200s': not a name of a folder", dir);
    if (atomic_mkdirs_first(os->dir, os->made, sizeof os->made) != 0)
        return keep(os, err, errlen, "%s: cannot create the folder: %s", os->dir,
                    strerror(errno));
    sweep_stale(os->dir);
    os->is_open = 1;
    return 0;
}

/* A name inside the folder: relative, no empty, "." or ".." part, nothing
 * named like a temporary. */
static int name_ok(const char *name)
{
    if (!name[0] || name[0] == '/' || strlen(name) > 1024)
        return 0;
    for (const char *p = name; *p;) {
        size_t n = strcspn(p, "/");
        if (n == 0 || (n == 1 && p[0] == '.') || (n == 2 && !strncmp(p, "..", 2)) ||
            !strncmp(p, PRV_TMP_PREFIX, strlen(PRV_TMP_PREFIX)))
            return 0;
        p += n;
        if (*p == '/' && *++p == '\0')
            return 0;
    }
    return 1;
}

/* Every folder NAME puts its file in must be a folder (or not exist yet),
 * and the file itself a regular one. */
static int check_target(const struct outset *os, const struct outset_file *f, char *err,
                        size_t errlen)
{
    char path[2 * OUTSET_PATH_MAX];
    for (const char *p = strchr(f->name, '/'); p; p = strchr(p + 1, '/')) {
        snprintf(path, sizeof path, "%s/%.*s", os->dir, (int)(p - f->name), f->name);
        struct stat st;
        if (stat(path, &st) != 0) {
            if (errno == ENOENT)
                break;
            return err_set(err, errlen, "%s: %s", path, strerror(errno));
        }
        if (!S_ISDIR(st.st_mode))
            return err_set(err, errlen, "%s: not a folder", path);
    }
    return atomic_check_target(f->target, err, errlen);
}

/* DIR/NAME; NAME alone in ".", as the user wrote it. */
static char *join(const char *dir, const char *name)
{
    int here = !strcmp(dir, ".");
    size_t n = strlen(dir) + strlen(name) + 2;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, "%s%s%s", here ? "" : dir, here ? "" : "/", name);
    return s;
}

static void file_free(struct outset_file *f)
{
    if (!f)
        return;
    wstream_close(&f->ws);
    free(f->name);
    free(f->target);
    free(f->tmp_path);
    free(f);
}

static int append(struct outset *os, struct outset_file *f)
{
    if (os->n == os->cap) {
        size_t cap = os->cap ? 2 * os->cap : 16;
        struct outset_file **v = realloc(os->files, cap * sizeof *v);
        if (!v)
            return -1;
        os->files = v;
        os->cap = cap;
    }
    os->files[os->n++] = f;
    return 0;
}

/* The temporary folder, made when the first name is added. */
static int ensure_tmp(struct outset *os, char *err, size_t errlen)
{
    if (os->tmp[0])
        return 0;
    snprintf(os->tmp, sizeof os->tmp, "%s/" PRV_TMP_PREFIX "%ld.XXXXXX", os->dir,
             (long)getpid());
    if (mkdtemp(os->tmp))
        return 0;
    int e = errno;
    os->tmp[0] = '\0';
    return keep(os, err, errlen, "%s: cannot create a temporary folder: %s", os->dir,
                strerror(e));
}

/* The record of NAME, its target checked and its temporary's folder made;
 * NULL with the error kept. */
static struct outset_file *add_file(struct outset *os, const char *name, char *err,
                                    size_t errlen)
{
    if (!os->is_open) {
        err_set(err, errlen, "%s", os->error[0] ? os->error : "output set not open");
        return NULL;
    }
    if (!name_ok(name)) {
        keep(os, err, errlen, "'%.200s': not a file name inside %s", name, os->dir);
        return NULL;
    }
    for (size_t i = 0; i < os->n; i++)
        if (!strcmp(os->files[i]->name, name)) {
            keep(os, err, errlen, "%s/%s: written twice", os->dir, name);
            return NULL;
        }
    struct outset_file *f = calloc(1, sizeof *f);
    if (f) {
        f->ws.fd = -1;
        f->name = strdup(name);
        f->target = join(os->dir, name);
    }
    if (!f || !f->name || !f->target || append(os, f) != 0) {
        file_free(f);
        keep(os, err, errlen, "out of memory");
        return NULL;
    }
    char msg[sizeof os->error];
    if (check_target(os, f, msg, sizeof msg) != 0) {
        keep(os, err, errlen, "%s", msg);
        return NULL;
    }
    if (ensure_tmp(os, err, errlen) != 0)
        return NULL;
    f->tmp_path = join(os->tmp, name);
    if (!f->tmp_path) {
        keep(os, err, errlen, "out of memory");
        return NULL;
    }
    const char *slash = strrchr(f->tmp_path, '/');
    if (slash > f->tmp_path + strlen(os->tmp)) {
        char sub[2 * OUTSET_PATH_MAX];
        snprintf(sub, sizeof sub, "%.*s", (int)(slash - f->tmp_path), f->tmp_path);
        if (atomic_mkdirs(sub) != 0) {
            keep(os, err, errlen, "%s: cannot create: %s", sub, strerror(errno));
            return NULL;
        }
    }
    return f;
}

FILE *outset_fopen(struct outset *os, const char *name, char *err, size_t errlen)
{
    struct outset_file *f = add_file(os, name, err, errlen);
    if (!f)
        return NULL;
    if (wstream_open(&f->ws, f->tmp_path) != 0) {
        keep(os, err, errlen, "%s: cannot create: %s", f->target, strerror(errno));
        return NULL;
    }
    return f->ws.fp;
}

const char *outset_tmp_path(struct outset *os, const char *name, char *err, size_t errlen)
{
    struct outset_file *f = add_file(os, name, err, errlen);
    return f ? f->tmp_path : NULL;
}

/* ---- Commit and abort ------------------------------------------------------------ */

/* Every stream flushed and closed, every path-written file present. */
static int close_files(struct outset *os, char *err, size_t errlen)
{
    if (os->error[0] || !os->is_open)
        return err_set(err, errlen, "%s", os->error[0] ? os->error : "output set not open");
    for (size_t i = 0; i < os->n; i++) {
        struct outset_file *f = os->files[i];
        struct stat st;
        /* a stream of outset_fopen's; one never opened closes as a no-op */
        if (wstream_close(&f->ws) != 0)
            return keep(os, err, errlen, "%s: cannot write: %s", f->target, strerror(errno));
        if (lstat(f->tmp_path, &st) != 0)
            f->absent = 1;
        else if (!S_ISREG(st.st_mode))
            return keep(os, err, errlen, "%s: was not written as a file", f->target);
    }
    return 0;
}

static int check_targets(struct outset *os, char *err, size_t errlen)
{
    for (size_t i = 0; i < os->n; i++)
        if (!os->files[i]->absent && check_target(os, os->files[i], err, errlen) != 0)
            return -1;
    return 0;
}

static int move_files(struct outset *os, char *err, size_t errlen)
{
    for (size_t i = 0; i < os->n; i++) {
        struct outset_file *f = os->files[i];
        if (f->absent)
            continue;
        const char *slash = strrchr(f->target, '/');
        if (strchr(f->name, '/')) {
            char sub[2 * OUTSET_PATH_MAX];
            snprintf(sub, sizeof sub, "%.*s", (int)(slash - f->target), f->target);
            if (atomic_mkdirs(sub) != 0)
                return err_set(err, errlen, "%s: cannot create: %s", sub, strerror(errno));
        }
        if (rename(f->tmp_path, f->target) != 0)
            return err_set(err, errlen, "%s: cannot move into place: %s", f->target,
                           strerror(errno));
    }
    return 0;
}

/* The folders outset_open() made, deepest first, as far as they are empty. */
static void unmake_dirs(struct outset *os)
{
    if (!os->made[0])
        return;
    char path[OUTSET_PATH_MAX];
    snprintf(path, sizeof path, "%s", os->dir);
    while (rmdir(path) == 0 && strcmp(path, os->made) != 0) {
        char *slash = strrchr(path, '/');
        if (!slash || slash == path)
            return;
        *slash = '\0';
    }
}

/* Frees the set and removes its temporary folder; moved says whether
 * anything reached DIR. */
static void finish(struct outset *os, int moved)
{
    for (size_t i = 0; i < os->n; i++)
        file_free(os->files[i]);
    free(os->files);
    if (os->tmp[0])
        remove_tree(os->tmp);
    if (os->is_open && !moved)
        unmake_dirs(os);
    os->files = NULL;
    os->n = os->cap = 0;
    os->tmp[0] = '\0';
    os->is_open = 0;
}

static int anything_moved(const struct outset *os)
{
    for (size_t i = 0; i < os->n; i++)
        if (!os->files[i]->absent)
            return 1;
    return 0;
}

int outset_commit_all(struct outset *const sets[], size_t n, char *err, size_t errlen)
{
    int rc = prv_interrupted() ? err_set(err, errlen, "interrupted") : 0;
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = close_files(sets[i], err, errlen);
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = check_targets(sets[i], err, errlen);
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = move_files(sets[i], err, errlen);
    for (size_t i = 0; i < n; i++)
        finish(sets[i], rc == 0 && anything_moved(sets[i]));
    return rc;
}

int outset_commit(struct outset *os, char *err, size_t errlen)
{
    return outset_commit_all(&os, 1, err, errlen);
}

void outset_abort(struct outset *os)
{
    finish(os, 0);
}

int outset_split(const char *path, char *dir, size_t dirlen, const char **name, char *err,
                 size_t errlen)
{
    const char *slash = strrchr(path, '/');
    *name = slash ? slash + 1 : path;
    if (!**name)
        return err_set(err, errlen, "%s: names a folder, not a file", path);
    int n = !slash ? snprintf(dir, dirlen, ".")
          : slash == path ? snprintf(dir, dirlen, "/")
                          : snprintf(dir, dirlen, "%.*s", (int)(slash - path), path);
    if (n < 0 || (size_t)n >= dirlen)
        return err_set(err, errlen, "%.200s...: path too long", path);
    return 0;
}
