/* gh-transient: how a packing heats up, particle temperatures in time. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "--times LIST [--t0 T|column:NAME] --hold 'AXIS<VALUE[:T]'|'AXIS>VALUE[:T]' ...\n"
    "       [--scheme bdf2|cn|be] [--dt STEP | --tol TOL] [--solver auto|cholmod|cg]\n"
    "       [--cg-tol T] [-s FILE] [--set KEY=VALUE] [-v] [-H] [-o FILE] [--progress]\n"
    "       --times LIST -x|-y|-z [--boundary touch:SKIN|layer:DEPTH] [--box ...]\n"
    "       [--tin T] [--tout T | --gradient G] [--t0 T] [...] [FILE]";

enum { O_TIMES = 1, O_T0, O_HOLD, O_SCHEME, O_DT, O_TOL, O_SOLVER, O_CGTOL,
	O_SCENE, O_AXIS, O_PLATES, O_TIN, O_TOUT, O_GRADIENT, O_VERBOSE, O_OUT,
	O_LAST_OPTION };
static const gh_option options[] = {
	{ "--times", O_TIMES, "LIST" },
	{ "--t0", O_T0, "T|column:NAME" },
	{ "--hold", O_HOLD, "AXIS<VALUE:T" },
	{ "--scheme", O_SCHEME, "bdf2|cn|be" },
	{ "--dt", O_DT, "STEP" },
	{ "--tol", O_TOL, "TOL" },
	{ "--solver", O_SOLVER, "auto|cholmod|cg" },
	{ "--cg-tol", O_CGTOL, "T" },
	{ "-s|--set", O_SCENE, "ARG" },
	{ "-x|-y|-z", O_AXIS, NULL },
	{ "--boundary|--box", O_PLATES, "ARG" },
	{ "--tin", O_TIN, "T" },
	{ "--tout", O_TOUT, "T" },
	{ "--gradient", O_GRADIENT, "G" },
	{ "-v", O_VERBOSE, NULL },
	{ "-o", O_OUT, "FILE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_transient_stage st;  /* the stage's options, the holds, the times */
	double *times;
	gh_hold *holds;
	int verbose, header_done;
	gh_scene_args sargs;
	FILE *out;
	long frameno;
} ctx;

/* --set KEY=VALUE here: the heat capacities only (solid.rho, solid.cp and
 * their per-type keys); the conductances are the edges' R, made upstream by
 * gh-resist, so any other key would be accepted and do nothing */
static void
check_set(const char *kv)
{
	size_t n = strcspn(kv, "=");

	if (gh_transient_key(kv))
		return;
	usage_error("--set %.*s: gh-transient takes the conductances from the edges' R "
	    "(set it on gh-neighbors and gh-resist); here only solid.rho, solid.cp "
	    "and their per-type keys apply", (int)n, kv);
}

/* temperatures are absolute (K): above 0, and at most 1e9 K, so that
 * differences, squares and sums of them cannot overflow */
static void
check_kelvin(const char *what, double T)
{
	if (!(T > 0 && T <= 1e9))
		usage_error("%s: temperature %g K is outside (0, 1e9] K", what, T);
}

static void
parse_hold(ctx *c, const char *s)
{
	gh_hold h;

	if (gh_parse_hold(s, &h))
		usage_error("--%s", tool_error());
	c->holds = ereallocarray(c->holds, c->st.nholds + 1, sizeof *c->holds);
	c->holds[c->st.nholds++] = h;
	c->st.holds = c->holds;
}

/* the scene about to be taken: an override said once */
static int
said(void *arg, gh_frame *f)
{
	ctx *c = arg;
	gh_scene sc;

	frame_scene(f, c->frameno, &c->sargs, &sc);
	return 0;
}

/* the output frame of time k: the input frame with T and the metadata,
 * and its row */
static int
emit(void *arg, gh_frame *f, const gh_transient_event *ev)
{
	ctx *c = arg;
	const gh_transient_stats *st = ev->st;

	if (gh_frame_write(stdout, f))
		eprintf("%s", tool_error());
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\ttime\tmean_T\tmean_T_free\theat\tq_held\t"
		    "steps\trejected\tfactorisations\tseconds\tsource\n");
	fprintf(c->out, "%ld\t%s\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%ld\t%ld\t%ld\t%.6f\t%s\n",
	    frame_index(f, c->frameno), timestep(f), ev->t, ev->mean_T, ev->mean_T_free,
	    ev->heat, ev->q_held, st->steps, st->rejected, st->factorisations,
	    now_seconds() - c->st.start, frame_source(f));
	progress("frame %ld: t = %g s (%zu of %zu output times), %ld steps, mean T "
	    "%.6g K", c->frameno, ev->t, ev->k + 1, c->st.nt, st->steps, ev->mean_T);
	return 0;
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_transient_stats st;

	c->frameno = frameno;
	if (gh_stage_transient(f, &c->st, &st))
		eprintf("frame %ld: %s", frameno, tool_error());
	if (c->verbose)
		weprintf("frame %ld: %ld steps (%ld rejected), %ld factorisations, %ld CG "
		    "iterations, h0 %.6g s, largest step %.6g s, last %.6g s, %.3f s", frameno,
		    st.steps, st.rejected, st.factorisations, st.iterations, st.h0, st.hmax,
		    st.hlast, st.seconds);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	const char *ofile = NULL;
	int o, axes[3] = { 0, 0, 0 }, have_dt = 0, have_scheme = 0;
	char given[O_LAST_OPTION] = { 0 };   /* options given, for the conflicts */
	gh_args a;

	memset(&c, 0, sizeof c);
	c.st.axis = -1;
	c.st.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.st.tin = 293;
	c.st.gradient = 400;
	c.st.op.scheme = TR_BDF2;
	c.st.op.solve.method = SOLVE_AUTO;
	c.st.op.solve.tol = 1e-10;
	c.st.scene = &c.sargs;
	c.st.said = said;
	c.st.emit = emit;
	c.st.ctx = &c;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END) {
		if (o > 0 && o < O_LAST_OPTION)
			given[o] = 1;
		switch (o) {
		case O_TIMES:
			if (gh_parse_times(a.arg, &c.times, &c.st.nt))
				usage_error("--%s", tool_error());
			c.st.times = c.times;
			break;
		case O_T0:
			if (!strncmp(a.arg, "column:", 7)) {
				if (!a.arg[7])
					usage_error("--t0 column:NAME: a column name after 'column:'");
				c.st.t0col = a.arg + 7;
				c.st.have_t0 = 0;          /* the last --t0 given */
				break;
			}
			c.st.t0 = opt_double(&a);
			c.st.have_t0 = 1;
			c.st.t0col = NULL;
			break;
		case O_HOLD: parse_hold(&c, a.arg); break;
		case O_SCHEME:
			if (!strcmp(a.arg, "bdf2")) c.st.op.scheme = TR_BDF2;
			else if (!strcmp(a.arg, "cn")) c.st.op.scheme = TR_CN;
			else if (!strcmp(a.arg, "be")) c.st.op.scheme = TR_BE;
			else usage_error("--scheme: bdf2, cn or be");
			have_scheme = c.st.op.scheme != TR_BDF2;
			break;
		case O_DT:
			if (!((c.st.op.dt = opt_double(&a)) > 0))
				usage_error("--dt must be positive");
			have_dt = 1;
			break;
		case O_TOL:
			if (!((c.st.op.tol = opt_double(&a)) > 0))
				usage_error("--tol must be positive");
			c.st.have_tol = 1;
			break;
		case O_SOLVER:
			if (!strcmp(a.arg, "auto")) c.st.op.solve.method = SOLVE_AUTO;
			else if (!strcmp(a.arg, "cholmod")) c.st.op.solve.method = SOLVE_CHOLMOD;
			else if (!strcmp(a.arg, "cg")) c.st.op.solve.method = SOLVE_CG;
			else usage_error("--solver: auto, cholmod or cg");
			break;
		case O_CGTOL:
			if (!((c.st.op.solve.tol = opt_double(&a)) > 0))
				usage_error("--cg-tol must be positive");
			break;
		case O_SCENE:
			if (strcmp(a.name, "-s"))
				check_set(a.arg);
			opt_scene(&a, &c.sargs);
			break;
		case O_AXIS:
			opt_axes(&a, axes);
			if (axes[0] + axes[1] + axes[2] != 1)
				usage_error("one axis: -x, -y or -z");
			c.st.axis = axes[0] ? 0 : axes[1] ? 1 : 2;
			break;
		case O_PLATES: opt_plates(&a, &c.st.plates); break;
		case O_TIN: c.st.tin = opt_double(&a); break;
		case O_TOUT: c.st.tout = opt_double(&a); c.st.have_tout = 1; break;
		case O_GRADIENT: c.st.gradient = opt_double(&a); break;
		case O_VERBOSE: c.verbose = 1; break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	}
	if (!c.st.nt)
		usage_error("--times LIST is required");
	if (!c.st.nholds && c.st.axis < 0 && !c.st.t0col)
		usage_error("hold some particles: --hold, or the plates of -x, -y or -z "
		    "(or start from a field, --t0 column:NAME)");
	if (c.st.nholds && c.st.axis >= 0)
		usage_error("--hold and the plates (-x, -y, -z) exclude each other");
	/* an option accepted and ignored is an error */
	if (c.st.nholds && (given[O_TIN] || given[O_TOUT] || given[O_GRADIENT] ||
	    given[O_PLATES]))
		usage_error("--hold sets the held particles' temperatures: --tin, --tout, "
		    "--gradient, --boundary and --box are for the plates (-x, -y, -z)");
	if (given[O_TOUT] && given[O_GRADIENT])
		usage_error("--tout and --gradient exclude each other");
	if (given[O_CGTOL] && c.st.op.solve.method == SOLVE_CHOLMOD)
		usage_error("--cg-tol is CG's: --solver cholmod is direct");
	if (have_dt && c.st.have_tol)
		usage_error("--dt and --tol exclude each other");
	if (c.st.have_tol && have_scheme)
		usage_error("--tol: the adaptive step is --scheme bdf2 only");
	if (have_scheme && !have_dt)
		usage_error("--scheme %s needs --dt", c.st.op.scheme == TR_CN ? "cn" : "be");
	if (c.st.axis >= 0 && (c.st.have_tout ? !(c.st.tout < c.st.tin) : !(c.st.gradient > 0)))
		usage_error("need T_out < T_in (a positive gradient)");
	if (c.st.have_t0)
		check_kelvin("--t0", c.st.t0);
	check_kelvin("--tin", c.st.tin);
	if (c.st.have_tout)
		check_kelvin("--tout", c.st.tout);
	for (o = 0; o < c.st.nholds; o++)
		if (!isnan(c.holds[o].T))
			check_kelvin(c.holds[o].text, c.holds[o].T);
	refuse_tty_stdout();
	c.out = report_open(ofile, 1);
	filter(process, &c, 0, c.out);
	report_close(c.out, ofile);
	close_stdout();
	scene_args_free(&c.sargs);
	gh_transient_stage_free(&c.st);
	free(c.times);
	free(c.holds);
	return 0;
}
