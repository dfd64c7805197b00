/*
 * csv.c - a CSV file that appears complete or not at all, or a stream.
 *
 * Where --out leads is out_path.c's decision. A file's rows go to a
 * temporary file next to its final target (TARGET.tmp.XXXXXX, so that the
 * final rename stays within one file system and is atomic); committing
 * flushes it, fsyncs it and renames it onto TARGET, so an existing file is
 * replaced only by a complete one. A write error is kept until the commit,
 * as cli_out keeps a failed allocation, and then nothing is renamed: the
 * temporary file is cut after its last whole row and kept, and the message
 * names it, so that a full disk loses no row that reached it. A stream
 * (stdout, a FIFO, a character device) gets the rows as they are made;
 * what it took is its reader's, and nothing else can be kept. A table of
 * numbers named *.npy is written the same way in NumPy's format (npy.c).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

#define TMP_SUFFIX ".tmp.XXXXXX"

/* mkstemp makes the file private (0600); the result should get the mode
 * any new file gets, 0666 less the umask, which can only be read by
 * setting it. */
static int default_mode(int fd)
{
    mode_t mask = umask(0);
    umask(mask);
    return fchmod(fd, 0666 & ~mask);
}

static int open_tmp(cli_csv *csv, cli_error *err)
{
    csv->tmp = malloc(strlen(csv->target) + sizeof TMP_SUFFIX);
    if (!csv->tmp)
        return cli_check(err, CF_ENOMEM, csv->path);
    strcpy(csv->tmp, csv->target);
    strcat(csv->tmp, TMP_SUFFIX);
    int fd = mkstemp(csv->tmp);
    if (fd >= 0 && default_mode(fd) == 0 && (csv->file = fdopen(fd, "w")) != NULL)
        return CF_OK;
    int errnum = errno;
    if (fd >= 0) {
        close(fd);
        unlink(csv->tmp);
    }
    free(csv->tmp);
    csv->tmp = NULL;
    return cli_fail_errno(err, csv->path, errnum);
}

/* A .npy file records its row count in its header when the run ends, so
 * it must be a file: a FIFO or a device is refused before it is opened
 * (opening a FIFO waits for its reader). */
static int npy_is_a_file(const char *path, cli_error *err)
{
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return cli_fail(err, path,
                        "a .npy file records its row count in its header when the run ends, "
                        "so it must be a file, not a stream");
    return CF_OK;
}

int cli_csv_text_only(const char *path, cli_error *err)
{
    if (strcmp(path, "-") != 0 && cli_npy_named(path))
        return cli_fail(err, path, "this file is CSV text: only the samples of simulate --out "
                                   "and spectrum --out can be written as .npy");
    return CF_OK;
}

/* The file at path with its header: CSV, or with npy a .npy file. */
static int open_as(cli_csv *csv, const char *path, const char *header, int npy, cli_error *err)
{
    cli_csv c = {.path = path, .header_len = strlen(header) + 1};
    int status = npy ? npy_is_a_file(path, err) : CF_OK;
    if (status == CF_OK)
        status = cli_csv_where(&c, err);
    if (status == CF_OK && c.target)
        status = open_tmp(&c, err);
    if (status == CF_OK && npy)
        status = cli_npy_begin(&c, header, err);
    else if (status == CF_OK && fprintf(c.file, "%s\n", header) < 0)
        c.errnum = errno;
    if (status != CF_OK) {
        if (c.tmp && c.file) {
            fclose(c.file);
            unlink(c.tmp);
        }
        free(c.npy_columns);
        free(c.tmp);
        free(c.target);
        return status;
    }
    *csv = c;
    return CF_OK;
}

int cli_csv_open(cli_csv *csv, const char *path, const char *header, cli_error *err)
{
    int status = cli_csv_text_only(path, err);
    return status != CF_OK ? status : open_as(csv, path, header, 0, err);
}

int cli_table_open(cli_csv *csv, const char *path, const char *header, cli_error *err)
{
    return open_as(csv, path, header, cli_npy_named(path), err);
}

/* A number as --precision asks: that many significant digits, or the
 * fewest that read back as the same double. */
static const char *csv_num(const cli_csv *csv, char num[CLI_NUM_LEN], double value)
{
    if (!csv->digits)
        return cli_num(num, value);
    snprintf(num, CLI_NUM_LEN, "%.*g", csv->digits, value);
    return num;
}

void cli_csv_row(cli_csv *csv, const double *values, int n)
{
    if (csv->npy_columns) {
        cli_npy_row(csv, values, n);
        return;
    }
    for (int i = 0; i < n && !csv->errnum; i++) {
        char num[CLI_NUM_LEN];
        if (fputs(csv_num(csv, num, values[i]), csv->file) == EOF ||
            putc(i + 1 < n ? ',' : '\n', csv->file) == EOF)
            csv->errnum = errno;
    }
}

/* Text already formatted as rows (sweep and merge rows), newlines
 * included. A line-buffered file (a journal) writes at each newline, and a
 * failure there shows in the stream's error flag, not always in fwrite's
 * count. */
void cli_csv_text(cli_csv *csv, const char *text, size_t len)
{
    if (csv->npy_columns && !csv->errnum)
        csv->errnum = EINVAL; /* cli_csv_open refuses a .npy name for text */
    if (!csv->errnum && (fwrite(text, 1, len, csv->file) != len || ferror(csv->file)))
        csv->errnum = errno ? errno : EIO;
}

static void note(cli_csv *csv, int failed)
{
    if (failed && !csv->errnum)
        csv->errnum = errno ? errno : EIO;
}

void cli_csv_sync_ahead(cli_csv *csv)
{
    if (!csv->target || csv->errnum)
        return;
    note(csv, fflush(csv->file) != 0);
    (void)fdatasync(fileno(csv->file)); /* the commit's fsync says if it failed */
}

/* Everything written reaches the disk before the name points at it; a
 * stream cannot be synced, and stdout stays open for main. */
static int close_output(cli_csv *csv)
{
    if (csv->npy_columns && !csv->errnum)
        note(csv, cli_npy_seal(csv) != 0);
    note(csv, fflush(csv->file) != 0 || ferror(csv->file) ||
                  (csv->target && fsync(fileno(csv->file)) != 0));
    if (csv->file != stdout)
        note(csv, fclose(csv->file) != 0);
    csv->file = NULL;
    return csv->errnum ? -1 : 0;
}

static void release(cli_csv *csv)
{
    free(csv->tmp);
    free(csv->target);
    free(csv->npy_columns);
    csv->tmp = NULL;
    csv->target = NULL;
    csv->npy_columns = NULL;
}

/* The length of the file up to its last newline, or -1. */
static off_t whole_lines(int fd)
{
    struct stat st;
    char buf[4096];
    if (fstat(fd, &st) != 0)
        return -1;
    for (off_t end = st.st_size; end > 0;) {
        off_t start = end > (off_t)sizeof buf ? end - (off_t)sizeof buf : 0;
        if (pread(fd, buf, (size_t)(end - start), start) != end - start)
            return -1;
        for (off_t i = end - start; i > 0; i--)
            if (buf[i - 1] == '\n')
                return start + i;
        end = start;
    }
    return 0;
}

/* Cut the file after its last whole line; its new length, or -1. A cut
 * frees space, so it works on a full disk. */
static off_t cut_to_lines(const char *path)
{
    int fd = open(path, O_RDWR);
    if (fd < 0)
        return -1;
    off_t len = whole_lines(fd);
    if (len >= 0 && ftruncate(fd, len) != 0)
        len = -1;
    close(fd);
    return len;
}

/* After a fault in a file, the rows that reached the disk are kept, whole,
 * in the temporary file, which the message names; it goes only when not
 * one row below the header reached the disk. */
static int keep_rows(cli_csv *csv, cli_error *err)
{
    char why[CLI_ERROR_LEN];
    const char *error = strerror(csv->errnum);
    off_t len = csv->npy_columns ? (off_t)cli_npy_cut(csv) : cut_to_lines(csv->tmp);
    if (len < 0)
        snprintf(why, sizeof why, "%s; what was written is kept in %s", error, csv->tmp);
    else if ((size_t)len > csv->header_len)
        snprintf(why, sizeof why, "%s; the whole rows written are kept in %s", error, csv->tmp);
    else {
        unlink(csv->tmp);
        snprintf(why, sizeof why, "%s; not one row was written, so no file is kept", error);
    }
    release(csv);
    return cli_fail_exit(err, CLI_EXIT_FAILURE, csv->path, why);
}

/* A stream cannot be kept from: what its reader or device took is there,
 * the rest is lost, and no file exists to hold it. */
static int stream_failed(cli_csv *csv, cli_error *err)
{
    char why[CLI_ERROR_LEN];
    snprintf(why, sizeof why, "%s; written as a stream, so no file keeps the rows it did not take",
             strerror(csv->errnum));
    return cli_fail_exit(err, CLI_EXIT_FAILURE, csv->path, why);
}

int cli_csv_commit(cli_csv *csv, cli_error *err)
{
    if (close_output(csv) == 0 && csv->target && rename(csv->tmp, csv->target) != 0)
        csv->errnum = errno;
    if (!csv->errnum) {
        release(csv);
        return CF_OK;
    }
    return csv->target ? keep_rows(csv, err) : stream_failed(csv, err);
}

/* No file appears; a stream keeps what it took, and a resumed temporary
 * file the rows it held. */
void cli_csv_discard(cli_csv *csv)
{
    if (csv->file && csv->file != stdout)
        fclose(csv->file);
    if (csv->tmp && !csv->resumed)
        unlink(csv->tmp);
    csv->file = NULL;
    release(csv);
}
