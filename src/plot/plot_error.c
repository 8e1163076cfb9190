/* plot_error.c — the error convention of plot_error.h. */
#include "plot/plot_error.h"

#include <stdarg.h>
#include <stdio.h>

int plot_error(char *err, size_t errlen, const char *fmt, ...)
{
    if (err && errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return -1;
}
