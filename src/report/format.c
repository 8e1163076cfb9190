/* format.c — units, formats and headers of measures. */
#include "report/format.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

struct known_key {
    const char *key;
    const char *label; /* HTML */
};

static const struct known_key known[] = {
    {"pressure_increment_bar", "pressure increment P<sub>o</sub>"},
    {"p_settled_bar", "settled p<sub>1</sub>"},
    {"p_peak_bar", "peak p<sub>1</sub>"},
    {"overshoot_bar", "overshoot P<sub>1</sub>"},
    {"overshoot_pct", "overshoot P<sub>1</sub>/P<sub>o</sub>"},
    {"t_peak_ms", "peak rising time T<sub>1</sub>"},
    {"period_ms", "period T<sub>d</sub>"},
    {"amplitude_ratio", "amplitude ratio r<sub>d</sub> = a<sub>2</sub>/a<sub>1</sub>"},
    {"zeta", "damping ratio &zeta;"},
    {"t_settle_ms", "settling time"},
    {"p_crack_pilot_bar", "p<sub>1</sub> at pilot cracking"},
    {"p_crack_main_bar", "p<sub>1</sub> at main opening"},
    {"y_settled_mm", "settled main opening y"},
    {"x_settled_mm", "settled pilot opening x"},
    {"x0_mm", "pilot precompression x<sub>0</sub>"},
    {"override_bar", "pressure override"},
    {"p_rated_bar", "p<sub>1</sub> at rated flow"},
    {"ripple_late_bar", "largest |p<sub>1</sub> &minus; settled| after 0.2 s"},
    {"main_opening_bar", "&Delta;p across the main poppet at opening"},
    {"Q_crack_main_lpm", "Q<sub>1</sub> at main opening"},
    {"Q_rated_lpm", "rated flow"},
    {"ramp_deviation_bar", "slow ramp against the static curve, largest |&Delta;p<sub>1</sub>|"},
};

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && !strcmp(s + n - m, suffix);
}

const char *report_key_unit(const char *key)
{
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

void report_key_header(const char *key, char *out, size_t outlen)
{
    const char *label = NULL;
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (!strcmp(known[i].key, key))
            label = known[i].label;
    char stem[128];
    if (!label) {
        /* The key without its unit suffix, '_' and '.' read as blanks. */
        size_t n = 0, cut = strlen(key);
        const char *under = strrchr(key, '_');
        if (report_key_unit(key)[0] && under)
            cut = (size_t)(under - key);
        for (size_t i = 0; i < cut && n + 1 < sizeof stem; i++)
            stem[n++] = (key[i] == '_' || key[i] == '.') ? ' ' : key[i];
        stem[n] = '\0';
        label = stem;
    }
    const char *unit = report_key_unit(key);
    if (unit[0])
        snprintf(out, outlen, "%s <span class=\"unit\">[%s]</span>", label, unit);
    else
        snprintf(out, outlen, "%s", label);
}
