/* format.c — units, formats and headers of measures. */
#include "report/format.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/measures.h"

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && !strcmp(s + n - m, suffix);
}

/* A measure's unit is the measure table's (analysis/measures.h); other keys
 * (a static case's, the solver's) say theirs in their suffix. */
const char *report_key_unit(const char *key)
{
    const struct measure_def *d = measure_find(key);
    if (d)
        return measure_unit(d);
    if (ends_with(key, "_bar"))
        return "bar";
    if (ends_with(key, "_ms"))
        return "ms";
    if (ends_with(key, "_mm"))
        return "mm";
    if (ends_with(key, "_pct"))
        return "%";
    if (ends_with(key, "_lpm"))
        return "L/min";
    return "";
}

const char *report_key_format(const char *key)
{
    const char *unit = report_key_unit(key);
    if (!strcmp(unit, "bar"))
        return "%.2f";
    if (!strcmp(unit, "ms") || !strcmp(unit, "%"))
        return "%.1f";
    if (!strcmp(unit, "mm"))
        return "%.3f";
    if (!strcmp(unit, "L/min"))
        return "%.2f";
    if (!strcmp(unit, "Hz"))
        return "%.1f";
    return "%.4g";
}

int report_format_ok(const char *fmt)
{
    const char *p = fmt;
    if (*p++ != '%')
        return 0;
    while (*p && strchr("-+ 0#", *p))
        p++;
    for (int i = 0; i < 2 && isdigit((unsigned char)*p); i++)
        p++;
    if (*p == '.') {
        p++;
        for (int i = 0; i < 2 && isdigit((unsigned char)*p); i++)
            p++;
    }
    return *p && strchr("feEgGdi", *p) && p[1] == '\0';
}

void report_format_value(double v, const char *fmt, char *out, size_t outlen)
{
    if (!fmt)
        fmt = "%.4g";
    if (isnan(v) || !report_format_ok(fmt)) {
        snprintf(out, outlen, "%s", REPORT_NA);
        return;
    }
    char conv = fmt[strlen(fmt) - 1];
    /* fmt is checked above: one conversion of the type passed. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
    if (conv == 'd' || conv == 'i')
        snprintf(out, outlen, fmt, (int)lround(v));
    else
        snprintf(out, outlen, fmt, v);
#pragma GCC diagnostic pop
    /* No "-0.0": a rounded negative zero reads as a sign error. */
    if (out[0] == '-' && strspn(out + 1, "0.") == strlen(out + 1))
        memmove(out, out + 1, strlen(out));
}

void report_format_display(double v, const char *fmt, char *out, size_t outlen)
{
    report_format_value(v, fmt, out, outlen);
    size_t n = strlen(out);
    if (out[0] == '-' && n + 2 < outlen) {
        memmove(out + 3, out + 1, n); /* the digits and the terminator */
        memcpy(out, "\xe2\x88\x92", 3); /* U+2212 MINUS SIGN, as the figures' ticks */
    }
}

void report_key_header(const char *key, char *out, size_t outlen)
{
    const struct measure_def *d = measure_find(key);
    const char *unit = report_key_unit(key);
    if (d) {
        snprintf(out, outlen, "<span title=\"%s\">%s</span>%s%s%s", d->desc, d->symbol,
                 unit[0] ? " <span class=\"unit\">[" : "", unit, unit[0] ? "]</span>" : "");
        return;
    }
    /* Otherwise the key without its unit suffix, '_' and '.' read as blanks. */
    char stem[128];
    size_t n = 0, cut = strlen(key);
    const char *under = strrchr(key, '_');
    if (unit[0] && under)
        cut = (size_t)(under - key);
    for (size_t i = 0; i < cut && n + 1 < sizeof stem; i++)
        stem[n++] = (key[i] == '_' || key[i] == '.') ? ' ' : key[i];
    stem[n] = '\0';
    if (unit[0])
        snprintf(out, outlen, "%s <span class=\"unit\">[%s]</span>", stem, unit);
    else
        snprintf(out, outlen, "%s", stem);
}
