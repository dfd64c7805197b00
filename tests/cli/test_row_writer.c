/*
 * test_row_writer.c - the samples' writer thread (examples/cli/row_writer.c):
 * the chunks put reach the sink whole, in their order and with their
 * contents, whatever the sink's pace against the caller's; once the sink
 * asks to stop, later puts say so and nothing after reaches it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <time.h>

#include <cmocka.h>

#include "cli.h"

#define WIDTH 3
#define CHUNKS 40

typedef struct seen {
    double first[CHUNKS]; /* each chunk's first value, in the order received */
    size_t rows[CHUNKS];
    int chunks, bad;      /* chunks received; any whose values were not its own */
    int stop_at;          /* the chunk whose write fails, or -1 */
    long nap_ns;          /* the sink's pause a chunk */
} seen;

/* Chunk c's samples: value i of it is 1000 c + i. */
static void fill(double *buf, int c, size_t rows)
{
    for (size_t i = 0; i < rows * WIDTH; i++)
        buf[i] = 1000.0 * c + (double)i;
}

static int record_chunk(void *user, const double *buf, size_t rows)
{
    seen *s = user;
    struct timespec nap = {0, s->nap_ns};
    nanosleep(&nap, NULL);
    int c = (int)(buf[0] / 1000.0);
    for (size_t i = 0; i < rows * WIDTH; i++)
        s->bad |= buf[i] != 1000.0 * c + (double)i;
    s->first[s->chunks] = buf[0];
    s->rows[s->chunks] = rows;
    s->chunks++;
    return s->chunks - 1 == s->stop_at;
}

/* CHUNKS chunks of 1 to CLI_CHUNK rows put one after the other, the buffer
 * overwritten at once after each put (the recorder reuses its own). */
static int put_all(seen *s, int *refused)
{
    static double buf[CLI_CHUNK * WIDTH];
    cli_row_writer *w = NULL;
    assert_int_equal(cli_row_writer_start(&w, WIDTH, record_chunk, s), CF_OK);
    *refused = -1;
    for (int c = 0; c < CHUNKS; c++) {
        size_t rows = 1 + (size_t)(c * 977) % CLI_CHUNK;
        fill(buf, c, rows);
        if (cli_row_writer_put(w, buf, rows) != 0 && *refused < 0)
            *refused = c;
        memset(buf, 0, sizeof buf);
    }
    return cli_row_writer_finish(w);
}

static void chunks_arrive_whole_and_in_order(void **state)
{
    (void)state;
    for (long nap = 0; nap <= 200000; nap += 200000) { /* a fast sink, and a slow one */
        seen s = {.stop_at = -1, .nap_ns = nap};
        int refused;
        assert_int_equal(put_all(&s, &refused), 0);
        assert_int_equal(refused, -1);
        assert_int_equal(s.chunks, CHUNKS);
        assert_false(s.bad);
        for (int c = 0; c < CHUNKS; c++) {
            assert_true(s.first[c] == 1000.0 * c);
            assert_int_equal(s.rows[c], 1 + (size_t)(c * 977) % CLI_CHUNK);
        }
    }
}

static void a_failed_write_stops_the_rest(void **state)
{
    (void)state;
    seen s = {.stop_at = 5, .nap_ns = 100000};
    int refused;
    assert_int_not_equal(put_all(&s, &refused), 0);
    /* nothing after the failed chunk was written, and the puts said so
     * within the two chunks the writer may hold by then */
    assert_int_equal(s.chunks, 6);
    assert_false(s.bad);
    assert_in_range(refused, 6, 8);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(chunks_arrive_whole_and_in_order),
        cmocka_unit_test(a_failed_write_stops_the_rest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
