/* What every tool shares and lib/ does not do: the command line (one
 * option parser, usage, the common options), where reports go, and the
 * exits.  tools/tool.c. */
#ifndef GH_TOOL_H
#define GH_TOOL_H

#include "gh.h"
#include "stage.h"

/* ---- options: a table per tool ----------------------------------------- */
typedef struct {
	const char *names;      /* "-o", "--tol", or aliases "--centres|--centers" */
	int id;                 /* > 0, what opt_next returns */
	const char *arg;        /* the argument's name ("FILE"), NULL for a flag */
} gh_option;

typedef struct {
	int argc, i;
	char **argv;
	const gh_option *table;
	const char *usage;
	const char *name;       /* the option as given, for messages */
	const char *arg;        /* its argument, or the operand */
	const char *cluster;    /* the rest of "-xz" */
	char flag[3];
	int no_more;            /* after "--" */
} gh_args;

enum { OPT_END = 0, OPT_OPERAND = -1, OPT_PROGRESS = 999 };
/* --progress, for the tables of the tools that report progress; handled
 * inside opt_next (sets opt_progress) */
#define OPT_PROGRESS_ENTRY { "--progress", OPT_PROGRESS, NULL }
extern int opt_progress;
/* --keep COLS and --drop COLS (gh-read, gh-neighbors, gh-resist): the
 * columns the tool writes, by name, comma-separated; in the table as
 * OPT_COLUMNS_ENTRIES, handled by `case OPT_KEEP: case OPT_DROP:
 * opt_columns(&a); break;`; filter() and select_columns() apply them */
enum { OPT_KEEP = 997, OPT_DROP = 998 };
#define OPT_COLUMNS_ENTRIES { "--keep", OPT_KEEP, "COLS" }, \
	{ "--drop", OPT_DROP, "COLS" }
void opt_columns(const gh_args *);
/* -H (--no-header), a common option: a tool that prints TSV prints its
 * header line only when this is 0, so that outputs join with cat */
extern int opt_noheader;
/* setprogname(argv[0]) and the table; the common options (-h, -V) are
 * everyone's and handled inside opt_next */
void opt_init(gh_args *, int argc, char **argv, const gh_option *, const char *usage);
/* the next option's id (its argument in ->arg: the next word whatever it
 * is, or after '=' in --name=value), OPT_OPERAND (->arg), or OPT_END */
int opt_next(gh_args *);
/* a filter's optional FILE operand, like cat's (none or "-": stdin), for
 * filter(): `case OPT_OPERAND: opt_input(&a); break;` */
void opt_input(const gh_args *);
double opt_double(const gh_args *);          /* ->arg as a number */
long opt_long(const gh_args *, long min);
_Noreturn void usage_error(const char *fmt, ...); /* message + exit 2 */
/* gh_error() with the tool's flag or stage for what it is about (lib
 * speaks of quantities: gh_fail_about) */
const char *tool_error(void);

/* the options of several tools, as one case each */
void opt_axes(const gh_args *, int axes[3]);   /* -x -y -z -a (and -xz) */
void opt_plates(const gh_args *, gh_plates *); /* --boundary, --box */
void opt_scene(const gh_args *, gh_scene_args *); /* -s FILE, --set K=V */

/* ---- output ------------------------------------------------------------ */
void close_stdout(void);             /* check stdout at exit */
void refuse_tty_stdout(void);        /* binary to a terminal: refuse */
FILE *report_open(const char *path, int stream_on_stdout); /* -o FILE */
void report_close(FILE *, const char *path);

/* ---- progress on stderr: with --progress, or when stderr is a terminal;
 * nothing in a tool's first second, then a line a second at most ---------- */
int progress_enabled(void);
void progress(const char *fmt, ...);       /* a line, if one is due */
void progress_done(const char *fmt, ...);  /* the last line */
/* gh_solve_opts.progress: what (a string) names the solve */
void progress_cg(void *what, long iterations, double residual);

/* ---- frames: lib's statuses made exits ----------------------------------- */
/* gh_filter or exit; counts the frames for progress() */
void filter(gh_process *, void *ctx, int pass_on, FILE *report);
/* before filter(): columns (NULL-terminated names) the tool never reads,
 * checked and not kept in memory when it passes nothing on (gh_reader) */
void filter_skip(const char *const *cols);
void view(gh_frame *, long frameno, int need, gh_net *);
/* --keep/--drop on a frame about to be written (filter() does it after
 * process()); exits when a name is no column of the frame */
void select_columns(gh_frame *, long frameno);
gh_table *need_table(gh_frame *, long frameno, const char *name);
void *need_col(void *col_or_null, long frameno);   /* exits on NULL */
gh_table *add_table(gh_frame *, const char *name, size_t nrows);
void *add_col(gh_table *, const char *name, int type);
/* the frame's scene with the tool's options; says once on stderr when the
 * options override the scene the stream carries */
void frame_scene(gh_frame *, long frameno, const gh_scene_args *, gh_scene *);
/* frame_scene, resolved for the frame's mean radius (which effects, the
 * numbers of the formulas); exits with a message naming the frame */
void frame_physics(gh_frame *, long frameno, const gh_scene_args *, gh_scene *,
    gh_physics *);
/* once a run each: a warning when the plates' layers differ by more than a
 * factor 3 in particles, and (check_cover) when the particles cover less
 * than GH_COVER_MIN of the box's cross-section normal to ax */
#define GH_COVER_MIN 0.9
double cross_section_cover(const gh_net *, int ax, const double box[6]);
void check_plates(const gh_net *, int ax, const double box[6], size_t nin,
    size_t nout, long frameno, int check_cover);
/* the frame's "tilt" metadata (LAMMPS' triclinic xy xz yz, m): 1 when a
 * tilt is not 0, 0 orthogonal or absent; exits when malformed */
int frame_tilt(const gh_frame *, long frameno, double t[3]);
/* exits with one line naming what when the frame's cell is tilted */
void refuse_tilt(const gh_frame *, long frameno, const char *what);
const char *timestep(const gh_frame *);     /* "0" when absent */
/* what identifies a frame's rows: its number in gh-read's input (the
 * "index" metadata gh-read writes when its selection skipped frames, else
 * the stream's frameno), and its file ("source", "-" when absent; tabs and
 * newlines in it printed as spaces) */
long frame_index(const gh_frame *, long frameno);
const char *frame_source(const gh_frame *);

#endif
