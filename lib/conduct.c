/* Conduction through the network (gh-physics(7), the thermal network
 * model): k_eff along an axis between two plates, and the conductivity
 * tensor of a periodic cell or of a sample between affine walls. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

/* the roles by the plates, the sample's length and cross-section, the
 * temperature difference (*dT) and outlet temperature (*Tout), the
 * plates' mean coordinates (cin); 0, -1 */
static int
axis_setup(const gh_net *N, int ax, const double box[6], gh_conduct_opts *o,
    signed char *role, gh_axis_result *res, double cin[2], double *dT,
    double *Tout)
{
	double lo = box[2 * ax], hi = box[2 * ax + 1];
	size_t i;

	plates_roles(&o->plates, ax, N->np, N->xyz, N->r, box, role, &res->nin, &res->nout);
	if (gh_plates_check(&o->plates, ax, N, box, role, res->nin, res->nout))
		return -1;
	for (i = 0; i < N->np; i++) {
		if (role[i] > 0) cin[0] += N->xyz[ax][i] / res->nin;
		if (role[i] < 0) cin[1] += N->xyz[ax][i] / res->nout;
	}
	res->L = o->length_centres ? cin[0] - cin[1] : hi - lo;
	res->area = (box[2 * ((ax + 1) % 3) + 1] - box[2 * ((ax + 1) % 3)]) *
	    (box[2 * ((ax + 2) % 3) + 1] - box[2 * ((ax + 2) % 3)]);
	/* the difference asked for, not a difference of two rounded
	 * temperatures (a gradient of 1e-15 K/m leaves T_in - T_out = 0) */
	*dT = o->have_tout ? o->tin - o->tout : o->gradient * res->L;
	*Tout = o->have_tout ? o->tout : o->tin - *dT;
	if (!(isfinite(*dT) && *dT > 0) || !isfinite(*Tout))
		return gh_fail("T_in - T_out = %g K (T_in %g, T_out %g): not a finite "
		    "positive temperature difference", *dT, o->tin, *Tout);
	if (!(isfinite(res->area) && res->area > 0 && isfinite(res->L)))
		return gh_fail("sample box %g m long, cross-section %g m2: not a finite "
		    "positive size", res->L, res->area);
	return 0;
}

/* theta to the temperatures T = T_out + dT theta (o->theta keeps theta) */
static void
to_temperatures(const gh_net *N, gh_conduct_opts *o, double *T, double Tout,
    double dT)
{
	size_t i;

	for (i = 0; i < N->np; i++) {
		if (o->theta) o->theta[i] = T[i];
		T[i] = Tout + dT * T[i];
	}
}

/* CG starts from the previous frame's theta where given (a warm start),
 * else from the linear profile between the plates' centres */
static void
start_guess(const gh_net *N, int ax, const gh_conduct_opts *o,
    const int32_t *fi, const double cin[2], double *x)
{
	size_t i;

	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0) {
			double u = (N->xyz[ax][i] - cin[1]) / (cin[0] - cin[1]);
			if (o->guess && isfinite(o->guess[i]))
				u = o->guess[i];
			x[fi[i]] = fmin(1, fmax(0, u));
		}
}

/* CG bounds the error of q_in = qconst - b.x: the inlet's conductances to
 * free particles (b's sum) and to outlet particles */
static double
inlet_qconst(const gh_net *N, const signed char *role,
    const unsigned char *keep, const double *b, size_t nf)
{
	double qc = 0;
	size_t i, k;

	for (i = 0; i < nf; i++)
		qc += b[i];
	for (k = 0; k < N->ne; k++) {
		int32_t a = N->i[k], c = N->j[k];
		if (keep[a] && keep[c] && role[a] * role[c] < 0)
			qc += N->g[k];
	}
	return qc;
}

/* the frame's ordering, restricted to the free block */
static int32_t *
free_perm(const int32_t *perm, const int32_t *fi, size_t np, size_t nf)
{
	int32_t *p = emalloc((nf ? nf : 1) * sizeof *p);
	size_t k, m = 0;

	for (k = 0; k < np; k++)
		if (fi[perm[k]] >= 0)
			p[m++] = fi[perm[k]];
	return p;
}

/* heat into the inlet particles' neighbours (*qin), out of the outlet's
 * (*qout), in theta units; q: each edge's flow in W, or NULL */
static void
plate_flows(const gh_net *N, const signed char *role,
    const unsigned char *keep, const double *T, double dT, double *q,
    double *qin, double *qout)
{
	size_t k;

	for (k = 0; k < N->ne; k++) {
		int32_t a = N->i[k], c = N->j[k];
		double flow = keep[a] && keep[c] ? N->g[k] * (T[a] - T[c]) : 0;
		if (q) q[k] = flow * dT;
		if (role[a] > 0 && role[c] <= 0) *qin += flow;
		if (role[c] > 0 && role[a] <= 0) *qin -= flow;
		if (role[c] < 0 && role[a] >= 0) *qout += flow;
		if (role[a] < 0 && role[c] >= 0) *qout -= flow;
	}
}

/* k_bulk: the least-squares slope of theta against x_a over the solved
 * particles whose centres lie in the middle half of the box */
void
gh_bulk_slope(const gh_net *N, int ax, double lo, double hi, const int32_t *fi,
    const double *T, double qin, gh_axis_result *res)
{
	double c = 0.5 * (lo + hi), h = 0.25 * (hi - lo), sx = 0, st_ = 0, sxx = 0,
	    sxt = 0, xm, tm, slope;
	size_t n = 0, i;

	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0 && fabs(N->xyz[ax][i] - c) <= h) {
			n++;
			sx += N->xyz[ax][i];
			st_ += T[i];
		}
	if (n >= 2) {
		xm = sx / n;
		tm = st_ / n;
		for (i = 0; i < N->np; i++)
			if (fi[i] >= 0 && fabs(N->xyz[ax][i] - c) <= h) {
				sxx += (N->xyz[ax][i] - xm) * (N->xyz[ax][i] - xm);
				sxt += (N->xyz[ax][i] - xm) * (T[i] - tm);
			}
		slope = sxx > 0 ? sxt / sxx : 0;
		if (slope != 0 && isfinite(qin / res->area / fabs(slope)))
			res->kbulk = qin / res->area / fabs(slope);
	}
	res->nbulk = n;
}

int
gh_conduct_axis(const gh_net *N, int ax, const double box[6], gh_conduct_opts *o,
    const int32_t *perm, double *T, signed char *role, double *q, gh_axis_result *res)
{
	double t0 = now_seconds(), lo = box[2 * ax], hi = box[2 * ax + 1],
	    cin[2] = { 0, 0 }, Tout, dT, qin = 0, qout = 0;
	unsigned char *keep;
	int32_t *fi;
	size_t i, k, nf = 0;
	gh_solve_opts so = o->solve;
	gh_spd A;
	double *b, *x;
	int perc, st;

	memset(res, 0, sizeof *res);
	if (axis_setup(N, ax, box, o, role, res, cin, &dT, &Tout))
		return -1;
	keep = emalloc(N->np ? N->np : 1);
	fi = emalloc((N->np ? N->np : 1) * sizeof *fi);
	perc = res->nin && res->nout ? gh_dirichlet_connect(N, role, keep) : 0;
	if (!res->nin || !res->nout)
		memset(keep, 0, N->np);
	/* solved for theta = (T - T_out) / (T_in - T_out) in [0, 1]: near the
	 * plates its digits are those of 1 and 0, not of 293 K, so the heat
	 * through strongly coupled plate particles keeps 1000 times more of
	 * its digits; k comes from the theta flows, whatever T_in - T_out */
	for (i = 0; i < N->np; i++)
		T[i] = role[i] > 0;
	nf = gh_free_index(N->np, role, keep, fi, &res->nremoved);
	if (!perc) {
		res->status = AXIS_NO_PATH;
		for (k = 0; k < N->ne; k++)
			if (q) q[k] = 0;
		to_temperatures(N, o, T, Tout, dT);
		res->seconds = now_seconds() - t0;
		free(keep); free(fi);
		return 0;
	}
	b = ecalloc(nf ? nf : 1, sizeof *b);
	x = ecalloc(nf ? nf : 1, sizeof *x);
	gh_assemble_dirichlet(N, role, keep, T, fi, nf, &A, b);
	start_guess(N, ax, o, fi, cin, x);
	so.guess = 1;
	so.cold = !o->guess;    /* the linear profile: CG's coarse level at once */
	so.perm = NULL;
	so.qconst = inlet_qconst(N, role, keep, b, nf);
	if (perm)
		so.perm = free_perm(perm, fi, N->np, nf);
	st = spd_solve(&A, b, x, 1, &so);
	free((void *)so.perm);
	if (st < 0) {
		gh_spd_free(&A);
		free(b); free(x); free(keep); free(fi);
		return -1;
	}
	res->status = st == GH_NOT_CONVERGED ? AXIS_MAXIT : AXIS_OK;
	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0)
			T[i] = x[fi[i]];
	plate_flows(N, role, keep, T, dT, q, &qin, &qout);
	res->k = k_from_heat(qin, res->area, 1, res->L);
	res->qin = qin * dT;
	res->qout = qout * dT;
	gh_bulk_slope(N, ax, lo, hi, fi, T, qin, res);
	to_temperatures(N, o, T, Tout, dT);
	res->residual = so.residual;
	res->iterations = so.iterations;
	res->solver = so.used;
	res->seconds = now_seconds() - t0;
	gh_spd_free(&A);
	free(b); free(x); free(keep); free(fi);
	if (!isfinite(res->k) || !isfinite(res->qin) || !isfinite(res->qout))
		return gh_fail("k_eff = %g, q_in = %g W, q_out = %g W: not finite "
		    "(T_in - T_out = %g K, box %g m long, cross-section %g m2)", res->k,
		    res->qin, res->qout, dT, res->L, res->area);
	return 0;
}

/* A fill-reducing ordering of the whole network, computed once per frame
 * for the direct solver: every axis's free block is this network less its
 * plates, and the ordering restricted to it serves as well (measured: the
 * same factor size within a few percent, and two orderings saved). */
int32_t *
gh_network_order(const gh_net *N, const gh_solve_opts *o)
{
	size_t np = N->np ? N->np : 1, i;
	unsigned char *keep = emalloc(np);
	signed char *role = ecalloc(np, 1);
	double *T = ecalloc(np, sizeof *T), *b = ecalloc(np, sizeof *b);
	int32_t *fi = emalloc(np * sizeof *fi), *perm;
	gh_spd A;

	memset(keep, 1, np);
	for (i = 0; i < N->np; i++)
		fi[i] = (int32_t)i;
	gh_assemble_dirichlet(N, role, keep, T, fi, N->np, &A, b);
	perm = spd_order(&A, o);
	gh_spd_free(&A);
	free(keep); free(role); free(T); free(b); free(fi);
	return perm;
}

/* The mean heat flux of unit gradient g, <q>_a = (1/V) sum q_ij l_ij,a
 * (l_ij = d n_ij the branch vector), into K[a][g] for the rows a in the
 * mask rows.  c NULL: a macroscopic gradient, T = -x_g + phi with phi the
 * solution (0 on a fixed particle); else the walls, T = phi, fixed
 * particles at -(x - c)_g. */
static void
mean_flux(const gh_net *N, const unsigned char *keep, const int32_t *fi,
    const double *phi, int g, const double *c, int rows, double V, double K[3][3])
{
	size_t k;
	int a;

	for (k = 0; k < N->ne; k++) {
		int32_t p = N->i[k], q = N->j[k];
		double l[3], dT, qf, phi_p, phi_q;
		if (!keep[p] || !keep[q])
			continue;
		for (a = 0; a < 3; a++)
			l[a] = N->d[k] * N->n[a][k];
		if (!c) {
			phi_p = fi[p] >= 0 ? phi[fi[p]] : 0;
			phi_q = fi[q] >= 0 ? phi[fi[q]] : 0;
			dT = l[g] + phi_p - phi_q;
		} else {
			phi_p = fi[p] >= 0 ? phi[fi[p]] : -(N->xyz[g][p] - c[g]);
			phi_q = fi[q] >= 0 ? phi[fi[q]] : -(N->xyz[g][q] - c[g]);
			dT = phi_p - phi_q;
		}
		qf = N->g[k] * dT;
		for (a = 0; a < 3; a++)
			if (rows >> a & 1)
				K[a][g] += qf * l[a] / V;
	}
}

/* The unit-gradient problems once the sample's fixed particles (role),
 * kept particles (keep) and free numbering (fi, nf of them) are set: for
 * every axis g of gmask, T = -x_g (about gc, if given) on the fixed and
 * phi free, all solved with one factorisation; the mean fluxes (about mc,
 * rows fmask) into res->K. */
static int
gradient_solve(const gh_net *N, int gmask, int pmask, const double *gc,
    const double *mc, int fmask, const signed char *role,
    const unsigned char *keep, const int32_t *fi, size_t nf, double V,
    const gh_solve_opts *o, gh_tensor_result *res)
{
	double *T, *b, *x;
	size_t nb;
	gh_solve_opts so = *o;
	gh_spd A;
	int g, col[3], nc = 0, st = GH_CONVERGED;

	for (g = 0; g < 3; g++)
		col[g] = gmask >> g & 1 ? nc++ : -1;
	nb = nc * (nf ? nf : 1);
	T = ecalloc(N->np ? N->np : 1, sizeof *T);
	b = ecalloc(nb, sizeof *b);
	x = ecalloc(nb, sizeof *x);
	gh_assemble_dirichlet(N, role, keep, T, fi, nf, &A, b);  /* the matrix; b stays 0 */
	memset(b, 0, nb * sizeof *b);
	for (g = 0; g < 3; g++)
		if (col[g] >= 0)
			gh_assemble_gradient(N, pmask, g, gc, role, keep, fi, b + col[g] * nf);
	so.guess = 0;
	so.perm = NULL;
	if (nf && (st = spd_solve(&A, b, x, nc, &so)) < 0)
		goto done;
	for (g = 0; g < 3; g++)     /* a row not in gmask: insulated, not defined */
		if (col[g] >= 0)
			mean_flux(N, keep, fi, x + col[g] * nf, g, mc, fmask, V, res->K);
	res->residual = nf ? so.residual : 0;
	res->status = st == GH_NOT_CONVERGED ? AXIS_MAXIT : AXIS_OK;
done:
	gh_spd_free(&A);
	free(T); free(b); free(x);
	return st < 0 ? -1 : 0;
}

/* Three unit gradients, one factorisation, three right-hand sides.
 * periodic: T = -G.x + phi, phi periodic, one particle per connected
 * component fixed at phi = 0 (the Laplacian is singular only by a
 * constant per component).  walls: T = -G.(x - centre) on every particle
 * of the six plates, the rest free.  <q> = (1/V) sum over edges q_ij l_ij,
 * l_ij = d n_ij the (minimum-image) branch vector from i to j. */
int
gh_conduct_tensor(const gh_net *N, int pmask, const gh_plates *plates,
    const double box[6], double V, gh_solve_opts *o, gh_tensor_result *res)
{
	double t0 = now_seconds(), c[3];
	unsigned char *keep;
	signed char *role;
	int32_t *fi;
	size_t i, nf = 0, np1 = N->np ? N->np : 1;
	int a, periodic = pmask == 7, st;

	memset(res, 0, sizeof *res);
	if (pmask != 0 && pmask != 7)       /* gh_conduct_mixed's */
		return gh_fail("partially periodic samples are not supported here "
		    "(periodic axes %s%s%s)", pmask & 1 ? "x" : "", pmask & 2 ? "y" : "",
		    pmask & 4 ? "z" : "");
	keep = emalloc(np1);
	role = ecalloc(np1, 1);
	fi = emalloc(np1 * sizeof *fi);
	for (a = 0; a < 3; a++)
		c[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
	if (periodic) {
		gh_pin_components(N, role);
		memset(keep, 1, N->np);
		res->method = "periodic";
	} else {
		size_t nin, nout;
		signed char *r1 = emalloc(np1);
		for (a = 0; a < 3; a++) {
			plates_roles(plates, a, N->np, N->xyz, N->r, box, r1, &nin, &nout);
			if (gh_plates_check(plates, a, N, box, r1, nin, nout)) {
				free(r1); free(keep); free(role); free(fi);
				return -1;
			}
			for (i = 0; i < N->np; i++)
				role[i] |= r1[i] != 0;
		}
		free(r1);
		gh_dirichlet_connect(N, role, keep);
		res->method = "walls";
	}
	for (i = 0; i < N->np; i++) {
		fi[i] = -1;
		if (!role[i] && keep[i])
			fi[i] = (int32_t)nf++;
		res->nremoved += !keep[i];
	}
	st = gradient_solve(N, 7, pmask, c, periodic ? NULL : c, 7, role, keep, fi,
	    nf, V, o, res);
	res->seconds = now_seconds() - t0;
	free(keep); free(role); free(fi);
	return st;
}

/* A sample periodic along some axes only, k along a periodic axis g:
 * T = -x_g + phi, phi periodic along pmask, no Dirichlet particle (the
 * walled faces insulated), one particle per connected component pinned at
 * phi = 0; <q>_a = (1/V) sum q_ij l_ij,a with l_ij the branch vector
 * (minimum image along pmask).  Columns of the walled axes stay 0. */
int
gh_conduct_mixed(const gh_net *N, int pmask, double V, gh_solve_opts *o,
    gh_tensor_result *res)
{
	double t0 = now_seconds();
	unsigned char *keep;
	signed char *role;
	int32_t *fi;
	size_t i, nf = 0, np1 = N->np ? N->np : 1;
	int st;

	memset(res, 0, sizeof *res);
	res->method = "mixed";
	if (!(pmask & 7))
		return gh_fail("no periodic axis: use the plates");
	keep = emalloc(np1);
	role = ecalloc(np1, 1);
	fi = emalloc(np1 * sizeof *fi);
	gh_pin_components(N, role);
	memset(keep, 1, N->np);
	for (i = 0; i < N->np; i++)
		fi[i] = role[i] ? -1 : (int32_t)nf++;
	st = gradient_solve(N, pmask, pmask, NULL, NULL, pmask, role, keep, fi, nf,
	    V, o, res);
	res->seconds = now_seconds() - t0;
	free(keep); free(role); free(fi);
	return st;
}
