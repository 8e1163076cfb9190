/* prv_mpi.c — the MPI plugin of bin/prv (util/cluster.h): MPI_Init, and
 * the gathering of the ranks' records to rank 0 in item order. Built as
 * prv-mpi.so with OpenMPI's flags; nothing else of prvsim links MPI. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mpi.h>

#include "util/cluster.h"
#include "util/error.h"

static int mpi_fail(int rc, const char *call, char *err, size_t errlen)
{
    char text[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(rc, text, &len);
    return err_set(err, errlen, "%s failed: %.*s", call, len, text);
}

static int mpi_init(int *argc, char ***argv, int *rank, int *size, char *err, size_t errlen)
{
    int rc = MPI_Init(argc, argv);
    if (rc != MPI_SUCCESS)
        return mpi_fail(rc, "MPI_Init", err, errlen);
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    if ((rc = MPI_Comm_rank(MPI_COMM_WORLD, rank)) != MPI_SUCCESS ||
        (rc = MPI_Comm_size(MPI_COMM_WORLD, size)) != MPI_SUCCESS)
        return mpi_fail(rc, "MPI_Comm_rank/size", err, errlen);
    return 0;
}

/* Rank r's records are items r, r + size, r + 2 size, ...: gathered by
 * rank into a staging buffer, then dealt back into item order. */
static int mpi_gather(const void *mine, size_t n_mine, void *all, size_t n_total, size_t record,
                      char *err, size_t errlen)
{
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (n_total * record > (size_t)INT_MAX)
        return err_set(err, errlen, "%zu records of %zu bytes are too many to gather at once",
                       n_total, record);
    int *counts = NULL, *displs = NULL;
    unsigned char *staging = NULL;
    if (rank == 0) {
        counts = calloc((size_t)size, sizeof *counts);
        displs = calloc((size_t)size, sizeof *displs);
        staging = malloc(n_total * record + 1);
        if (!counts || !displs || !staging) {
            free(counts), free(displs), free(staging);
            return err_set(err, errlen, "out of memory gathering the runs");
        }
        for (int r = 0, at = 0; r < size; r++) {
            counts[r] = (int)(cluster_rank_share(n_total, (size_t)r, (size_t)size) * record);
            displs[r] = at;
            at += counts[r];
        }
    }
    int rc = MPI_Gatherv(mine, (int)(n_mine * record), MPI_BYTE, staging, counts, displs,
                         MPI_BYTE, 0, MPI_COMM_WORLD);
    if (rc == MPI_SUCCESS && rank == 0)
        for (int r = 0; r < size; r++)
            for (size_t j = 0; j * record < (size_t)counts[r]; j++)
                memcpy((unsigned char *)all + ((size_t)r + j * (size_t)size) * record,
                       staging + (size_t)displs[r] + j * record, record);
    free(counts), free(displs), free(staging);
    return rc == MPI_SUCCESS ? 0 : mpi_fail(rc, "MPI_Gatherv", err, errlen);
}

static void mpi_finalize(void)
{
    MPI_Finalize();
}

const struct cluster_ops prv_mpi_ops = {CLUSTER_ABI, mpi_init, mpi_gather, mpi_finalize};
