/* plot_error.h — the error convention of plot.h and figures.h: a message
 * into (err, errlen), and -1 for the caller to return. */
#ifndef PRV_PLOT_ERROR_H
#define PRV_PLOT_ERROR_H

#include <stddef.h>

/* Formats the message into err (err may be NULL or errlen 0: nothing is
 * written). Always returns -1. */
int plot_error(char *err, size_t errlen, const char *fmt, ...);

#endif
