/* The particle-element network model (network=element, gh-physics(7)).
 *
 * A particle of radius r and conductivity k with Z contact disks (radii
 * a_m, outward normals n_m) carrying heat Q_m into it, sum Q_m = 0, has
 * disk temperatures T_m = T_0 + sum_l Gamma_ml Q_l, T_0 its mean (surface,
 * centre and volume) temperature, Gamma from the Neumann function of the
 * ball (Legendre series, sum over n >= 1 of (2n+1)/(4 pi k r n) P_n):
 *   self   (isothermal-disk flux on a cap of angle t, a = r sin t)
 *          S(t) / (4 pi k r sin^2(t/2)) + LENS / (4 pi k r), S in closed form
 *   mutual (2 r asin(A/s)/A - 2 + ln(4 r^2 / (s (s + 2 r)))) / (4 pi k r),
 *          s = r |n_m - n_l|, A^2 = a_m^2 + a_l^2
 * Its heat Q = C (T - T_0), C = Gamma^-1: on the nodes (disks..., centre)
 * the element matrix [C, -C1; -1'C, 1'C1].  A contact disk is one node of
 * both particles; the global matrix is the sum of the element matrices,
 * a free centre condensed out where only its element touches it (the
 * system is then on the disks), solved by the toolkit's SPD solver. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "element_int.h"

/* one solve's system: the elements, the free nodes fi (-1 held, pinned
 * or removed) and keep, the particles whose centre is condensed out (cond)
 * and the unknowns ri (-1 also a condensed centre), the node temperatures */
typedef struct {
	elems E;
	int32_t *fi, *ri;
	unsigned char *keep, *cond;
	double *Tn;
	size_t nf, nr;
} el_sys;

static void
sys_free(el_sys *S)
{
	free(S->fi); free(S->ri); free(S->keep); free(S->cond); free(S->Tn);
	elems_free(&S->E);
}

/* the unknowns: the free nodes less the free centres that only their own
 * element touches (no gas bond ends there): those are condensed out, the
 * system is on the disks (a quarter fewer unknowns and entries in vacuum,
 * and CG's steps cross a particle in one, not two) */
static void
sys_unknowns(el_sys *S)
{
	const elems *E = &S->E;
	size_t i, p;

	S->cond = ecalloc(E->np ? E->np : 1, 1);
	for (p = 0; p < E->np; p++)
		S->cond[p] = S->fi[p] >= 0 && E->ps[p + 1] > E->ps[p];
	for (i = 0; i < E->nb; i++) {
		if ((size_t)E->ba[i] < E->np)
			S->cond[E->ba[i]] = 0;
		if ((size_t)E->bb[i] < E->np)
			S->cond[E->bb[i]] = 0;
	}
	S->ri = emalloc((E->nn ? E->nn : 1) * sizeof *S->ri);
	S->nr = 0;
	for (i = 0; i < E->nn; i++)
		S->ri[i] = S->fi[i] >= 0 && !(i < E->np && S->cond[i]) ?
		    (int32_t)S->nr++ : -1;
}

/* the node temperatures: a held node its value, an unknown x, a condensed
 * centre from its disks (f: the free nodes' right-hand sides, NULL none),
 * a removed or pinned node 0 */
static void
sys_temps(el_sys *S, const double *x, const double *f)
{
	const elems *E = &S->E;
	size_t i, p;

	if (!S->Tn)
		S->Tn = emalloc((E->nn ? E->nn : 1) * sizeof *S->Tn);
	for (i = 0; i < E->nn; i++)
		S->Tn[i] = isfinite(E->fixT[i]) ? E->fixT[i] : S->ri[i] >= 0 ? x[S->ri[i]] : 0;
	for (p = 0; p < E->np; p++)
		if (S->cond[p])
			S->Tn[p] = el_centre_temp(E, p, S->Tn, f ? f[S->fi[p]] : 0);
}

/* ---- along an axis, between plates ------------------------------------ */

/* the elements of the frame's previous axis, and what they were built of */
struct gh_element_keep {
	elems E;
	const gh_net *N;
	const double *kp, *rc;
	double kf, lam;
};

void
gh_element_keep_free(gh_element_keep *k)
{
	if (k)
		elems_free(&k->E);
	free(k);
}

/* the kept elements if they are this network's, else NULL */
static const elems *
keep_get(gh_element_keep **keep, const gh_net *N, const double *kp, const double *rc,
    double kf, double lam)
{
	gh_element_keep *k = keep ? *keep : NULL;

	if (k && k->N == N && k->kp == kp && k->rc == rc && k->kf == kf && k->lam == lam &&
	    k->E.np == N->np)
		return &k->E;
	return NULL;
}

/* S's elements kept for the next axis */
static void
keep_put(gh_element_keep **keep, el_sys *S, const gh_net *N, const double *kp,
    const double *rc, double kf, double lam)
{
	gh_element_keep *k;

	if (!keep)
		return;
	k = *keep = emalloc(sizeof *k);
	k->E = S->E;
	memset(&S->E, 0, sizeof S->E);
	k->N = N;
	k->kp = kp;
	k->rc = rc;
	k->kf = kf;
	k->lam = lam;
}

/* the axis's plates, the sample's length and section, the temperature
 * difference dT and the outlet's Tout; cin the plates' mean positions */
static int
axis_setup(const gh_net *N, int ax, const double box[6], gh_conduct_opts *o,
    signed char *role, gh_axis_result *res, double cin[2], double *dT, double *Tout)
{
	size_t i;

	plates_roles(&o->plates, ax, N->np, N->xyz, N->r, box, role, &res->nin, &res->nout);
	if (gh_plates_check(&o->plates, ax, N, box, role, res->nin, res->nout))
		return -1;
	cin[0] = cin[1] = 0;
	for (i = 0; i < N->np; i++) {
		if (role[i] > 0) cin[0] += N->xyz[ax][i] / res->nin;
		if (role[i] < 0) cin[1] += N->xyz[ax][i] / res->nout;
	}
	res->L = o->length_centres ? cin[0] - cin[1] : box[2 * ax + 1] - box[2 * ax];
	res->area = (box[2 * ((ax + 1) % 3) + 1] - box[2 * ((ax + 1) % 3)]) *
	    (box[2 * ((ax + 2) % 3) + 1] - box[2 * ((ax + 2) % 3)]);
	*dT = o->have_tout ? o->tin - o->tout : o->gradient * res->L;
	*Tout = o->have_tout ? o->tout : o->tin - *dT;
	if (!(isfinite(*dT) && *dT > 0) || !isfinite(*Tout))
		return gh_fail("T_in - T_out = %g K: not a finite positive temperature "
		    "difference", *dT);
	if (!(isfinite(res->area) && res->area > 0 && isfinite(res->L)))
		return gh_fail("sample box %g m long, cross-section %g m2: not a finite "
		    "positive size", res->L, res->area);
	return 0;
}

/* held: the plate disks (elems_build), and the centres of the plate
 * particles that the face does not cut.  The free nodes: those of a
 * component with a held node (keep); 1 when a component joins both plates */
static int
axis_free(el_sys *S, const signed char *role)
{
	elems *E = &S->E;
	size_t i, p, m, nn = E->nn ? E->nn : 1, *root = emalloc(nn * sizeof *root);
	unsigned char *has = ecalloc(nn, 2);
	int perc = 0;

	for (p = 0; p < E->np; p++)
		if (role[p]) {
			int cut = 0;
			for (m = E->ps[p]; m < E->ps[p + 1]; m++)
				cut |= E->edge[m] == -1;
			if (!cut)
				E->fixT[p] = role[p] > 0;
		}
	el_node_components(E, root);
	for (i = 0; i < E->nn; i++)
		if (isfinite(E->fixT[i]))
			has[2 * root[i] + (E->fixT[i] > 0.5)] = 1;
	S->keep = emalloc(nn);
	S->fi = emalloc(nn * sizeof *S->fi);
	for (i = 0, S->nf = 0; i < E->nn; i++) {
		S->keep[i] = has[2 * root[i]] || has[2 * root[i] + 1];
		S->fi[i] = S->keep[i] && !isfinite(E->fixT[i]) ? (int32_t)S->nf++ : -1;
		perc |= has[2 * root[i]] && has[2 * root[i] + 1];
	}
	free(root);
	free(has);
	return perc;
}

/* no component joins the plates: no heat, the plates' temperatures */
static void
axis_nopath(const gh_net *N, gh_conduct_opts *o, const signed char *role,
    double Tout, double dT, double *T, double *q, gh_axis_result *res)
{
	size_t i;

	res->status = AXIS_NO_PATH;
	for (i = 0; q && i < N->ne; i++)
		q[i] = 0;
	for (i = 0; i < N->np; i++) {
		T[i] = Tout + dT * (role[i] > 0);
		if (o->theta) o->theta[i] = role[i] > 0;
	}
}

/* CG's start: the linear profile between the plates' mean positions at
 * each unknown node's place (a disk's: its flux centre) */
static void
axis_start(const el_sys *S, const gh_net *N, int ax, const double cin[2], double *x)
{
	const elems *E = &S->E;
	size_t p, m;

	for (p = 0; p < E->np; p++)
		for (m = E->ps[p]; m <= E->ps[p + 1]; m++) {
			int32_t nd = m < E->ps[p + 1] ? E->node[m] : (int32_t)p, u = S->ri[nd];
			double at = N->xyz[ax][p] + (m < E->ps[p + 1] ? E->dx[3 * m + ax] : 0);
			if (u >= 0)
				x[u] = fmin(1, fmax(0, (at - cin[1]) / (cin[0] - cin[1])));
		}
}

/* the heat the held nodes give (a held centre -sum Q, a held disk its Q)
 * into *qin, out at *qout, and along every edge (q, or NULL) */
static void
axis_heat(const el_sys *S, const gh_net *N, double dT, double *q, double *qin,
    double *qout)
{
	const elems *E = &S->E;
	double *Q = emalloc(el_max_z(E) * sizeof *Q), *Tn = S->Tn;
	size_t i, p, m;

	for (i = 0; q && i < N->ne; i++)
		q[i] = 0;
	for (p = 0; p < N->np; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p];
		double sum = 0;
		if (!Z || !S->keep[p])
			continue;
		elem_heat(E, p, Tn, NULL, Q);
		for (m = 0; m < Z; m++) {
			int32_t nd = E->node[E->ps[p] + m], k = E->edge[E->ps[p] + m];
			if (k >= 0 && q && N->i[k] == (int32_t)p && nd == E->enode[k])
				q[k] -= Q[m] * dT;     /* heat from i to j: the contact's */
			if (k == -1 && E->fixT[nd] > 0.5) *qin += Q[m];   /* a held plate disk */
			if (k == -1 && E->fixT[nd] < 0.5) *qout -= Q[m];
			sum += Q[m];
		}
		if (isfinite(E->fixT[p])) {  /* a held centre gives -sum Q */
			if (E->fixT[p] > 0.5) *qin -= sum;
			else *qout += sum;
		}
	}
	free(Q);
	for (i = 0; i < E->nb; i++) {       /* and the gas's */
		double g = E->bg[i] * (Tn[E->ba[i]] - Tn[E->bb[i]]);
		if (E->bedge[i] >= 0) {
			if (q) q[E->bedge[i]] += g * dT;
		} else if (E->fixT[E->bb[i]] > 0.5)   /* a plate's gas */
			*qin -= g;
		else
			*qout += g;
	}
}

/* the direct path: the matrix assembled (its own b) for spd_solve */
static int
axis_matrix(el_sys *S, double *x, gh_solve_opts *so)
{
	double *b = ecalloc(S->nr ? S->nr : 1, sizeof *b), t0 = now_seconds(), t1;
	gh_spd A;
	int st;

	so->qconst = el_assemble(&S->E, S->ri, S->nr, S->E.fixT, S->cond, &A, b);
	t1 = now_seconds();
	st = spd_solve(&A, b, x, 1, so);
	if (gh_debug)
		weprintf("element: %zu unknowns, %zu entries (lower), assembly %.3f s, "
		    "solve %.3f s, %ld iterations", S->nr, A.colp[S->nr], t1 - t0,
		    now_seconds() - t1, so->iterations);
	gh_spd_free(&A);
	free(b);
	return st;
}

/* CG element by element (element_cg.c); auto's (so->fallback) within
 * solver.c's budget, then the direct solver if its factor fits, else CG
 * on to maxit, as spd_solve does */
static int
axis_cg(el_sys *S, const gh_net *N, const double *b, double *x, gh_solve_opts *so)
{
	long maxit = so->maxit > 0 ? so->maxit : (long)(10 * S->nr + 100),
	    budget = 200 + (long)(20 * cbrt((double)S->nr));
	gh_solve_opts c = *so;
	int st;

	if (!so->fallback || budget >= maxit)
		return el_cg_solve(&S->E, N, S->ri, S->nr, S->cond, b, x, so);
	c.maxit = budget;
	st = el_cg_solve(&S->E, N, S->ri, S->nr, S->cond, b, x, &c);
	so->iterations = c.iterations;
	so->residual = c.residual;
	so->error = c.error;
	so->used = c.used;
	if (st != GH_NOT_CONVERGED)
		return st;
	c = *so;
	c.method = SOLVE_CHOLMOD;
	if (axis_matrix(S, x, &c) == GH_CONVERGED) {
		weprintf("CG not converged in %ld iterations (badly conditioned: a "
		    "chain?): solved by CHOLMOD", budget);
		so->used = SOLVE_CHOLMOD;
		so->iterations = 0;
		so->residual = c.residual;
		so->error = 0;
		return GH_CONVERGED;
	}
	c = *so;                /* no room for the factor: CG on */
	c.maxit = maxit - so->iterations;
	st = el_cg_solve(&S->E, N, S->ri, S->nr, S->cond, b, x, &c);
	c.iterations += so->iterations;
	*so = c;
	so->maxit = maxit;
	return st;
}

/* the free nodes' temperatures solved for: 0, -1 (the solver's status in
 * *st); so's iterations and residual */
static int
axis_solve(el_sys *S, const gh_net *N, int ax, const double cin[2],
    gh_solve_opts *so, int *st)
{
	double *b = ecalloc(S->nr ? S->nr : 1, sizeof *b),
	    *x = ecalloc(S->nr ? S->nr : 1, sizeof *x), t0 = now_seconds();

	axis_start(S, N, ax, cin, x);
	so->guess = 1;
	so->perm = NULL;
	if (so->method == SOLVE_CG) {
		/* CG bounds the error of the heat into the inlet, qconst - b.x */
		so->qconst = el_rhs(&S->E, S->ri, S->E.fixT, S->cond, b);
		*st = axis_cg(S, N, b, x, so);
		if (gh_debug)
			weprintf("element: %zu unknowns, CG element by element %.3f s, %ld "
			    "iterations", S->nr, now_seconds() - t0, so->iterations);
	} else {
		*st = axis_matrix(S, x, so);
	}
	if (*st >= 0)
		sys_temps(S, x, NULL);
	free(b);
	free(x);
	return *st < 0 ? -1 : 0;
}

int
gh_element_axis(const gh_net *N, const double *kp, const double *rc, double kf,
    double lam, int ax, const double box[6], gh_conduct_opts *o, double *T,
    signed char *role, double *q, gh_axis_result *res, gh_element_keep **keep)
{
	double t0 = now_seconds(), cin[2], Tout, dT, qin = 0, qout = 0;
	gh_solve_opts so = o->solve;
	el_sys S;
	size_t p;
	int st, rc_ = 0;

	memset(res, 0, sizeof *res);
	memset(&S, 0, sizeof S);
	if (axis_setup(N, ax, box, o, role, res, cin, &dT, &Tout) ||
	    elems_build(&S.E, N, kp, rc, role, ax, box, kf, lam,
	    keep_get(keep, N, kp, rc, kf, lam)))
		return -1;
	if (keep) {             /* built: the previous axis's are not needed */
		gh_element_keep_free(*keep);
		*keep = NULL;
	}
	if (gh_debug)
		weprintf("element: %zu particles, %zu nodes, elements built in %.3f s",
		    N->np, S.E.nn, now_seconds() - t0);
	if (!axis_free(&S, role)) {
		for (p = 0; p < N->np; p++)
			res->nremoved += !S.keep[p] && !role[p];
		axis_nopath(N, o, role, Tout, dT, T, q, res);
		res->seconds = now_seconds() - t0;
		sys_free(&S);
		return 0;
	}
	for (p = 0; p < N->np; p++)
		res->nremoved += !S.keep[p] && !role[p];
	sys_unknowns(&S);
	if (axis_solve(&S, N, ax, cin, &so, &st)) {
		sys_free(&S);
		return -1;
	}
	res->status = st == GH_NOT_CONVERGED ? AXIS_MAXIT : AXIS_OK;
	axis_heat(&S, N, dT, q, &qin, &qout);
	res->k = k_from_heat(qin, res->area, 1, res->L);
	res->qin = qin * dT;
	res->qout = qout * dT;
	gh_bulk_slope(N, ax, box[2 * ax], box[2 * ax + 1], S.fi, S.Tn, qin, res);
	for (p = 0; p < N->np; p++) {
		double th = S.keep[p] ? S.Tn[p] : role[p] > 0;
		if (o->theta) o->theta[p] = th;
		T[p] = Tout + dT * th;
	}
	res->residual = so.residual;
	res->iterations = so.iterations;
	res->solver = so.used;
	res->seconds = now_seconds() - t0;
	if (!isfinite(res->k) || !isfinite(res->qin) || !isfinite(res->qout))
		rc_ = gh_fail("k_eff = %g, q_in = %g W, q_out = %g W: not finite", res->k,
		    res->qin, res->qout);
	keep_put(keep, &S, N, kp, rc, kf, lam);
	sys_free(&S);
	return rc_;
}

/* ---- the gradient: a periodic cell or a mixed sample ------------------ */

/* the free nodes: all but the lowest node of each component (pinned) */
static void
grad_free(el_sys *S)
{
	const elems *E = &S->E;
	size_t i, nn = E->nn ? E->nn : 1, *root = emalloc(nn * sizeof *root);
	unsigned char *pinned = ecalloc(nn, 1);

	el_node_components(E, root);
	S->fi = emalloc(nn * sizeof *S->fi);
	for (i = 0, S->nf = 0; i < E->nn; i++) {
		S->fi[i] = -1;
		if (pinned[root[i]])
			S->fi[i] = (int32_t)S->nf++;
		else
			pinned[root[i]] = 1;
	}
	free(root);
	free(pinned);
}

/* the free nodes' right-hand side f of gradient g: T = -G.x + phi,
 * u_m = -G.(x_m - x_p); then b, the unknowns', the condensed centres'
 * folded onto their disks */
static void
grad_rhs(const el_sys *S, const gh_net *N, int g, double *f, double *b)
{
	const elems *E = &S->E;
	const int32_t *fi = S->fi;
	size_t i, p, m, l;

	for (p = 0; p < N->np; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p];
		const double *C = E->C + E->cs[p];
		double s = 0;
		for (m = 0; m < Z; m++) {
			double cu = 0;
			for (l = 0; l < Z; l++)
				cu += EL_C(C, m, l) * -E->dx[3 * (E->ps[p] + l) + g];
			if (fi[E->node[E->ps[p] + m]] >= 0)
				f[fi[E->node[E->ps[p] + m]]] -= cu;
			s += cu;
		}
		if (Z && fi[p] >= 0)
			f[fi[p]] += s;
	}
	for (i = 0; i < E->nb; i++) {   /* u = T_A - T_B's part: G.(x_B - x_A) */
		int32_t k = E->bedge[i];
		double u = N->d[k] * N->n[g][k] + E->bl[3 * i + g];
		if (fi[E->ba[i]] >= 0) f[fi[E->ba[i]]] -= E->bg[i] * u;
		if (fi[E->bb[i]] >= 0) f[fi[E->bb[i]]] += E->bg[i] * u;
	}
	for (i = 0; i < E->nn; i++)
		if (S->ri[i] >= 0)
			b[S->ri[i]] = f[fi[i]];
	for (p = 0; p < N->np; p++)
		if (S->cond[p])
			el_fold_rhs(E, p, S->ri, f[fi[p]], b);
}

/* column g of K from the node temperatures S->Tn: the elements' heat
 * and the gas bonds' */
static void
grad_column(const el_sys *S, const gh_net *N, int pmask, double V, int g,
    double *u, double *Q, gh_tensor_result *res)
{
	const elems *E = &S->E;
	size_t i, p, m;
	int a;

	for (p = 0; p < N->np; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p];
		if (!Z)
			continue;
		for (m = 0; m < Z; m++)
			u[m] = -E->dx[3 * (E->ps[p] + m) + g];
		elem_heat(E, p, S->Tn, u, Q);
		for (m = 0; m < Z; m++)
			for (a = 0; a < 3; a++)
				if (pmask >> a & 1)
					res->K[a][g] -= E->dx[3 * (E->ps[p] + m) + a] * Q[m] / V;
	}
	for (i = 0; i < E->nb; i++) {   /* a gas bond: q (x_B - x_A) */
		int32_t k = E->bedge[i];
		double qb = E->bg[i] * (S->Tn[E->ba[i]] - S->Tn[E->bb[i]] +
		    N->d[k] * N->n[g][k] + E->bl[3 * i + g]);
		for (a = 0; a < 3; a++)
			if (pmask >> a & 1)
				res->K[a][g] += qb * (N->d[k] * N->n[a][k] + E->bl[3 * i + a]) / V;
	}
}

int
gh_element_gradient(const gh_net *N, const double *kp, const double *rc, double kf,
    double lam, int pmask, double V, gh_solve_opts *o, gh_tensor_result *res)
{
	double t0 = now_seconds(), *f, *b, *x, *u, *Q;
	el_sys S;
	size_t p, nr, nf, Zmax;
	gh_solve_opts so = *o;
	gh_spd A;
	int g, col[3], nc = 0, st = GH_CONVERGED;

	memset(res, 0, sizeof *res);
	memset(&S, 0, sizeof S);
	res->method = pmask == 7 ? "periodic" : "mixed";
	for (g = 0; g < 3; g++)
		col[g] = pmask >> g & 1 ? nc++ : -1;
	if (!nc)
		return gh_fail_about(GH_ABOUT_WALLS_TENSOR, "network=element: the "
		    "tensor between walls is not implemented (a periodic cell, or "
		    "a solve along an axis)");
	if (elems_build(&S.E, N, kp, rc, NULL, 0, NULL, kf, lam, NULL))
		return -1;
	grad_free(&S);
	sys_unknowns(&S);
	nr = S.nr ? S.nr : 1;
	nf = S.nf ? S.nf : 1;
	for (p = 0; p < N->np; p++)
		res->nremoved += S.E.ps[p + 1] == S.E.ps[p];
	f = ecalloc(nc * nf, sizeof *f);
	b = ecalloc(nc * nr, sizeof *b);
	x = ecalloc(nc * nr, sizeof *x);
	el_assemble(&S.E, S.ri, S.nr, NULL, S.cond, &A, b);
	for (g = 0; g < 3; g++)
		if (col[g] >= 0)
			grad_rhs(&S, N, g, f + col[g] * nf, b + col[g] * nr);
	so.guess = 0;
	so.perm = NULL;
	if (S.nr && (st = spd_solve(&A, b, x, nc, &so)) < 0)
		goto done;
	Zmax = el_max_z(&S.E);
	u = emalloc(Zmax * sizeof *u);
	Q = emalloc(Zmax * sizeof *Q);
	for (g = 0; g < 3; g++)
		if (col[g] >= 0) {
			sys_temps(&S, x + col[g] * nr, f + col[g] * nf);
			grad_column(&S, N, pmask, V, g, u, Q, res);
		}
	free(u);
	free(Q);
	res->residual = S.nr ? so.residual : 0;
	res->status = st == GH_NOT_CONVERGED ? AXIS_MAXIT : AXIS_OK;
	res->seconds = now_seconds() - t0;
done:
	gh_spd_free(&A);
	free(f); free(b); free(x);
	sys_free(&S);
	return st < 0 ? -1 : 0;
}
