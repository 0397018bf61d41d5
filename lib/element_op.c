/* The element model's free block as an operator (network=element): each
 * particle's condensed element matrix stored once as its packed lower
 * triangle on its unknowns (k(k+1)/2 values and k indices a particle, not
 * a CSR row per node: about half the bytes a product reads, and no
 * assembled matrix), the particles in a spatial order; the product, and
 * the coarse level of element_cg.c's preconditioner on blocks of space. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cholmod.h>

#include "gh.h"
#include "element_int.h"

#define EL_COARSE_ROWS 128      /* unknowns a cell, about (the grid rounds) */

/* The unknowns are renumbered as the elements first touch them, the
 * particles taken cell by cell (cells of EL_COARSE_ROWS unknowns, z
 * slowest): an element's unknowns lie close together in memory, and the
 * elements split into EL_PARTS parts of equal work whose unknowns are
 * nearly disjoint ranges.  A part's product goes into its own buffer
 * over its range; the buffers are summed in their order, so the iterates
 * do not depend on the number of threads.  The coarse level (cg.c's
 * additive two-level preconditioner, o->precond 0): an aggregate per
 * cell, Ac = P^T K P summed element by element, factored by CHOLMOD. */
void
el_op_free(el_op *A)
{
	int t;

	free(A->eo); free(A->vo); free(A->idx); free(A->agg); free(A->v);
	free(A->d); free(A->perm); free(A->scr);
	for (t = 0; t < EL_PARTS; t++)
		free(A->buf[t]);
	memset(A, 0, sizeof *A);
}

/* the particles by cells of about EL_COARSE_ROWS unknowns (z slowest,
 * then y, x), each particle's cell in cell[] */
static size_t *
op_order(const gh_net *N, size_t nr, size_t *cell, size_t *ncell)
{
	size_t np = N->np, p, c, nc[3], *cnt, *ord = emalloc((np ? np : 1) * sizeof *ord);
	double lo[3], hi[3], h, vol = 1;
	int a;

	for (a = 0; a < 3; a++) {
		lo[a] = INFINITY;
		hi[a] = -INFINITY;
		for (p = 0; p < np; p++) {
			lo[a] = fmin(lo[a], N->xyz[a][p]);
			hi[a] = fmax(hi[a], N->xyz[a][p]);
		}
		vol *= fmax(hi[a] - lo[a], 1e-300);
	}
	h = cbrt(vol * EL_COARSE_ROWS / (double)(nr ? nr : 1));
	for (a = 0; a < 3; a++) {
		double m = floor((hi[a] - lo[a]) / h) + 1;
		nc[a] = np && isfinite(m) && m < 1024 ? (size_t)m : 1;
	}
	*ncell = nc[0] * nc[1] * nc[2];
	cnt = ecalloc(*ncell + 1, sizeof *cnt);
	for (p = 0; p < np; p++) {
		size_t ci[3];
		for (a = 0; a < 3; a++) {
			double f = floor((N->xyz[a][p] - lo[a]) / h);
			ci[a] = f >= 0 && f < (double)nc[a] ? (size_t)f : nc[a] - 1;
		}
		cell[p] = (ci[2] * nc[1] + ci[1]) * nc[0] + ci[0];
		cnt[cell[p] + 1]++;
	}
	for (c = 0; c < *ncell; c++)
		cnt[c + 1] += cnt[c];
	for (p = 0; p < np; p++)
		ord[cnt[cell[p]]++] = p;
	free(cnt);
	return ord;
}

/* unknown u numbered here on first touch, its cell that of the toucher */
static int32_t
op_touch(el_op *A, int32_t u, size_t cell, size_t *next)
{
	if (A->perm[u] < 0) {
		A->perm[u] = (int32_t)(*next)++;
		A->agg[A->perm[u]] = (int32_t)cell;
	}
	return A->perm[u];
}

/* element e's values from the nk x nk matrix K on the nodes nd: the rows
 * and columns of its unknowns, packed lower, into A; the diagonal */
static void
op_put(el_op *A, size_t e, const int32_t *ri, const int32_t *nd, size_t nk,
    const double *K, size_t cell, size_t *next, size_t *pos)
{
	size_t m, l, k = A->eo[e], v = A->vo[e];

	for (m = 0; m < nk; m++)
		if (ri[nd[m]] >= 0) {
			pos[k - A->eo[e]] = m;
			A->idx[k++] = op_touch(A, ri[nd[m]], cell, next);
		}
	A->eo[e + 1] = k;
	for (m = 0; m < k - A->eo[e]; m++) {
		for (l = 0; l <= m; l++)
			A->v[v++] = K[pos[m] * nk + pos[l]];
		A->d[A->idx[A->eo[e] + m]] += K[pos[m] * nk + pos[m]];
	}
	A->vo[e + 1] = v;
}

/* the parts: equal shares of the values, each's range of unknowns */
static void
op_parts(el_op *A)
{
	size_t t, m, e = 0;
	double acc = 0;

	for (t = 0; t < EL_PARTS; t++) {
		A->e0[t] = e;
		while (e < A->ne && acc < (double)A->vo[A->ne] * (t + 1) / EL_PARTS)
			acc = (double)A->vo[++e];
		A->lo[t] = A->n;
		A->hi[t] = 0;
		for (m = A->eo[A->e0[t]]; m < A->eo[e]; m++) {
			if ((size_t)A->idx[m] < A->lo[t]) A->lo[t] = (size_t)A->idx[m];
			if ((size_t)A->idx[m] + 1 > A->hi[t]) A->hi[t] = (size_t)A->idx[m] + 1;
		}
		if (A->hi[t] < A->lo[t])
			A->lo[t] = A->hi[t] = 0;
		A->buf[t] = ecalloc(A->hi[t] - A->lo[t] + 1, sizeof *A->buf[t]);
	}
	A->e0[EL_PARTS] = A->ne;
	A->scr = emalloc(2 * EL_PARTS * A->kmax * sizeof *A->scr);
}

/* the operator of the free block (ri, nr, cond: el_assemble's unknowns):
 * the elements in cell order, then the gas bonds */
void
el_op_build(el_op *A, const elems *E, const gh_net *N, const int32_t *ri, size_t nr,
    const unsigned char *cond)
{
	size_t p, j, nv = 0, ni = 0, next = 0, e = 0, *cell, *ord, zmax = el_max_z(E) + 1,
	    *pos = emalloc(zmax * sizeof *pos);
	int32_t *nd = emalloc(zmax * sizeof *nd);
	double *K = emalloc(zmax * zmax * sizeof *K), *w = emalloc(zmax * sizeof *w);

	memset(A, 0, sizeof *A);
	A->n = nr;
	A->ne = N->np + E->nb;
	cell = emalloc((N->np ? N->np : 1) * sizeof *cell);
	ord = op_order(N, nr, cell, &A->ncell);
	for (p = 0; p < N->np; p++) {         /* sizes: every node counted */
		size_t k = E->ps[p + 1] - E->ps[p] + !cond[p];
		ni += k;
		nv += k * (k + 1) / 2;
	}
	A->eo = emalloc((A->ne + 1) * sizeof *A->eo);
	A->vo = emalloc((A->ne + 1) * sizeof *A->vo);
	A->idx = emalloc((ni + 2 * E->nb + 1) * sizeof *A->idx);
	A->v = emalloc((nv + 3 * E->nb + 1) * sizeof *A->v);
	A->d = ecalloc(nr ? nr : 1, sizeof *A->d);
	A->agg = emalloc((nr ? nr : 1) * sizeof *A->agg);
	A->perm = emalloc((nr ? nr : 1) * sizeof *A->perm);
	for (j = 0; j < nr; j++)
		A->perm[j] = -1;
	A->eo[0] = A->vo[0] = 0;
	A->kmax = 2;
	for (j = 0; j < N->np; j++, e++) {
		size_t nk = 0;
		p = ord[j];
		if (E->ps[p + 1] > E->ps[p])
			nk = el_matrix(E, p, cond[p], nd, K, w);
		op_put(A, e, ri, nd, nk, K, cell[p], &next, pos);
		if (A->eo[e + 1] - A->eo[e] > A->kmax)
			A->kmax = A->eo[e + 1] - A->eo[e];
	}
	for (j = 0; j < E->nb; j++, e++) {    /* a bond: [g, -g; -g, g] */
		double g = E->bg[j];
		int32_t bn[2] = { E->ba[j], E->bb[j] };
		K[0] = K[3] = g;
		K[1] = K[2] = -g;
		op_put(A, e, ri, bn, 2, K, cell[bn[0] < (int32_t)N->np ? bn[0] : 0], &next, pos);
	}
	for (j = 0; j < nr; j++)              /* (none: every unknown is in one) */
		if (A->perm[j] < 0)
			op_touch(A, (int32_t)j, 0, &next);
	op_parts(A);
	free(cell); free(ord); free(nd); free(K); free(w); free(pos);
}

/* part t's product into its buffer (zero on entry); returns x'y over its
 * elements (their energies: the parts' sum is x'Ax) */
double
el_op_part(const el_op *A, int t, const double *x)
{
	double *xe = A->scr + 2 * t * A->kmax, *ye = xe + A->kmax, *y = A->buf[t] - A->lo[t],
	    xy = 0;
	size_t e, i, j;

	for (e = A->e0[t]; e < A->e0[t + 1]; e++) {
		const int32_t *I = A->idx + A->eo[e];
		const double *v = A->v + A->vo[e];
		size_t k = A->eo[e + 1] - A->eo[e];
		for (i = 0; i < k; i++) {      /* two sums: half the add chain */
			double xi = xe[i] = x[I[i]], y0 = 0, y1 = 0;
			for (j = 0; j + 1 < i; j += 2) {
				y0 += v[j] * xe[j];
				y1 += v[j + 1] * xe[j + 1];
				ye[j] += v[j] * xi;
				ye[j + 1] += v[j + 1] * xi;
			}
			if (j < i) {
				y0 += v[j] * xe[j];
				ye[j] += v[j] * xi;
			}
			ye[i] = (y0 + y1) + v[i] * xi;
			v += i + 1;
		}
		for (i = 0; i < k; i++) {
			y[I[i]] += ye[i];
			xy += xe[i] * ye[i];
		}
	}
	return xy;
}

/* q[i0..i1) from the parts' buffers, which are zeroed for the next */
void
el_op_gather(const el_op *A, size_t i0, size_t i1, double *q)
{
	size_t i, a, b;
	int t;

	memset(q + i0, 0, (i1 - i0) * sizeof *q);
	for (t = 0; t < EL_PARTS; t++) {
		a = A->lo[t] > i0 ? A->lo[t] : i0;
		b = A->hi[t] < i1 ? A->hi[t] : i1;
		for (i = a; i < b; i++) {
			q[i] += A->buf[t][i - A->lo[t]];
			A->buf[t][i - A->lo[t]] = 0;
		}
	}
}

/* ---- the coarse level -------------------------------------------------- */

struct el_coarse {
	size_t nc;              /* cells with an unknown */
	int32_t *agg;           /* each unknown's aggregate */
	cholmod_common c;
	cholmod_factor *L;
	cholmod_dense *B, *X, *Y, *E;
	int on, blas;           /* blas: gh_blas_serial's, restored at the end */
};

/* an open-addressing table of Ac's off-diagonal lower entries (I > J) */
typedef struct { uint64_t *key; double *val; size_t cap, n; } el_hash;

static void
hash_add(el_hash *H, uint64_t key, double v)
{
	size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & (H->cap - 1);

	while (H->key[h] != UINT64_MAX && H->key[h] != key)
		h = (h + 1) & (H->cap - 1);
	if (H->key[h] == UINT64_MAX) {
		H->key[h] = key;
		H->val[h] = 0;
		H->n++;
	}
	H->val[h] += v;
}

/* Ac = P^T K P into H (off the diagonal) and dg (its diagonal) */
static void
coarse_galerkin(const el_op *A, const int32_t *agg, el_hash *H, double *dg)
{
	size_t e, i, j;

	for (e = 0; e < A->ne; e++) {
		const int32_t *I = A->idx + A->eo[e];
		const double *v = A->v + A->vo[e];
		size_t k = A->eo[e + 1] - A->eo[e];
		for (i = 0; i < k; i++, v += i) {
			uint64_t ai = (uint64_t)agg[I[i]];
			for (j = 0; j <= i; j++) {
				uint64_t aj = (uint64_t)agg[I[j]];
				if (ai == aj)
					dg[ai] += j == i ? v[j] : 2 * v[j];
				else if (H->n * 2 < H->cap)
					hash_add(H, ai > aj ? ai << 32 | aj : aj << 32 | ai, v[j]);
			}
		}
	}
}

/* the aggregates (the op's cells that hold an unknown), Ac factored;
 * NULL (Jacobi alone) where CHOLMOD fails or the table is full */
el_coarse *
el_coarse_build(const el_op *A)
{
	size_t n = A->n, i, nc = 0, m, J, *cnt;
	int32_t *map = emalloc((A->ncell ? A->ncell : 1) * sizeof *map);
	el_coarse *K = ecalloc(1, sizeof *K);
	el_hash H;
	double *dg;
	cholmod_sparse *S;

	for (i = 0; i < A->ncell; i++)
		map[i] = -1;
	K->agg = emalloc((n ? n : 1) * sizeof *K->agg);
	for (i = 0; i < n; i++) {
		if (map[A->agg[i]] < 0)
			map[A->agg[i]] = (int32_t)nc++;
		K->agg[i] = map[A->agg[i]];
	}
	free(map);
	K->nc = nc;
	for (H.cap = 1024; H.cap < 64 * nc; H.cap *= 2)
		;
	H.n = 0;
	H.key = emalloc(H.cap * sizeof *H.key);
	H.val = emalloc(H.cap * sizeof *H.val);
	memset(H.key, 0xff, H.cap * sizeof *H.key);
	dg = ecalloc(nc ? nc : 1, sizeof *dg);
	coarse_galerkin(A, K->agg, &H, dg);
	gh_cholmod_start(&K->c);
	K->c.supernodal = CHOLMOD_SUPERNODAL;
	S = H.n * 2 < H.cap ? cholmod_l_allocate_sparse(nc, nc, H.n + nc, 1, 1, -1,
	    CHOLMOD_REAL, &K->c) : NULL;
	if (S) {             /* by columns J: the diagonal, then rows I > J */
		SuiteSparse_long *sp = S->p, *si = S->i;
		double *sx = S->x;
		cnt = ecalloc(nc + 1, sizeof *cnt);
		for (m = 0; m < H.cap; m++)
			if (H.key[m] != UINT64_MAX)
				cnt[(H.key[m] & 0xffffffffu) + 1]++;
		for (J = 0; J < nc; J++)
			cnt[J + 1] += cnt[J] + 1;
		for (J = 0; J < nc; J++) {
			sp[J] = (SuiteSparse_long)cnt[J];
			si[cnt[J]] = (SuiteSparse_long)J;
			sx[cnt[J]++] = dg[J];
		}
		sp[nc] = (SuiteSparse_long)cnt[nc];
		for (m = 0; m < H.cap; m++)
			if (H.key[m] != UINT64_MAX) {
				J = H.key[m] & 0xffffffffu;
				si[cnt[J]] = (SuiteSparse_long)(H.key[m] >> 32);
				sx[cnt[J]++] = H.val[m];
			}
		free(cnt);
		S->sorted = 0;
		/* OpenBLAS on one thread for the factor and the solves */
		K->blas = (K->L = cholmod_l_analyze(S, &K->c)) ? gh_blas_serial(K->c.fl) : 0;
		if (K->L)
			cholmod_l_factorize(S, K->L, &K->c);
		cholmod_l_free_sparse(&S, &K->c);
	}
	free(H.key); free(H.val); free(dg);
	K->B = cholmod_l_zeros(nc, 1, CHOLMOD_REAL, &K->c);
	K->on = K->L && K->B && K->c.status == CHOLMOD_OK && K->L->minor == nc;
	if (gh_debug)
		weprintf("element CG: %zu unknowns, %zu aggregates%s", n, nc,
		    K->on ? "" : ": coarse factor failed, Jacobi alone");
	if (!K->on) {
		el_coarse_free(K);
		return NULL;
	}
	return K;
}

const int32_t *el_coarse_agg(const el_coarse *K) { return K->agg; }

void
el_coarse_free(el_coarse *K)
{
	if (!K)
		return;
	cholmod_l_free_dense(&K->B, &K->c);
	cholmod_l_free_dense(&K->X, &K->c);
	cholmod_l_free_dense(&K->Y, &K->c);
	cholmod_l_free_dense(&K->E, &K->c);
	cholmod_l_free_factor(&K->L, &K->c);
	cholmod_l_finish(&K->c);
	gh_blas_restore(K->blas);
	free(K->agg);
	free(K);
}

/* *zc = Ac^-1 P^T r; returns (P^T r).zc */
double
el_coarse_solve(el_coarse *K, const double *r, size_t n, const double **zcp)
{
	double *rc = K->B->x, s = 0, *zc;
	size_t i;

	memset(rc, 0, K->nc * sizeof *rc);
	for (i = 0; i < n; ) {    /* by runs of one aggregate (the cells' order) */
		int32_t a = K->agg[i];
		double s[4] = { 0, 0, 0, 0 };
		for (; i + 3 < n && K->agg[i + 1] == a && K->agg[i + 2] == a &&
		    K->agg[i + 3] == a; i += 4) {
			s[0] += r[i]; s[1] += r[i + 1]; s[2] += r[i + 2]; s[3] += r[i + 3];
		}
		for (; i < n && K->agg[i] == a; i++)
			s[0] += r[i];
		rc[a] += (s[0] + s[1]) + (s[2] + s[3]);
	}
	if (!cholmod_l_solve2(CHOLMOD_A, K->L, K->B, NULL, &K->X, NULL, &K->Y, &K->E,
	    &K->c))
		eprintf("CHOLMOD's coarse solve failed (status %d)", K->c.status);
	zc = K->X->x;
	for (i = 0; i < K->nc; i++)
		s += rc[i] * zc[i];
	*zcp = zc;
	return s;
}

