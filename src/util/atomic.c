/* atomic.c — a temporary file beside the target, then rename. */
#include "util/atomic.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.h"
#include "util/file_kind.h"

int atomic_check_target(const char *path, char *err, size_t errlen)
{
    struct stat st;
    if (lstat(path, &st) != 0) {
        if (errno == ENOENT)
            return 0;
        int e = errno;
        err_set(err, errlen, "%s: %s", path, strerror(e));
        errno = e;
        return -1;
    }
    if (S_ISREG(st.st_mode))
        return 0;
    err_set(err, errlen, "%s: not a regular file (%s)", path, file_kind(st.st_mode));
    errno = S_ISDIR(st.st_mode) ? EISDIR : EEXIST;
    return -1;
}

/* -1 with errno kept and "PATH: why" in af->error. */
static int fail(struct atomic_file *af, const char *what)
{
    int e = errno;
    snprintf(af->error, sizeof af->error, "%s: %s%s", af->path, what, strerror(e));
    errno = e;
    return -1;
}

int atomic_open(struct atomic_file *af, const char *path)
{
    memset(af, 0, sizeof *af);
    af->ws.fd = -1;
    if (strlen(path) >= sizeof af->path) {
        errno = ENAMETOOLONG;
        snprintf(af->error, sizeof af->error, "%.200s...: %s", path, strerror(errno));
        return -1;
    }
    strcpy(af->path, path);
    if (atomic_check_target(path, af->error, sizeof af->error) != 0)
        return -1;
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path + 1) : 0;
    snprintf(af->tmp_path, sizeof af->tmp_path, "%.*s" PRV_TMP_PREFIX "%ld.%s", dir_len, path,
             (long)getpid(), path + dir_len);
    if (wstream_open(&af->ws, af->tmp_path) != 0)
        return fail(af, "cannot create: ");
    af->fp = af->ws.fp;
    return 0;
}

int atomic_commit(struct atomic_file *af)
{
    af->fp = NULL;
    int rc = wstream_close(&af->ws);
    if (rc != 0)
        fail(af, "cannot write: ");
    else if (atomic_check_target(af->path, af->error, sizeof af->error) != 0)
        rc = -1;
    else if (rename(af->tmp_path, af->path) != 0)
        rc = fail(af, "cannot rename into place: ");
    if (rc != 0) {
        int e = errno;
        remove(af->tmp_path);
        errno = e;
    }
    return rc;
}

void atomic_abort(struct atomic_file *af)
{
    int e = errno;
    af->fp = NULL;
    wstream_close(&af->ws);
    if (af->tmp_path[0])
        remove(af->tmp_path);
    errno = e;
}

int atomic_mkdirs_first(const char *dir, char *first_made, size_t len)
{
    char path[ATOMIC_PATH_MAX];
    if (first_made && len)
        first_made[0] = '\0';
    if (strlen(dir) >= sizeof path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(path, dir);
    for (char *p = path + 1; ; p++) {
        if (*p != '/' && *p != '\0')
            continue;
        char c = *p;
        *p = '\0';
        if (mkdir(path, 0777) == 0) {
            if (first_made && len && !first_made[0])
                snprintf(first_made, len, "%s", path);
        } else if (errno != EEXIST) {
            return -1;
        }
        *p = c;
        if (c == '\0')
            break;
    }
    struct stat st;
    if (stat(dir, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

int atomic_mkdirs(const char *dir)
{
    return atomic_mkdirs_first(dir, NULL, 0);
}
