/* textfile.c — regular files only, lines of any length. */
#include "io/textfile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "util/error.h"
#include "util/file_kind.h"

static int not_regular(const char *path, mode_t mode, char *err, size_t errlen)
{
    return err_set(err, errlen, "%s: not a regular file (%s)", path, file_kind(mode));
}

int textfile_open(struct textfile *tf, const char *path, char *err, size_t errlen)
{
    memset(tf, 0, sizeof *tf);
    tf->path = path;
    if (!path[0])
        return err_set(err, errlen, "an empty file name");
    /* stat before fopen: opening a FIFO would wait for a writer. */
    struct stat st;
    if (stat(path, &st) != 0)
        return err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    if (!S_ISREG(st.st_mode))
        return not_regular(path, st.st_mode, err, errlen);
    tf->fp = fopen(path, "r");
    if (!tf->fp)
        return err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    /* The file may have been replaced between stat and fopen. */
    if (fstat(fileno(tf->fp), &st) != 0 || !S_ISREG(st.st_mode)) {
        textfile_close(tf);
        return not_regular(path, st.st_mode, err, errlen);
    }
    return 0;
}

/* A NUL or a control character other than tab: not a text file. */
static int check_text(const struct textfile *tf, const char *line, size_t len, char *err,
                      size_t errlen)
{
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)line[i];
        if (c == '\0')
            return err_set(err, errlen, "%s:%d: a NUL byte: not a text file", tf->path,
                           tf->line);
        if ((c < 0x20 && c != '\t') || c == 0x7f)
            return err_set(err, errlen, "%s:%d: control character 0x%02x: not a text file",
                           tf->path, tf->line, c);
    }
    return 0;
}

int textfile_next(struct textfile *tf, char **line, char *err, size_t errlen)
{
    errno = 0;
    ssize_t got = getline(&tf->buf, &tf->cap, tf->fp);
    if (got < 0) {
        if (ferror(tf->fp))
            return err_set(err, errlen, "%s: read error: %s", tf->path,
                           strerror(errno ? errno : EIO));
        return 0;
    }
    tf->line++;
    size_t len = (size_t)got;
    if (len && tf->buf[len - 1] == '\n')
        len--;
    if (len && tf->buf[len - 1] == '\r')
        len--;
    tf->buf[len] = '\0';
    if (check_text(tf, tf->buf, len, err, errlen) != 0)
        return -1;
    /* A UTF-8 byte order mark (some editors on Windows start a file with
     * one) is no part of the first line: every reader then sees its text. */
    int bom = tf->line == 1 && !strncmp(tf->buf, "\xEF\xBB\xBF", 3);
    *line = tf->buf + (bom ? 3 : 0);
    return 1;
}

void textfile_close(struct textfile *tf)
{
    if (tf->fp)
        fclose(tf->fp);
    free(tf->buf);
    tf->fp = NULL;
    tf->buf = NULL;
    tf->cap = 0;
}
