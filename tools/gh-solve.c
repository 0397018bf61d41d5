/* gh-solve: effective thermal conductivity by the thermal network model. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static const char usage[] =
    "-x | -y | -z | -a [--boundary touch:SKIN|layer:DEPTH] [--box xlo,...,zhi]\n"
    "       [--length box|centres] [--tin T] [--tout T | --gradient G]\n"
    "       [--solver cholmod|cg] [--tol T] [--maxit N] [--ordering auto|amd|metis]\n"
    "       [--mem-limit BYTES] [--temps] [-o FILE]\n"
    "       --tensor [--periodic | --walls] [solver options] [-o FILE]";

static int axes[3], length_centres, temps, have_tout, tensor, force_periodic = -1;
static double tin = 293, tout, gradient = 400;
static gh_plates plates = { BND_TOUCH, 0.5, 0, { 0 } };
static gh_solve_opts sopt = { .method = SOLVE_CHOLMOD, .tol = 1e-10, .ordering = 2 };
static FILE *out;
static int header_done;
static int32_t *frame_perm;  /* one ordering of the frame's network for all axes */

typedef struct {          /* the network of one frame */
	size_t np, ne;
	int32_t *ei, *ej;
	double *g;              /* edge conductance 1/R */
	double *xyz[3], *r;
} net;

static size_t
find(size_t *parent, size_t i)
{
	while (parent[i] != i)
		i = parent[i] = parent[parent[i]];
	return i;
}

/* keep[i]: particle i is connected to a Dirichlet particle.  Returns 1 if
 * some component holds both an inlet and an outlet particle. */
static int
connectivity(const net *N, const signed char *role, unsigned char *keep)
{
	size_t *parent = emalloc(N->np * sizeof *parent), i, k;
	unsigned char *flag = ecalloc(N->np, 1);
	int perc = 0;

	for (i = 0; i < N->np; i++)
		parent[i] = i;
	for (k = 0; k < N->ne; k++) {
		size_t a = find(parent, N->ei[k]), b = find(parent, N->ej[k]);
		if (a != b)
			parent[a] = b;
	}
	for (i = 0; i < N->np; i++)
		flag[find(parent, i)] |= role[i] > 0 ? 1 : role[i] < 0 ? 2 : 0;
	for (i = 0; i < N->np; i++) {
		unsigned char fl = flag[find(parent, i)];
		keep[i] = fl != 0;
		perc |= fl == 3;
	}
	free(parent);
	free(flag);
	return perc;
}

static int
cmp_row(const void *a, const void *b)
{
	const int32_t *x = a, *y = b;

	return (*x > *y) - (*x < *y);
}

/* Assemble the free block (lower triangle) and the right-hand side with
 * the Dirichlet temperatures eliminated. */
static void
assemble(const net *N, const signed char *role, const unsigned char *keep,
    const double *T, const int32_t *fi, size_t nf, gh_spd *A, double *b)
{
	size_t k, j, w, *cnt = ecalloc(nf + 1, sizeof *cnt), *fill;
	double *diag = ecalloc(nf ? nf : 1, sizeof *diag);
	struct { int32_t row; double v; } *tmp;

	for (k = 0; k < N->ne; k++) {
		int32_t a = N->ei[k], c = N->ej[k];
		if (!keep[a] || !keep[c])
			continue;
		if (fi[a] >= 0) { diag[fi[a]] += N->g[k]; if (role[c]) b[fi[a]] += N->g[k] * T[c]; }
		if (fi[c] >= 0) { diag[fi[c]] += N->g[k]; if (role[a]) b[fi[c]] += N->g[k] * T[a]; }
		if (fi[a] >= 0 && fi[c] >= 0)
			cnt[(fi[a] < fi[c] ? fi[a] : fi[c]) + 1]++;
	}
	for (j = 0; j < nf; j++)
		cnt[j + 1] += cnt[j] + 1;
	A->n = nf;
	A->colp = cnt;
	A->rowi = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *A->rowi);
	A->val = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *A->val);
	fill = ereallocarray(NULL, nf ? nf : 1, sizeof *fill);
	for (j = 0; j < nf; j++) {
		fill[j] = cnt[j] + 1;
		A->rowi[cnt[j]] = (int32_t)j;
		A->val[cnt[j]] = diag[j];
	}
	for (k = 0; k < N->ne; k++) {
		int32_t a = fi[N->ei[k]], c = fi[N->ej[k]], lo, hi;
		if (a < 0 || c < 0 || !keep[N->ei[k]])
			continue;
		lo = a < c ? a : c;
		hi = a < c ? c : a;
		A->rowi[fill[lo]] = hi;
		A->val[fill[lo]++] = -N->g[k];
	}
	/* rows sorted within each column, duplicate edges summed */
	tmp = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *tmp);
	for (j = 0, w = 0; j < nf; j++) {
		size_t s = cnt[j], e = cnt[j + 1], m, w0 = w;
		for (m = s + 1; m < e; m++) {
			tmp[m].row = A->rowi[m];
			tmp[m].v = A->val[m];
		}
		qsort(tmp + s + 1, e - s - 1, sizeof *tmp, cmp_row);
		A->rowi[w] = A->rowi[s];
		A->val[w++] = A->val[s];
		for (m = s + 1; m < e; m++) {
			if (w > w0 + 1 && tmp[m].row == A->rowi[w - 1]) {
				A->val[w - 1] += tmp[m].v;
				continue;
			}
			A->rowi[w] = tmp[m].row;
			A->val[w++] = tmp[m].v;
		}
		cnt[j] = w0;
	}
	cnt[nf] = w;
	free(tmp);
	free(fill);
	free(diag);
}

typedef struct {
	double k, qin, qout, L, area, seconds, residual;
	size_t nin, nout, nremoved;
	long iterations;
} result;

static void
solve_axis(net *N, int ax, const double box[6], result *res, double *T,
    signed char *role, double *q)
{
	double t0 = now_seconds(), lo = box[2 * ax], hi = box[2 * ax + 1],
	    cin[2] = { 0, 0 }, Tout, dT;
	unsigned char *keep = emalloc(N->np ? N->np : 1);
	int32_t *fi = emalloc((N->np ? N->np : 1) * sizeof *fi);
	size_t i, k, nf = 0;
	gh_spd A;
	double *b, *x;
	int perc;

	memset(res, 0, sizeof *res);
	plates_roles(&plates, ax, N->np, N->xyz, N->r, box, role, &res->nin, &res->nout);
	for (i = 0; i < N->np; i++) {
		if (role[i] > 0) cin[0] += N->xyz[ax][i] / res->nin;
		if (role[i] < 0) cin[1] += N->xyz[ax][i] / res->nout;
	}
	res->L = length_centres ? cin[0] - cin[1] : hi - lo;
	res->area = (box[2 * ((ax + 1) % 3) + 1] - box[2 * ((ax + 1) % 3)]) *
	    (box[2 * ((ax + 2) % 3) + 1] - box[2 * ((ax + 2) % 3)]);
	Tout = have_tout ? tout : tin - gradient * res->L;
	dT = tin - Tout;
	perc = res->nin && res->nout ? connectivity(N, role, keep) : 0;
	if (!res->nin || !res->nout)
		memset(keep, 0, N->np);
	/* solved for theta = (T - T_out) / (T_in - T_out) in [0, 1]: near the
	 * plates its digits are those of 1 and 0, not of 293 K, so the heat
	 * through strongly coupled plate particles keeps 1000 times more of
	 * its digits */
	for (i = 0; i < N->np; i++) {
		fi[i] = -1;
		T[i] = role[i] > 0;
		if (!keep[i] && !role[i])
			res->nremoved++;
		else if (!role[i])
			fi[i] = (int32_t)nf++;
	}
	if (!perc) {
		weprintf("axis %c: no path from inlet to outlet (%zu inlet, %zu outlet "
		    "particles): k_eff = 0", 'x' + ax, res->nin, res->nout);
		for (k = 0; k < N->ne; k++)
			if (q) q[k] = 0;
		for (i = 0; i < N->np; i++)
			T[i] = Tout + dT * T[i];
		res->seconds = now_seconds() - t0;
		free(keep); free(fi);
		return;
	}
	b = ecalloc(nf ? nf : 1, sizeof *b);
	x = ecalloc(nf ? nf : 1, sizeof *x);
	assemble(N, role, keep, T, fi, nf, &A, b);
	/* CG starts from the linear profile between the plates' mean centres */
	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0) {
			double u = (N->xyz[ax][i] - cin[1]) / (cin[0] - cin[1]);
			x[fi[i]] = fmin(1, fmax(0, u));
		}
	sopt.guess = 1;
	if (frame_perm) {         /* the frame's ordering, restricted to the free block */
		int32_t *p = emalloc((nf ? nf : 1) * sizeof *p);
		size_t m = 0;
		for (k = 0; k < N->np; k++)
			if (fi[frame_perm[k]] >= 0)
				p[m++] = fi[frame_perm[k]];
		sopt.perm = p;
	}
	spd_solve(&A, b, x, 1, &sopt);
	free((void *)sopt.perm);
	sopt.perm = NULL;
	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0)
			T[i] = x[fi[i]];
	/* heat into the inlet particles' neighbours, out of the outlet's */
	for (k = 0; k < N->ne; k++) {
		int32_t a = N->ei[k], c = N->ej[k];
		double flow = keep[a] && keep[c] ? N->g[k] * (T[a] - T[c]) * dT : 0;
		if (q) q[k] = flow;
		if (role[a] > 0 && role[c] <= 0) res->qin += flow;
		if (role[c] > 0 && role[a] <= 0) res->qin -= flow;
		if (role[c] < 0 && role[a] >= 0) res->qout += flow;
		if (role[a] < 0 && role[c] >= 0) res->qout -= flow;
	}
	res->k = res->qin / res->area / (dT / res->L);
	for (i = 0; i < N->np; i++)
		T[i] = Tout + dT * T[i];
	res->residual = sopt.residual;
	res->iterations = sopt.iterations;
	res->seconds = now_seconds() - t0;
	free(A.colp); free(A.rowi); free(A.val);
	free(b); free(x); free(keep); free(fi);
}

/* A fill-reducing ordering of the whole network, computed once per frame
 * for the direct solver: every axis's free block is this network less its
 * plates, and the ordering restricted to it serves as well (measured: the
 * same factor size within a few percent, and two orderings saved). */
static int32_t *
network_order(net *N)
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
	assemble(N, role, keep, T, fi, N->np, &A, b);
	perm = spd_order(&A, &sopt);
	free(A.colp); free(A.rowi); free(A.val);
	free(keep); free(role); free(T); free(b); free(fi);
	return perm;
}

/* ---- the conductivity tensor (periodic cells, or affine walls) -------- */

static int
periodic_mask(gh_frame *f)
{
	return force_periodic >= 0 ? (force_periodic ? 7 : 0) : frame_periodic(f);
}

typedef struct {
	double K[3][3];          /* <q>_i = K_ij G_j, T = -G . x (+ phi) */
	double residual, seconds;
	size_t nremoved;
	const char *method;
} tresult;

/* Three unit gradients, one factorisation, three right-hand sides.
 * periodic: T = -G.x + phi, phi periodic, one particle per connected
 * component fixed at phi = 0 (the Laplacian is singular only by a
 * constant per component).  walls: T = -G.(x - centre) on every particle
 * of the six plates, the rest free.  <q> = (1/V) sum over edges q_ij l_ij,
 * l_ij = d n_ij the (minimum-image) branch vector from i to j. */
static void
conductivity_tensor(net *N, gh_table *et, int periodic, const double box[6],
    double V, tresult *res)
{
	double t0 = now_seconds(), *d = gh_f64(et, "d"), *n[3], c[3], *T, *b, *x;
	unsigned char *keep = emalloc(N->np ? N->np : 1);
	signed char *role = ecalloc(N->np ? N->np : 1, 1);
	int32_t *fi = emalloc((N->np ? N->np : 1) * sizeof *fi);
	size_t i, k, nf = 0;
	gh_spd A;
	int a, g;

	memset(res, 0, sizeof *res);
	n[0] = gh_f64(et, "nx"); n[1] = gh_f64(et, "ny"); n[2] = gh_f64(et, "nz");
	for (a = 0; a < 3; a++)
		c[a] = 0.5 * (box[2 * a] + box[2 * a + 1]);
	if (periodic) {
		size_t *parent = emalloc((N->np ? N->np : 1) * sizeof *parent);
		for (i = 0; i < N->np; i++)
			parent[i] = i;
		for (k = 0; k < N->ne; k++) {
			size_t p = find(parent, N->ei[k]), q = find(parent, N->ej[k]);
			if (p != q)
				parent[p < q ? q : p] = p < q ? p : q;   /* root: lowest row */
		}
		for (i = 0; i < N->np; i++)
			role[i] = find(parent, i) == i;             /* fixed: phi = 0 */
		free(parent);
		memset(keep, 1, N->np);
		res->method = "periodic";
	} else {
		size_t nin, nout;
		signed char *r1 = emalloc(N->np ? N->np : 1);
		for (a = 0; a < 3; a++) {
			plates_roles(&plates, a, N->np, N->xyz, N->r, box, r1, &nin, &nout);
			for (i = 0; i < N->np; i++)
				role[i] |= r1[i] != 0;
		}
		free(r1);
		connectivity(N, role, keep);
		res->method = "walls";
	}
	for (i = 0; i < N->np; i++) {
		fi[i] = -1;
		if (!role[i] && keep[i])
			fi[i] = (int32_t)nf++;
		res->nremoved += !keep[i];
	}
	T = ecalloc(N->np ? N->np : 1, sizeof *T);
	b = ecalloc(3 * (nf ? nf : 1), sizeof *b);
	x = ecalloc(3 * (nf ? nf : 1), sizeof *x);
	assemble(N, role, keep, T, fi, nf, &A, b);  /* the matrix; b stays 0 */
	memset(b, 0, 3 * (nf ? nf : 1) * sizeof *b);
	for (g = 0; g < 3; g++) {
		double *bg = b + g * nf;
		for (k = 0; k < N->ne; k++) {
			int32_t p = N->ei[k], q = N->ej[k];
			double lg = d[k] * n[g][k];
			if (!keep[p] || !keep[q])
				continue;
			if (periodic) {           /* b_i = -sum_j g G.l_ij */
				if (fi[p] >= 0) bg[fi[p]] -= N->g[k] * lg;
				if (fi[q] >= 0) bg[fi[q]] += N->g[k] * lg;
			} else {                  /* Dirichlet T = -(x - c)_g folded in */
				double Tp = -(N->xyz[g][p] - c[g]), Tq = -(N->xyz[g][q] - c[g]);
				if (fi[p] >= 0 && role[q]) bg[fi[p]] += N->g[k] * Tq;
				if (fi[q] >= 0 && role[p]) bg[fi[q]] += N->g[k] * Tp;
			}
		}
	}
	sopt.guess = 0;
	if (nf)
		spd_solve(&A, b, x, 3, &sopt);
	for (g = 0; g < 3; g++) {
		double phi_p, phi_q;
		for (k = 0; k < N->ne; k++) {
			int32_t p = N->ei[k], q = N->ej[k];
			double l[3], dT, qf;
			if (!keep[p] || !keep[q])
				continue;
			for (a = 0; a < 3; a++)
				l[a] = d[k] * n[a][k];
			if (periodic) {
				phi_p = fi[p] >= 0 ? x[g * nf + fi[p]] : 0;
				phi_q = fi[q] >= 0 ? x[g * nf + fi[q]] : 0;
				dT = l[g] + phi_p - phi_q;
			} else {
				phi_p = fi[p] >= 0 ? x[g * nf + fi[p]] : -(N->xyz[g][p] - c[g]);
				phi_q = fi[q] >= 0 ? x[g * nf + fi[q]] : -(N->xyz[g][q] - c[g]);
				dT = phi_p - phi_q;
			}
			qf = N->g[k] * dT;
			for (a = 0; a < 3; a++)
				res->K[a][g] += qf * l[a] / V;
		}
	}
	res->residual = nf ? sopt.residual : 0;
	res->seconds = now_seconds() - t0;
	free(A.colp); free(A.rowi); free(A.val);
	free(T); free(b); free(x); free(keep); free(role); free(fi);
}

static void
print_tensor(long frame, const char *ts, const tresult *r)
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
	if (!header_done++)
		fprintf(out, "frame\ttimestep\tmethod\tk_xx\tk_xy\tk_xz\tk_yy\tk_yz\tk_zz\t"
		    "k_1\tk_2\tk_3\tv1_x\tv1_y\tv1_z\tv2_x\tv2_y\tv2_z\tv3_x\tv3_y\tv3_z\t"
		    "anisotropy\tasymmetry\tn_removed\tsolver\tresidual\tseconds\n");
	fprintf(out, "%ld\t%s\t%s", frame, ts ? ts : "0", r->method);
	fprintf(out, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", S[0][0], S[0][1],
	    S[0][2], S[1][1], S[1][2], S[2][2]);
	fprintf(out, "\t%.17g\t%.17g\t%.17g", w[0], w[1], w[2]);
	for (j = 0; j < 3; j++)
		fprintf(out, "\t%.17g\t%.17g\t%.17g", v[0][j], v[1][j], v[2][j]);
	fprintf(out, "\t%.17g\t%.3g\t%zu\t%s\t%.3g\t%.6f\n", w[2] > 0 ? w[0] / w[2] : 0,
	    kmax > 0 ? asym / kmax : 0, r->nremoved,
	    sopt.method == SOLVE_CG ? "cg" : "cholmod", r->residual, r->seconds);
}

static void
print_row(long frame, const char *ts, int ax, const result *r)
{
	if (!header_done++)
		fprintf(out, "frame\ttimestep\taxis\tk_eff\tq_in\tq_out\tn_inlet\t"
		    "n_outlet\tn_removed\tlength\tarea\tsolver\tresidual\tseconds\t"
		    "iterations\n");
	fprintf(out, "%ld\t%s\t%c\t%.17g\t%.17g\t%.17g\t%zu\t%zu\t%zu\t%.17g\t%.17g\t"
	    "%s\t%.3g\t%.6f\t%ld\n", frame, ts ? ts : "0", 'x' + ax, r->k, r->qin,
	    r->qout, r->nin, r->nout, r->nremoved, r->L, r->area,
	    sopt.method == SOLVE_CG ? "cg" : "cholmod", r->residual, r->seconds,
	    r->iterations);
}

/* A periodic cell has no plates: k_eff along an axis is K_aa of the
 * periodic tensor, and q_in = q_out the heat through the cell's face for
 * the gradient asked for. */
static void
periodic_rows(gh_frame *f, long frameno, const tresult *tr, const double d[6])
{
	int ax;

	for (ax = 0; ax < 3; ax++) {
		result r;
		if (!axes[ax])
			continue;
		memset(&r, 0, sizeof r);
		r.k = tr->K[ax][ax];
		r.L = d[2 * ax + 1] - d[2 * ax];
		r.area = (d[2 * ((ax + 1) % 3) + 1] - d[2 * ((ax + 1) % 3)]) *
		    (d[2 * ((ax + 2) % 3) + 1] - d[2 * ((ax + 2) % 3)]);
		r.qin = r.qout = r.k * gradient * r.area;
		r.nremoved = tr->nremoved;
		r.residual = tr->residual;
		r.seconds = tr->seconds;
		print_row(frameno, gh_meta_get(f, "timestep"), ax, &r);
	}
}

static void
process(gh_frame *f, long frameno)
{
	gh_table *pt = gh_table_need(f, "particles"), *et = gh_table_need(f, "edges");
	double *R = gh_f64(et, "R"), box[6];
	net N;
	size_t k;
	int ax, pmask;
	signed char *role;

	N.np = pt->nrows;
	N.ne = et->nrows;
	N.ei = gh_i32(et, "i");
	N.ej = gh_i32(et, "j");
	N.xyz[0] = gh_f64(pt, "x"); N.xyz[1] = gh_f64(pt, "y"); N.xyz[2] = gh_f64(pt, "z");
	N.r = gh_f64(pt, "r");
	N.g = emalloc((N.ne ? N.ne : 1) * sizeof *N.g);
	for (k = 0; k < N.ne; k++) {
		if (N.ei[k] < 0 || N.ej[k] < 0 || (size_t)N.ei[k] >= N.np ||
		    (size_t)N.ej[k] >= N.np || N.ei[k] == N.ej[k])
			eprintf("frame %ld: edge %zu: particle index out of range", frameno, k);
		if (!(R[k] > 0) || !isfinite(R[k]))
			eprintf("frame %ld: edge %zu: resistance must be positive and "
			    "finite, got %g", frameno, k, R[k]);
		N.g[k] = 1 / R[k];
	}
	if (!N.np)
		eprintf("frame %ld: no particles", frameno);
	sample_box(&plates, N.np, N.xyz, N.r, box);
	pmask = periodic_mask(f);
	if (tensor || pmask) {
		tresult tr;
		if (pmask && pmask != 7)
			eprintf("frame %ld: partially periodic samples are not supported "
			    "(periodic axes %s%s%s)", frameno, pmask & 1 ? "x" : "",
			    pmask & 2 ? "y" : "", pmask & 4 ? "z" : "");
		double cell[6];   /* a periodic cell is the domain, else the box */
		if (pmask != 7 || !frame_domain(f, cell))
			memcpy(cell, box, sizeof cell);
		conductivity_tensor(&N, et, pmask == 7, box, (cell[1] - cell[0]) *
		    (cell[3] - cell[2]) * (cell[5] - cell[4]), &tr);
		if (tensor)
			print_tensor(frameno, gh_meta_get(f, "timestep"), &tr);
		else
			periodic_rows(f, frameno, &tr, cell);
		free(N.g);
		return;
	}
	role = emalloc(N.np);
	if (sopt.method == SOLVE_CHOLMOD && axes[0] + axes[1] + axes[2] > 1)
		frame_perm = network_order(&N);
	for (ax = 0; ax < 3; ax++) {
		result res;
		double *T = NULL, *q = NULL;
		char name[16];
		if (!axes[ax])
			continue;
		if (temps) {
			snprintf(name, sizeof name, "T_%c", 'x' + ax);
			T = gh_col_add(pt, name, GH_F64);
			snprintf(name, sizeof name, "q_%c", 'x' + ax);
			q = gh_col_add(et, name, GH_F64);
		} else {
			T = emalloc(N.np * sizeof *T);
		}
		/* gh_col_add may move the edge table's columns: refresh */
		N.ei = gh_i32(et, "i");
		N.ej = gh_i32(et, "j");
		solve_axis(&N, ax, box, &res, T, role, q);
		if (temps) {
			int32_t *rc;
			snprintf(name, sizeof name, "role_%c", 'x' + ax);
			rc = gh_col_add(pt, name, GH_I32);
			for (k = 0; k < N.np; k++)
				rc[k] = role[k];
			N.xyz[0] = gh_f64(pt, "x"); N.xyz[1] = gh_f64(pt, "y");
			N.xyz[2] = gh_f64(pt, "z"); N.r = gh_f64(pt, "r");
		} else {
			free(T);
		}
		print_row(frameno, gh_meta_get(f, "timestep"), ax, &res);
		if (temps)
			gh_meta_setf(f, ax == 0 ? "solve.x" : ax == 1 ? "solve.y" : "solve.z",
			    "k_eff=%.17g q_in=%.17g q_out=%.17g", res.k, res.qin, res.qout);
	}
	free(role);
	free(N.g);
	free(frame_perm);
	frame_perm = NULL;
	if (temps)
		gh_history_add(f, "temps");
}

int
main(int argc, char **argv)
{
	int i, any = 0;
	const char *ofile = NULL;

	std_options(argc, argv, usage);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (axes_option(a, axes)) {
			any = 1;
		} else if (!strcmp(a, "--boundary") || !strcmp(a, "--box")) {
			plates_option(&plates, a, v); i++;
		} else if (!strcmp(a, "--length") && v) {
			if (!strcmp(v, "box")) length_centres = 0;
			else if (!strcmp(v, "centres") || !strcmp(v, "centers")) length_centres = 1;
			else usage_error("--length: box or centres");
			i++;
		} else if (!strcmp(a, "--tin")) { tin = opt_double(a, v); i++; }
		else if (!strcmp(a, "--tout")) { tout = opt_double(a, v); have_tout = 1; i++; }
		else if (!strcmp(a, "--gradient")) { gradient = opt_double(a, v); i++; }
		else if (!strcmp(a, "--solver") && v) {
			if (!strcmp(v, "cholmod")) sopt.method = SOLVE_CHOLMOD;
			else if (!strcmp(v, "cg")) sopt.method = SOLVE_CG;
			else usage_error("--solver: cholmod or cg");
			i++;
		} else if (!strcmp(a, "--tol")) { sopt.tol = opt_double(a, v); i++; }
		else if (!strcmp(a, "--maxit")) { sopt.maxit = opt_long(a, v, 1); i++; }
		else if (!strcmp(a, "--ordering") && v) {
			if (!strcmp(v, "amd")) sopt.ordering = 0;
			else if (!strcmp(v, "metis")) sopt.ordering = 1;
			else if (!strcmp(v, "auto")) sopt.ordering = 2;
			else usage_error("--ordering: amd, metis or auto");
			i++;
		} else if (!strcmp(a, "--mem-limit")) { sopt.mem_limit = opt_double(a, v); i++; }
		else if (!strcmp(a, "--temps")) temps = 1;
		else if (!strcmp(a, "--tensor")) tensor = 1;
		else if (!strcmp(a, "--periodic")) force_periodic = 1;
		else if (!strcmp(a, "--walls")) force_periodic = 0;
		else if (!strcmp(a, "-o") && v) { ofile = v; i++; }
		else usage_error("unknown option '%s'", a);
	}
	if (!any && !tensor)
		usage_error("give an axis (-x, -y, -z or -a) or --tensor");
	if (tensor && (any || temps))
		usage_error("--tensor goes without axes and --temps");
	if (!(sopt.tol > 0))
		usage_error("--tol must be positive");
	if (have_tout ? !(tout < tin) : !(gradient > 0))
		usage_error("need T_out < T_in (a positive gradient)");
	if (temps)
		refuse_tty_stdout();
	out = report_open(ofile, temps);
	gh_filter(process, temps, out);
	report_close(out, ofile);
	close_stdout();
	return 0;
}
