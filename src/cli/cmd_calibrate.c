/* cmd_calibrate.c — `prv calibrate FILE`: fit the A parameters to the
 * paper's stated numbers and write the calibration record. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/calibrate.h"
#include "cli/commands.h"

int cmd_calibrate(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: prv calibrate FILE\n");
        return 1;
    }
    struct calibration *cal = malloc(sizeof *cal);
    char err[1024];
    if (!cal || cal_load(argv[1], cal, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", cal ? err : "out of memory");
        free(cal);
        return 1;
    }
    printf("calibrating %d parameters against %d targets over %d runs\n", cal->n_params,
           cal->n_targets, cal->n_runs);
    double objective;
    int evals = cal_minimise(cal, stdout, &objective, err, sizeof err);
    int rc = 0;
    if (evals < 0 || cal_write_record(cal, objective, evals, err, sizeof err) != 0) {
        fprintf(stderr, "prv: %s\n", err);
        rc = 2;
    } else {
        printf("calibrated values (put them in the valve file, and list them in "
               "[valve] calibrated):\n");
        for (int k = 0; k < cal->n_params; k++)
            printf("  %s = %.4g %s\n", cal->params[k].def->name,
                   param_display(cal->params[k].def, cal->params[k].best),
                   cal->params[k].def->unit ? cal->params[k].def->unit : "");
        printf("record: %s\n", cal->record_path);
    }
    cal_free(cal);
    free(cal);
    return rc;
}
