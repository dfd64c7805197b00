/*
 * cli.h - what the files of the cagefree command-line driver share.
 *
 * A subcommand is one cli_command: a name, its help text, the options it
 * accepts and a run function. The run function computes everything into a
 * cli_out buffer, or records one cli_error, before anything is printed, so
 * that a failing command writes nothing to stdout. Adding a subcommand means
 * writing its cli_command and adding it to the table in commands.c.
 */
#ifndef CAGEFREE_CLI_H
#define CAGEFREE_CLI_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "cagefree/cagefree.h"

/* Exit statuses: 2 for anything the user typed wrong or the library refused,
 * 1 for failures of the machine (memory, a closed stdout, a file that cannot
 * be written or read) and of a simulation once it runs; a command stopped by
 * SIGINT or SIGTERM exits with 128 + the signal's number, as a shell reports
 * a process the signal killed. */
enum { CLI_EXIT_OK = 0, CLI_EXIT_FAILURE = 1, CLI_EXIT_USAGE = 2, CLI_EXIT_SIGNAL = 128 };

/* The most options one subcommand takes (--set is not counted);
 * each command's table is checked against it with CLI_STATIC_OPTS. */
#define CLI_MAX_OPTS 24
#define CLI_STATIC_OPTS(opts) \
    _Static_assert(CLI_COUNT(opts) <= CLI_MAX_OPTS, "raise CLI_MAX_OPTS")

/* The length of the one-line error message, value quotes included. */
#define CLI_ERROR_LEN 512

/* Room for a number printed by cli_num, sign and exponent included. */
#define CLI_NUM_LEN 32

/* Growing text buffer; the first failed allocation sticks in `failed`. */
typedef struct cli_out {
    char *text;
    size_t len;
    size_t cap;
    int failed;
} cli_out;

/* The single line a failing command prints on stderr, and the exit status
 * it calls for. */
typedef struct cli_error {
    char msg[CLI_ERROR_LEN];
    int exit_status; /* CLI_EXIT_USAGE or CLI_EXIT_FAILURE */
} cli_error;

/* What an option's value is: a number, one word of a fixed list (read as
 * the number the list pairs it with), any non-empty text (a file name), or
 * nothing: a flag, 1 when given and 0 otherwise. */
typedef enum cli_kind { CLI_NUMBER = 0, CLI_WORD, CLI_TEXT, CLI_FLAG } cli_kind;

typedef struct cli_word {
    const char *word; /* NULL ends a list */
    double value;
} cli_word;

/* A flag that stands for a simulation option: in a command that takes
 * simulation options it also sets `option` to to_si(value), or to the value
 * itself when to_si is NULL, in command-line order with --set. Its value is
 * checked against the option's range in every command, and a refusal gives
 * the range in the flag's unit (from_si, unit) when it has one of its own. */
typedef struct cli_alias {
    cf_sim_option option;
    double (*to_si)(double value);
    double (*from_si)(double si);
    const char *unit;
} cli_alias;

/* The numbers a numeric option of the driver's own takes: [min, max], min
 * excluded when min_open, whole numbers only when whole; unit for the help
 * and the messages (NULL: dimensionless). */
typedef struct cli_range {
    double min, max;
    int min_open;
    int whole;
    const char *unit;
} cli_range;
extern const cli_range cli_positive_seconds, cli_positive_hz;

/* An option such as --rpm. */
typedef struct cli_opt {
    const char *flag;    /* "--rpm" */
    const char *metavar; /* "R", for the help text */
    double def;          /* the value when it is not given; NaN when the
                            command computes it (help then says how) or
                            for a CLI_TEXT option */
    const char *help;    /* one line for --help, without the default */
    cli_kind kind;       /* CLI_NUMBER unless said otherwise */
    const cli_word *words; /* a CLI_WORD option's list */
    const cli_alias *sets; /* the simulation option it stands for, or NULL */
    int required;          /* 1: the command cannot run without it */
    const cli_range *range; /* a number's allowed values; NULL: any */
    int repeats;           /* 1: it may be given up to CLI_MAX_REPEATS times, each kept
                            * in order (cli_args.values); else a later one wins */
} cli_opt;

/* The times a repeatable option may be given. */
#define CLI_MAX_REPEATS 8

/* A numeric option. Designated, so that the fields it leaves out are 0
 * without a missing-initializer warning. */
#define CLI_OPT_NUMBER(flag_, metavar_, def_, help_) \
    {.flag = (flag_), .metavar = (metavar_), .def = (def_), .help = (help_)}
#define CLI_OPT_RANGED(flag_, metavar_, def_, help_, range_)                  \
    {.flag = (flag_), .metavar = (metavar_), .def = (def_), .help = (help_), \
     .range = (range_)}

/* The shaft speed option, shared by every command that needs one. */
extern const cli_alias cli_rpm_sets;
#define CLI_OPT_RPM                                                                     \
    {.flag = "--rpm", .metavar = "R", .def = 1800.0, .help = "inner-ring speed, r/min", \
     .sets = &cli_rpm_sets}

/* The options of every command that runs a simulation (recorder.c). */
#define CLI_OPT_DURATION(def_) \
    CLI_OPT_RANGED("--duration", "S", (def_), "simulated time", &cli_positive_seconds)
#define CLI_OPT_FS CLI_OPT_RANGED("--fs", "HZ", 20000.0, "sample rate", &cli_positive_hz)
/* A long command's progress line on stderr (progress.c). */
#define CLI_OPT_QUIET {.flag = "--quiet", .kind = CLI_FLAG, .help = "no progress line"}
#define CLI_OPT_PROGRESS                                                            \
    {.flag = "--progress", .kind = CLI_FLAG,                                        \
     .help = "the progress line also when stderr is not a terminal (for logs)"}
extern const cli_word cli_integrator_words[];
extern const cli_alias cli_integrator_sets;
#define CLI_OPT_INTEGRATOR                                                          \
    {.flag = "--integrator", .metavar = "NAME", .def = CF_INTEGRATOR_DOPRI5,        \
     .help = "rk4 (fixed step), dopri5 (adaptive) or ros34pw2 (adaptive, linearly " \
             "implicit: for stiff cases)",                                          \
     .kind = CLI_WORD,                                                              \
     .words = cli_integrator_words, .sets = &cli_integrator_sets}
extern const cli_word cli_start_words[];
extern const cli_alias cli_start_sets;
#define CLI_OPT_START                                                                \
    {.flag = "--start", .metavar = "NAME", .def = CF_START_EVEN,                     \
     .help = "even (from first_ball_angle) or bunched (around bunch_angle)",         \
     .kind = CLI_WORD, .words = cli_start_words, .sets = &cli_start_sets}
extern const cli_word cli_contact_words[];
extern const cli_alias cli_contact_sets;
#define CLI_OPT_CONTACT                                                                \
    {.flag = "--contact", .metavar = "NAME", .def = CF_CONTACT_GROOVE,                  \
     .help = "groove (groove-centre model) or fixed_angle (the paper's eq 3.4)",        \
     .kind = CLI_WORD, .words = cli_contact_words, .sets = &cli_contact_sets}
extern const cli_word cli_ball_model_words[];
extern const cli_alias cli_ball_model_sets;
#define CLI_OPT_BALL_MODEL                                                              \
    {.flag = "--ball-model", .metavar = "NAME", .def = CF_BALL_MODEL_SPIN,             \
     .help = "orbital (no spin), spin (spin and stick-slip traction) or paper (eq 2.2's " \
             "speeds)",                                                                 \
     .kind = CLI_WORD, .words = cli_ball_model_words, .sets = &cli_ball_model_sets}
/* The file a command writes; required_ 0 when it may write none. */
#define CLI_OPT_OUT(help_, required_)                                                  \
    {.flag = "--out", .metavar = "FILE", .def = NAN, .help = (help_), .kind = CLI_TEXT, \
     .required = (required_)}
/* What --out does with what stands at FILE (out_path.c, csv.c), for the
 * help of every command that takes it. */
#define CLI_OUT_HELP                                                               \
    "--out FILE: a regular file, or a new name, is written under a temporary\n"    \
    "name beside it and renamed onto FILE once complete; a symbolic link is\n"     \
    "followed to its target (a missing one too), where the file appears and\n"    \
    "the link stays. A FIFO or a character device (/dev/null) is written in\n"    \
    "place as a stream, and - is stdout: the key = value lines then go to\n"      \
    "stderr, after the rows. A directory, a socket or a block device is\n"        \
    "refused with nothing written (exit status 2). When a write fails (a\n"       \
    "full disk), nothing is renamed, FILE stays as it was, the whole rows\n"      \
    "written are kept in the temporary file that the one line on stderr\n"        \
    "names, and the exit status is 1; a stream keeps only what it took.\n"

/* What the command line says the bearing and the simulation are: each
 * --set and aliased flag applied, in the order typed, to the definition it
 * belongs to. */
typedef struct cli_defs {
    cf_bearing_def bearing;
    cf_sim_def sim; /* the defaults, for a command whose sim_options is 0 */
} cli_defs;

/* The bearing --set options a failure of the whole bearing quotes. */
#define CLI_MAX_BEARING_SETS 8

/* Room for a mark per setting: two tables (settings.c) of at most
 * CLI_MAX_KEYS keys each. */
#define CLI_MAX_KEYS 64
#define CLI_MAX_SETTINGS (2 * CLI_MAX_KEYS)

/* What a run function gets: the definitions, the bearing made from them
 * once every argument was read, and each option's value in the order of
 * its command's table. */
typedef struct cli_args {
    cli_defs defs;
    /* How each setting got its value, by cli_setting_mark: 0 (not typed),
     * CLI_TYPED_SET or CLI_TYPED_FLAG. */
    unsigned char typed[CLI_MAX_SETTINGS];
    cf_bearing *bearing;
    const char *bearing_set[CLI_MAX_BEARING_SETS]; /* the first bearing --set texts */
    int n_bearing_sets;
    const char *recess_table; /* --recess-table FILE, or NULL */
    double value[CLI_MAX_OPTS];
    const char *text[CLI_MAX_OPTS]; /* a CLI_TEXT option's value, else NULL */
    int given[CLI_MAX_OPTS];        /* 1 when the user typed the option */
    /* A repeatable option's every value and text, in the order typed. */
    double values[CLI_MAX_OPTS][CLI_MAX_REPEATS];
    const char *texts[CLI_MAX_OPTS][CLI_MAX_REPEATS];
    int times[CLI_MAX_OPTS];
    /* The arguments that are not options, in the order typed, for a
     * command with operands (cli_parse gathers them at the front of argv). */
    char **operand;
    int n_operands;
} cli_args;

typedef struct cli_command {
    const char *name;
    const char *summary; /* one line for the top-level help */
    const char *help;    /* what it prints, for `cagefree NAME --help` */
    const char *help_more; /* NULL, or what follows help (a C string literal is held to
                            * 4095 characters) */
    const cli_opt *opts;
    int n_opts;
    int sim_options; /* 1: --set also takes simulation options */
    int no_set;      /* 1: the command has no bearing, so no --set */
    int own_bearing; /* 1: run makes the bearing (cli_make_bearing), from
                        settings of its own and the command line's */
    /* The operands' metavar for help ("PART.csv..."), or NULL when the
     * command takes none; "--" makes every later argument an operand. */
    const char *operands;
    /* Returns CF_OK, or a failure with err filled in. */
    int (*run)(const cli_args *args, cli_out *out, cli_error *err);
} cli_command;

extern const cli_command cli_cmd_params;
extern const cli_command cli_cmd_geometry;
extern const cli_command cli_cmd_frequencies;
extern const cli_command cli_cmd_collision;
extern const cli_command cli_cmd_stiffness;
extern const cli_command cli_cmd_simulate;
extern const cli_command cli_cmd_static;
extern const cli_command cli_cmd_sweep;
extern const cli_command cli_cmd_merge;
extern const cli_command cli_cmd_summarize;
extern const cli_command cli_cmd_spectrum;
extern const cli_command cli_cmd_help;

/* commands.c: every subcommand, in the order of the top-level help. */
extern const cli_command *const cli_commands[];
extern const int cli_n_commands;

/* output.c */
void cli_out_printf(cli_out *out, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
const char *cli_num(char buf[CLI_NUM_LEN], double value);
void cli_out_num(cli_out *out, const char *key, double value);
void cli_out_word(cli_out *out, const char *key, const char *word);
void cli_out_clear(cli_out *out);
void cli_out_free(cli_out *out);
int cli_fail(cli_error *err, const char *what, const char *why);
int cli_fail_exit(cli_error *err, int exit_status, const char *what, const char *why);
int cli_fail_errno(cli_error *err, const char *path, int errnum);
int cli_fail_line(cli_error *err, const char *path, size_t line, const char *why);
int cli_check(cli_error *err, int status, const char *blame);

/* cmd_help.c: the usage texts, made from the command tables. */
void cli_help_usage(cli_out *out);
void cli_help_command(cli_out *out, const cli_command *cmd);
const cli_command *cli_find_command(const char *name);

/* options.c */
int cli_is_help(const char *arg);
int cli_parse_number(const char *text, double *value, const char **why);
int cli_parse(const cli_command *cmd, int argc, char **argv, cli_args *args,
              cli_error *err, int *want_help);

/* settings.c */
/* One name of the --set namespace: a bearing parameter or a simulation
 * option. */
typedef struct cli_setting {
    const struct set_table *table;
    int key;
} cli_setting;
enum { CLI_TYPED_SET = 1, CLI_TYPED_FLAG = 2 };
int cli_defs_init(cli_defs *defs);
int cli_setting_find(const char *name, cli_setting *setting);
cli_setting cli_sim_setting(cf_sim_option option);
int cli_setting_needs_sim(const cli_setting *setting);
int cli_setting_apply(const cli_setting *setting, cli_defs *defs, double value);
const char *cli_setting_name(const cli_setting *setting);
const char *cli_setting_unit(const cli_setting *setting);
int cli_setting_bounds(const cli_setting *setting, double *min, double *max);
int cli_setting_whole(const cli_setting *setting);
int cli_setting_is(const cli_setting *setting, cf_sim_option option);
void cli_setting_mark(cli_args *args, const cli_setting *setting, int how);
typedef int (*cli_setting_fn)(void *user, const cli_setting *setting, double value,
                              cli_error *err);
int cli_each_setting(const cli_defs *defs, cli_setting_fn fn, void *user, cli_error *err);
int cli_setting_typed(const cli_args *args, const cli_setting *setting);
int cli_apply_set(cli_args *args, const char *text, int sim_options, cli_error *err);
int cli_make_bearing(cli_args *args, cli_error *err);
int cli_sim_create(const cli_args *args, cf_sim **out, cli_error *err);

/* recess_table.c: --recess-table FILE, taken as it is typed (it sets
 * recess_shape=3 in the bearing's definition), and the table the file holds
 * given to a bearing once it is made. */
int cli_take_recess_table(cli_args *args, const char *path, int sim_options, cli_error *err);
int cli_load_recess_table(const char *path, cf_bearing *b, cli_error *err);

/* recorder.c: a simulation recorded in chunks of one reused buffer. */
/* The accelerations a summary follows: the ring's ax, ay, az, and of a
 * measured record (cf_sim_record_measured) the housing's hax, hay and the
 * sensor's output. */
enum { CLI_RING_AXES = 3, CLI_SUMMARY_AXES = 6 };
/* Streaming sums for the RMS and the peak of |a| per axis. */
typedef struct cli_summary {
    double sum_sq[CLI_SUMMARY_AXES];
    double peak[CLI_SUMMARY_AXES];
    size_t samples;
} cli_summary;
/* Takes each chunk of n samples (CF_SAMPLE_FIELDS doubles each, or
 * CF_MEASURED_FIELDS in a measured record) as it is recorded; returns 0 to
 * go on, non-zero to stop the recording. */
typedef int (*cli_sink)(void *user, const double *samples, size_t n);
/* A sink run on a thread of its own (row_writer.c): each chunk put is
 * copied and handed to the sink there, in order, one at a time, while the
 * caller goes on; a put waits while the chunk before it is still
 * unclaimed. width: doubles a sample, CLI_CHUNK samples a chunk at most. A put or the finish returns non-zero
 * once the sink has asked to stop (the chunks after it are not written);
 * the finish writes what was put and ends the thread. The sink must not
 * read the simulation, which goes on meanwhile. */
typedef struct cli_row_writer cli_row_writer;
int cli_row_writer_start(cli_row_writer **w, size_t width, cli_sink sink, void *user);
int cli_row_writer_put(cli_row_writer *w, const double *samples, size_t n);
int cli_row_writer_finish(cli_row_writer *w);
/* Samples per cf_sim_record call: CLI_CHUNK, or 1 for a sink that reads
 * the simulation's state at each sample (the simulation then stands at
 * the sample's time whenever the sink gets it). */
#define CLI_CHUNK 4096
/* How a recording is made: chunk samples a call at most, measured (1) or
 * the ring's alone (0). */
typedef struct cli_recording {
    size_t chunk;
    int measured;
} cli_recording;
/* cli_record's status when the sink or a signal stopped the recording: not
 * a library status, since the library's CF_ESTOPPED says that a call took
 * its step_limit steps (the CLI installs no event callback). */
#define CLI_STOPPED (-100)
int cli_record(cf_sim *sim, double duration, double fs, cli_recording how, cli_sink sink,
               void *user, cli_summary *sum);
/* What a run measures beside the ring (cf_sim_record_measured), from its
 * options: the housing (housing_mass > 0), the sensor (any stage of it:
 * sensor_frequency, antialias_order or sensor_noise above 0). */
typedef struct cli_measuring {
    int housing;
    int sensor;
} cli_measuring;
cli_measuring cli_measuring_of(const cf_sim_def *d);
int cli_measures(cli_measuring m);
int cli_is_sim_failure(int status);
void cli_summary_rms(const cli_summary *sum, double rms[CLI_SUMMARY_AXES]);
void cli_axis_key(char *key, size_t size, const char *stem, int axis);

/* ranges.c: what a value may be, as help and errors say it, and the hints
 * for a value that looks typed in another unit. */
int cli_opt_allowed(const cli_opt *opt, char *text, size_t size);
int cli_check_range(const cli_opt *opt, double value, const char *what, cli_error *err);
int cli_check_alias(const cli_opt *opt, double value, const char *what, cli_error *err);
void cli_setting_allowed(const cli_setting *setting, char *text, size_t size);
int cli_refuse_setting(const cli_setting *setting, double value, const char *what,
                       cli_error *err);
int cli_unit_hint(const cli_setting *setting, double value, char *text, size_t size);
void cli_note(const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
void cli_speed_note(const cli_args *args);

/* progress.c: a long command's progress line on stderr. */
typedef struct cli_progress {
    int on;
    const char *what; /* the command's name, which starts the line */
    double started;   /* wall time, s, of the start and of the last line */
    double last;
    int width; /* of the longest line drawn, to blank what it leaves */
    int drawn; /* a line is on stderr, not yet ended */
} cli_progress;
int cli_progress_wanted(int quiet, int forced);
void cli_progress_start(cli_progress *p, const char *what, int on);
void cli_progress_show(cli_progress *p, double done, double total, const char *detail);
void cli_progress_end(cli_progress *p);

/* interrupt.c: SIGINT and SIGTERM stop a long command cleanly. */
int cli_interrupt_install(cli_error *err, const char *blame);
int cli_interrupted(void);
int cli_fail_interrupted(cli_error *err, const char *what, const char *when);

/* csv.c: a CSV file that appears complete or not at all, or a stream;
 * out_path.c: which of the two an --out path names; npy.c: a table of
 * numbers as a .npy file instead, where its name ends in .npy. */
typedef struct cli_csv {
    const char *path;  /* as typed, for messages ("stdout" for -) */
    char *target;      /* the file it becomes, links resolved; NULL: a stream */
    char *tmp;         /* the temporary file written until then */
    FILE *file;
    size_t header_len; /* bytes of the header, newline included */
    int errnum;        /* the first write error (an errno), sticky; 0: none */
    int resumed;       /* tmp held rows before this run (journal.c): never removed */
    int digits;        /* significant digits of a CSV's numbers; 0: the fewest that
                        * read back as the same double */
    char *npy_columns; /* a .npy file: its column names, comma-separated; else NULL */
    int npy_fields;    /* its columns */
    unsigned long long npy_rows; /* its rows written */
} cli_csv;
int cli_csv_open(cli_csv *csv, const char *path, const char *header, cli_error *err);
/* A table of numbers (cli_csv_row only): a .npy file where path ends in
 * .npy, else as cli_csv_open. */
int cli_table_open(cli_csv *csv, const char *path, const char *header, cli_error *err);
/* CF_OK, or the refusal of a .npy name for a file of CSV text. */
int cli_csv_text_only(const char *path, cli_error *err);
void cli_csv_row(cli_csv *csv, const double *values, int n);
void cli_csv_text(cli_csv *csv, const char *text, size_t len);
int cli_csv_commit(cli_csv *csv, cli_error *err);
void cli_csv_discard(cli_csv *csv);
/* What is written so far sent to the disk now (a file, not a stream), so
 * that the commit's fsync has only what follows to wait for; for a thread
 * that writes while the run goes on. A failure is the commit's to report. */
void cli_csv_sync_ahead(cli_csv *csv);
int cli_csv_where(cli_csv *csv, cli_error *err);
void cli_summary_aside(const char *path, cli_out *out);
int cli_npy_named(const char *path);
int cli_npy_begin(cli_csv *csv, const char *header, cli_error *err);
void cli_npy_row(cli_csv *csv, const double *values, int n);
int cli_npy_seal(cli_csv *csv);
long long cli_npy_cut(const cli_csv *csv); /* the length cut to whole rows, or -1 */

/* ball_rows.c: simulate --balls, each ball's state at every sample. */
int cli_ball_values(int balls);
void cli_ball_columns(cli_out *out, int balls);
int cli_ball_row(cli_csv *csv, const cf_sim *sim, double t, int balls, double *row);

/* read_file.c: the whole file at path, in memory the caller frees (*text
 * NULL on failure, with err filled in). */
int cli_read_file(const char *path, char **text, size_t *len, cli_error *err);

/* journal.c: a sweep's temporary file under a name fixed by id (a hash of
 * what its rows depend on). A new one, refused when one is there; or, with
 * resume, the one left behind: its text (*kept, *kept_len, to be freed) is
 * handed back and cli_journal_keep cuts it to the len bytes found good and
 * writes on from there. A stream is opened as cli_csv_open opens it. */
int cli_journal_open(cli_csv *csv, const char *path, const char *header, unsigned long long id,
                     int resume, char **kept, size_t *kept_len, cli_error *err);
int cli_journal_keep(cli_csv *csv, size_t len, cli_error *err);

#define CLI_PI 3.14159265358979323846
#define CLI_COUNT(array) ((int)(sizeof(array) / sizeof((array)[0])))

/* Unit conversions for the printed keys (see the top-level help). */
#define CLI_DEG (180.0 / CLI_PI)
#define CLI_MM 1e3
#define CLI_UM 1e6
#define CLI_US 1e6

/* cmd_geometry.c: the defect frequencies FTF, BPFO, BPFI and BSF. */
#define CLI_N_DEFECTS 4
extern const char *const cli_defect_names[CLI_N_DEFECTS];
int cli_defect_frequencies(const cf_bearing *b, double w, double hz[CLI_N_DEFECTS]);
void cli_out_defects(cli_out *out, const char *prefix, const double hz[CLI_N_DEFECTS]);

/* cmd_spectrum.c */
void cli_remove_mean(double *x, size_t n);

/* r/min to rad/s. */
double cli_rpm_to_rad_s(double rpm);

#endif /* CAGEFREE_CLI_H */
