/* Sparse symmetric positive definite solves: CHOLMOD (supernodal Cholesky)
 * or conjugate gradients with a Jacobi preconditioner.  CHOLMOD's output
 * goes to stderr, never to stdout (which carries the stream).  Failures
 * are statuses (gh_error()); CG stopping at maxit is GH_NOT_CONVERGED. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cholmod.h>

#include "gh.h"

static int
to_stderr(const char *fmt, ...)
{
	va_list ap;
	int n;

	va_start(ap, fmt);
	n = vfprintf(stderr, fmt, ap);
	va_end(ap);
	return n;
}

/* CHOLMOD's memory, in huge pages where large (see bigpages): the factor
 * is touched once, and its page faults were most of a solve's time */
static void *ss_malloc(size_t n) { return bigpages(malloc(n), n); }
static void *ss_calloc(size_t n, size_t k) { return bigpages(calloc(n, k), n * k); }
static void *ss_realloc(void *p, size_t n) { return bigpages(realloc(p, n), n); }

/* CHOLMOD reports here, then returns with c->status set: the message is
 * kept for gh_cholmod_check */
static char ss_msg[256];

static void
cholmod_error_handler(int status, const char *file, int line, const char *msg)
{
	if (status < 0)
		snprintf(ss_msg, sizeof ss_msg, "CHOLMOD error %d (%s:%d): %s", status,
		    file, line, msg);
	else
		weprintf("CHOLMOD warning %d: %s", status, msg);
}

int
gh_cholmod_check(cholmod_common *c, const char *what)
{
	if (c->status == CHOLMOD_OUT_OF_MEMORY)
		return gh_fail("%s: out of memory (try --solver cg)", what);
	if (c->status < 0)
		return gh_fail("%s failed: CHOLMOD status %d%s%s", what, c->status,
		    ss_msg[0] ? ": " : "", ss_msg);
	return 0;
}

const char *
spd_method_name(int method)
{
	return method == SOLVE_CG ? "cg" : method == SOLVE_CHOLMOD ? "cholmod" : "auto";
}

/* SOLVE_AUTO: the direct solver is exact and, below GH_AUTO_CG_FROM
 * particles, about as fast; CG at GH_AUTO_CG_TOL is faster above */
void
spd_choose(gh_solve_opts *o, size_t np, int tol_given)
{
	if (o->method != SOLVE_AUTO)
		return;
	if (np < GH_AUTO_CG_FROM) {
		o->method = SOLVE_CHOLMOD;
	} else {
		o->method = SOLVE_CG;
		o->fallback = 1;
		if (!tol_given)
			o->tol = GH_AUTO_CG_TOL;
	}
}

/* the iterations auto gives CG before the direct solver: a 3D packing
 * of n spheres needs about 2 n^(1/3) (bench: 170 at 2e4, 190-230 at 1e6
 * with Jacobi), a chain of n about n */
static long
cg_budget(size_t n)
{
	return 200 + (long)(20 * cbrt((double)n));
}

/* y = A x for the symmetric matrix stored as its lower triangle */
void
spd_mul(const gh_spd *A, const double *x, double *y)
{
	size_t j, k;

	memset(y, 0, A->n * sizeof *y);
	for (j = 0; j < A->n; j++)
		for (k = A->colp[j]; k < A->colp[j + 1]; k++) {
			size_t i = (size_t)A->rowi[k];
			y[i] += A->val[k] * x[j];
			if (i != j)
				y[j] += A->val[k] * x[i];
		}
}

static double
norm2(const double *v, size_t n)
{
	double s = 0;
	size_t i;

	for (i = 0; i < n; i++)
		s += v[i] * v[i];
	return sqrt(s);
}

static double
residual(const gh_spd *A, const double *b, const double *x, double *tmp)
{
	double nb = norm2(b, A->n);
	size_t i;

	spd_mul(A, x, tmp);
	for (i = 0; i < A->n; i++)
		tmp[i] = b[i] - tmp[i];
	return nb > 0 ? norm2(tmp, A->n) / nb : norm2(tmp, A->n);
}

static double
phys_bytes(void)
{
	long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);

	return pages > 0 && size > 0 ? (double)pages * size : 1e18;
}

/* CHOLMOD started with its output on stderr (never the stream on
 * stdout), our allocator, errors kept for gh_cholmod_check, warnings on
 * stderr */
void
gh_cholmod_start(cholmod_common *c)
{
	cholmod_l_start(c);
	SuiteSparse_config.printf_func = to_stderr;
	SuiteSparse_config.malloc_func = ss_malloc;
	SuiteSparse_config.calloc_func = ss_calloc;
	SuiteSparse_config.realloc_func = ss_realloc;
	SuiteSparse_config.free_func = free;
	c->print = 0;
	c->error_handler = cholmod_error_handler;
	ss_msg[0] = 0;
}

/* CHOLMOD started as above with the ordering asked for; A copied in as
 * its lower triangle */
static cholmod_sparse *
ss_start(cholmod_common *c, const gh_spd *A, const gh_solve_opts *o)
{
	cholmod_sparse *S;
	size_t j, n = A->n;

	gh_cholmod_start(c);
	c->supernodal = CHOLMOD_SUPERNODAL;
	if (o->ordering == 2) {
		c->nmethods = 0;    /* CHOLMOD's default: AMD, then METIS if AMD fills badly */
	} else {
		c->nmethods = 1;
		c->method[0].ordering = o->ordering ? CHOLMOD_METIS : CHOLMOD_AMD;
	}
	c->postorder = 1;
	S = cholmod_l_allocate_sparse(n, n, A->colp[n], 1, 1, -1, CHOLMOD_REAL, c);
	if (!S || gh_cholmod_check(c, "cholmod_allocate_sparse")) {
		cholmod_l_finish(c);
		return NULL;
	}
	for (j = 0; j <= n; j++)
		((SuiteSparse_long *)S->p)[j] = (SuiteSparse_long)A->colp[j];
	for (j = 0; j < A->colp[n]; j++)
		((SuiteSparse_long *)S->i)[j] = A->rowi[j];
	memcpy(S->x, A->val, A->colp[n] * sizeof(double));
	return S;
}

/* A fill-reducing ordering of A's pattern (CHOLMOD's choice, as for a
 * solve): computed once for a frame's whole network, it serves every axis's
 * free block, restricted to it. */
int32_t *
spd_order(const gh_spd *A, const gh_solve_opts *o)
{
	cholmod_common c;
	cholmod_sparse *S = ss_start(&c, A, o);
	cholmod_factor *L;
	int32_t *perm;
	size_t j;

	if (!S)
		return NULL;
	L = cholmod_l_analyze(S, &c);
	if (!L || gh_cholmod_check(&c, "cholmod_analyze")) {
		cholmod_l_free_sparse(&S, &c);
		cholmod_l_finish(&c);
		return NULL;
	}
	perm = emalloc((A->n ? A->n : 1) * sizeof *perm);
	for (j = 0; j < A->n; j++)
		perm[j] = (int32_t)((SuiteSparse_long *)L->Perm)[j];
	cholmod_l_free_factor(&L, &c);
	cholmod_l_free_sparse(&S, &c);
	cholmod_l_finish(&c);
	return perm;
}

static int
solve_cholmod(const gh_spd *A, const double *b, double *x, int nrhs,
    gh_solve_opts *o)
{
	cholmod_common c;
	cholmod_sparse *S;
	cholmod_factor *L = NULL;
	cholmod_dense *B = NULL, *X = NULL;
	double need, limit, t0, t1, t2;
	size_t j, n = A->n;
	int rc = -1;

	if (!(S = ss_start(&c, A, o)))
		return -1;
	t0 = now_seconds();
	if (o->perm) {             /* an ordering computed once for the frame */
		c.nmethods = 1;
		c.method[0].ordering = CHOLMOD_GIVEN;
		SuiteSparse_long *p = emalloc((n ? n : 1) * sizeof *p);
		for (j = 0; j < n; j++)
			p[j] = o->perm[j];
		L = cholmod_l_analyze_p(S, p, NULL, 0, &c);
		free(p);
	} else {
		L = cholmod_l_analyze(S, &c);
	}
	if (!L || gh_cholmod_check(&c, "cholmod_analyze"))
		goto done;
	t1 = now_seconds();
	/* the factor: lnz doubles and about as many row indices */
	need = c.lnz * (sizeof(double) + sizeof(SuiteSparse_long)) + 64.0 * n;
	limit = o->mem_limit > 0 ? o->mem_limit : 0.8 * phys_bytes();
	if (need > limit) {
		gh_fail("the Cholesky factor needs about %.3g GB, more than the %.3g GB "
		    "allowed: use --solver cg", need / 1e9, limit / 1e9);
		goto done;
	}
	cholmod_l_factorize(S, L, &c);
	if (gh_cholmod_check(&c, "cholmod_factorize"))
		goto done;
	t2 = now_seconds();
	if (c.status == CHOLMOD_NOT_POSDEF || L->minor < n) {
		gh_fail("matrix not positive definite at column %zu (a bug: "
		    "unconnected particles should have been removed)", (size_t)L->minor);
		goto done;
	}
	B = cholmod_l_allocate_dense(n, nrhs, n, CHOLMOD_REAL, &c);
	if (!B || gh_cholmod_check(&c, "cholmod_allocate_dense"))
		goto done;
	memcpy(B->x, b, n * nrhs * sizeof(double));
	X = cholmod_l_solve(CHOLMOD_A, L, B, &c);
	if (!X || gh_cholmod_check(&c, "cholmod_solve"))
		goto done;
	memcpy(x, X->x, n * nrhs * sizeof(double));
	if (gh_debug)
		weprintf("analyze %.3f s, factorize %.3f s, solve %.3f s", t1 - t0, t2 - t1,
		    now_seconds() - t2);
	o->iterations = 0;
	rc = GH_CONVERGED;
done:
	cholmod_l_free_dense(&X, &c);
	cholmod_l_free_dense(&B, &c);
	cholmod_l_free_factor(&L, &c);
	cholmod_l_free_sparse(&S, &c);
	cholmod_l_finish(&c);
	return rc;
}

/* Preconditioned CG, Jacobi, on the full symmetric matrix in rows (both
 * triangles, the diagonal apart): the product is one pass over rows, its
 * rows split between threads without conflicting writes.  An iteration is
 * three passes: q = A p (with p.q), the fused update of x and r (with
 * r.z, r.r and b.x, z = r / diag not stored), and p = z + beta p.  Every
 * sum is taken over fixed blocks of rows, then over the blocks in order:
 * the iterates do not depend on the number of threads.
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
#define CG_WINDOW 10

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

static double
cg_sum(const cg_team *T, int which)
{
	double s = 0;
	size_t blk;

	for (blk = 0; blk < T->nb; blk++)
		s += T->part[4 * blk + which];
	return s;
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
static double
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

static int
solve_cg(const gh_spd *A, const double *b, double *x, gh_solve_opts *o)
{
	size_t n = A->n, i, nb = (n + CG_BLOCK - 1) / CG_BLOCK, blk;
	double *r = emalloc(n * sizeof *r), *p = emalloc(n * sizeof *p),
	    *q = emalloc(n * sizeof *q), nb2, rz, rr, bx, win[CG_WINDOW];
	long it, maxit = o->maxit > 0 ? o->maxit : (long)(10 * n + 100);
	pthread_t tid[GH_CG_THREADS];
	cg_team T;
	cg_mat M;
	int st, t, conv = 0;

	cg_mat_build(&M, A);
	memset(&T, 0, sizeof T);
	T.M = &M;
	T.b = b;
	T.x = x;
	T.r = r;
	T.p = p;
	T.q = q;
	T.nb = nb;
	T.part = ecalloc(4 * (nb ? nb : 1), sizeof *T.part);
	T.nthr = cg_threads(o, M.rp[n], nb);
	for (t = 0; t < T.nthr; t++) {
		T.parts[t].T = &T;
		T.parts[t].b0 = nb * t / T.nthr;
		T.parts[t].b1 = nb * (t + 1) / T.nthr;
	}
	if (T.nthr > 1) {
		pthread_barrier_init(&T.go, NULL, T.nthr);
		pthread_barrier_init(&T.done, NULL, T.nthr);
		for (t = 1; t < T.nthr; t++)
			if (pthread_create(&tid[t], NULL, cg_worker, &T.parts[t]))
				eprintf("cannot start a CG thread");
	}
	if (!o->guess)
		memset(x, 0, n * sizeof *x);
	/* r = b - A x, by the team: q = A x, then r = b - q */
	memcpy(p, x, n * sizeof *p);
	cg_run(&T, 0);
	for (nb2 = 0, rz = 0, rr = 0, bx = 0, i = 0; i < n; i++) {
		r[i] = b[i] - q[i];
		nb2 += b[i] * b[i];
	}
	for (blk = 0; blk < nb; blk++) {    /* the sums in the blocks' order */
		size_t i0 = blk * CG_BLOCK, i1 = i0 + CG_BLOCK < n ? i0 + CG_BLOCK : n;
		double s1 = 0, s2 = 0, s3 = 0;
		for (i = i0; i < i1; i++) {
			p[i] = r[i] / M.d[i];
			s1 += r[i] * r[i] / M.d[i];
			s2 += r[i] * r[i];
			s3 += b[i] * x[i];
		}
		rz += s1; rr += s2; bx += s3;
	}
	for (it = 0; it < maxit && nb2 > 0 && !gh_interrupted; it++) {
		double pq, rz1, xa, err;
		if (sqrt(rr) <= o->tol * sqrt(nb2) && conv)
			break;
		cg_run(&T, 0);
		pq = cg_sum(&T, 0);
		T.alpha = rz / pq;
		cg_run(&T, 1);
		rz1 = cg_sum(&T, 1);
		rr = cg_sum(&T, 2);
		bx = cg_sum(&T, 3);
		/* ||e||_A^2 still to come, alpha_j r_j.z_j, extrapolated (the
		 * same extrapolated on q's own steps alpha_j b.p_j was measured
		 * 2 times short of the error at 96000 spheres: not used) */
		win[it % CG_WINDOW] = T.alpha * rz;
		xa = sqrt(fabs(bx));
		err = sqrt(cg_tail(win, it));
		err = o->qconst > 0 ? xa * err / fabs(o->qconst - bx) : err / xa;
		conv = err <= o->tol;
		o->error = err;
		T.beta = rz1 / rz;
		rz = rz1;
		cg_run(&T, 2);
		if (o->progress)
			o->progress(o->progress_ctx, o->iterations + it + 1,
			    sqrt(rr) / sqrt(nb2));
	}
	o->iterations += it;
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
	return st;
}

int
spd_solve(const gh_spd *A, const double *b, double *x, int nrhs,
    gh_solve_opts *o)
{
	double *tmp, res = 0;
	int k, rc = GH_CONVERGED;

	o->iterations = 0;
	o->residual = 0;
	o->error = 0;
	if (A->n == 0)
		return GH_CONVERGED;
	spd_choose(o, A->n, 1);
	o->used = o->method;
	if (o->method == SOLVE_CHOLMOD) {
		if ((rc = solve_cholmod(A, b, x, nrhs, o)) < 0)
			return rc;
	} else {
		long maxit = o->maxit > 0 ? o->maxit : (long)(10 * A->n + 100), done = 0;
		int guess = o->guess;
		/* auto's CG: within its budget, else the direct solver if its
		 * factor fits, else CG on to maxit */
		if (o->fallback && cg_budget(A->n) < maxit) {
			gh_solve_opts c = *o;
			c.maxit = cg_budget(A->n);
			for (k = 0; k < nrhs; k++) {
				int st = solve_cg(A, b + k * A->n, x + k * A->n, &c);
				if (st < 0)
					return st;
				if (st == GH_NOT_CONVERGED)
					rc = GH_NOT_CONVERGED;
			}
			done = c.iterations;
			o->error = c.error;
			if (rc == GH_CONVERGED) {
				o->iterations = done;
				goto residual;
			}
			if (solve_cholmod(A, b, x, nrhs, &c) == GH_CONVERGED) {
				weprintf("CG not converged in %ld iterations (badly conditioned: a "
				    "chain?): solved by CHOLMOD", c.maxit);
				o->used = SOLVE_CHOLMOD;
				o->iterations = 0;
				o->error = 0;
				rc = GH_CONVERGED;
				goto residual;
			}
			o->guess = 1;      /* no room for the factor: CG on */
			rc = GH_CONVERGED;
		}
		o->maxit = maxit - done / nrhs;
		for (k = 0; k < nrhs; k++) {
			int st = solve_cg(A, b + k * A->n, x + k * A->n, o);
			if (st < 0)
				return st;
			if (st == GH_NOT_CONVERGED)
				rc = GH_NOT_CONVERGED;
		}
		o->iterations += done;
		o->maxit = maxit;
		o->guess = guess;
	}
residual:
	tmp = emalloc(A->n * sizeof *tmp);
	for (k = 0; k < nrhs; k++)
		res = fmax(res, residual(A, b + k * A->n, x + k * A->n, tmp));
	free(tmp);
	o->residual = res;
	return rc;
}
