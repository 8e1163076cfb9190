/* fuzz_calibrate.c — calibration files (io/calibration_file.h).
 *
 * The input is written as TMP/cases/valves/fuzz.calibrate.ini, where
 * cases/valves/paper.calibrate.ini stands in cases/, so that its base case
 * (base = ../transient-100bar.ini) is the repository's case and its runs
 * load. A file that loads has every run's parameters checked (fuzz.h),
 * and is then judged as `prv calibrate` judges a run of the model, on
 * made-up measures (fuzz_metrics): the objective of every target, each
 * parameter's bound hit, the record's path. Nothing is run. */
#include <stdlib.h>

#include "fuzz.h"
#include "io/calibration_file.h"

static void judge(const struct calibration *cal)
{
    for (int i = 0; i < cal->n_runs; i++)
        fuzz_check_params(cal->path, &cal->runs[i].params);
    struct cal_measures m[CAL_MAX_RUNS];
    int met[CAL_MAX_TARGETS];
    for (int i = 0; i < CAL_MAX_RUNS; i++) {
        m[i].ok = i % 3 != 2; /* a failed run now and then */
        fuzz_metrics(&m[i].m, 1.0 + 0.1 * i);
    }
    cal_objective(cal, m, met);
    for (int i = 0; i < cal->n_params; i++)
        cal_bound_hit(&cal->params[i]);
    char record[CAL_PATH_MAX * 2];
    calibration_file_record_path(cal, record, sizeof record);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[FUZZ_PATH_MAX], err[2048];
    fuzz_tmp_path(path, "cases/valves/fuzz.calibrate.ini");
    fuzz_write(path, data, size);
    struct calibration *cal = malloc(sizeof *cal);
    if (cal && calibration_file_load(path, cal, err, sizeof err) == 0) {
        judge(cal);
        calibration_file_free(cal);
    }
    free(cal);
    return 0;
}
