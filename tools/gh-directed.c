/* gh-directed: the directed network thermal resistance R (gh-physics(7)). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "-x | -y | -z | -a [--mode paired|all] [--boundary touch:SKIN|layer:DEPTH]\n"
    "       [--box xlo,...,zhi] [--paths] [-H] [-o FILE] [--progress] [FILE]";

enum { O_AXIS = 1, O_MODE, O_PLATES, O_PATHS, O_OUT };
static const gh_option options[] = {
	{ "-x|-y|-z|-a", O_AXIS, NULL },
	{ "--mode", O_MODE, "paired|all" },
	{ "--boundary|--box", O_PLATES, "ARG" },
	{ "--paths", O_PATHS, NULL },
	{ "-o", O_OUT, "FILE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	int axes[3], mode, paths;
	gh_plates plates;
	FILE *out;
	int header_done;
} ctx;

/* the resistors of every axis as the tables paths and path_nodes */
static void
write_paths(gh_frame *f, const gh_paths P[3])
{
	gh_table *t, *tn;
	int32_t *pa, *pp, *pk, *pj, *pi, *po, *na, *nb, *nc, *nd;
	size_t n = 0, m = 0, row = 0, node = 0, k, i;
	double *pr;
	int ax;

	for (ax = 0; ax < 3; ax++)
		for (k = 0, n += P[ax].n; k < P[ax].n; k++)
			m += P[ax].p[k].n;
	t = add_table(f, "paths", n);
	pa = add_col(t, "axis", GH_I32); pp = add_col(t, "path", GH_I32);
	pk = add_col(t, "kind", GH_I32); pj = add_col(t, "joins", GH_I32);
	pi = add_col(t, "hops", GH_I32); pr = add_col(t, "R", GH_F64);
	po = add_col(t, "inlet", GH_I32);
	tn = add_table(f, "path_nodes", m);
	na = add_col(tn, "axis", GH_I32); nb = add_col(tn, "path", GH_I32);
	nc = add_col(tn, "pos", GH_I32); nd = add_col(tn, "particle", GH_I32);
	for (ax = 0; ax < 3; ax++)
		for (k = 0; k < P[ax].n; k++, row++) {
			const gh_path *p = &P[ax].p[k];
			pa[row] = ax; pp[row] = (int32_t)k; pk[row] = p->kind;
			pj[row] = p->joins; pi[row] = (int32_t)p->n - 1; pr[row] = p->R;
			po[row] = p->nodes[0];
			for (i = 0; i < p->n; i++, node++) {
				na[node] = ax; nb[node] = (int32_t)k;
				nc[node] = (int32_t)i; nd[node] = p->nodes[i];
			}
		}
}

/* unwrapped coordinates (dumps with xu yu zu) wrapped into the cell along
 * the periodic axes: the plates and the direction of every edge are those
 * of the wrapped sample.  Returns the arrays to free (NULL where the view's
 * own coordinates serve). */
static double *
wrap_axis(const gh_net *N, int ax, const double dm[6])
{
	double lo = dm[2 * ax], L = dm[2 * ax + 1] - dm[2 * ax], *w = NULL;
	const double *x = N->xyz[ax];
	size_t i;

	for (i = 0; i < N->np; i++)
		if (x[i] < lo || x[i] >= lo + L)
			break;
	if (i == N->np)
		return NULL;        /* inside the cell already: unchanged, bit for bit */
	w = emalloc(N->np * sizeof *w);
	for (i = 0; i < N->np; i++) {
		w[i] = x[i] - L * floor((x[i] - lo) / L);
		if (w[i] >= lo + L)     /* rounding at the high face */
			w[i] -= L;
		if (w[i] < lo)
			w[i] = lo;
	}
	return w;
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_net N;
	double box[6], dm[6], period, *wrapped[3] = { NULL, NULL, NULL }, *own[3];
	gh_paths P[3] = { { 0 } };
	signed char *role;
	int ax, pmask = gh_frame_periodic(f);

	if (pmask)
		refuse_tilt(f, frameno, "gh-directed on a periodic cell");
	view(f, frameno, NET_R | NET_GEOM | NET_NORMAL, &N);
	if (gh_sample_cell(f, pmask, &c->plates, &N, dm))   /* the domain checked */
		eprintf("frame %ld: %s", frameno, gh_error());
	for (ax = 0; ax < 3; ax++) {
		own[ax] = N.xyz[ax];
		if (pmask >> ax & 1 && (wrapped[ax] = wrap_axis(&N, ax, dm)))
			N.xyz[ax] = wrapped[ax];
	}
	role = emalloc(N.np);
	sample_box(&c->plates, N.np, N.xyz, N.r, box);
	for (ax = 0; ax < 3; ax++) {
		gh_directed_result res;
		size_t nin, nout;
		if (!c->axes[ax])
			continue;
		period = pmask >> ax & 1 ? dm[2 * ax + 1] - dm[2 * ax] : 0;
		plates_roles(&c->plates, ax, N.np, N.xyz, N.r, box, role, &nin, &nout);
		if (gh_plates_check(&c->plates, ax, &N, box, role, nin, nout))
			eprintf("frame %ld: axis %c: %s", frameno, 'x' + ax, gh_error());
		check_plates(&N, ax, box, nin, nout, frameno, 0);
		gh_directed_axis(&N, ax, role, nin, nout, period, c->mode, &res, &P[ax]);
		if (!res.nres)
			weprintf("frame %ld: axis %c: no directed path from inlet to outlet: "
			    "R = inf", frameno, 'x' + ax);
		/* the last guard: only R may be inf (no path), nothing is nan */
		if (isnan(res.R) || (isinf(res.R) && res.nres) || !isfinite(res.mean_hops))
			eprintf("frame %ld: axis %c: R = %g, mean_hops = %g: not a number",
			    frameno, 'x' + ax, res.R, res.mean_hops);
		if (!c->header_done++ && !opt_noheader)
			fprintf(c->out, "frame\ttimestep\taxis\tR\tn_resistors\tn_inlet\t"
			    "n_outlet\tn_unreached\tmean_hops\tseconds\tmode\tsource\n");
		fprintf(c->out, "%ld\t%s\t%c\t%.17g\t%zu\t%zu\t%zu\t%zu\t%.17g\t%.6f\t%s\t%s\n",
		    frame_index(f, frameno), timestep(f), 'x' + ax, res.R, res.nres, res.nin, res.nout,
		    res.nunreached, res.mean_hops, res.seconds,
		    c->mode == R_ALL ? "all" : "paired", frame_source(f));
		progress("frame %ld, axis %c: R = %.6g K/W, %zu resistors", frameno,
		    'x' + ax, res.R, res.nres);
	}
	free(role);
	for (ax = 0; ax < 3; ax++) {
		N.xyz[ax] = own[ax];
		free(wrapped[ax]);
	}
	gh_net_free(&N);
	if (c->paths) {
		gh_table_remove(f, "paths");
		gh_table_remove(f, "path_nodes");
		write_paths(f, P);
		gh_history_add(f, "mode=%s paths", c->mode == R_ALL ? "all" : "paired");
	}
	for (ax = 0; ax < 3; ax++)
		gh_paths_free(&P[ax]);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c = { { 0, 0, 0 }, R_PAIRED, 0, GH_PLATES_DEFAULT, NULL, 0 };
	const char *ofile = NULL;
	int o, any = 0;
	gh_args a;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_AXIS: opt_axes(&a, c.axes); any = 1; break;
		case O_MODE:
			if (!strcmp(a.arg, "paired")) c.mode = R_PAIRED;
			else if (!strcmp(a.arg, "all")) c.mode = R_ALL;
			else usage_error("--mode: paired or all");
			break;
		case O_PLATES: opt_plates(&a, &c.plates); break;
		case O_PATHS: c.paths = 1; break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (!any)
		usage_error("give an axis: -x, -y, -z or -a");
	if (c.paths)
		refuse_tty_stdout();
	c.out = report_open(ofile, c.paths);
	filter(process, &c, c.paths, c.out);
	report_close(c.out, ofile);
	close_stdout();
	return 0;
}
