/* epoch.h — SOURCE_DATE_EPOCH as a number of seconds: the date `prv report`
 * and `prv datasheet` print instead of the clock's (reproducible-builds.org).
 *
 * The value is a non-negative integer in decimal digits only (no sign, no
 * blanks), at most EPOCH_LATEST, so that every date has a four-digit year.
 * Anything else is an error, the same for both commands. */
#ifndef PRV_EPOCH_H
#define PRV_EPOCH_H

#include <stddef.h>

#define EPOCH_LATEST 253402300799LL /* 9999-12-31T23:59:59Z */

/* TEXT (SOURCE_DATE_EPOCH's value, not empty) as seconds in *secs. Returns
 * 0, or -1 with "SOURCE_DATE_EPOCH='TEXT' is not a number of seconds". */
int epoch_parse(const char *text, long long *secs, char *err, size_t errlen);

#endif
