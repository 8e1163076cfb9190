/* buf.h — a growing text buffer for building the report.
 *
 * Every append keeps the text NUL-terminated. An allocation failure is
 * remembered (failed = 1) and later appends do nothing, so callers check
 * once at the end. report_buf_html() appends text escaped for HTML content
 * and attribute values; report_buf_base64() appends bytes as base64. */
#ifndef PRV_REPORT_BUF_H
#define PRV_REPORT_BUF_H

#include <stddef.h>

struct report_buf {
    char *s;
    size_t len, cap;
    int failed;
};

void report_buf_init(struct report_buf *b);
void report_buf_free(struct report_buf *b);
void report_buf_add(struct report_buf *b, const char *text);
void report_buf_addn(struct report_buf *b, const char *text, size_t n);
void report_buf_printf(struct report_buf *b, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
void report_buf_html(struct report_buf *b, const char *text);
void report_buf_base64(struct report_buf *b, const unsigned char *data, size_t n);
/* Takes the text out of the buffer (caller frees); the buffer is reset. */
char *report_buf_take(struct report_buf *b);

/* Reads a whole regular file into memory (NUL-terminated). Returns NULL
 * with "PATH: REASON" in err, or "PATH: not a regular file (a directory)". */
char *report_read_file(const char *path, size_t *len, char *err, size_t errlen);

#endif
