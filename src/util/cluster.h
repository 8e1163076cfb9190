/* cluster.h — runs spread over MPI ranks, when prv was started by mpirun or
 * srun; one process otherwise.
 *
 * bin/prv does not link MPI: every command would pay for loading it. When
 * the environment says an MPI launcher started this process (OpenMPI's
 * OMPI_COMM_WORLD_SIZE, PMIx's PMIX_RANK, PMI's PMI_RANK), cluster_open()
 * loads the plugin prv-mpi.so (built from src/mpi/prv_mpi.c against
 * Debian's OpenMPI) from beside the executable or from ../lib/prvsim/, and
 * calls MPI_Init through it. Otherwise the cluster is one rank of size 1 and
 * nothing is loaded.
 *
 * Work is dealt out cyclically: rank r runs the items k with k % size == r,
 * in order. cluster_gather() brings every rank's items to rank 0 in item
 * order, so rank 0 sees exactly what one process would have computed. */
#ifndef PRV_CLUSTER_H
#define PRV_CLUSTER_H

#include <stddef.h>

/* What the plugin offers (its symbol prv_mpi_ops). */
struct cluster_ops {
    int abi;  /* CLUSTER_ABI */
    int (*init)(int *argc, char ***argv, int *rank, int *size, char *err, size_t errlen);
    /* Rank 0 receives into `all` the n_total records of `record` bytes of
     * every rank; each rank passes its own n_mine records in `mine`. */
    int (*gather)(const void *mine, size_t n_mine, void *all, size_t n_total, size_t record,
                  char *err, size_t errlen);
    void (*finalize)(void);
};
#define CLUSTER_ABI 1

struct cluster {
    int rank, size;
    const struct cluster_ops *ops; /* NULL: one process */
    void *handle;
};

/* Joins the MPI job if there is one. Returns 0, or -1 with a message (an
 * MPI launch whose plugin cannot be loaded is an error, not a silent single
 * process: every rank would write the same files). */
int cluster_open(struct cluster *c, int *argc, char ***argv, char *err, size_t errlen);
void cluster_close(struct cluster *c);

/* How many of n items rank r runs. */
size_t cluster_share(const struct cluster *c, size_t n);

/* The share of rank `rank` of `size` ranks, as cluster_share() counts it.
 * Inline: the plugin (src/mpi/prv_mpi.c), which counts every rank's share
 * for its gather, is built with util/error.c alone. */
static inline size_t cluster_rank_share(size_t n, size_t rank, size_t size)
{
    return n / size + (rank < n % size ? 1 : 0);
}

/* mine holds this rank's cluster_share() records, in order; on rank 0, all
 * gets every one of the n records in item order. One process: a copy. */
int cluster_gather(const struct cluster *c, const void *mine, void *all, size_t n,
                   size_t record, char *err, size_t errlen);

#endif
