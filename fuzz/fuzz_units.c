/* fuzz_units.c — values with units (model/units.h).
 *
 * The input, as one value's text, is parsed for every kind of quantity
 * (units_parse), as a whole number in a few ranges (units_parse_count) and
 * as a unit's symbol (units_factor). Beyond not crashing, the contracts of
 * units.h are checked, and a breach aborts (a finding): a value accepted is
 * finite, a count accepted lies in its range, a refusal says why. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"
#include "model/units.h"

static void parse_every_kind(const char *text)
{
    for (int k = UK_NONE; k <= UK_PRESSURE_LIST; k++) {
        double si = NAN;
        char err[512] = "";
        if (units_parse(text, (enum unit_kind)k, &si, err, sizeof err) == 0) {
            if (!isfinite(si))
                fuzz_finding("fuzz_units: a value that is not finite was accepted for '%s'",
                             text);
        } else if (!err[0]) {
            fuzz_finding("fuzz_units: a refusal without a message for '%s'", text);
        }
        double f = units_factor((enum unit_kind)k, text);
        if (!(f >= 0) || !isfinite(f))
            fuzz_finding("fuzz_units: a unit factor that is not finite and >= 0 for '%s'", text);
    }
}

static void parse_counts(const char *text)
{
    static const long ranges[][2] = {{0, 10}, {1, 1000000}, {-5, 5}, {LONG_MIN, LONG_MAX}};
    for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
        long count = 0;
        char err[512] = "";
        if (units_parse_count(text, ranges[i][0], ranges[i][1], &count, err, sizeof err) == 0) {
            if (count < ranges[i][0] || count > ranges[i][1])
                fuzz_finding("fuzz_units: a count out of its range was accepted for '%s'", text);
        } else if (!err[0]) {
            fuzz_finding("fuzz_units: a refusal without a message for '%s'", text);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    parse_every_kind(text);
    parse_counts(text);
    free(text);
    return 0;
}
