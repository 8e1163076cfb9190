/* buf.c — growing text buffer, HTML escaping, base64, whole-file reads. */
#include "report/buf.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "util/error.h"
#include "util/file_kind.h"

void report_buf_init(struct report_buf *b)
{
    memset(b, 0, sizeof *b);
}

void report_buf_free(struct report_buf *b)
{
    free(b->s);
    report_buf_init(b);
}

static int reserve(struct report_buf *b, size_t extra)
{
    if (b->failed)
        return -1;
    if (b->len + extra + 1 <= b->cap)
        return 0;
    size_t cap = b->cap ? b->cap : 256;
    while (cap < b->len + extra + 1)
        cap *= 2;
    char *s = realloc(b->s, cap);
    if (!s) {
        b->failed = 1;
        return -1;
    }
    b->s = s;
    b->cap = cap;
    return 0;
}

void report_buf_addn(struct report_buf *b, const char *text, size_t n)
{
    if (reserve(b, n) != 0)
        return;
    memcpy(b->s + b->len, text, n);
    b->len += n;
    b->s[b->len] = '\0';
}

void report_buf_add(struct report_buf *b, const char *text)
{
    report_buf_addn(b, text, strlen(text));
}

void report_buf_printf(struct report_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0 || reserve(b, (size_t)n) != 0)
        return;
    va_start(ap, fmt);
    vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void report_buf_html(struct report_buf *b, const char *text)
{
    const char *run = text;
    for (const char *p = text; *p; p++) {
        const char *rep = NULL;
        switch (*p) {
        case '&': rep = "&amp;"; break;
        case '<': rep = "&lt;"; break;
        case '>': rep = "&gt;"; break;
        case '"': rep = "&quot;"; break;
        default: break;
        }
        if (rep) {
            report_buf_addn(b, run, (size_t)(p - run));
            report_buf_add(b, rep);
            run = p + 1;
        }
    }
    report_buf_add(b, run);
}

void report_buf_base64(struct report_buf *b, const unsigned char *data, size_t n)
{
    static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    if (reserve(b, (n + 2) / 3 * 4) != 0)
        return;
    char *out = b->s + b->len;
    size_t i = 0, o = 0;
    for (; i + 2 < n; i += 3) {
        unsigned v = (unsigned)data[i] << 16 | (unsigned)data[i + 1] << 8 | data[i + 2];
        out[o++] = alphabet[v >> 18 & 63];
        out[o++] = alphabet[v >> 12 & 63];
        out[o++] = alphabet[v >> 6 & 63];
        out[o++] = alphabet[v & 63];
    }
    if (i < n) {
        unsigned v = (unsigned)data[i] << 16 | (i + 1 < n ? (unsigned)data[i + 1] << 8 : 0u);
        out[o++] = alphabet[v >> 18 & 63];
        out[o++] = alphabet[v >> 12 & 63];
        out[o++] = i + 1 < n ? alphabet[v >> 6 & 63] : '=';
        out[o++] = '=';
    }
    b->len += o;
    b->s[b->len] = '\0';
}

char *report_buf_take(struct report_buf *b)
{
    char *s = b->s;
    if (!s && !b->failed)
        s = calloc(1, 1);
    if (b->failed) {
        free(s);
        s = NULL;
    }
    report_buf_init(b);
    return s;
}

/* Only a regular file: a device (/dev/zero) would be read for ever, a FIFO
 * wait for a writer, a folder fail as an I/O error. */
char *report_read_file(const char *path, size_t *len, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "rb");
    struct stat st;
    if (!fp || fstat(fileno(fp), &st) != 0) {
        err_set(err, errlen, "%s: %s", path, strerror(errno));
        if (fp)
            fclose(fp);
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        err_set(err, errlen, "%s: not a regular file (%s)", path, file_kind(st.st_mode));
        fclose(fp);
        return NULL;
    }
    struct report_buf b;
    report_buf_init(&b);
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, fp)) > 0)
        report_buf_addn(&b, chunk, n);
    int bad = ferror(fp);
    fclose(fp);
    if (bad || b.failed) {
        err_set(err, errlen, "%s: %s", path, bad ? strerror(EIO) : "out of memory");
        report_buf_free(&b);
        return NULL;
    }
    if (len)
        *len = b.len;
    return report_buf_take(&b);
}
