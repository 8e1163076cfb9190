/* format.h — how the report prints a measure.
 *
 * A measure's unit follows from its key's suffix: _bar → bar, _ms → ms,
 * _mm → mm, _pct → %, _lpm → L/min; anything else has none. A value is
 * printed with a printf format of one conversion (%f %e %g %d with flags,
 * width and precision, nothing else); %d rounds to the nearest integer. A
 * value that does not exist (null in the metrics, NaN here) prints as an em
 * dash. */
#ifndef PRV_REPORT_FORMAT_H
#define PRV_REPORT_FORMAT_H

#include <stddef.h>

#define REPORT_NA "\xE2\x80\x94" /* — */

/* 1 when FMT is one allowed conversion. */
int report_format_ok(const char *fmt);

/* V printed with FMT (NULL: the key's default), or REPORT_NA for NaN. */
void report_format_value(double v, const char *fmt, char *out, size_t outlen);
/* The same for a reader (prose and tables of the report): a negative value
 * with the minus sign U+2212, not a hyphen. report_format_value's plain
 * ASCII stays for data files (claims.csv). */
void report_format_display(double v, const char *fmt, char *out, size_t outlen);

/* "bar", "ms", "mm", "%", "L/min" or "". */
const char *report_key_unit(const char *key);

/* The default format of a key: %.2f bar, %.1f ms, %.3f mm, %.1f %,
 * %.2f L/min, else %.4g. */
const char *report_key_format(const char *key);

/* A column header for KEY, as HTML: a name (from a list of the known
 * measures, else the key) and its unit. */
void report_key_header(const char *key, char *out, size_t outlen);

#endif
