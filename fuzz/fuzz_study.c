/* fuzz_study.c — study files (io/study_file.h).
 *
 * The input is written as TMP/cases/studies/fuzz.ini, where a study of
 * cases/studies/ stands, so that its case (case = ../transient-100bar.ini)
 * is the repository's. study_file_load reads it, loads the case and builds
 * the design once to check it; nothing runs. The case it loaded is checked
 * (fuzz_check_case). */
#include <stdlib.h>

#include "fuzz.h"
#include "io/study_file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[FUZZ_PATH_MAX], err[2048];
    fuzz_tmp_path(path, "cases/studies/fuzz.ini");
    fuzz_write(path, data, size);
    struct study_file *sf = malloc(sizeof *sf);
    if (sf) {
        if (study_file_load(path, NULL, 0, sf, err, sizeof err) == 0)
            fuzz_check_case(&sf->case_def);
        study_file_free(sf);
    }
    free(sf);
    return 0;
}
