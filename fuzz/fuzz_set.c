/* fuzz_set.c — --set KEY=VALUE overrides (io/case.h).
 *
 * The input's first line names the file the overrides apply to, one of the
 * files below (anything else: the first); every further line is one
 * argument, "KEY=VALUE" or "SECTION.KEY=VALUE", as `prv run FILE --set ...`
 * passes them. A valve file is loaded with case_load_valve_sets, as `prv
 * datasheet` does, a case file with case_load; what loads is checked
 * against io/case.h's contract (fuzz_check_case). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "io/case.h"

#define MAX_SETS 64

/* A plain step, a sweep, a flow table, a static curve, a valve. */
static const char *const files[] = {
    "transient-100bar.ini", "clearance-100bar.ini", "table1-flow.ini",
    "static-100bar.ini",    "valves/paper.ini",
};

static const char *pick(const char *first)
{
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (!strcmp(first, files[i]))
            return files[i];
    return files[0];
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size), *lines[MAX_SETS + 1], rel[64], path[FUZZ_PATH_MAX];
    int n = fuzz_lines(text, lines, MAX_SETS + 1);
    const char *file = pick(lines[0]);
    snprintf(rel, sizeof rel, "cases/%s", file);
    fuzz_root_path(path, rel);
    const char *const *sets = (const char *const *)lines + 1;
    struct case_def *cd = malloc(sizeof *cd);
    char err[2048];
    int rc = -1;
    if (cd && !strncmp(file, "valves/", 7))
        rc = case_load_valve_sets(path, sets, n - 1, cd, err, sizeof err);
    else if (cd)
        rc = case_load(path, sets, n - 1, cd, err, sizeof err);
    if (rc == 0) {
        fuzz_check_case(cd);
        for (int i = 0; i < cd->sweep.n; i++)
            case_member_name(cd, i, err, sizeof err);
        case_free(cd);
    }
    free(cd);
    free(text);
    return 0;
}
