/* The element model's conjugate gradients (network=element): CG on the
 * free block as element_op.c's operator (the product element by element,
 * its parts shared between threads), preconditioned by Jacobi and the
 * coarse correction on blocks of space (cg.c's additive two-level
 * M^-1 = D^-1 + P Ac^-1 P^T), stopped as cg.c stops: the residual and
 * the estimated error of q = qconst - b.x below the tolerance.  Every sum
 * is over fixed blocks, the product's parts fixed: the iterates do not
 * depend on the number of threads. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "gh.h"
#include "element_int.h"

#define EL_BLOCK 4096           /* unknowns a block of the sums */
#define EL_COARSE_FROM 4096     /* unknowns from which the coarse level */
typedef struct el_team el_team;
typedef struct { el_team *T; int t; } el_part;
struct el_team {
	el_op *A;
	const double *b, *zc;
	const int32_t *agg;     /* the coarse level's, or NULL */
	double *x, *r, *p, *q;
	double *part;           /* per block: 4 partial sums */
	double pq[EL_PARTS];    /* per part: p'Ap of its elements */
	int fused;              /* the update gathers q first */
	size_t nb;
	double alpha, beta;
	int phase, nthr;        /* 0 product, 1 gather, 2 update, 3 direction, 4 quit */
	pthread_barrier_t go, done;
	el_part parts[GH_CG_THREADS];
};

static void
team_block(el_team *T, size_t blk)
{
	const el_op *A = T->A;
	size_t i0 = blk * EL_BLOCK, i1 = i0 + EL_BLOCK < A->n ? i0 + EL_BLOCK : A->n, i;
	double *s = T->part + 4 * blk, a = T->alpha, be = T->beta, *x = T->x,
	    *r = T->r, *p = T->p, *q = T->q, pq = 0, rz = 0, rr = 0, bx = 0;

	switch (T->phase) {
	case 1:
		el_op_gather(A, i0, i1, q);
		for (i = i0; i < i1; i++)
			pq += p[i] * q[i];
		s[0] = pq;
		break;
	case 2:
		if (T->fused)
			el_op_gather(A, i0, i1, q);
		for (i = i0; i < i1; i++) {
			double ri = r[i] - a * q[i];
			x[i] += a * p[i];
			r[i] = ri;
			rz += ri * ri / A->d[i];
			rr += ri * ri;
			bx += T->b[i] * x[i];
		}
		s[1] = rz;
		s[2] = rr;
		s[3] = bx;
		break;
	case 3:
		for (i = i0; i < i1; i++)
			p[i] = r[i] / A->d[i] + (T->agg ? T->zc[T->agg[i]] : 0) + be * p[i];
		break;
	}
}

/* thread t's share of the phase: its parts of the product, or its blocks */
static void
team_share(el_team *T, int t)
{
	size_t k, k0, k1;

	if (T->phase == 0) {
		for (k = (size_t)t * EL_PARTS / T->nthr; k < (size_t)(t + 1) * EL_PARTS / T->nthr;
		    k++)
			T->pq[k] = el_op_part(T->A, (int)k, T->p);
		return;
	}
	k0 = T->nb * t / T->nthr;
	k1 = T->nb * (t + 1) / T->nthr;
	for (k = k0; k < k1; k++)
		team_block(T, k);
}

static void *
team_worker(void *arg)
{
	el_part *P = arg;

	for (;;) {
		pthread_barrier_wait(&P->T->go);
		if (P->T->phase == 4)
			return NULL;
		team_share(P->T, P->t);
		pthread_barrier_wait(&P->T->done);
	}
}

static void
team_run(el_team *T, int phase)
{
	T->phase = phase;
	if (T->nthr > 1)
		pthread_barrier_wait(&T->go);
	team_share(T, 0);
	if (T->nthr > 1)
		pthread_barrier_wait(&T->done);
}


static void
team_start(el_team *T, el_op *A, const gh_solve_opts *o, pthread_t *tid)
{
	long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
	int t, n = o->threads > 0 ? o->threads :
	    A->vo[A->ne] >= GH_CG_THREADS_FROM ? (int)ncpu : 1;

	T->A = A;
	T->nb = (A->n + EL_BLOCK - 1) / EL_BLOCK;
	T->part = ecalloc(4 * (T->nb ? T->nb : 1), sizeof *T->part);
	T->nthr = n < 1 ? 1 : n > GH_CG_THREADS ? GH_CG_THREADS : n;
	if (T->nthr > EL_PARTS)
		T->nthr = EL_PARTS;
	if (T->nthr > 1) {
		pthread_barrier_init(&T->go, NULL, T->nthr);
		pthread_barrier_init(&T->done, NULL, T->nthr);
		for (t = 1; t < T->nthr; t++) {
			T->parts[t].T = T;
			T->parts[t].t = t;
			if (pthread_create(&tid[t], NULL, team_worker, &T->parts[t]))
				eprintf("cannot start a CG thread");
		}
	}
}

static void
team_stop(el_team *T, pthread_t *tid)
{
	int t;

	if (T->nthr > 1) {
		T->phase = 4;
		pthread_barrier_wait(&T->go);
		for (t = 1; t < T->nthr; t++)
			pthread_join(tid[t], NULL);
		pthread_barrier_destroy(&T->go);
		pthread_barrier_destroy(&T->done);
	}
	free(T->part);
}

/* q = A v by the team */
static void
team_mul(el_team *T, double *v, double *q)
{
	double *p = T->p;

	T->p = v;
	T->q = q;
	team_run(T, 0);
	team_run(T, 1);
	T->p = p;
}

/* r = b - A x, p = z = M^-1 r; r.z, r.r, b.x */
static void
team_init(el_team *T, el_coarse *K, double *rz, double *rr, double *bx)
{
	size_t n = T->A->n, i;
	const double *d = T->A->d;

	team_mul(T, T->x, T->q);
	*rz = *rr = *bx = 0;
	for (i = 0; i < n; i++) {
		T->r[i] = T->b[i] - T->q[i];
		T->p[i] = T->r[i] / d[i];
		*rz += T->r[i] * T->r[i] / d[i];
		*rr += T->r[i] * T->r[i];
		*bx += T->b[i] * T->x[i];
	}
	T->agg = NULL;
	if (K) {
		const double *zc;
		*rz += el_coarse_solve(K, T->r, n, &zc);
		T->agg = el_coarse_agg(K);
		for (i = 0; i < n; i++)
			T->p[i] += zc[T->agg[i]];
	}
}

/* CG on the operator: x (in its numbering) from its start; cg.c's stop */
static int
op_cg(el_op *A, const double *b, double *x, gh_solve_opts *o)
{
	size_t n = A->n, i;
	double *r = emalloc(n * sizeof *r), *p = emalloc(n * sizeof *p),
	    *q = emalloc(n * sizeof *q), nb2 = 0, rz, rr, bx, win[CG_WINDOW], t0 = now_seconds();
	long it, maxit = o->maxit > 0 ? o->maxit : (long)(10 * n + 100);
	pthread_t tid[GH_CG_THREADS];
	el_team T;
	el_coarse *K = NULL;
	int st, conv = 0;

	memset(&T, 0, sizeof T);
	T.b = b; T.x = x; T.r = r; T.p = p; T.q = q;
	team_start(&T, A, o, tid);
	if (o->precond == 0 && n >= EL_COARSE_FROM)
		K = el_coarse_build(A);
	team_init(&T, K, &rz, &rr, &bx);
	for (i = 0; i < n; i++)
		nb2 += b[i] * b[i];
	for (it = 0; it < maxit && nb2 > 0 && !gh_interrupted; it++) {
		double rz1, xa, err, pq;
		int k;
		if (sqrt(rr) <= o->tol * sqrt(nb2) && conv)
			break;
		team_run(&T, 0);       /* q = A p (its parts), p.q from the parts */
		for (pq = 0, k = 0; k < EL_PARTS; k++)
			pq += T.pq[k];
		T.alpha = rz / pq;
		T.fused = 1;           /* q gathered, x and r updated */
		team_run(&T, 2);
		T.fused = 0;
		rz1 = cg_part_sum(T.part, T.nb, 1);
		rr = cg_part_sum(T.part, T.nb, 2);
		bx = cg_part_sum(T.part, T.nb, 3);
		win[it % CG_WINDOW] = T.alpha * rz;
		xa = sqrt(fabs(bx));
		err = sqrt(cg_tail(win, it));
		err = o->qconst > 0 ? xa * err / fabs(o->qconst - bx) : err / xa;
		conv = err <= o->tol;
		o->error = err;
		if (K)
			rz1 += el_coarse_solve(K, r, n, &T.zc);
		T.beta = rz1 / rz;
		rz = rz1;
		team_run(&T, 3);
		if (o->progress)
			o->progress(o->progress_ctx, o->iterations + it + 1, sqrt(rr) / sqrt(nb2));
	}
	o->iterations += it;
	st = nb2 > 0 && !(sqrt(rr) <= o->tol * sqrt(nb2) && conv) ? GH_NOT_CONVERGED :
	    GH_CONVERGED;
	if (nb2 == 0)
		o->error = 0;
	team_mul(&T, x, q);                /* the true residual */
	for (rr = 0, i = 0; i < n; i++)
		rr += (b[i] - q[i]) * (b[i] - q[i]);
	o->residual = nb2 > 0 ? sqrt(rr / nb2) : sqrt(rr);
	team_stop(&T, tid);
	if (gh_debug)
		weprintf("element CG: %ld iterations (%s), %.3f s, %d threads", it,
		    K ? "the coarse level" : "Jacobi", now_seconds() - t0, T.nthr);
	if (gh_interrupted)
		st = gh_fail("interrupted (CG at iteration %ld)", it);
	free(r); free(p); free(q);
	el_coarse_free(K);
	return st;
}

/* the free block's solve by CG element by element (ri, nr, cond: the
 * unknowns, as el_assemble's), b the right-hand side, x the start (and
 * the answer), both in the system's numbering; o as spd_solve's, CG's
 * maxit its own (0: 10 n + 100) */
int
el_cg_solve(const elems *E, const gh_net *N, const int32_t *ri, size_t nr,
    const unsigned char *cond, const double *b, double *x, gh_solve_opts *o)
{
	el_op A;
	double *bp, *xp;
	size_t i;
	int st;

	o->iterations = 0;
	o->residual = o->error = 0;
	o->used = SOLVE_CG;
	if (!nr)
		return GH_CONVERGED;
	el_op_build(&A, E, N, ri, nr, cond);
	bp = emalloc(nr * sizeof *bp);
	xp = emalloc(nr * sizeof *xp);
	for (i = 0; i < nr; i++) {
		bp[A.perm[i]] = b[i];
		xp[A.perm[i]] = o->guess ? x[i] : 0;
	}
	st = op_cg(&A, bp, xp, o);
	for (i = 0; i < nr; i++)
		x[i] = xp[A.perm[i]];
	free(bp); free(xp);
	el_op_free(&A);
	return st;
}
