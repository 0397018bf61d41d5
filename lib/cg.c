/* The conjugate gradients of spd_solve (solver.c): CG on the matrix in
 * rows preconditioned by Jacobi and a coarse correction (CHOLMOD on
 * aggregates of rows), its passes shared between threads, stopped on its
 * estimated error. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cholmod.h>

#include "gh.h"

/* Preconditioned CG on the full symmetric matrix in rows (both
 * triangles, the diagonal apart): the product is one pass over rows, its
 * rows split between threads without conflicting writes.  An iteration is
 * three passes: q = A p (with p.q), the fused update of x and r (with
 * r.D^-1 r, r.r and b.x), and p = z + beta p, z = M^-1 r not stored.
 * Every sum is taken over fixed blocks of rows, then over the blocks in
 * order: the iterates do not depend on the number of threads.
 *
 * The preconditioner (o->precond 0, from CG_COARSE_FROM rows): additive
 * two-level, M^-1 = D^-1 + P Ac^-1 P^T, P piecewise constant on
 * aggregates of rows (cg_aggregate, repeated until CG_COARSE times fewer
 * than the rows), Ac = P^T A P factored once by CHOLMOD; P^T r in the
 * calling thread, P zc in the direction's pass; r.z = r.D^-1 r +
 * (P^T r).zc.  Built only when Jacobi has not converged in
 * CG_COARSE_AFTER iterations (a fast warm start never pays its set-up),
 * CG restarted there (bench/results/speed.md).  o->precond 1: Jacobi.
 *
 * The stop: the relative residual below tol, and the error estimated
 * below tol too.  The A-norm error of iterate k is the sum of
 * alpha_j r_j.z_j over j >= k (exact for CG); the terms still to come are
 * extrapolated from the decay of the last CG_WINDOW of them (a plateau:
 * not stopped).  Where the caller reports q = qconst - b.x (the heat into
 * the inlet), |dq| <= ||x||_A ||e||_A bounds its error, relative to q;
 * else ||e||_A relative to ||x||_A.  A small residual alone is no small
 * error on a badly conditioned network (a chain of 1e5 spheres: residual
 * 1e-8, k off by 8e-4). */
#define CG_BLOCK 4096           /* rows a block of the sums */
#define CG_COARSE 64            /* rows per aggregate, at least */
#define CG_COARSE_FROM 4096     /* rows from which the coarse correction */
#define CG_COARSE_AFTER 20      /* Jacobi's iterations before it */

typedef struct {
	size_t n, *rp;          /* rows, their offsets */
	int32_t *ci;
	double *v, *d;          /* off-diagonal values, diagonal */
} cg_mat;

/* the rows of A from its lower triangle by columns, in one pass: row i
 * receives its columns below i as the columns rise, then at column i those
 * above, in order: every row sorted */
static void
cg_mat_build(cg_mat *M, const gh_spd *A)
{
	size_t n = A->n, j, k, *at;

	M->n = n;
	M->rp = ecalloc(n + 1, sizeof *M->rp);
	M->d = ecalloc(n ? n : 1, sizeof *M->d);
	for (j = 0; j < n; j++)
		for (k = A->colp[j]; k < A->colp[j + 1]; k++)
			if ((size_t)A->rowi[k] != j) {
				M->rp[A->rowi[k] + 1]++;
				M->rp[j + 1]++;
			}
	for (j = 0; j < n; j++)
		M->rp[j + 1] += M->rp[j];
	M->ci = ereallocarray(NULL, M->rp[n] ? M->rp[n] : 1, sizeof *M->ci);
	M->v = ereallocarray(NULL, M->rp[n] ? M->rp[n] : 1, sizeof *M->v);
	at = emalloc((n ? n : 1) * sizeof *at);
	memcpy(at, M->rp, n * sizeof *at);
	for (j = 0; j < n; j++)
		for (k = A->colp[j]; k < A->colp[j + 1]; k++) {
			size_t i = (size_t)A->rowi[k];
			if (i == j) {
				M->d[j] += A->val[k];
				continue;
			}
			M->ci[at[i]] = (int32_t)j;
			M->v[at[i]++] = A->val[k];
			M->ci[at[j]] = (int32_t)i;
			M->v[at[j]++] = A->val[k];
		}
	free(at);
}

static void
cg_mat_free(cg_mat *M)
{
	free(M->rp); free(M->ci); free(M->v); free(M->d);
}

/* the coarse level: agg[i] the aggregate of row i, Ac's factor, rc, zc;
 * BLAS on one thread while it lives (its solves' threads spun: 5 % of CPU) */
typedef struct {
	size_t nc;
	int32_t *agg;
	cholmod_common c;
	cholmod_factor *L;
	cholmod_dense *B, *X, *Y, *E;
	int on, blas;
} cg_coarse;

/* aggregates of M's rows: a row whose neighbours are all free with them,
 * then each free row to its strongest neighbour's, the rest alone: count */
static size_t
cg_aggregate(const cg_mat *M, int32_t *agg)
{
	size_t n = M->n, i, k, nc = 0;

	for (i = 0; i < n; i++)
		agg[i] = -1;
	for (i = 0; i < n; i++) {
		if (agg[i] >= 0)
			continue;
		for (k = M->rp[i]; k < M->rp[i + 1] && agg[M->ci[k]] < 0; k++)
			;
		if (k < M->rp[i + 1])
			continue;
		agg[i] = (int32_t)nc;
		for (k = M->rp[i]; k < M->rp[i + 1]; k++)
			agg[M->ci[k]] = (int32_t)nc;
		nc++;
	}
	for (i = 0; i < n; i++) {
		double best = 0;
		int32_t a = -1;
		if (agg[i] >= 0)
			continue;
		for (k = M->rp[i]; k < M->rp[i + 1]; k++)
			if (agg[M->ci[k]] >= 0 && fabs(M->v[k]) > best) {
				best = fabs(M->v[k]);
				a = agg[M->ci[k]];
			}
		agg[i] = a >= 0 ? a : -2 - (int32_t)i;   /* -2 - i: still alone */
	}
	for (i = 0; i < n; i++)
		if (agg[i] < -1)
			agg[i] = (int32_t)nc++;
	return nc;
}

/* C = P^T M P for the aggregates agg (nc of them), in M's form */
static void
cg_galerkin(const cg_mat *M, const int32_t *agg, size_t nc, cg_mat *C)
{
	size_t n = M->n, i, k, I, *first = ecalloc(nc + 1, sizeof *first), m = 0, cap = 0;
	int32_t *mem = emalloc((n ? n : 1) * sizeof *mem);
	ptrdiff_t *mark = emalloc((nc ? nc : 1) * sizeof *mark);
	double *acc = ecalloc(nc ? nc : 1, sizeof *acc);
	int32_t *cols;

	for (i = 0; i < n; i++)         /* the members of each, by counting */
		first[agg[i] + 1]++;
	for (I = 0; I < nc; I++)
		first[I + 1] += first[I];
	for (i = 0; i < n; i++)         /* first[I] to the end of I's, */
		mem[first[agg[i]]++] = (int32_t)i;
	memmove(first + 1, first, nc * sizeof *first);  /* then back */
	first[0] = 0;
	C->n = nc;
	C->rp = ecalloc(nc + 1, sizeof *C->rp);
	C->d = ecalloc(nc ? nc : 1, sizeof *C->d);
	C->ci = NULL;
	C->v = NULL;
	cols = emalloc((nc ? nc : 1) * sizeof *cols);
	memset(mark, -1, (nc ? nc : 1) * sizeof *mark);   /* all -1 */
	for (I = 0; I < nc; I++) {
		size_t q, nn = 0;
		for (q = first[I]; q < first[I + 1]; q++) {
			i = (size_t)mem[q];
			C->d[I] += M->d[i];
			for (k = M->rp[i]; k < M->rp[i + 1]; k++) {
				size_t J = (size_t)agg[M->ci[k]];
				if (J == I) {
					C->d[I] += M->v[k];
					continue;
				}
				if (mark[J] != (ptrdiff_t)I) {
					mark[J] = (ptrdiff_t)I;
					acc[J] = 0;
					cols[nn++] = (int32_t)J;
				}
				acc[J] += M->v[k];
			}
		}
		if (m + nn > cap) {     /* grown by halves: few copies */
			cap = m + nn + cap / 2 + 1024;
			C->ci = ereallocarray(C->ci, cap, sizeof *C->ci);
			C->v = ereallocarray(C->v, cap, sizeof *C->v);
		}
		for (q = 0; q < nn; q++) {
			C->ci[m + q] = cols[q];
			C->v[m + q] = acc[cols[q]];
		}
		m += nn;
		C->rp[I + 1] = m;
	}
	free(first); free(mem); free(mark); free(acc); free(cols);
}

/* the coarse level of M, Ac factored; off below CG_COARSE_FROM rows, or
 * where CHOLMOD fails (then Jacobi alone) */
static void
cg_coarse_build(cg_coarse *K, const cg_mat *M, int precond)
{
	size_t n = M->n, i, nc = n, J;
	int32_t *a;
	cg_mat C = *M, C2;
	cholmod_sparse *S;
	int lev;

	memset(K, 0, sizeof *K);
	if (precond != 0 || n < CG_COARSE_FROM)
		return;
	K->agg = emalloc(n * sizeof *K->agg);
	for (i = 0; i < n; i++)
		K->agg[i] = (int32_t)i;
	for (lev = 0; lev < 6 && nc * CG_COARSE > n; lev++) {
		a = emalloc((C.n ? C.n : 1) * sizeof *a);
		nc = cg_aggregate(&C, a);
		for (i = 0; i < n; i++)
			K->agg[i] = a[K->agg[i]];
		cg_galerkin(&C, a, nc, &C2);
		if (lev > 0)
			cg_mat_free(&C);
		C = C2;
		free(a);
	}
	K->nc = nc;
	gh_cholmod_start(&K->c);
	K->c.supernodal = CHOLMOD_SUPERNODAL;
	S = cholmod_l_allocate_sparse(nc, nc, C.rp[nc] / 2 + nc, 1, 1, -1, CHOLMOD_REAL,
	    &K->c);
	if (S) {           /* the lower triangle by columns: row J's columns >= J */
		SuiteSparse_long *sp = S->p, *si = S->i, m = 0;
		double *sx = S->x;
		size_t k;
		for (J = 0; J < nc; J++) {
			sp[J] = m;
			si[m] = (SuiteSparse_long)J;
			sx[m++] = C.d[J];
			for (k = C.rp[J]; k < C.rp[J + 1]; k++)
				if ((size_t)C.ci[k] > J) {
					si[m] = C.ci[k];
					sx[m++] = C.v[k];
				}
		}
		sp[nc] = m;
		S->sorted = 0;
		K->blas = (K->L = cholmod_l_analyze(S, &K->c)) ? gh_blas_serial(K->c.fl) : 0;
		if (K->L)
			cholmod_l_factorize(S, K->L, &K->c);
		cholmod_l_free_sparse(&S, &K->c);
	}
	cg_mat_free(&C);
	K->B = cholmod_l_zeros(nc, 1, CHOLMOD_REAL, &K->c);
	K->on = K->L && K->B && K->c.status == CHOLMOD_OK && K->L->minor == nc;
	if (gh_debug)
		weprintf("CG: %zu rows, %zu aggregates (%d levels)%s", n, nc, lev,
		    K->on ? "" : ": coarse factor failed, Jacobi alone");
}

static void
cg_coarse_free(cg_coarse *K)
{
	if (!K->agg)
		return;
	cholmod_l_free_dense(&K->B, &K->c);
	cholmod_l_free_dense(&K->X, &K->c);
	cholmod_l_free_dense(&K->Y, &K->c);
	cholmod_l_free_dense(&K->E, &K->c);
	cholmod_l_free_factor(&K->L, &K->c);
	cholmod_l_finish(&K->c);
	gh_blas_restore(K->blas);
	free(K->agg);
}

/* zc = Ac^-1 P^T r (K->X); returns (P^T r).zc */
static double
cg_coarse_solve(cg_coarse *K, const double *r, size_t n)
{
	double *rc = K->B->x, s = 0, *zc;
	size_t i;

	memset(rc, 0, K->nc * sizeof *rc);
	for (i = 0; i < n; i++)
		rc[K->agg[i]] += r[i];
	if (!cholmod_l_solve2(CHOLMOD_A, K->L, K->B, NULL, &K->X, NULL, &K->Y, &K->E,
	    &K->c))
		eprintf("CHOLMOD's coarse solve failed (status %d)", K->c.status);
	zc = K->X->x;
	for (i = 0; i < K->nc; i++)
		s += rc[i] * zc[i];
	return s;
}

typedef struct cg_team cg_team;
typedef struct {
	cg_team *T;
	size_t b0, b1;          /* this thread's blocks */
} cg_part;
struct cg_team {
	const cg_mat *M;
	const double *b;
	double *x, *r, *p, *q;
	double *part;           /* per block: 4 partial sums */
	const int32_t *agg;     /* the coarse correction's aggregates, or NULL */
	const double *zc;       /* its solution */
	size_t nb;              /* blocks */
	double alpha, beta;
	int phase, nthr;        /* 0 product, 1 update, 2 direction, 3 quit */
	pthread_barrier_t go, done;
	cg_part parts[GH_CG_THREADS];
};

static void
cg_block(cg_team *T, size_t blk)
{
	const cg_mat *M = T->M;
	size_t i0 = blk * CG_BLOCK, i1 = i0 + CG_BLOCK < M->n ? i0 + CG_BLOCK : M->n, i, k;
	double *s = T->part + 4 * blk, a = T->alpha, be = T->beta;
	double *x = T->x, *r = T->r, *p = T->p, *q = T->q;

	switch (T->phase) {
	case 0: {
		double pq = 0;
		for (i = i0; i < i1; i++) {
			double y = M->d[i] * p[i];
			for (k = M->rp[i]; k < M->rp[i + 1]; k++)
				y += M->v[k] * p[M->ci[k]];
			q[i] = y;
			pq += p[i] * y;
		}
		s[0] = pq;
		break;
	}
	case 1: {
		double rz = 0, rr = 0, bx = 0;
		for (i = i0; i < i1; i++) {
			double ri = r[i] - a * q[i];
			x[i] += a * p[i];
			r[i] = ri;
			rz += ri * ri / M->d[i];
			rr += ri * ri;
			bx += T->b[i] * x[i];
		}
		s[1] = rz;
		s[2] = rr;
		s[3] = bx;
		break;
	}
	case 2:
		if (T->agg)
			for (i = i0; i < i1; i++)
				p[i] = r[i] / M->d[i] + T->zc[T->agg[i]] + be * p[i];
		else
			for (i = i0; i < i1; i++)
				p[i] = r[i] / M->d[i] + be * p[i];
		break;
	}
}

static void *
cg_worker(void *arg)
{
	cg_part *P = arg;
	cg_team *T = P->T;
	size_t blk;

	for (;;) {
		pthread_barrier_wait(&T->go);
		if (T->phase == 3)
			return NULL;
		for (blk = P->b0; blk < P->b1; blk++)
			cg_block(T, blk);
		pthread_barrier_wait(&T->done);
	}
}

/* one phase over every block, by the team */
static void
cg_run(cg_team *T, int phase)
{
	size_t blk;

	T->phase = phase;
	if (T->nthr > 1)
		pthread_barrier_wait(&T->go);
	for (blk = T->parts[0].b0; blk < T->parts[0].b1; blk++)
		cg_block(T, blk);
	if (T->nthr > 1)
		pthread_barrier_wait(&T->done);
}

/* threads for a product of nnz entries: two cores pay from about 2e5
 * (measured, bench/results/cg.tsv); o->threads > 0 forces */
static int
cg_threads(const gh_solve_opts *o, size_t nnz, size_t nb)
{
	long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
	int t = o->threads > 0 ? o->threads : nnz >= GH_CG_THREADS_FROM ? (int)ncpu : 1;

	if (t > GH_CG_THREADS)
		t = GH_CG_THREADS;
	if (t < 1)
		t = 1;
	return (size_t)t > nb ? (int)nb : t;
}

/* the sum of the terms still to come, from the last CG_WINDOW: the later
 * half's sum over the earlier half's is the decay r over half a window;
 * a geometric tail beyond, r / (1 - r) times the later half (r >= 1, or
 * too few terms: not known, infinite) */
double
cg_tail(const double *win, long it)
{
	double s1 = 0, s2 = 0, r;
	int k;

	if (it + 1 < CG_WINDOW)
		return INFINITY;
	for (k = 0; k < CG_WINDOW; k++) {
		double v = win[(it + 1 + k) % CG_WINDOW];   /* oldest first */
		if (k < CG_WINDOW / 2)
			s1 += v;
		else
			s2 += v;
	}
	r = s2 / s1;
	return r < 1 ? s2 * r / (1 - r) : INFINITY;
}

/* the team of CG's threads on M's nb blocks, the workers started */
static void
cg_team_start(cg_team *T, const cg_mat *M, const double *b, double *x,
    double *r, double *p, double *q, size_t nb, const gh_solve_opts *o,
    pthread_t *tid)
{
	int t;

	memset(T, 0, sizeof *T);
	T->M = M;
	T->b = b;
	T->x = x;
	T->r = r;
	T->p = p;
	T->q = q;
	T->nb = nb;
	T->part = ecalloc(4 * (nb ? nb : 1), sizeof *T->part);
	T->nthr = cg_threads(o, M->rp[M->n], nb);
	for (t = 0; t < T->nthr; t++) {
		T->parts[t].T = T;
		T->parts[t].b0 = nb * t / T->nthr;
		T->parts[t].b1 = nb * (t + 1) / T->nthr;
	}
	if (T->nthr > 1) {
		pthread_barrier_init(&T->go, NULL, T->nthr);
		pthread_barrier_init(&T->done, NULL, T->nthr);
		for (t = 1; t < T->nthr; t++)
			if (pthread_create(&tid[t], NULL, cg_worker, &T->parts[t]))
				eprintf("cannot start a CG thread");
	}
}

/* r = b - A x, p = z = M^-1 r by the team (q = A x first); r.z, r.r, b.x */
static void
cg_init(cg_team *T, const cg_mat *M, cg_coarse *K, double *rz, double *rr,
    double *bx)
{
	size_t n = M->n, i, blk, nb = T->nb;
	const double *b = T->b, *x = T->x, *q = T->q;
	double *r = T->r, *p = T->p;

	memcpy(p, x, n * sizeof *p);
	cg_run(T, 0);
	for (*rz = 0, *rr = 0, *bx = 0, blk = 0; blk < nb; blk++) {  /* blocks' order */
		size_t i0 = blk * CG_BLOCK, i1 = i0 + CG_BLOCK < n ? i0 + CG_BLOCK : n;
		double s1 = 0, s2 = 0, s3 = 0;
		for (i = i0; i < i1; i++) {
			r[i] = b[i] - q[i];
			p[i] = r[i] / M->d[i];
			s1 += r[i] * r[i] / M->d[i];
			s2 += r[i] * r[i];
			s3 += b[i] * x[i];
		}
		*rz += s1; *rr += s2; *bx += s3;
	}
	T->agg = NULL;
	if (K->on) {             /* p = D^-1 r + P zc */
		*rz += cg_coarse_solve(K, r, n);
		for (i = 0; i < n; i++)
			p[i] += ((double *)K->X->x)[K->agg[i]];
		T->agg = K->agg;
	}
}

int
solve_cg(const gh_spd *A, const double *b, double *x, gh_solve_opts *o)
{
	size_t n = A->n, i, nb = (n + CG_BLOCK - 1) / CG_BLOCK;
	double *r = emalloc(n * sizeof *r), *p = emalloc(n * sizeof *p),
	    *q = emalloc(n * sizeof *q), nb2 = 0, rz, rr, bx, win[CG_WINDOW],
	    t0 = now_seconds(), t1 = 0;
	long it, it0 = 0, maxit = o->maxit > 0 ? o->maxit : (long)(10 * n + 100);
	pthread_t tid[GH_CG_THREADS];
	cg_team T;
	cg_mat M;
	cg_coarse K;
	int st, t, conv = 0;

	memset(&K, 0, sizeof K);
	cg_mat_build(&M, A);
	cg_team_start(&T, &M, b, x, r, p, q, nb, o, tid);
	if (!o->guess)
		memset(x, 0, n * sizeof *x);
	cg_init(&T, &M, &K, &rz, &rr, &bx);
	for (i = 0; i < n; i++)
		nb2 += b[i] * b[i];
	for (it = 0; it < maxit && nb2 > 0 && !gh_interrupted; it++) {
		double pq, rz1, xa, err;
		if (sqrt(rr) <= o->tol * sqrt(nb2) && conv)
			break;
		/* not converged in CG_COARSE_AFTER (cold: at once): restarted with it */
		if (it == (o->cold ? 0 : CG_COARSE_AFTER) && !K.agg) {
			t1 = now_seconds();
			cg_coarse_build(&K, &M, o->precond);
			if (K.on) {
				cg_init(&T, &M, &K, &rz, &rr, &bx);
				it0 = it;
				conv = 0;
			}
			t1 = now_seconds() - t1;
		}
		cg_run(&T, 0);
		pq = cg_part_sum(T.part, T.nb, 0);
		T.alpha = rz / pq;
		cg_run(&T, 1);
		rz1 = cg_part_sum(T.part, T.nb, 1);
		rr = cg_part_sum(T.part, T.nb, 2);
		bx = cg_part_sum(T.part, T.nb, 3);
		/* ||e||_A^2 still to come, alpha_j r_j.z_j, extrapolated (the
		 * same extrapolated on q's own steps alpha_j b.p_j was measured
		 * 2 times short of the error at 96000 spheres: not used) */
		win[(it - it0) % CG_WINDOW] = T.alpha * rz;
		xa = sqrt(fabs(bx));
		err = sqrt(cg_tail(win, it - it0));
		err = o->qconst > 0 ? xa * err / fabs(o->qconst - bx) : err / xa;
		conv = err <= o->tol;
		o->error = err;
		if (K.on) {
			rz1 += cg_coarse_solve(&K, r, n);
			T.zc = K.X->x;
		}
		T.beta = rz1 / rz;
		rz = rz1;
		cg_run(&T, 2);
		if (o->progress)
			o->progress(o->progress_ctx, o->iterations + it + 1,
			    sqrt(rr) / sqrt(nb2));
	}
	o->iterations += it;
	if (gh_debug)
		weprintf("CG: %ld iterations (%ld with the coarse level, set up in %.3f s), "
		    "%.3f s", it, K.on ? it - it0 : 0, t1, now_seconds() - t0);
	/* stopped by maxit, not by the tolerance: say so */
	st = nb2 > 0 && !(sqrt(rr) <= o->tol * sqrt(nb2) && conv) ? GH_NOT_CONVERGED :
	    GH_CONVERGED;
	if (nb2 == 0)
		o->error = 0;
	if (T.nthr > 1) {
		T.phase = 3;
		pthread_barrier_wait(&T.go);
		for (t = 1; t < T.nthr; t++)
			pthread_join(tid[t], NULL);
		pthread_barrier_destroy(&T.go);
		pthread_barrier_destroy(&T.done);
	}
	if (gh_interrupted)        /* granheat_interrupt(): Ctrl-C in Python */
		st = gh_fail("interrupted (CG at iteration %ld)", it);
	free(r); free(p); free(q); free(T.part);
	cg_mat_free(&M);
	cg_coarse_free(&K);
	return st;
}
