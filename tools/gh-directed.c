/* gh-directed: the directed network thermal resistance R (gh-physics(7);
 * lib/stage_directed.c). */
#include <stdio.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "-x | -y | -z | -a [--mode paired|all] [--boundary touch:SKIN|layer:DEPTH]\n"
    "       [--box xlo,...,zhi] [--paths] [--threads N] [-H] [-o FILE] [--progress]\n"
    "       [FILE]";

enum { O_AXIS = 1, O_MODE, O_PLATES, O_PATHS, O_OUT, O_THREADS };
/* columns gh-directed never reads: not held in memory unless --paths
 * passes the stream on */
static const char *const unread[] = { "vx", "vy", "vz", "fx", "fy", "fz",
	"rc", "rc_eff", "R_pi", "R_m", "R_pj", NULL };

static const gh_option options[] = {
	{ "-x|-y|-z|-a", O_AXIS, NULL },
	{ "--mode", O_MODE, "paired|all" },
	{ "--boundary|--box", O_PLATES, "ARG" },
	{ "--paths", O_PATHS, NULL },
	{ "--threads", O_THREADS, "N" },
	{ "-o", O_OUT, "FILE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_directed_opts o;
	FILE *out;
	int header_done;
	gh_frame *f;
	long frameno;
} ctx;

/* an axis' row, as the stage gives it */
static int
row(void *arg, const gh_directed_event *ev)
{
	ctx *c = arg;
	const gh_directed_result *res = ev->res;
	long frameno = c->frameno;
	int ax = ev->ax;

	check_plates(ev->N, ax, ev->box, ev->nin, ev->nout, frameno, 0);
	if (gh_directed_check(ax, res))   /* the no-path warning, the last guard */
		eprintf("frame %ld: %s", frameno, tool_error());
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\taxis\tR\tn_resistors\tn_inlet\t"
		    "n_outlet\tn_unreached\tmean_hops\tseconds\tmode\tsource\n");
	fprintf(c->out, "%ld\t%s\t%c\t%.17g\t%zu\t%zu\t%zu\t%zu\t%.17g\t%.6f\t%s\t%s\n",
	    frame_index(c->f, frameno), timestep(c->f), 'x' + ax, res->R, res->nres,
	    res->nin, res->nout, res->nunreached, res->mean_hops, res->seconds,
	    c->o.mode == R_ALL ? "all" : "paired", frame_source(c->f));
	progress("frame %ld, axis %c: R = %.6g K/W, %zu resistors", frameno,
	    'x' + ax, res->R, res->nres);
	return 0;
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;

	c->f = f;
	c->frameno = frameno;
	if (gh_stage_directed(f, &c->o))
		eprintf("frame %ld: %s", frameno, tool_error());
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c = { { { 0, 0, 0 }, R_PAIRED, 0, GH_PLATES_DEFAULT, row, NULL, 0 }, NULL, 0,
	    NULL, 0 };
	const char *ofile = NULL;
	int o, any = 0;
	gh_args a;

	c.o.hook_ctx = &c;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_AXIS: opt_axes(&a, c.o.axes); any = 1; break;
		case O_MODE:
			if (!strcmp(a.arg, "paired")) c.o.mode = R_PAIRED;
			else if (!strcmp(a.arg, "all")) c.o.mode = R_ALL;
			else usage_error("--mode: paired or all");
			break;
		case O_PLATES: opt_plates(&a, &c.o.plates); break;
		case O_PATHS: c.o.paths = 1; break;
		case O_THREADS:
			c.o.threads = (int)opt_long(&a, 1);
			if (c.o.threads > 3)
				usage_error("--threads %d: at most 3 (one an axis)", c.o.threads);
			break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (!any)
		usage_error("give an axis: -x, -y, -z or -a");
	if (c.o.paths)
		refuse_tty_stdout();
	c.out = report_open(ofile, c.o.paths);
	filter_skip(unread);
	filter(process, &c, c.o.paths, c.out);
	report_close(c.out, ofile);
	close_stdout();
	return 0;
}
