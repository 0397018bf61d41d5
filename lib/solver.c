/* Sparse symmetric positive definite solves: the choice of method, CHOLMOD
 * (supernodal Cholesky) and spd_solve, which runs it or the conjugate
 * gradients of cg.c.  CHOLMOD's output goes to stderr, never to stdout
 * (which carries the stream).  Failures are statuses (gh_error()); CG
 * stopping at maxit is GH_NOT_CONVERGED. */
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
		return gh_fail_about(GH_ABOUT_FACTOR, "%s: out of memory",
		    what);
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

/* OpenBLAS, where it is the BLAS (a weak reference: another BLAS leaves
 * these NULL), threads a supernodal factor's dense blocks; on a small
 * factor its threads cost more than they do (spinning, sched_yield: at
 * 6000 spheres gh-solve -a's CPU 0.22-1.12 s by run, 0.19-0.35 s with one
 * thread, bench/results/speed.md).  One thread below GH_BLAS_THREADS_FROM
 * flops while any such factor is in hand (the API's callers may factor in
 * several threads at once: the setting is the process's), the number
 * found restored when the last is done. */
#if defined(__GNUC__) || defined(__clang__)
extern int openblas_get_num_threads(void) __attribute__((weak));
extern void openblas_set_num_threads(int) __attribute__((weak));
#define HAVE_WEAK 1
#endif
static pthread_mutex_t blas_mu = PTHREAD_MUTEX_INITIALIZER;
static int blas_users, blas_saved;

int
gh_blas_serial(double flops)
{
#ifdef HAVE_WEAK
	if (!openblas_get_num_threads || !openblas_set_num_threads ||
	    flops >= GH_BLAS_THREADS_FROM)
		return 0;
	pthread_mutex_lock(&blas_mu);
	if (blas_users++ == 0 && (blas_saved = openblas_get_num_threads()) > 1)
		openblas_set_num_threads(1);
	pthread_mutex_unlock(&blas_mu);
	return 1;
#else
	(void)flops;
	return 0;
#endif
}

void
gh_blas_restore(int token)
{
#ifdef HAVE_WEAK
	if (!token)
		return;
	pthread_mutex_lock(&blas_mu);
	if (--blas_users == 0 && blas_saved > 1)
		openblas_set_num_threads(blas_saved);
	pthread_mutex_unlock(&blas_mu);
#else
	(void)token;
#endif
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
	int rc = -1, blas = 0;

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
		gh_fail_about(GH_ABOUT_FACTOR, "the Cholesky factor needs about "
		    "%.3g GB, more than the %.3g GB allowed", need / 1e9,
		    limit / 1e9);
		goto done;
	}
	blas = gh_blas_serial(c.fl);   /* the factor and its solve */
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
		weprintf("analyze %.3f s, factorize %.3f s (%.3g flops, BLAS %s), solve %.3f s",
		    t1 - t0, t2 - t1, c.fl, blas ? "one thread" : "as set", now_seconds() - t2);
	o->iterations = 0;
	rc = GH_CONVERGED;
done:
	gh_blas_restore(blas);
	cholmod_l_free_dense(&X, &c);
	cholmod_l_free_dense(&B, &c);
	cholmod_l_free_factor(&L, &c);
	cholmod_l_free_sparse(&S, &c);
	cholmod_l_finish(&c);
	return rc;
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
