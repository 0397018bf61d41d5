/* gh-solve: effective thermal conductivity by the thermal network model. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "-x | -y | -z | -a [--boundary touch:SKIN|layer:DEPTH] [--box xlo,...,zhi]\n"
    "       [--length box|centres] [--tin T] [--tout T | --gradient G]\n"
    "       [--solver auto|cholmod|cg] [--tol T] [--maxit N]\n"
    "       [--ordering auto|amd|metis] [--mem-limit BYTES] [--temps] [-o FILE]\n"
    "       --tensor [--periodic AXES|none | --walls] [solver options] [-o FILE]";

enum { O_AXIS = 1, O_PLATES, O_LENGTH, O_TIN, O_TOUT, O_GRADIENT, O_SOLVER,
	O_TOL, O_MAXIT, O_ORDERING, O_MEM, O_TEMPS, O_TENSOR, O_PERIODIC,
	O_WALLS, O_OUT };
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
	{ "--ordering", O_ORDERING, "auto|amd|metis" },
	{ "--mem-limit", O_MEM, "BYTES" },
	{ "--temps", O_TEMPS, NULL },
	{ "--tensor", O_TENSOR, NULL },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "--walls", O_WALLS, NULL },
	{ "-o", O_OUT, "FILE" },
	{ NULL, 0, NULL }
};

typedef struct {
	int axes[3], temps, tensor, periodic;  /* periodic: -1 from the frame */
	int tol_given;
	gh_conduct_opts co;
	FILE *out;
	int header_done;
} ctx;

static const char *
status_name(int st)
{
	return st == AXIS_MAXIT ? "maxit" : st == AXIS_NO_PATH ? "no-path" : "ok";
}

static void
print_tensor(ctx *c, long frame, const char *ts, const gh_tensor_result *r, int method)
{
	double S[3][3], w[3], v[3][3], asym = 0, kmax = 0;
	int i, j;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++) {
			S[i][j] = 0.5 * (r->K[i][j] + r->K[j][i]);
			asym = fmax(asym, fabs(r->K[i][j] - r->K[j][i]));
			kmax = fmax(kmax, fabs(r->K[i][j]));
		}
	sym3_eigen(S, w, v);
	if (!c->header_done++)
		fprintf(c->out, "frame\ttimestep\tmethod\tk_xx\tk_xy\tk_xz\tk_yy\tk_yz\tk_zz\t"
		    "k_1\tk_2\tk_3\tv1_x\tv1_y\tv1_z\tv2_x\tv2_y\tv2_z\tv3_x\tv3_y\tv3_z\t"
		    "anisotropy\tasymmetry\tn_removed\tsolver\tresidual\tseconds\tstatus\n");
	fprintf(c->out, "%ld\t%s\t%s", frame, ts, r->method);
	fprintf(c->out, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", S[0][0], S[0][1],
	    S[0][2], S[1][1], S[1][2], S[2][2]);
	fprintf(c->out, "\t%.17g\t%.17g\t%.17g", w[0], w[1], w[2]);
	for (j = 0; j < 3; j++)
		fprintf(c->out, "\t%.17g\t%.17g\t%.17g", v[0][j], v[1][j], v[2][j]);
	fprintf(c->out, "\t%.17g\t%.3g\t%zu\t%s\t%.3g\t%.6f\t%s\n",
	    w[2] > 0 ? w[0] / w[2] : 0, kmax > 0 ? asym / kmax : 0, r->nremoved,
	    spd_method_name(method), r->residual, r->seconds, status_name(r->status));
}

static void
print_row(ctx *c, long frame, const char *ts, int ax, const gh_axis_result *r,
    int method)
{
	if (!c->header_done++)
		fprintf(c->out, "frame\ttimestep\taxis\tk_eff\tq_in\tq_out\tn_inlet\t"
		    "n_outlet\tn_removed\tlength\tarea\tsolver\tresidual\tseconds\t"
		    "iterations\tstatus\n");
	fprintf(c->out, "%ld\t%s\t%c\t%.17g\t%.17g\t%.17g\t%zu\t%zu\t%zu\t%.17g\t%.17g\t"
	    "%s\t%.3g\t%.6f\t%ld\t%s\n", frame, ts, 'x' + ax, r->k, r->qin,
	    r->qout, r->nin, r->nout, r->nremoved, r->L, r->area,
	    spd_method_name(method), r->residual, r->seconds, r->iterations,
	    status_name(r->status));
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

/* A periodic cell has no plates: k_eff along an axis is K_aa of the
 * periodic tensor, and q_in = q_out the heat through the cell's face for
 * the gradient asked for. */
static void
periodic_rows(ctx *c, gh_frame *f, long frameno, const gh_tensor_result *tr,
    const double d[6], int method)
{
	int ax;

	for (ax = 0; ax < 3; ax++) {
		gh_axis_result r;
		if (!c->axes[ax])
			continue;
		memset(&r, 0, sizeof r);
		r.k = tr->K[ax][ax];
		r.L = d[2 * ax + 1] - d[2 * ax];
		r.area = (d[2 * ((ax + 1) % 3) + 1] - d[2 * ((ax + 1) % 3)]) *
		    (d[2 * ((ax + 2) % 3) + 1] - d[2 * ((ax + 2) % 3)]);
		r.qin = r.qout = heat_from_k(r.k, c->co.gradient, r.area);
		r.nremoved = tr->nremoved;
		r.residual = tr->residual;
		r.seconds = tr->seconds;
		r.status = tr->status;
		print_row(c, frameno, timestep(f), ax, &r, method);
	}
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_conduct_opts co = c->co;     /* this frame's: the solver chosen for it */
	gh_table *pt, *et;
	gh_net N;
	double box[6];
	size_t k;
	int ax, pmask;
	signed char *role;
	int32_t *perm = NULL;

	view(f, frameno, NET_R, &N);
	spd_choose(&co.solve, N.np, c->tol_given);
	sample_box(&co.plates, N.np, N.xyz, N.r, box);
	pmask = c->periodic >= 0 ? c->periodic : gh_frame_periodic(f);
	if (c->tensor || pmask) {
		gh_tensor_result tr;
		double cell[6];     /* a periodic cell is the domain, else the box */
		if (pmask && pmask != 7)
			eprintf("frame %ld: partially periodic samples are not supported "
			    "(periodic axes %s%s%s)", frameno, pmask & 1 ? "x" : "",
			    pmask & 2 ? "y" : "", pmask & 4 ? "z" : "");
		gh_net_free(&N);
		view(f, frameno, NET_R | NET_GEOM | NET_NORMAL, &N);
		if (pmask != 7 || gh_meta_domain(f, cell) <= 0)
			memcpy(cell, box, sizeof cell);
		if (gh_conduct_tensor(&N, pmask, &co.plates, box, (cell[1] - cell[0]) *
		    (cell[3] - cell[2]) * (cell[5] - cell[4]), &co.solve, &tr))
			eprintf("frame %ld: %s", frameno, gh_error());
		if (tr.status == AXIS_MAXIT)
			weprintf("frame %ld: tensor: CG stopped at --maxit, residual %.3g "
			    "above --tol %.3g", frameno, tr.residual, co.solve.tol);
		if (c->tensor)
			print_tensor(c, frameno, timestep(f), &tr, co.solve.method);
		else
			periodic_rows(c, f, frameno, &tr, cell, co.solve.method);
		gh_net_free(&N);
		return 0;
	}
	role = emalloc(N.np);
	if (co.solve.method == SOLVE_CHOLMOD && c->axes[0] + c->axes[1] + c->axes[2] > 1 &&
	    !(perm = gh_network_order(&N, &co.solve)))
		eprintf("frame %ld: %s", frameno, gh_error());
	pt = need_table(f, frameno, GH_PARTICLES);
	et = need_table(f, frameno, GH_EDGES);
	for (ax = 0; ax < 3; ax++) {
		gh_axis_result res;
		double *T = NULL, *q = NULL;
		char name[16];
		if (!c->axes[ax])
			continue;
		if (c->temps) {
			snprintf(name, sizeof name, "T_%c", 'x' + ax);
			T = add_col(pt, name, GH_F64);
			snprintf(name, sizeof name, "q_%c", 'x' + ax);
			q = add_col(et, name, GH_F64);
		} else {
			T = emalloc(N.np * sizeof *T);
		}
		if (gh_conduct_axis(&N, ax, box, &co, perm, T, role, q, &res))
			eprintf("frame %ld: axis %c: %s", frameno, 'x' + ax, gh_error());
		warn_status(frameno, ax, &res, &co.solve);
		if (c->temps) {
			int32_t *rc;
			snprintf(name, sizeof name, "role_%c", 'x' + ax);
			rc = add_col(pt, name, GH_I32);
			for (k = 0; k < N.np; k++)
				rc[k] = role[k];
			gh_meta_setf(f, ax == 0 ? "solve.x" : ax == 1 ? "solve.y" : "solve.z",
			    "k_eff=%.17g q_in=%.17g q_out=%.17g", res.k, res.qin, res.qout);
		} else {
			free(T);
		}
		print_row(c, frameno, timestep(f), ax, &res, co.solve.method);
	}
	free(role);
	free(perm);
	gh_net_free(&N);
	if (c->temps)
		gh_history_add(f, "temps");
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	const char *ofile = NULL;
	int o, any = 0;
	gh_args a;

	memset(&c, 0, sizeof c);
	c.periodic = -1;
	c.co.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.co.tin = 293;
	c.co.gradient = 400;
	c.co.solve.method = SOLVE_AUTO;
	c.co.solve.tol = 1e-10;
	c.co.solve.ordering = 2;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_AXIS: opt_axes(&a, c.axes); any = 1; break;
		case O_PLATES: opt_plates(&a, &c.co.plates); break;
		case O_LENGTH:
			if (!strcmp(a.arg, "box")) c.co.length_centres = 0;
			else if (!strcmp(a.arg, "centres") || !strcmp(a.arg, "centers"))
				c.co.length_centres = 1;
			else usage_error("--length: box or centres");
			break;
		case O_TIN: c.co.tin = opt_double(&a); break;
		case O_TOUT: c.co.tout = opt_double(&a); c.co.have_tout = 1; break;
		case O_GRADIENT: c.co.gradient = opt_double(&a); break;
		case O_SOLVER:
			if (!strcmp(a.arg, "auto")) c.co.solve.method = SOLVE_AUTO;
			else if (!strcmp(a.arg, "cholmod")) c.co.solve.method = SOLVE_CHOLMOD;
			else if (!strcmp(a.arg, "cg")) c.co.solve.method = SOLVE_CG;
			else usage_error("--solver: auto, cholmod or cg");
			break;
		case O_TOL: c.co.solve.tol = opt_double(&a); c.tol_given = 1; break;
		case O_MAXIT: c.co.solve.maxit = opt_long(&a, 1); break;
		case O_ORDERING:
			if (!strcmp(a.arg, "amd")) c.co.solve.ordering = 0;
			else if (!strcmp(a.arg, "metis")) c.co.solve.ordering = 1;
			else if (!strcmp(a.arg, "auto")) c.co.solve.ordering = 2;
			else usage_error("--ordering: amd, metis or auto");
			break;
		case O_MEM: c.co.solve.mem_limit = opt_double(&a); break;
		case O_TEMPS: c.temps = 1; break;
		case O_TENSOR: c.tensor = 1; break;
		case O_PERIODIC:
			if ((c.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_WALLS: c.periodic = 0; break;
		case O_OUT: ofile = a.arg; break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (!any && !c.tensor)
		usage_error("give an axis (-x, -y, -z or -a) or --tensor");
	if (c.tensor && (any || c.temps))
		usage_error("--tensor goes without axes and --temps");
	if (!(c.co.solve.tol > 0))
		usage_error("--tol must be positive");
	if (c.co.have_tout ? !(c.co.tout < c.co.tin) : !(c.co.gradient > 0))
		usage_error("need T_out < T_in (a positive gradient)");
	if (c.temps)
		refuse_tty_stdout();
	c.out = report_open(ofile, c.temps);
	filter(process, &c, c.temps, c.out);
	report_close(c.out, ofile);
	close_stdout();
	return 0;
}
