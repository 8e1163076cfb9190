/* parallel.c — a shared counter hands out the jobs. */
#include "analysis/parallel.h"

#include <pthread.h>
#include <unistd.h>

#define MAX_THREADS 16

struct pool {
    size_t n, next;
    void (*job)(size_t i, void *ctx);
    void *ctx;
    pthread_mutex_t lock;
};

static void *worker(void *arg)
{
    struct pool *p = arg;
    for (;;) {
        pthread_mutex_lock(&p->lock);
        size_t i = p->next++;
        pthread_mutex_unlock(&p->lock);
        if (i >= p->n)
            return NULL;
        p->job(i, p->ctx);
    }
}

void parallel_for(size_t n, void (*job)(size_t i, void *ctx), void *ctx)
{
    struct pool p = {n, 0, job, ctx, PTHREAD_MUTEX_INITIALIZER};
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    size_t n_threads = cores < 1 ? 1 : (size_t)cores;
    if (n_threads > n)
        n_threads = n;
    if (n_threads > MAX_THREADS)
        n_threads = MAX_THREADS;
    pthread_t threads[MAX_THREADS];
    size_t started = 0;
    for (size_t i = 0; i < n_threads; i++)
        if (pthread_create(&threads[started], NULL, worker, &p) == 0)
            started++;
    if (started == 0)
        worker(&p); /* no threads to be had: run them here */
    for (size_t i = 0; i < started; i++)
        pthread_join(threads[i], NULL);
    pthread_mutex_destroy(&p.lock);
}
