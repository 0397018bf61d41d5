/* The tools' side of the house: options, usage, reports, exits. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tool.h"

/* ---- options ------------------------------------------------------------ */
enum { OPT_HELP = 1000, OPT_VERSION, OPT_NOHEADER };
static double progress_t0, progress_last;   /* the tool's start, last line */
static const gh_option common[] = {   /* every tool's; a new one is a line */
	{ "-h|--help", OPT_HELP, NULL },
	{ "-V|--version", OPT_VERSION, NULL },
	{ "-H|--no-header", OPT_NOHEADER, NULL },
	{ NULL, 0, NULL }
};

_Noreturn void
usage_error(const char *fmt, ...)
{
	va_list ap;

	fflush(stdout);
	fprintf(stderr, "%s: ", argv0);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, " (%s -h for usage)\n", argv0);
	exit(2);
}

/* the flags and stages of lib's quantities: where a message of lib's is
 * about one (gh_fail_about), the tool names it, before or after; or, where
 * lib's message has its own words for it (word), in their place */
static const struct { const char *about, *pre, *post, *word; } flags[] = {
	{ GH_ABOUT_RADIUS, "", " (give gh-read --radius R)", NULL },
	{ GH_ABOUT_BOX, "--box: ", "", NULL },
	{ GH_ABOUT_BOUNDARY, "--boundary ", "", NULL },
	{ GH_ABOUT_SCENE_ARG, "--set: ", "", NULL },
	{ GH_ABOUT_FACTOR, "", ": use --solver cg", NULL },
	{ GH_ABOUT_EDGES, "", ": run gh-neighbors before this stage (gh-read "
	    "FILE | gh-neighbors | ...)", NULL },
	{ GH_ABOUT_TABLE, "", ": is a stage missing from the pipeline?", NULL },
	{ GH_ABOUT_R, "", ": run gh-resist before this stage (... | "
	    "gh-neighbors | gh-resist | ...)", NULL },
	{ GH_ABOUT_STREAM, "", ": pipe it through gh-read (gh-read FILE | ...)",
	    NULL },
	{ GH_ABOUT_NOT_STREAM, "", ": dumps, VTK, CSV and tsv go through "
	    "gh-read first (gh-read FILE | ...)", NULL },
	{ GH_ABOUT_T0_COLUMN, "--t0 column:", "", "the initial-temperature column " },
	{ GH_ABOUT_HOLD, "--hold ", "", "the hold " },
	{ GH_ABOUT_TOUT, "give --tout or a smaller --gradient", "",
	    "give T_out or a smaller gradient" },
	{ GH_ABOUT_DIRECTED, "gh-directed", "", "the directed resistance" },
	{ GH_ABOUT_WALLS_TENSOR, "gh-solve along an axis", "",
	    "a solve along an axis" },
};

const char *
tool_error(void)
{
	static char m[1400];
	const char *e = gh_error(), *about, *w;
	size_t at, k;

	if (!(about = gh_error_about(&at)))
		return e;
	for (k = 0; k < sizeof flags / sizeof *flags; k++) {
		if (strcmp(about, flags[k].about))
			continue;
		if (!flags[k].word)
			snprintf(m, sizeof m, "%.*s%s%s%s", (int)at, e, flags[k].pre,
			    e + at, flags[k].post);
		else if ((w = strstr(e + at, flags[k].word)))
			snprintf(m, sizeof m, "%.*s%s%s%s", (int)(w - e), e,
			    flags[k].pre, w + strlen(flags[k].word), flags[k].post);
		else
			return e;
		return m;
	}
	return e;
}

void
opt_init(gh_args *a, int argc, char **argv, const gh_option *table, const char *usage)
{
	memset(a, 0, sizeof *a);
	gh_heap_setup();
	setprogname(argv[0]);
	gh_debug = getenv("GH_DEBUG") != NULL;
	a->argc = argc;
	a->argv = argv;
	a->i = 1;
	a->table = table;
	a->usage = usage;
	progress_t0 = now_seconds();
}

/* the entry whose names (one, or several joined by '|') include s[0..n) */
static const gh_option *
lookup(const gh_option *t, const char *s, size_t n)
{
	for (; t && t->names; t++) {
		const char *p = t->names, *e;
		for (;;) {
			e = strchr(p, '|');
			if ((size_t)((e ? e : p + strlen(p)) - p) == n && !strncmp(p, s, n))
				return t;
			if (!e)
				break;
			p = e + 1;
		}
	}
	return NULL;
}

static const gh_option *
find(const gh_args *a, const char *s, size_t n)
{
	const gh_option *o = lookup(a->table, s, n);

	return o ? o : lookup(common, s, n);
}

int opt_noheader;
int opt_progress;

/* -h and -V print and exit: 0 only when the text got out */
static _Noreturn void
print_exit(void)
{
	if (fflush(stdout) == EOF || ferror(stdout))
		eprintf("write error on stdout:");
	exit(0);
}

static int
common_option(gh_args *a, int id)
{
	switch (id) {
	case OPT_HELP:
		printf("usage: %s %s\n", argv0, a->usage);
		print_exit();
	case OPT_VERSION:
		printf("%s (granheat) %s\n", argv0, GH_VERSION);
		print_exit();
	case OPT_NOHEADER:      /* a flag of every tool that prints TSV */
		opt_noheader = 1;
		return opt_next(a);
	case OPT_PROGRESS:      /* in the tables of the tools that report it */
		opt_progress = 1;
		return opt_next(a);
	}
	return id;
}

int
opt_next(gh_args *a)
{
	const gh_option *o;
	const char *s, *eq;

	if (a->cluster && *a->cluster) {       /* -xz: the next letter */
		a->flag[0] = '-';
		a->flag[1] = *a->cluster++;
		a->name = a->flag;
		return common_option(a, find(a, a->flag, 2)->id);
	}
	if (a->i >= a->argc)
		return OPT_END;
	s = a->argv[a->i++];
	a->arg = NULL;
	a->name = s;
	if (a->no_more || s[0] != '-' || !s[1]) {
		a->arg = s;
		return OPT_OPERAND;
	}
	if (!strcmp(s, "--")) {
		a->no_more = 1;
		return opt_next(a);
	}
	if (s[1] == '-' && (eq = strchr(s, '='))) {   /* --name=value */
		static char name[64];
		size_t n = (size_t)(eq - s);
		if (!(o = find(a, s, n)))
			usage_error("unknown option '%.*s'", (int)n, s);
		if (!o->arg)
			usage_error("option '%.*s' takes no argument", (int)n, s);
		snprintf(name, sizeof name, "%.*s", (int)n, s);
		a->name = name;
		a->arg = eq + 1;
		return o->id;
	}
	if ((o = find(a, s, strlen(s)))) {
		if (o->arg) {
			if (a->i >= a->argc)
				usage_error("%s needs an argument (%s)", s, o->arg);
			a->arg = a->argv[a->i++];
		}
		return common_option(a, o->id);
	}
	if (s[1] != '-') {                     /* a cluster of flags: -xz */
		const char *c;
		for (c = s + 1; *c; c++) {
			char f[3] = { '-', *c, 0 };
			if (!(o = find(a, f, 2)) || o->arg)
				usage_error("unknown option '%s'", s);
		}
		a->cluster = s + 1;
		return opt_next(a);
	}
	usage_error("unknown option '%s'", s);
}

static const char *input;      /* opt_input's FILE, NULL: stdin */

void
opt_input(const gh_args *a)
{
	if (input)
		usage_error("one input FILE at most, got '%s' and '%s'", input,
		    a->arg);
	input = a->arg;
}

double
opt_double(const gh_args *a)
{
	double v;

	if (!parse_double(a->arg, &v))
		usage_error("%s: not a number: '%s'", a->name, a->arg);
	return v;
}

long
opt_long(const gh_args *a, long min)
{
	long v;

	if (!parse_long(a->arg, &v) || v < min)
		usage_error("%s: not an integer >= %ld: '%s'", a->name, min, a->arg);
	return v;
}

void
opt_axes(const gh_args *a, int axes[3])
{
	int ax = a->name[1] == 'a' ? -1 : axis_parse(a->name[1]);

	if (ax < 0)
		axes[0] = axes[1] = axes[2] = 1;
	else
		axes[ax] = 1;
}

void
opt_plates(const gh_args *a, gh_plates *p)
{
	const char *arg = a->arg;
	char *end;
	int i;

	if (!strcmp(a->name, "--boundary")) {
		const char *v = strchr(arg, ':');
		gh_args sub = *a;
		if (!strncmp(arg, "touch", 5) && (!arg[5] || v == arg + 5)) {
			p->kind = BND_TOUCH;
			sub.arg = v ? v + 1 : "0.5";
		} else if (!strncmp(arg, "layer:", 6)) {
			p->kind = BND_LAYER;
			sub.arg = v + 1;
		} else {
			usage_error("--boundary: touch:SKIN or layer:DEPTH, not '%s'", arg);
		}
		if ((p->value = opt_double(&sub)) < 0)
			usage_error("--boundary: negative skin or depth");
		return;
	}
	/* --box xlo,xhi,ylo,yhi,zlo,zhi */
	for (i = 0; i < 6; i++) {
		p->box[i] = strtod(arg, &end);
		if (end == arg || (i < 5 && *end != ',') || (i == 5 && *end) ||
		    !isfinite(p->box[i]) || strpbrk(arg, "xX"))
			usage_error("--box: expected xlo,xhi,ylo,yhi,zlo,zhi");
		arg = end + 1;
	}
	for (i = 0; i < 3; i++)
		if (!(p->box[2 * i + 1] > p->box[2 * i]))
			usage_error("--box: hi must exceed lo");
	p->have_box = 1;
}

void
opt_scene(const gh_args *a, gh_scene_args *s)
{
	if (!strcmp(a->name, "-s")) {
		if (scene_args_load(s, a->arg))
			eprintf("%s", tool_error());
	} else if (scene_args_set(s, a->arg)) {
		usage_error("%s", tool_error());
	}
}

/* --keep, --drop: the names, which of the two, the list as given */
static char **colnames;
static int ncolnames, colkeep = -1;
static char *collist;

void
opt_columns(const gh_args *a)
{
	int keep = !strcmp(a->name, "--keep");
	const char *s = a->arg, *e;
	size_t n;

	if (colkeep >= 0 && colkeep != keep)
		usage_error("--keep and --drop exclude each other");
	colkeep = keep;
	for (;;) {
		e = strchr(s, ',');
		n = e ? (size_t)(e - s) : strlen(s);
		if (!n)
			usage_error("%s: column names separated by commas, not '%s'",
			    a->name, a->arg);
		colnames = ereallocarray(colnames, ncolnames + 1, sizeof *colnames);
		colnames[ncolnames] = emalloc(n + 1);
		memcpy(colnames[ncolnames], s, n);
		colnames[ncolnames++][n] = 0;
		if (!e)
			break;
		s = e + 1;
	}
	n = (collist ? strlen(collist) + 1 : 0) + strlen(a->arg) + 1;
	collist = ereallocarray(collist, n, 1);
	if (n == strlen(a->arg) + 1)
		strcpy(collist, a->arg);
	else
		strcat(strcat(collist, ","), a->arg);
}

void
select_columns(gh_frame *f, long frameno)
{
	if (colkeep < 0)
		return;
	if (gh_frame_select_cols(f, colnames, ncolnames, colkeep))
		eprintf("frame %ld: %s: %s", frameno, colkeep ? "--keep" : "--drop",
		    tool_error());
	gh_history_add(f, "%s=%s", colkeep ? "keep" : "drop", collist);
}

/* ---- output ------------------------------------------------------------- */
void
close_stdout(void)
{
	if (fflush(stdout) == EOF || ferror(stdout) || fclose(stdout) == EOF)
		eprintf("write error on stdout:");
}

void
refuse_tty_stdout(void)
{
	if (isatty(STDOUT_FILENO))
		usage_error("refusing to write a binary stream to a terminal "
		    "(pipe it into gh-cat)");
}

/* Where a tool's TSV report goes: FILE, or stdout, or stderr when stdout
 * carries the stream on. */
FILE *
report_open(const char *path, int stream_on_stdout)
{
	FILE *fp;

	if (!path)
		return stream_on_stdout ? stderr : stdout;
	if (!(fp = fopen(path, "w")))
		eprintf("%s: cannot open:", path);
	return fp;
}

void
report_close(FILE *fp, const char *path)
{
	if (path && (ferror(fp) || fclose(fp) == EOF))
		eprintf("%s: write error:", path);
}

/* ---- progress ------------------------------------------------------------- */
/* Lines, never \r: the stages of a pipeline share the terminal.  Nothing in
 * the first second (a short run stays quiet on a terminal), then at most
 * one line a second a tool; the last line when --progress was given or a
 * line was shown. */
#define PROGRESS_EVERY 1.0
static int progress_on = -1, progress_shown;

int
progress_enabled(void)
{
	if (progress_on < 0)
		progress_on = opt_progress || isatty(2);
	return progress_on;
}

static char progress_said[256];     /* the last line's text */

static void
progress_emit(const char *msg)
{
	if (msg != progress_said)
		snprintf(progress_said, sizeof progress_said, "%s", msg);
	fprintf(stderr, "%s: %s (%.1f s)\n", argv0, progress_said,
	    now_seconds() - progress_t0);
	progress_shown = 1;
}

static void
progress_line(const char *fmt, va_list ap)
{
	vsnprintf(progress_said, sizeof progress_said, fmt, ap);
	progress_emit(progress_said);
}

void
progress(const char *fmt, ...)
{
	va_list ap;
	double t;

	if (!progress_enabled())
		return;
	t = now_seconds();
	if (t - progress_t0 < PROGRESS_EVERY || t - progress_last < PROGRESS_EVERY)
		return;
	progress_last = t;
	va_start(ap, fmt);
	progress_line(fmt, ap);
	va_end(ap);
}

void
progress_done(const char *fmt, ...)
{
	va_list ap;
	char now[256];

	if (!progress_enabled() || !(opt_progress || progress_shown))
		return;
	va_start(ap, fmt);
	vsnprintf(now, sizeof now, fmt, ap);
	va_end(ap);
	if (progress_shown && !strcmp(now, progress_said))
		return;         /* the last line said it already */
	progress_emit(now);
}

void
progress_cg(void *what, long iterations, double residual)
{
	progress("%s: CG iteration %ld, residual %.3g", (const char *)what,
	    iterations, residual);
}

/* ---- frames --------------------------------------------------------------- */
typedef struct {
	gh_process *process;
	void *ctx;
	long frames;
} counted;

/* lib's warnings (gh_warn) as the tools' lines: "prog: frame N: ..." */
static long warn_frame;

static void
warn_line(void *ctx, const char *msg)
{
	(void)ctx;
	weprintf("frame %ld: %s", warn_frame, msg);
}

static int
count_frame(gh_frame *f, long frameno, void *arg)
{
	counted *c = arg;
	int rc;

	warn_frame = frameno;
	gh_warn_to(warn_line, NULL);
	rc = c->process(f, frameno, c->ctx);
	if (!rc)
		select_columns(f, frameno);
	c->frames++;
	progress("%ld frame%s done", c->frames, c->frames == 1 ? "" : "s");
	return rc;
}

static const char *const *skip_cols;

void
filter_skip(const char *const *cols)
{
	skip_cols = cols;
}

void
filter(gh_process *process, void *ctx, int pass_on, FILE *report)
{
	counted c = { process, ctx, 0 };
	FILE *in = stdin;
	int rc;

	if (input && strcmp(input, "-") && !(in = fopen(input, "rb")))
		eprintf("%s: cannot open:", input);
	rc = gh_filter_skip(in, in == stdin ? "<stdin>" : input, skip_cols,
	    count_frame, &c, pass_on, report);
	if (in != stdin)
		fclose(in);
	if (rc)
		eprintf("%s", tool_error());
	progress_done("%ld frame%s done", c.frames, c.frames == 1 ? "" : "s");
}

void
view(gh_frame *f, long frameno, int need, gh_net *N)
{
	if (gh_net_view(f, need, N))
		eprintf("frame %ld: %s", frameno, tool_error());
}

gh_table *
need_table(gh_frame *f, long frameno, const char *name)
{
	gh_table *t = gh_table_need(f, name);

	if (!t)
		eprintf("frame %ld: %s", frameno, tool_error());
	return t;
}

void *
need_col(void *col, long frameno)
{
	if (!col)
		eprintf("frame %ld: %s", frameno, tool_error());
	return col;
}

gh_table *
add_table(gh_frame *f, const char *name, size_t nrows)
{
	gh_table *t = gh_table_add(f, name, nrows);

	if (!t)
		eprintf("%s", tool_error());
	return t;
}

void *
add_col(gh_table *t, const char *name, int type)
{
	void *d = gh_col_add(t, name, type);

	if (!d)
		eprintf("%s", tool_error());
	return d;
}

void
frame_scene(gh_frame *f, long frameno, const gh_scene_args *a, gh_scene *s)
{
	static int said;
	char changed[1024];

	if (scene_for_frame(f, a, s, changed, sizeof changed) < 0)
		eprintf("frame %ld: %s", frameno, tool_error());
	if (changed[0] && !said++) {
		gh_nbinfo nb;
		gh_physics p;
		double rmean = gh_mean_radius(f);
		int searched = gh_meta_neighbors(f, &nb) > 0;

		weprintf("frame %ld: -s/--set override the scene the stream carries: %s%s",
		    frameno, changed, searched && nb.cutoff == 0 && rmean > 0 &&
		    !scene_resolve(s, rmean, &p) &&
		    scene_wants_near(&p) ? " (gh-neighbors searched contacts only: the "
		    "near-contacts this scene needs are missing)" : "");
	}
}

void
frame_physics(gh_frame *f, long frameno, const gh_scene_args *a, gh_scene *s,
    gh_physics *p)
{
	frame_scene(f, frameno, a, s);
	if (scene_resolve(s, gh_mean_radius(f), p))
		eprintf("frame %ld: %s", frameno, tool_error());
}

/* the fraction of the box's cross-section normal to ax that the particles'
 * projected squares (side 2r: a lattice's columns tile the section) cover,
 * on a raster of about r/4 (at most 4M cells) */
double
cross_section_cover(const gh_net *N, int ax, const double box[6])
{
	int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
	double l1 = box[2 * a1 + 1] - box[2 * a1], l2 = box[2 * a2 + 1] - box[2 * a2];
	double rm = 0, cell;
	size_t i, n1, n2, hit = 0;
	unsigned char *on;

	if (!N->np || !(l1 > 0) || !(l2 > 0) || !isfinite(l1) || !isfinite(l2))
		return 1;
	for (i = 0; i < N->np; i++)
		rm += N->r[i];
	rm /= N->np;
	cell = rm / 4;
	if (l1 / cell * (l2 / cell) > 4e6)
		cell = sqrt(l1 * l2 / 4e6);
	/* at most 2000 cells along each side (extents 1e300 by 1e-300 made
	 * 7e158 cells of one, a float-to-integer cast out of range: fuzz) */
	if (!(l1 / cell <= 2000) || !(l2 / cell <= 2000))
		cell = fmax(l1, l2) / 2000;
	n1 = (size_t)fmax(1, ceil(l1 / cell));
	n2 = (size_t)fmax(1, ceil(l2 / cell));
	on = ecalloc(n1 * n2, 1);
	for (i = 0; i < N->np; i++) {
		double c1 = N->xyz[a1][i] - box[2 * a1], c2 = N->xyz[a2][i] - box[2 * a2];
		double r = N->r[i];
		long j1, j2, lo1, hi1, lo2, hi2;
		/* cells of the particle's square, clamped before the casts */
		if (!isfinite(c1) || !isfinite(c2) || !isfinite(r))
			continue;
		lo1 = (long)fmax(-1, fmin((double)n1, floor((c1 - r) / cell)));
		hi1 = (long)fmax(-1, fmin((double)n1, floor((c1 + r) / cell)));
		lo2 = (long)fmax(-1, fmin((double)n2, floor((c2 - r) / cell)));
		hi2 = (long)fmax(-1, fmin((double)n2, floor((c2 + r) / cell)));
		for (j1 = lo1 < 0 ? 0 : lo1; j1 <= hi1 && j1 < (long)n1; j1++)
			for (j2 = lo2 < 0 ? 0 : lo2; j2 <= hi2 && j2 < (long)n2; j2++) {
				double d1 = (j1 + 0.5) * cell - c1, d2 = (j2 + 0.5) * cell - c2;
				if (fabs(d1) <= r && fabs(d2) <= r)
					on[(size_t)j1 * n2 + (size_t)j2] = 1;
			}
	}
	for (i = 0; i < n1 * n2; i++)
		hit += on[i];
	free(on);
	return (double)hit / (double)(n1 * n2);
}

void
check_plates(const gh_net *N, int ax, const double box[6], size_t nin,
    size_t nout, long frameno, int check_cover)
{
	static int warned_plates, warned_cover;
	double cover;

	if (!warned_plates && nin && nout && (nin > 3 * nout || nout > 3 * nin)) {
		weprintf("frame %ld: axis %c: warning: %zu inlet and %zu outlet particles, "
		    "more than a factor 3 apart: a face of the sample is not flat (a heap, "
		    "a container that is not a box?); give the plates with --box or "
		    "--boundary layer:DEPTH (gh-solve(1), CONTAINERS)", frameno, 'x' + ax,
		    nin, nout);
		warned_plates = 1;
	}
	if (check_cover && !warned_cover &&
	    (cover = cross_section_cover(N, ax, box)) < GH_COVER_MIN) {
		int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
		double A = (box[2 * a1 + 1] - box[2 * a1]) * (box[2 * a2 + 1] - box[2 * a2]);
		weprintf("frame %ld: axis %c: warning: the particles cover %.0f %% of the "
		    "cross-section k_eff is divided by (%.3g m2, the box's; their projection "
		    "%.3g m2): a container that is not a box (a cylinder covers 79 %%)? "
		    "give its cross-section with --area A (gh-solve(1), CONTAINERS)",
		    frameno, 'x' + ax, 100 * cover, A, cover * A);
		warned_cover = 1;
	}
}

int
frame_tilt(const gh_frame *f, long frameno, double t[3])
{
	int rc = gh_meta_tilt(f, t);

	if (rc < 0)
		eprintf("frame %ld: %s", frameno, tool_error());
	return rc;
}

void
refuse_tilt(const gh_frame *f, long frameno, const char *what)
{
	if (gh_refuse_tilt(f, NULL, what))
		eprintf("frame %ld: %s", frameno, tool_error());
}

const char *
timestep(const gh_frame *f)
{
	const char *ts = gh_meta_get(f, "timestep");

	return ts ? ts : "0";
}

long
frame_index(const gh_frame *f, long frameno)
{
	const char *s = gh_meta_get(f, "index");
	long v;

	return s && parse_long(s, &v) && v >= 0 ? v : frameno;
}

const char *
frame_source(const gh_frame *f)
{
	static char buf[4096];
	const char *s = gh_meta_get(f, "source");
	size_t k;

	if (!s || !*s)
		return "-";
	snprintf(buf, sizeof buf, "%s", s);
	for (k = 0; buf[k]; k++)
		if (buf[k] == '\t' || buf[k] == '\n' || buf[k] == '\r')
			buf[k] = ' ';
	return buf;
}
