/* figdiff_util.h — what the figdiff modules share among themselves (paths,
 * whole files, growing arrays, numbers, messages). figdiff.h is the contract
 * for everyone else; nothing outside src/render/figdiff*.c includes this. */
#ifndef PRV_FIGDIFF_UTIL_H
#define PRV_FIGDIFF_UTIL_H

#include <stddef.h>

#include "figdiff/figdiff.h"

#define FIGDIFF_PATH_MAX 4096

/* opt itself, or the defaults, set in *defaults, when opt is NULL. */
const struct figdiff_options *figdiff_options_or(const struct figdiff_options *opt,
                                                 struct figdiff_options *defaults);

/* DIR/NAME with one slash between. Returns 0, or -1 when it does not fit. */
int figdiff_join_path(char *buf, size_t size, const char *dir, const char *name);

/* Creates the folder that will hold path. Returns 0 or -1. */
int figdiff_mkdirs_for(const char *path);

/* The whole file in *buf (NUL after its len bytes; the caller frees).
 * Returns 0, or -1 with errno set. */
int figdiff_read_all(const char *path, char **buf, size_t *len);

/* Makes the array *p, of *cap elements of elem bytes, hold need elements.
 * Returns 0, or -1 (the array untouched). */
int figdiff_grow(void **p, size_t *cap, size_t need, size_t elem);

/* 1 when s is one number, spaces around allowed; the number in *v. */
int figdiff_parse_number(const char *s, double *v);

/* printf at the end of the NUL-terminated buf of size bytes, cut to fit. */
void figdiff_appendf(char *buf, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
