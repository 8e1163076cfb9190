/* epoch.c — SOURCE_DATE_EPOCH read (epoch.h). */
#include "util/epoch.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>

#include "util/error.h"

int epoch_parse(const char *text, long long *secs, char *err, size_t errlen)
{
    int digits = text[0] != '\0';
    for (const char *p = text; *p; p++)
        digits &= isdigit((unsigned char)*p) != 0;
    errno = 0;
    *secs = digits ? strtoll(text, NULL, 10) : -1;
    if (!digits || errno != 0 || *secs > EPOCH_LATEST)
        return err_set(err, errlen, "SOURCE_DATE_EPOCH='%s' is not a number of seconds", text);
    return 0;
}
