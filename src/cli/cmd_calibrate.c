/* cmd_calibrate.c — `prv calibrate FILE`: fit the A parameters to the
 * paper's stated numbers and write the calibration record. The record's
 * output set is opened before the minimisation: a record that cannot be
 * written fails at once, and Ctrl-C leaves nothing behind. Exit codes
 * (util/exitcode.h): 1 bad input, 2 the fit failed or a run fails with the
 * calibrated values, 4 the record could not be written; help: commands.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/calibrate.h"
#include "cli/commands.h"
#include "io/calibration_file.h"
#include "util/outset.h"

static void print_values(const struct calibration *cal, const char *record)
{
    printf("calibrated values (put them in the valve file, and list them in "
           "[valve] calibrated):\n");
    for (int k = 0; k < cal->n_params; k++)
        printf("  %s = %.4g %s\n", cal->params[k].def->name,
               param_display(cal->params[k].def, cal->params[k].best),
               cal->params[k].def->unit ? cal->params[k].def->unit : "");
    printf("record: %s\n", record);
}

/* The minimisation and the record into fp; 0, or an exit code with err. */
static int fit(struct calibration *cal, FILE *fp, char *err, size_t errlen)
{
    printf("calibrating %d parameters against %d targets over %d runs\n", cal->n_params,
           cal->n_targets, cal->n_runs);
    double objective;
    int evals = cal_minimise(cal, stdout, &objective, err, errlen);
    if (evals < 0)
        return PRV_EXIT_SOLVER;
    /* a run fails with the calibrated values, or interrupted (main.c then
     * gives the signal's code) */
    if (cal_write_record(cal, objective, evals, fp, err, errlen) != 0)
        return PRV_EXIT_SOLVER;
    return PRV_EXIT_OK;
}

static int calibrate(struct calibration *cal, char *err, size_t errlen)
{
    char record[CAL_PATH_MAX], dir[CAL_PATH_MAX];
    const char *name;
    struct outset set;
    calibration_file_record_path(cal, record, sizeof record);
    if (outset_split(record, dir, sizeof dir, &name, err, errlen) != 0 ||
        outset_open(&set, dir, err, errlen) != 0)
        return PRV_EXIT_IO;
    FILE *fp = outset_fopen(&set, name, err, errlen);
    int rc = fp ? fit(cal, fp, err, errlen) : PRV_EXIT_IO;
    if (rc != PRV_EXIT_OK) {
        outset_abort(&set);
        return rc;
    }
    if (outset_commit(&set, err, errlen) != 0)
        return PRV_EXIT_IO;
    print_values(cal, record);
    return PRV_EXIT_OK;
}

int cmd_calibrate(int argc, char **argv)
{
    if (argc < 2)
        return cli_usage_error("calibrate", "no calibration file given");
    if (argc > 2)
        return cli_usage_error("calibrate", "unexpected argument '%s'", argv[2]);
    struct calibration *cal = malloc(sizeof *cal);
    char err[1024];
    if (!cal) {
        fprintf(stderr, "prv: out of memory\n");
        return PRV_EXIT_IO;
    }
    if (calibration_file_load(argv[1], cal, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", err);
        free(cal);
        return PRV_EXIT_USAGE;
    }
    int rc = calibrate(cal, err, sizeof err);
    if (rc != PRV_EXIT_OK)
        fprintf(stderr, "prv: %s\n", err);
    calibration_file_free(cal);
    free(cal);
    return rc;
}
