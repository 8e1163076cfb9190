/* cluster.c — one process, or MPI through the prv-mpi.so plugin. */
#include "util/cluster.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "util/error.h"

static int launched_by_mpi(void)
{
    static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"};
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++)
        if (getenv(vars[i]))
            return 1;
    return 0;
}

/* The plugin beside the executable, or in ../lib/prvsim/ (make install). */
static void *load_plugin(char *err, size_t errlen)
{
    char exe[PATH_MAX], path[PATH_MAX + 64];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return err_set(err, errlen, "cannot find the prv executable"), NULL;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (slash)
        *slash = '\0';
    static const char *const places[] = {"%s/prv-mpi.so", "%s/../lib/prvsim/prv-mpi.so"};
    for (size_t i = 0; i < sizeof places / sizeof places[0]; i++) {
        snprintf(path, sizeof path, places[i], exe);
        void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (h)
            return h;
        if (i + 1 == sizeof places / sizeof places[0])
            err_set(err, errlen, "started by an MPI launcher, but %s/prv-mpi.so cannot be "
                    "loaded: %s (build it with make; it needs libopenmpi-dev)", exe, dlerror());
    }
    return NULL;
}

int cluster_open(struct cluster *c, int *argc, char ***argv, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    c->size = 1;
    if (!launched_by_mpi())
        return 0;
    c->handle = load_plugin(err, errlen);
    if (!c->handle)
        return -1;
    c->ops = dlsym(c->handle, "prv_mpi_ops");
    if (!c->ops || c->ops->abi != CLUSTER_ABI) {
        dlclose(c->handle);
        memset(c, 0, sizeof *c);
        return err_set(err, errlen, "prv-mpi.so does not match this prv (rebuild both)");
    }
    if (c->ops->init(argc, argv, &c->rank, &c->size, err, errlen) != 0) {
        dlclose(c->handle);
        memset(c, 0, sizeof *c);
        return -1;
    }
    return 0;
}

void cluster_close(struct cluster *c)
{
    if (c->ops)
        c->ops->finalize();
    /* The MPI library stays mapped: its atexit handlers may still run. */
    memset(c, 0, sizeof *c);
}

size_t cluster_share(const struct cluster *c, size_t n)
{
    return cluster_rank_share(n, (size_t)c->rank, (size_t)c->size);
}

int cluster_gather(const struct cluster *c, const void *mine, void *all, size_t n,
                   size_t record, char *err, size_t errlen)
{
    if (!c->ops) {
        memcpy(all, mine, n * record);
        return 0;
    }
    return c->ops->gather(mine, cluster_share(c, n), all, n, record, err, errlen);
}
