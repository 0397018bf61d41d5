/* gh-solve: effective thermal conductivity by the thermal network model. */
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

typedef struct {          /* a frame's theta by particle id, for warm starts */
	double id, theta;
} idtheta;

typedef struct {
	int axes[3], temps, tensor, periodic;  /* periodic: -1 from the frame */
	int tol_given;
	gh_conduct_opts co;
	FILE *out;
	int header_done;
	int warm;               /* --warm */
	double area;            /* --area: the cross-section (m2), else 0 */
	idtheta *prev[3];       /* the previous frame's theta, sorted by id */
	size_t nprev[3];
	double *pid;            /* the previous frame's ids, edges, ordering */
	int32_t *pi, *pj, *pperm;
	size_t pnp, pne;
	long reused, ordered;   /* orderings reused and computed (GH_DEBUG) */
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
	double S[3][3], w[3], v[3][3], asym = 0, kmax = 0;
	int i, j;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++) {
			S[i][j] = 0.5 * (r->K[i][j] + r->K[j][i]);
			asym = fmax(asym, fabs(r->K[i][j] - r->K[j][i]));
			kmax = fmax(kmax, fabs(r->K[i][j]));
		}
	sym3_eigen(S, w, v);
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			if (!isfinite(r->K[i][j]))
				eprintf("frame %ld: tensor: k_%c%c = %g is not finite", frame,
				    'x' + i, 'x' + j, r->K[i][j]);
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\tmethod\tk_xx\tk_xy\tk_xz\tk_yy\tk_yz\tk_zz\t"
		    "k_1\tk_2\tk_3\tv1_x\tv1_y\tv1_z\tv2_x\tv2_y\tv2_z\tv3_x\tv3_y\tv3_z\t"
		    "anisotropy\tasymmetry\tn_removed\tsolver\tresidual\tseconds\tstatus\t"
		    "source\n");
	fprintf(c->out, "%ld\t%s\t%s", frame, ts, r->method);
	fprintf(c->out, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", S[0][0], S[0][1],
	    S[0][2], S[1][1], S[1][2], S[2][2]);
	fprintf(c->out, "\t%.17g\t%.17g\t%.17g", w[0], w[1], w[2]);
	for (j = 0; j < 3; j++)
		fprintf(c->out, "\t%.17g\t%.17g\t%.17g", v[0][j], v[1][j], v[2][j]);
	fprintf(c->out, "\t%.17g\t%.3g\t%zu\t%s\t%.3g\t%.6f\t%s\t%s\n",
	    w[2] > 0 ? w[0] / w[2] : 0, kmax > 0 ? asym / kmax : 0, r->nremoved,
	    spd_method_name(method), r->residual, r->seconds, status_name(r->status),
	    source);
}

/* the last guard: no row goes out with a value that is not a number */
static void
finite(long frame, int ax, const char *name, double v)
{
	if (!isfinite(v))
		eprintf("frame %ld: axis %c: %s = %g is not finite", frame, 'x' + ax, name, v);
}

static void
print_row(ctx *c, long frame, const char *ts, const char *source, int ax,
    const gh_axis_result *r, int method)
{
	finite(frame, ax, "k_eff", r->k);
	finite(frame, ax, "q_in", r->qin);
	finite(frame, ax, "q_out", r->qout);
	finite(frame, ax, "length", r->L);
	finite(frame, ax, "area", r->area);
	finite(frame, ax, "residual", r->residual);
	finite(frame, ax, "k_bulk", r->kbulk);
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

/* A periodic axis has no plates: k_eff along it is K_aa of the gradient
 * solve (the periodic tensor, or the mixed sample's with its walled faces
 * insulated), and q_in = q_out the heat through the box's face normal to
 * it for the gradient asked for.  k_bulk = k_eff: no plate, no edge layer. */
/* Along a periodic axis that no connected component wraps around, nothing
 * carries heat across the cell: row and column a of K are 0, exactly (the
 * solve leaves rounding there, 1e-18 and the like) */
static void
span_check(const gh_net *N, int pmask, const double box[6], gh_tensor_result *tr)
{
	double L[3];
	int a, b;

	for (a = 0; a < 3; a++)
		L[a] = box[2 * a + 1] - box[2 * a];
	tr->nopath = pmask & ~gh_periodic_spans(N, pmask, L);
	for (a = 0; a < 3; a++)
		if (tr->nopath >> a & 1)
			for (b = 0; b < 3; b++)
				tr->K[a][b] = tr->K[b][a] = 0;
}

static void
gradient_row(ctx *c, gh_frame *f, long frameno, int ax, const gh_tensor_result *tr,
    const double box[6], int method)
{
	gh_axis_result r;

	memset(&r, 0, sizeof r);
	r.k = r.kbulk = tr->K[ax][ax];
	r.L = box[2 * ax + 1] - box[2 * ax];
	r.area = (box[2 * ((ax + 1) % 3) + 1] - box[2 * ((ax + 1) % 3)]) *
	    (box[2 * ((ax + 2) % 3) + 1] - box[2 * ((ax + 2) % 3)]);
	r.qin = r.qout = heat_from_k(r.k, c->co.gradient, r.area);
	r.nremoved = tr->nremoved;
	r.residual = tr->residual;
	r.seconds = tr->seconds;
	r.status = tr->status;
	if (tr->nopath >> ax & 1) {
		r.status = AXIS_NO_PATH;
		weprintf("frame %ld: axis %c: no connected component spans the periodic "
		    "cell: k_eff = 0", frameno, 'x' + ax);
	}
	if (!isfinite(r.qin))
		eprintf("frame %ld: axis %c: q_in = k %g x gradient %g x area %g is not "
		    "finite", frameno, 'x' + ax, r.k, c->co.gradient, r.area);
	print_row(c, frame_index(f, frameno), timestep(f), frame_source(f), ax, &r, method);
}

static const char *
axes_name(int mask, char buf[4])
{
	int a, n = 0;

	for (a = 0; a < 3; a++)
		if (mask >> a & 1)
			buf[n++] = 'x' + a;
	buf[n] = 0;
	return n ? buf : "none";
}

/* a method that does not fit the frame's edges is refused */
static int
frame_mask(const ctx *c, const gh_frame *f, long frameno)
{
	int pm = gh_frame_periodic(f);
	char b1[4], b2[4];

	if (c->periodic < 0 || c->periodic == pm)
		return pm;
	if (c->periodic == 0)
		eprintf("frame %ld: the edges wrap across the periodic faces (periodic "
		    "axes %s): --walls and --periodic none need a walled frame (search "
		    "the edges with gh-neighbors --periodic none)", frameno, axes_name(pm, b1));
	eprintf("frame %ld: --periodic %s needs edges searched periodic along exactly "
	    "those axes (this frame: %s)", frameno, axes_name(c->periodic, b1),
	    axes_name(pm, b2));
}

/* ---- warm starts (--warm) ------------------------------------------------ */
static int
cmp_idtheta(const void *a, const void *b)
{
	double x = ((const idtheta *)a)->id, y = ((const idtheta *)b)->id;

	return (x > y) - (x < y);
}

/* the previous frame's theta mapped onto this frame's particles by id,
 * NaN for a particle it did not have; NULL when there is nothing to map */
static double *
warm_guess(const ctx *c, int ax, const double *id, size_t np)
{
	double *g;
	size_t i;

	if (!c->warm || !id || !c->prev[ax])
		return NULL;
	g = emalloc(np * sizeof *g);
	for (i = 0; i < np; i++) {
		idtheta key = { id[i], 0 }, *hit = bsearch(&key, c->prev[ax], c->nprev[ax],
		    sizeof key, cmp_idtheta);
		g[i] = hit ? hit->theta : NAN;
	}
	return g;
}

static void
warm_keep(ctx *c, int ax, const double *id, const double *theta, size_t np)
{
	size_t i;

	free(c->prev[ax]);
	c->prev[ax] = NULL;
	if (!c->warm || !id)
		return;
	c->prev[ax] = emalloc(np * sizeof *c->prev[ax]);
	for (i = 0; i < np; i++) {
		c->prev[ax][i].id = id[i];
		c->prev[ax][i].theta = theta[i];
	}
	qsort(c->prev[ax], np, sizeof *c->prev[ax], cmp_idtheta);
	c->nprev[ax] = np;
}

/* the ordering of the previous frame serves this one while the particles
 * are the same, in the same order, and the pattern is the same edges
 * (sorted by (i, j), as gh-neighbors writes them).  Measured
 * (bench/warmstart.sh): reusing it across a tenth of changed edges made
 * the factor up to 2.5 times slower, so only an unchanged pattern allows. */
static int
same_pattern(const ctx *c, const gh_net *N, const double *id)
{
	size_t a = 0, b = 0, diff = 0;

	if (!c->pperm || !id || N->np != c->pnp || memcmp(id, c->pid, N->np * sizeof *id))
		return 0;
	while (a < N->ne && b < c->pne) {
		long ka = (long)N->i[a] * (long)N->np + N->j[a],
		    kb = (long)c->pi[b] * (long)N->np + c->pj[b];
		if (a && ka < (long)N->i[a - 1] * (long)N->np + N->j[a - 1])
			return 0;           /* not sorted */
		if (ka == kb) a++, b++;
		else if (ka < kb) a++, diff++;
		else b++, diff++;
	}
	diff += (N->ne - a) + (c->pne - b);
	return diff == 0;
}

static void
order_keep(ctx *c, const gh_net *N, const double *id, int32_t *perm)
{
	if (c->pperm == perm)
		return;
	free(c->pid); free(c->pi); free(c->pj); free(c->pperm);
	c->pid = NULL; c->pi = c->pj = c->pperm = NULL;
	if (!c->warm || !id || !perm)
		return;
	c->pnp = N->np;
	c->pne = N->ne;
	c->pid = emalloc(N->np * sizeof *c->pid);
	memcpy(c->pid, id, N->np * sizeof *c->pid);
	c->pi = emalloc((N->ne ? N->ne : 1) * sizeof *c->pi);
	c->pj = emalloc((N->ne ? N->ne : 1) * sizeof *c->pj);
	memcpy(c->pi, N->i, N->ne * sizeof *c->pi);
	memcpy(c->pj, N->j, N->ne * sizeof *c->pj);
	c->pperm = perm;
}

/* the particles' ids as doubles, or NULL without an id column */
static double *
frame_ids(gh_table *pt)
{
	gh_col *col = gh_col_get(pt, "id");
	double *id;
	size_t i;

	if (!col)
		return NULL;
	id = emalloc((pt->nrows ? pt->nrows : 1) * sizeof *id);
	for (i = 0; i < pt->nrows; i++)
		id[i] = gh_col_value(col, i);
	return id;
}

/* network=element (gh-physics(7)): the frame's scene, each particle's
 * conductivity, each contact's radius; NULL kp when the frame's network
 * is another model */
typedef struct { double *kp, *rc, kf, lam; } elem_in;

static int
frame_element(gh_frame *f, long frameno, gh_physics *P)
{
	gh_scene_args none;
	gh_scene s;
	const char *sc = gh_meta_get(f, "scene");

	/* only a scene that names the model is resolved: the paper's frames
	 * go through gh-solve exactly as before */
	if (!sc || !strstr(sc, "network=element"))
		return 0;
	memset(&none, 0, sizeof none);
	frame_physics(f, frameno, &none, &s, P);
	return P->network == NETWORK_ELEMENT;
}

static void
element_inputs(gh_frame *f, long frameno, const gh_net *N, elem_in *ei)
{
	gh_physics P;
	gh_table *pt, *et;
	int32_t *type;
	double *rce;
	size_t i;

	memset(ei, 0, sizeof *ei);
	if (!frame_element(f, frameno, &P))
		return;
	if (P.effects & EFF_RADIATION)
		eprintf("frame %ld: network=element: the model has no radiation yet "
		    "(gh-physics(7)); set effects=-radiation", frameno);
	ei->kf = P.effects & EFF_GAS ? P.kf : 0;
	ei->lam = P.effects & EFF_RAREFACTION ? 2 * P.M * P.mfp : 0;
	pt = need_table(f, frameno, GH_PARTICLES);
	et = need_table(f, frameno, GH_EDGES);
	if (!(type = particle_types(pt)))
		eprintf("frame %ld: %s", frameno, gh_error());
	ei->kp = emalloc((N->np ? N->np : 1) * sizeof *ei->kp);
	for (i = 0; i < N->np; i++)
		ei->kp[i] = particle_k(&P, type[i]);
	free(type);
	ei->rc = emalloc((N->ne ? N->ne : 1) * sizeof *ei->rc);
	rce = gh_f64(et, "rc_eff");
	for (i = 0; i < N->ne; i++) {
		double ri = N->r[N->i[i]], rj = N->r[N->j[i]];
		ei->rc[i] = N->h[i] >= 0 ? 0 : rce ? rce[i] :
		    contact_radius(&P, N->d[i], N->h[i], ri, rj);
	}
}

static int
element_gradient(const gh_net *N, const elem_in *ei, int pmask, const gh_plates *pl,
    const double box[6], double V, gh_solve_opts *so, gh_tensor_result *tr)
{
	if (!ei->kp)
		return pmask == 0 || pmask == 7 ? gh_conduct_tensor(N, pmask, pl, box, V, so, tr) :
		    gh_conduct_mixed(N, pmask, V, so, tr);
	return gh_element_gradient(N, ei->kp, ei->rc, ei->kf, ei->lam, pmask, V, so, tr);
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_conduct_opts co = c->co;     /* this frame's: the solver chosen for it */
	gh_table *pt, *et;
	gh_net N;
	double box[6], V, *id = NULL;
	size_t k;
	int ax, pmask, nwall = 0;
	signed char *role;
	int32_t *perm = NULL;
	gh_tensor_result tr;
	char b1[4], b2[4], what[64];
	elem_in ei;
	gh_physics P;

	if (progress_enabled()) {       /* CG's iterations and residual */
		co.solve.progress = progress_cg;
		co.solve.progress_ctx = what;
		snprintf(what, sizeof what, "frame %ld", frameno);
	}
	pmask = frame_mask(c, f, frameno);
	if (pmask && pmask != 7)
		refuse_tilt(f, frameno, "a sample periodic along some axes only");
	view(f, frameno, NET_R | (c->tensor || pmask || frame_element(f, frameno, &P) ?
	    NET_GEOM | NET_NORMAL : 0), &N);
	element_inputs(f, frameno, &N, &ei);
	spd_choose(&co.solve, N.np, c->tol_given);
	if (gh_sample_cell(f, pmask, &co.plates, &N, box))
		eprintf("frame %ld: %s", frameno, gh_error());
	V = (box[1] - box[0]) * (box[3] - box[2]) * (box[5] - box[4]);
	if (!(isfinite(V) && V > 0))
		eprintf("frame %ld: the sample box has volume %g m3: not a finite positive "
		    "size", frameno, V);
	if (c->tensor) {
		if (pmask == 0 || pmask == 7) {
			if (element_gradient(&N, &ei, pmask, &co.plates, box, V, &co.solve, &tr))
				eprintf("frame %ld: %s", frameno, gh_error());
		} else {
			if (element_gradient(&N, &ei, pmask, &co.plates, box, V, &co.solve, &tr))
				eprintf("frame %ld: %s", frameno, gh_error());
			axes_name(pmask, b1);
			axes_name(7 & ~pmask, b2);
			weprintf("frame %ld: --tensor on a sample periodic along %s only: the "
			    "block k_ab, a and b in %s, by the macroscopic gradient with the walled "
			    "faces insulated; the entries with a walled axis (%s) are not defined "
			    "by it and are printed as 0 (k along a walled axis: gh-solve -%c, "
			    "between plates)", frameno, b1, b1, b2, b2[0]);
		}
		if (pmask) {
			span_check(&N, pmask, box, &tr);
			if (tr.nopath)
				weprintf("frame %ld: tensor: no connected component spans the "
				    "periodic cell along %s: those rows and columns of K are 0",
				    frameno, axes_name(tr.nopath, b1));
		}
		if (tr.status == AXIS_MAXIT)
			weprintf("frame %ld: tensor: CG stopped at --maxit, residual %.3g "
			    "above --tol %.3g: K not converged", frameno, tr.residual,
			    co.solve.tol);
		print_tensor(c, frame_index(f, frameno), timestep(f), frame_source(f), &tr,
		    co.solve.method);
		free(ei.kp); free(ei.rc);
		gh_net_free(&N);
		return 0;
	}
	/* the periodic axes asked for: one gradient solve for them all */
	if (pmask & (c->axes[0] | c->axes[1] << 1 | c->axes[2] << 2)) {
		if (element_gradient(&N, &ei, pmask, &co.plates, box, V, &co.solve, &tr))
			eprintf("frame %ld: %s", frameno, gh_error());
		span_check(&N, pmask, box, &tr);
		if (tr.status == AXIS_MAXIT)
			weprintf("frame %ld: periodic axes: CG stopped at --maxit, residual "
			    "%.3g above --tol %.3g: k_eff not converged", frameno, tr.residual,
			    co.solve.tol);
	}
	for (ax = 0; ax < 3; ax++)
		nwall += c->axes[ax] && !(pmask >> ax & 1);
	role = emalloc(N.np);
	pt = need_table(f, frameno, GH_PARTICLES);
	et = need_table(f, frameno, GH_EDGES);
	if (c->warm)
		id = frame_ids(pt);
	if (!ei.kp && co.solve.method == SOLVE_CHOLMOD && (nwall > 1 || (c->warm && nwall))) {
		if (c->warm && same_pattern(c, &N, id)) {
			perm = c->pperm;
			c->reused++;
		} else {
			if (!(perm = gh_network_order(&N, &co.solve)))
				eprintf("frame %ld: %s", frameno, gh_error());
			c->ordered++;
		}
	}
	for (ax = 0; ax < 3; ax++) {
		gh_axis_result res;
		double *T = NULL, *q = NULL, *guess = NULL, *theta = NULL;
		char name[16];
		if (!c->axes[ax])
			continue;
		if (pmask >> ax & 1) {
			gradient_row(c, f, frameno, ax, &tr, box, co.solve.method);
			continue;
		}
		if (c->temps) {
			snprintf(name, sizeof name, "T_%c", 'x' + ax);
			T = add_col(pt, name, GH_F64);
			snprintf(name, sizeof name, "q_%c", 'x' + ax);
			q = add_col(et, name, GH_F64);
		} else {
			T = emalloc(N.np * sizeof *T);
		}
		if (c->warm && id) {
			if (co.solve.method == SOLVE_CG)
				guess = warm_guess(c, ax, id, N.np);
			theta = emalloc(N.np * sizeof *theta);
		}
		co.guess = guess;
		co.theta = theta;
		snprintf(what, sizeof what, "frame %ld, axis %c", frameno, 'x' + ax);
		if (ei.kp ? gh_element_axis(&N, ei.kp, ei.rc, ei.kf, ei.lam, ax, box, &co, T, role,
		    q, &res) :
		    gh_conduct_axis(&N, ax, box, &co, perm, T, role, q, &res))
			eprintf("frame %ld: axis %c: %s", frameno, 'x' + ax, gh_error());
		warn_status(frameno, ax, &res, &co.solve);
		check_plates(&N, ax, box, res.nin, res.nout, frameno, !c->area);
		if (c->area) {  /* the container's cross-section, not the box's */
			res.k *= res.area / c->area;
			res.kbulk *= res.area / c->area;
			res.area = c->area;
		}
		if (theta)
			warm_keep(c, ax, id, theta, N.np);
		free(guess);
		free(theta);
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
		print_row(c, frame_index(f, frameno), timestep(f), frame_source(f), ax, &res,
		    res.solver ? res.solver : co.solve.method);
	}
	if (c->warm)
		order_keep(c, &N, id, perm);
	else
		free(perm);
	free(id);
	free(role);
	free(ei.kp); free(ei.rc);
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
	char given[O_LAST_OPTION];   /* options given, for the conflicts */
	gh_args a;

	memset(&c, 0, sizeof c);
	memset(given, 0, sizeof given);
	c.periodic = -1;
	c.co.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.co.tin = 293;
	c.co.gradient = 400;
	c.co.solve.method = SOLVE_AUTO;
	c.co.solve.tol = 1e-10;
	c.co.solve.ordering = 2;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END) {
		if (o > 0 && o < O_LAST_OPTION)
			given[o] = 1;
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
		case O_THREADS:
			c.co.solve.threads = (int)opt_long(&a, 1);
			if (c.co.solve.threads > GH_CG_THREADS)
				usage_error("--threads %d: at most %d", c.co.solve.threads, GH_CG_THREADS);
			break;
		case O_ORDERING:
			if (!strcmp(a.arg, "amd")) c.co.solve.ordering = 0;
			else if (!strcmp(a.arg, "metis")) c.co.solve.ordering = 1;
			else if (!strcmp(a.arg, "auto")) c.co.solve.ordering = 2;
			else usage_error("--ordering: amd, metis or auto");
			break;
		case O_MEM:
			if (!((c.co.solve.mem_limit = opt_double(&a)) > 0))
				usage_error("--mem-limit: a positive number of bytes, not '%s'", a.arg);
			break;
		case O_WARM: c.warm = 1; break;
		case O_AREA:
			if (!((c.area = opt_double(&a)) > 0) || !isfinite(c.area))
				usage_error("--area: a cross-section in m2 > 0, not '%s'", a.arg);
			break;
		case O_TEMPS: c.temps = 1; break;
		case O_TENSOR: c.tensor = 1; break;
		case O_PERIODIC:
			if ((c.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_WALLS: c.periodic = 0; break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	}
	if (!any && !c.tensor)
		usage_error("give an axis (-x, -y, -z or -a) or --tensor");
	if (c.tensor && (any || c.temps))
		usage_error("--tensor goes without axes and --temps");
	if (c.area && (c.tensor || c.axes[0] + c.axes[1] + c.axes[2] != 1))
		usage_error("--area goes with one axis (-x, -y or -z): each axis has its "
		    "own cross-section");
	/* an option that would be accepted and ignored is an error */
	if (given[O_TOUT] && given[O_GRADIENT])
		usage_error("--tout and --gradient exclude each other (T_out = T_in - "
		    "gradient x L)");
	if (c.tensor && (given[O_WARM] || given[O_TIN] || given[O_TOUT] ||
	    given[O_GRADIENT] || given[O_LENGTH]))
		usage_error("--tensor solves unit gradients: --warm, --tin, --tout, "
		    "--gradient and --length do not apply");
	if (c.co.solve.method == SOLVE_CHOLMOD && (given[O_MAXIT] || given[O_TOL] ||
	    given[O_THREADS]))
		usage_error("--maxit, --tol and --threads are CG's: --solver cholmod is direct");
	if (!(c.co.solve.tol > 0 && c.co.solve.tol < 1))
		usage_error("--tol: a relative residual in (0, 1)");
	if (c.co.have_tout ? !(c.co.tout < c.co.tin) : !(c.co.gradient > 0))
		usage_error("need T_out < T_in (a positive gradient)");
	if (c.temps)
		refuse_tty_stdout();
	c.out = report_open(ofile, c.temps);
	filter(process, &c, c.temps, c.out);
	if (getenv("GH_DEBUG") && c.warm)
		weprintf("--warm: %ld orderings computed, %ld reused", c.ordered, c.reused);
	for (o = 0; o < 3; o++)
		free(c.prev[o]);
	order_keep(&c, NULL, NULL, NULL);
	report_close(c.out, ofile);
	close_stdout();
	return 0;
}
