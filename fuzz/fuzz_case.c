/* fuzz_case.c — case, valve and flow table files (io/ini_doc.h, io/case.h,
 * io/flow_table.h).
 *
 * The input is read five ways: as an INI document (ini_doc_read); as a case
 * file, TMP/cases/fuzz.ini (case_load); as a valve file,
 * TMP/cases/valves/fuzz.ini (case_load_valve); as the valve of a fixed case
 * file that names it (TMP/cases/fuzz-case.ini); and as the flow table CSV,
 * TMP/cases/fuzz-flow.csv, of another (TMP/cases/fuzz-table.ini). What a
 * load gives is checked against io/case.h's contract (fuzz_check_case) and
 * read back as the commands read it: every sweep member's name, every
 * parameter's value, range and origin. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "io/case.h"
#include "io/ini_doc.h"
#include "model/params.h"

static const char valve_case[] =
    "[case]\nvalve = valves/fuzz.ini\nrun = transient\n[solver]\nt_end = 50 ms\n";
static const char table_case[] =
    "[case]\nvalve = valves/paper.ini\nrun = transient\n[setting]\np_set = 100 bar\n"
    "[input]\nprofile = table\ntable_file = fuzz-flow.csv\n[solver]\nt_end = 10 s\n"
    "dt_out = 1 ms\n";

/* What prv run, prv params and the report ask of a loaded case. */
static void read_back(const struct case_def *cd)
{
    fuzz_check_case(cd);
    char text[CASE_PATH_MAX + 64];
    for (int i = 0; i < cd->sweep.n; i++)
        case_member_name(cd, i, text, sizeof text);
    size_t n;
    const struct param_def *t = param_table(&n);
    for (size_t i = 0; i < n; i++) {
        param_format_value(&cd->params, &t[i], text, sizeof text);
        param_format_range(&t[i], text, sizeof text);
        case_param_where(cd, &t[i], text, sizeof text);
    }
}

static void load(const char *path, int valve)
{
    struct case_def *cd = malloc(sizeof *cd);
    char err[2048];
    if (cd && (valve ? case_load_valve(path, cd, err, sizeof err)
                     : case_load(path, NULL, 0, cd, err, sizeof err)) == 0) {
        read_back(cd);
        case_free(cd);
    }
    free(cd);
}

static void read_doc(const char *path)
{
    struct ini_doc doc;
    char err[2048];
    if (ini_doc_read(&doc, path, err, sizeof err) == 0)
        for (size_t i = 0; i < doc.n; i++)
            ini_doc_find(&doc, doc.entries[i].section, doc.entries[i].key);
    ini_doc_free(&doc);
}

/* TMP/REL, written with TEXT when it is not there yet. */
static void fixed_file(char *path, const char *rel, const char *text)
{
    fuzz_tmp_path(path, rel);
    if (access(path, F_OK) != 0)
        fuzz_write(path, (const uint8_t *)text, strlen(text));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char case_path[FUZZ_PATH_MAX], valve_path[FUZZ_PATH_MAX], csv_path[FUZZ_PATH_MAX];
    char valve_case_path[FUZZ_PATH_MAX], table_case_path[FUZZ_PATH_MAX];
    fixed_file(valve_case_path, "cases/fuzz-case.ini", valve_case);
    fixed_file(table_case_path, "cases/fuzz-table.ini", table_case);
    fuzz_tmp_path(case_path, "cases/fuzz.ini");
    fuzz_tmp_path(valve_path, "cases/valves/fuzz.ini");
    fuzz_tmp_path(csv_path, "cases/fuzz-flow.csv");
    fuzz_write(case_path, data, size);
    fuzz_write(valve_path, data, size);
    fuzz_write(csv_path, data, size);
    read_doc(case_path);
    load(case_path, 0);
    load(valve_path, 1);
    load(valve_case_path, 0);
    load(table_case_path, 0);
    return 0;
}
