/* gh-solve: effective thermal conductivity by the thermal network model
 * (lib/stage_solve.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "-x | -y | -z | -a [--boundary touch:SKIN|layer:DEPTH] [--box xlo,...,zhi]\n"
    "       [--length box|centres] [--tin T] [--tout T | --gradient G]\n"
    "       [--solver auto|cholmod|cg] [--tol T] [--maxit N] [--threads N]\n"
    "       [--ordering auto|amd|metis] [--mem-limit BYTES] [--warm] [--temps]\n"
    "       [--area A] [-H] [-o FILE] [--progress]\n"
    "       --tensor [--periodic AXES|none | --walls] [solver options] [-o FILE] [FILE]";

enum { O_AXIS = 1, O_PLATES, O_LENGTH, O_TIN, O_TOUT, O_GRADIENT, O_SOLVER,
	O_TOL, O_MAXIT, O_ORDERING, O_MEM, O_TEMPS, O_TENSOR, O_PERIODIC,
	O_WALLS, O_OUT, O_WARM, O_AREA, O_THREADS, O_LAST_OPTION };
/* columns gh-solve never reads (the element model reads rc_eff): not held
 * in memory unless --temps passes the stream on (1.08e6 spheres: 227 MB
 * of the 986 MB peak) */
static const char *const unread[] = { "vx", "vy", "vz", "fx", "fy", "fz",
	"rc", "R_pi", "R_m", "R_pj", NULL };

static const gh_option options[] = {
	{ "-x|-y|-z|-a", O_AXIS, NULL },
	{ "--boundary|--box", O_PLATES, "ARG" },
	{ "--length", O_LENGTH, "box|centres" },
	{ "--tin", O_TIN, "T" },
	{ "--tout", O_TOUT, "T" },
	{ "--gradient", O_GRADIENT, "G" },
	{ "--solver", O_SOLVER, "auto|cholmod|cg" },
	{ "--tol", O_TOL, "T" },
	{ "--maxit", O_MAXIT, "N" },
	{ "--threads", O_THREADS, "N" },
	{ "--ordering", O_ORDERING, "auto|amd|metis" },
	{ "--mem-limit", O_MEM, "BYTES" },
	{ "--temps", O_TEMPS, NULL },
	{ "--tensor", O_TENSOR, NULL },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "--walls", O_WALLS, NULL },
	{ "-o", O_OUT, "FILE" },
	{ "--warm", O_WARM, NULL },
	{ "--area", O_AREA, "A" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_solve_stage_opts so; /* the axes, the conduction's options */
	gh_solve_state state;   /* --warm */
	FILE *out;
	int header_done;
	long frameno;           /* the frame in hand, for the hook */
	gh_frame *f;
	char what[64];          /* --progress: what CG solves */
} ctx;

static const char *
status_name(int st)
{
	return st == AXIS_MAXIT ? "maxit" : st == AXIS_NO_PATH ? "no-path" : "ok";
}

static void
print_tensor(ctx *c, long frame, const char *ts, const char *source,
    const gh_tensor_result *r, int method)
{
	double v[20];
	int k;

	if (gh_tensor_values(r, v))
		eprintf("frame %ld: %s", frame, tool_error());
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\tmethod\tk_xx\tk_xy\tk_xz\tk_yy\tk_yz\tk_zz\t"
		    "k_1\tk_2\tk_3\tv1_x\tv1_y\tv1_z\tv2_x\tv2_y\tv2_z\tv3_x\tv3_y\tv3_z\t"
		    "anisotropy\tasymmetry\tn_removed\tsolver\tresidual\tseconds\tstatus\t"
		    "source\n");
	fprintf(c->out, "%ld\t%s\t%s", frame, ts, r->method);
	for (k = 0; k < 19; k++)
		fprintf(c->out, "\t%.17g", v[k]);
	fprintf(c->out, "\t%.3g\t%zu\t%s\t%.3g\t%.6f\t%s\t%s\n", v[19], r->nremoved,
	    spd_method_name(method), r->residual, r->seconds, status_name(r->status),
	    source);
}

static void
print_row(ctx *c, long frame, const char *ts, const char *source, int ax,
    const gh_axis_result *r, int method)
{
	if (gh_axis_finite(ax, r))      /* the last guard: no row not a number */
		eprintf("frame %ld: %s", frame, tool_error());
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\taxis\tk_eff\tq_in\tq_out\tn_inlet\t"
		    "n_outlet\tn_removed\tlength\tarea\tsolver\tresidual\tseconds\t"
		    "iterations\tstatus\tk_bulk\tsource\n");
	fprintf(c->out, "%ld\t%s\t%c\t%.17g\t%.17g\t%.17g\t%zu\t%zu\t%zu\t%.17g\t%.17g\t"
	    "%s\t%.3g\t%.6f\t%ld\t%s\t%.17g\t%s\n", frame, ts, 'x' + ax, r->k, r->qin,
	    r->qout, r->nin, r->nout, r->nremoved, r->L, r->area,
	    spd_method_name(method), r->residual, r->seconds, r->iterations,
	    status_name(r->status), r->kbulk, source);
}

static void
warn_status(long frame, int ax, const gh_axis_result *r, const gh_solve_opts *so)
{
	if (r->status == AXIS_NO_PATH)
		weprintf("frame %ld: axis %c: no path from inlet to outlet (%zu inlet, %zu "
		    "outlet particles): k_eff = 0", frame, 'x' + ax, r->nin, r->nout);
	else if (r->status == AXIS_MAXIT)
		weprintf("frame %ld: axis %c: CG stopped at %ld iterations (--maxit), "
		    "residual %.3g above --tol %.3g: k_eff not converged", frame, 'x' + ax,
		    r->iterations, r->residual, so->tol);
}

/* a method that does not fit the frame's edges is refused */
static int
frame_mask(const ctx *c, const gh_frame *f, long frameno)
{
	int pm = gh_frame_periodic(f);
	char b1[4], b2[4];

	if (c->so.periodic < 0 || c->so.periodic == pm)
		return pm;
	if (c->so.periodic == 0)
		eprintf("frame %ld: the edges wrap across the periodic faces (periodic "
		    "axes %s): --walls and --periodic none need a walled frame (search "
		    "the edges with gh-neighbors --periodic none)", frameno, gh_axes_name(pm, b1));
	eprintf("frame %ld: --periodic %s needs edges searched periodic along exactly "
	    "those axes (this frame: %s)", frameno, gh_axes_name(c->so.periodic, b1),
	    gh_axes_name(pm, b2));
}

/* the stage's rows and warnings, as they come */
static void
tensor_done(ctx *c, const gh_solve_event *ev)
{
	const gh_tensor_result *tr = ev->tr;
	char b1[4], b2[4];
	long frameno = c->frameno;

	if (ev->pmask && ev->pmask != 7) {
		gh_axes_name(ev->pmask, b1);
		gh_axes_name(7 & ~ev->pmask, b2);
		weprintf("frame %ld: --tensor on a sample periodic along %s only: the "
		    "block k_ab, a and b in %s, by the macroscopic gradient with the walled "
		    "faces insulated; the entries with a walled axis (%s) are not defined "
		    "by it and are printed as 0 (k along a walled axis: gh-solve -%c, "
		    "between plates)", frameno, b1, b1, b2, b2[0]);
	}
	if (tr->nopath)
		weprintf("frame %ld: tensor: no connected component spans the periodic "
		    "cell along %s: those rows and columns of K are 0", frameno,
		    gh_axes_name(tr->nopath, b1));
	if (tr->status == AXIS_MAXIT)
		weprintf("frame %ld: tensor: CG stopped at --maxit, residual %.3g above "
		    "--tol %.3g: K not converged", frameno, tr->residual, c->so.co.solve.tol);
	print_tensor(c, frame_index(c->f, frameno), timestep(c->f), frame_source(c->f), tr,
	    ev->method);
}

static int
solved(void *arg, const gh_solve_event *ev)
{
	ctx *c = arg;
	long frameno = c->frameno;
	const gh_axis_result *r = ev->res;

	switch (ev->what) {
	case GH_SOLVE_START:
		snprintf(c->what, sizeof c->what, "frame %ld, axis %c", frameno, 'x' + ev->ax);
		break;
	case GH_SOLVE_GRADIENT:
		if (ev->tr->status == AXIS_MAXIT)
			weprintf("frame %ld: periodic axes: CG stopped at --maxit, residual "
			    "%.3g above --tol %.3g: k_eff not converged", frameno,
			    ev->tr->residual, c->so.co.solve.tol);
		break;
	case GH_SOLVE_TENSOR:
		tensor_done(c, ev);
		break;
	case GH_SOLVE_AXIS:
		if (ev->from_gradient && r->status == AXIS_NO_PATH)
			weprintf("frame %ld: axis %c: no connected component spans the "
			    "periodic cell: k_eff = 0", frameno, 'x' + ev->ax);
		if (!ev->from_gradient) {
			warn_status(frameno, ev->ax, r, &c->so.co.solve);
			check_plates(ev->N, ev->ax, ev->box, r->nin, r->nout, frameno,
			    !c->so.area);
		}
		print_row(c, frame_index(c->f, frameno), timestep(c->f), frame_source(c->f),
		    ev->ax, r, ev->method);
		break;
	}
	return 0;
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_solve_stage_opts so = c->so;

	c->frameno = frameno;
	c->f = f;
	if (progress_enabled()) {       /* CG's iterations and residual */
		so.co.solve.progress = progress_cg;
		so.co.solve.progress_ctx = c->what;
		snprintf(c->what, sizeof c->what, "frame %ld", frameno);
	}
	frame_mask(c, f, frameno);      /* the tool's words for a mismatch */
	if (gh_stage_solve(f, &so, &c->state))
		eprintf("frame %ld: %s", frameno, tool_error());
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	const char *ofile = NULL;
	int o, any = 0;
	char given[O_LAST_OPTION];   /* options given, for the conflicts */
	gh_args a;

	memset(&c, 0, sizeof c);
	memset(given, 0, sizeof given);
	c.so.periodic = -1;
	c.so.hook = solved;
	c.so.hook_ctx = &c;
	c.so.co.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.so.co.tin = 293;
	c.so.co.gradient = 400;
	c.so.co.solve.method = SOLVE_AUTO;
	c.so.co.solve.tol = 1e-10;
	c.so.co.solve.ordering = 2;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END) {
		if (o > 0 && o < O_LAST_OPTION)
			given[o] = 1;
		switch (o) {
		case O_AXIS: opt_axes(&a, c.so.axes); any = 1; break;
		case O_PLATES: opt_plates(&a, &c.so.co.plates); break;
		case O_LENGTH:
			if (!strcmp(a.arg, "box")) c.so.co.length_centres = 0;
			else if (!strcmp(a.arg, "centres") || !strcmp(a.arg, "centers"))
				c.so.co.length_centres = 1;
			else usage_error("--length: box or centres");
			break;
		case O_TIN: c.so.co.tin = opt_double(&a); break;
		case O_TOUT: c.so.co.tout = opt_double(&a); c.so.co.have_tout = 1; break;
		case O_GRADIENT: c.so.co.gradient = opt_double(&a); break;
		case O_SOLVER:
			if (!strcmp(a.arg, "auto")) c.so.co.solve.method = SOLVE_AUTO;
			else if (!strcmp(a.arg, "cholmod")) c.so.co.solve.method = SOLVE_CHOLMOD;
			else if (!strcmp(a.arg, "cg")) c.so.co.solve.method = SOLVE_CG;
			else usage_error("--solver: auto, cholmod or cg");
			break;
		case O_TOL: c.so.co.solve.tol = opt_double(&a); c.so.tol_given = 1; break;
		case O_MAXIT: c.so.co.solve.maxit = opt_long(&a, 1); break;
		case O_THREADS:
			c.so.co.solve.threads = (int)opt_long(&a, 1);
			if (c.so.co.solve.threads > GH_CG_THREADS)
				usage_error("--threads %d: at most %d", c.so.co.solve.threads, GH_CG_THREADS);
			break;
		case O_ORDERING:
			if (!strcmp(a.arg, "amd")) c.so.co.solve.ordering = 0;
			else if (!strcmp(a.arg, "metis")) c.so.co.solve.ordering = 1;
			else if (!strcmp(a.arg, "auto")) c.so.co.solve.ordering = 2;
			else usage_error("--ordering: amd, metis or auto");
			break;
		case O_MEM:
			if (!((c.so.co.solve.mem_limit = opt_double(&a)) > 0))
				usage_error("--mem-limit: a positive number of bytes, not '%s'", a.arg);
			break;
		case O_WARM: c.state.warm = 1; break;
		case O_AREA:
			if (!((c.so.area = opt_double(&a)) > 0) || !isfinite(c.so.area))
				usage_error("--area: a cross-section in m2 > 0, not '%s'", a.arg);
			break;
		case O_TEMPS: c.so.temps = 1; break;
		case O_TENSOR: c.so.tensor = 1; break;
		case O_PERIODIC:
			if ((c.so.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_WALLS: c.so.periodic = 0; break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	}
	if (!any && !c.so.tensor)
		usage_error("give an axis (-x, -y, -z or -a) or --tensor");
	if (c.so.tensor && (any || c.so.temps))
		usage_error("--tensor goes without axes and --temps");
	if (c.so.area && (c.so.tensor || c.so.axes[0] + c.so.axes[1] + c.so.axes[2] != 1))
		usage_error("--area goes with one axis (-x, -y or -z): each axis has its "
		    "own cross-section");
	/* an option that would be accepted and ignored is an error */
	if (given[O_TOUT] && given[O_GRADIENT])
		usage_error("--tout and --gradient exclude each other (T_out = T_in - "
		    "gradient x L)");
	if (c.so.tensor && (given[O_WARM] || given[O_TIN] || given[O_TOUT] ||
	    given[O_GRADIENT] || given[O_LENGTH]))
		usage_error("--tensor solves unit gradients: --warm, --tin, --tout, "
		    "--gradient and --length do not apply");
	if (c.so.co.solve.method == SOLVE_CHOLMOD && (given[O_MAXIT] || given[O_TOL] ||
	    given[O_THREADS]))
		usage_error("--maxit, --tol and --threads are CG's: --solver cholmod is direct");
	if (!(c.so.co.solve.tol > 0 && c.so.co.solve.tol < 1))
		usage_error("--tol: a relative residual in (0, 1)");
	if (c.so.co.have_tout ? !(c.so.co.tout < c.so.co.tin) : !(c.so.co.gradient > 0))
		usage_error("need T_out < T_in (a positive gradient)");
	if (c.so.temps)
		refuse_tty_stdout();
	c.out = report_open(ofile, c.so.temps);
	filter_skip(unread);
	filter(process, &c, c.so.temps, c.out);
	if (getenv("GH_DEBUG") && c.state.warm)
		weprintf("--warm: %ld orderings computed, %ld reused", c.state.ordered,
		    c.state.reused);
	gh_solve_state_free(&c.state);
	report_close(c.out, ofile);
	close_stdout();
	return 0;
}
