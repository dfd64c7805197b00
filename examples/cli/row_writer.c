/*
 * row_writer.c - a sink run on a thread of its own: each chunk the recorder
 * hands over is copied, and written there while the next chunk is
 * simulated, so that printing the samples' numbers (most of what a CSV
 * costs) overlaps the run on a second core. One chunk is written while the
 * next is recorded, at most, and the chunks reach the sink whole and in
 * their order, so the file is byte for byte the one written in line.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

struct cli_row_writer {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed; /* a chunk was handed over or taken, or the end */
    cli_sink sink;
    void *user;
    size_t width;        /* doubles a sample */
    double *slot, *work; /* the chunk handed over, and the one being written */
    size_t slot_rows, work_rows;
    int pending; /* the slot holds a chunk not yet taken */
    int closing; /* no more chunks will come */
    int failed;  /* the sink asked to stop: a write error */
};

/* Takes the handed chunk and writes it, until the last one is written. */
static void *write_chunks(void *arg)
{
    cli_row_writer *w = arg;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        while (!w->pending && !w->closing)
            pthread_cond_wait(&w->changed, &w->lock);
        if (!w->pending)
            break;
        double *taken = w->slot;
        w->slot = w->work;
        w->work = taken;
        w->work_rows = w->slot_rows;
        w->pending = 0;
        pthread_cond_broadcast(&w->changed);
        pthread_mutex_unlock(&w->lock);
        int stop = w->failed || w->sink(w->user, w->work, w->work_rows) != 0;
        pthread_mutex_lock(&w->lock);
        w->failed |= stop;
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

int cli_row_writer_start(cli_row_writer **out, size_t width, cli_sink sink, void *user)
{
    cli_row_writer *w = calloc(1, sizeof *w);
    double *bufs = malloc(2 * CLI_CHUNK * width * sizeof *bufs);
    if (!w || !bufs) {
        free(w);
        free(bufs);
        return CF_ENOMEM;
    }
    *w = (cli_row_writer){.sink = sink, .user = user, .width = width, .slot = bufs,
                          .work = bufs + CLI_CHUNK * width};
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    if (pthread_create(&w->thread, NULL, write_chunks, w) != 0) {
        pthread_cond_destroy(&w->changed);
        pthread_mutex_destroy(&w->lock);
        free(bufs);
        free(w);
        return CF_ENOMEM;
    }
    *out = w;
    return CF_OK;
}

int cli_row_writer_put(cli_row_writer *w, const double *samples, size_t n)
{
    pthread_mutex_lock(&w->lock);
    while (w->pending && !w->failed)
        pthread_cond_wait(&w->changed, &w->lock);
    int failed = w->failed;
    if (!failed) {
        memcpy(w->slot, samples, n * w->width * sizeof *samples);
        w->slot_rows = n;
        w->pending = 1;
        pthread_cond_broadcast(&w->changed);
    }
    pthread_mutex_unlock(&w->lock);
    return failed;
}

int cli_row_writer_finish(cli_row_writer *w)
{
    pthread_mutex_lock(&w->lock);
    w->closing = 1;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    pthread_join(w->thread, NULL);
    int failed = w->failed;
    pthread_cond_destroy(&w->changed);
    pthread_mutex_destroy(&w->lock);
    free(w->slot < w->work ? w->slot : w->work);
    free(w);
    return failed;
}
