/* The transient thermal network (man/gh-transient.1): C dT/dt = -L T on
 * the free particles, the fixed ones held.  Implicit steps: backward
 * Euler, Crank-Nicolson (Rannacher's start), BDF2 at a fixed step, and the
 * adaptive fixed-leading-coefficient BDF2 on steps h0 2^k with Milne's
 * estimate (bench/transient/ghnet.py is the reference it follows).
 *
 * Every step solves (beta C + L_FF) x = rhs for some beta = a/h.  With
 * D = diag(C) and S = D^-1/2 L_FF D^-1/2 that is D^1/2 (S + beta I) D^1/2,
 * so CHOLMOD analyses S once and factorises it numerically once per beta
 * (cholmod_factorize_p); the few latest factors are kept.  CG (Jacobi,
 * warm-started) solves the same matrices without factors.  Temperatures
 * are carried as u = T - T_ref (L's rows sum to 0), T_ref a free
 * particle's initial temperature, so that their digits are the change's.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cholmod.h>

#include "gh.h"

#define NCACHE 3

typedef struct {
	double beta;
	cholmod_factor *L;      /* CHOLMOD: the numeric factor of S + beta I */
	gh_spd M;               /* CG: beta C + L_FF */
	long used;
} tr_factor;

typedef struct {
	size_t nf;
	double *c, *isq;        /* capacities of the free particles, 1/sqrt(c) */
	gh_spd A;               /* L_FF, lower triangle */
	double *f;              /* -L_FH (T_H - T_ref) */
	int method;
	double cgtol;
	cholmod_common cm;
	int cm_started;
	cholmod_sparse *S;
	cholmod_factor *L0;     /* the symbolic analysis of S */
	tr_factor cache[NCACHE];
	long clock;
	gh_transient_stats *st;
	double *y;              /* scratch */
	double tfac, tsolve;    /* seconds, for GH_DEBUG */
} tr_sys;

static int
sys_start(tr_sys *s)
{
	size_t j, k, n = s->A.n;
	SuiteSparse_long *p, *ri;
	double *v;

	gh_cholmod_start(&s->cm);
	s->cm_started = 1;
	s->cm.nmethods = 0;
	s->cm.postorder = 1;
	s->S = cholmod_l_allocate_sparse(n, n, s->A.colp[n], 1, 1, -1, CHOLMOD_REAL, &s->cm);
	if (!s->S || gh_cholmod_check(&s->cm, "cholmod_allocate_sparse"))
		return -1;
	p = s->S->p;
	ri = s->S->i;
	v = s->S->x;
	for (j = 0; j <= n; j++)
		p[j] = (SuiteSparse_long)s->A.colp[j];
	for (j = 0; j < n; j++)
		for (k = s->A.colp[j]; k < s->A.colp[j + 1]; k++) {
			ri[k] = s->A.rowi[k];
			v[k] = s->A.val[k] * s->isq[j] * s->isq[s->A.rowi[k]];
		}
	s->L0 = cholmod_l_analyze(s->S, &s->cm);
	if (!s->L0 || gh_cholmod_check(&s->cm, "cholmod_analyze"))
		return -1;
	return 0;
}

static void
factor_free(tr_sys *s, tr_factor *F)
{
	if (F->L)
		cholmod_l_free_factor(&F->L, &s->cm);
	if (F->M.colp)
		gh_spd_free(&F->M);
	memset(F, 0, sizeof *F);
}

/* the factor (or CG matrix) of beta: cached, else made in the least
 * recently used slot */
static tr_factor *
get_factor(tr_sys *s, double beta)
{
	tr_factor *F = NULL;
	size_t j, k, n = s->nf;
	int q;

	for (q = 0; q < NCACHE; q++)
		if (s->cache[q].used && s->cache[q].beta == beta) {
			s->cache[q].used = ++s->clock;
			return &s->cache[q];
		}
	for (q = 0; q < NCACHE; q++)
		if (!F || s->cache[q].used < F->used)
			F = &s->cache[q];
	factor_free(s, F);
	F->beta = beta;
	F->used = ++s->clock;
	s->st->factorisations++;
	if (s->method == SOLVE_CHOLMOD) {
		double b[2] = { beta, 0 }, t0 = now_seconds();
		F->L = cholmod_l_copy_factor(s->L0, &s->cm);
		if (!F->L || gh_cholmod_check(&s->cm, "cholmod_copy_factor"))
			goto fail;
		cholmod_l_factorize_p(s->S, b, NULL, 0, F->L, &s->cm);
		if (gh_cholmod_check(&s->cm, "cholmod_factorize_p"))
			goto fail;
		if (s->cm.status == CHOLMOD_NOT_POSDEF || F->L->minor < n) {
			gh_fail("C/h + L not positive definite at column %zu (a bug)",
			    (size_t)F->L->minor);
			goto fail;
		}
		s->tfac += now_seconds() - t0;
	} else {
		F->M.n = n;
		F->M.colp = emalloc((n + 1) * sizeof *F->M.colp);
		memcpy(F->M.colp, s->A.colp, (n + 1) * sizeof *F->M.colp);
		F->M.rowi = emalloc((s->A.colp[n] ? s->A.colp[n] : 1) * sizeof *F->M.rowi);
		F->M.val = emalloc((s->A.colp[n] ? s->A.colp[n] : 1) * sizeof *F->M.val);
		memcpy(F->M.rowi, s->A.rowi, s->A.colp[n] * sizeof *F->M.rowi);
		memcpy(F->M.val, s->A.val, s->A.colp[n] * sizeof *F->M.val);
		for (j = 0; j < n; j++)
			for (k = F->M.colp[j]; k < F->M.colp[j + 1]; k++)
				if ((size_t)F->M.rowi[k] == j)
					F->M.val[k] += beta * s->c[j];
	}
	return F;
fail:
	factor_free(s, F);
	return NULL;
}

/* (beta C + L_FF) x = rhs; x holds a guess for CG on entry */
static int
sys_solve(tr_sys *s, double beta, const double *rhs, double *x)
{
	tr_factor *F;
	size_t i, n = s->nf;

	if (n == 0)
		return 0;
	if (!(F = get_factor(s, beta)))
		return -1;
	if (s->method == SOLVE_CHOLMOD) {
		cholmod_dense B, *X;
		double t0 = now_seconds();
		for (i = 0; i < n; i++)
			s->y[i] = rhs[i] * s->isq[i];
		memset(&B, 0, sizeof B);
		B.nrow = B.d = n;
		B.ncol = 1;
		B.nzmax = n;
		B.x = s->y;
		B.xtype = CHOLMOD_REAL;
		B.dtype = CHOLMOD_DOUBLE;
		X = cholmod_l_solve(CHOLMOD_A, F->L, &B, &s->cm);
		if (!X || gh_cholmod_check(&s->cm, "cholmod_solve"))
			return -1;
		for (i = 0; i < n; i++)
			x[i] = ((double *)X->x)[i] * s->isq[i];
		cholmod_l_free_dense(&X, &s->cm);
		s->tsolve += now_seconds() - t0;
	} else {
		gh_solve_opts o;
		int rc;
		memset(&o, 0, sizeof o);
		o.method = SOLVE_CG;
		o.tol = s->cgtol;
		o.guess = 1;
		rc = spd_solve(&F->M, rhs, x, 1, &o);
		s->st->iterations += o.iterations;
		if (rc < 0)
			return -1;
		if (rc == GH_NOT_CONVERGED)
			return gh_fail("CG did not converge in a step (residual %.3g above "
			    "the CG tolerance %.3g)", o.residual, s->cgtol);
	}
	return 0;
}

static void
sys_free(tr_sys *s)
{
	int q;

	for (q = 0; q < NCACHE; q++)
		factor_free(s, &s->cache[q]);
	if (s->cm_started) {
		if (s->L0)
			cholmod_l_free_factor(&s->L0, &s->cm);
		if (s->S)
			cholmod_l_free_sparse(&s->S, &s->cm);
		cholmod_l_finish(&s->cm);
	}
	gh_spd_free(&s->A);
	free(s->c);
	free(s->isq);
	free(s->f);
	free(s->y);
}

/* ---- the time loops ----------------------------------------------------- */
typedef struct {
	const gh_net *N;
	const int32_t *fi;
	double *T, Tref;         /* the full field, written at each output */
	const double *times;
	size_t nt, q;            /* next output */
	gh_transient_emit *emit;
	void *ctx;
} tr_out;

/* Lagrange weights of the quadratic through ta, tb, tc at t */
static void
lag3(double ta, double tb, double tc, double t, double w[3])
{
	w[0] = (t - tb) * (t - tc) / ((ta - tb) * (ta - tc));
	w[1] = (t - ta) * (t - tc) / ((tb - ta) * (tb - tc));
	w[2] = (t - ta) * (t - tb) / ((tc - ta) * (tc - tb));
}

static int
put(tr_out *o, const double *u)
{
	size_t i;

	for (i = 0; i < o->N->np; i++)
		if (o->fi[i] >= 0)
			o->T[i] = o->Tref + u[o->fi[i]];
	return o->emit(o->q, o->times[o->q], o->T, o->ctx);
}

/* (a) rhs = beta C u0 + f  */
static void
rhs_be(const tr_sys *s, double beta, const double *u0, double *r)
{
	size_t i;

	for (i = 0; i < s->nf; i++)
		r[i] = beta * s->c[i] * u0[i] + s->f[i];
}

static int
run_fixed(tr_sys *s, const gh_transient_opts *op, double *u, tr_out *o)
{
	size_t n = s->nf, i;
	double *up = emalloc((n ? n : 1) * sizeof *up), *r = emalloc((n ? n : 1) * sizeof *r),
	    *x = emalloc((n ? n : 1) * sizeof *x), *Lu = emalloc((n ? n : 1) * sizeof *Lu),
	    t = 0, hprev = 0, dt = op->dt;
	long nsteps = 0;
	int rc = 0, have_prev = 0;

	/* one step per dt up to the last time, plus one per output time */
	if (o->nt && !(o->times[o->nt - 1] / dt <= GH_TRANSIENT_MAXSTEPS))
		rc = gh_fail("the time step %g s: %.3g steps to reach t = %g s, more than %.0e",
		    dt, o->times[o->nt - 1] / dt, o->times[o->nt - 1], GH_TRANSIENT_MAXSTEPS);
	for (; o->q < o->nt && !rc; o->q++) {
		double tout = o->times[o->q];
		while (t < tout * (1 - 1e-14) && !rc) {
			double h = fmin(dt, tout - t), beta;
			if (tout - t - h < 1e-9 * dt)
				h = tout - t;
			for (i = 0; i < n; i++)       /* CG's guess: the extrapolation */
				x[i] = have_prev ? u[i] + h / hprev * (u[i] - up[i]) : u[i];
			if (op->scheme == TR_BE || (op->scheme == TR_BDF2 && !have_prev)) {
				beta = 1 / h;
				rhs_be(s, beta, u, r);
				rc = sys_solve(s, beta, r, x);
			} else if (op->scheme == TR_CN && nsteps == 0) {
				/* Rannacher: two backward Euler half steps, CN's matrix */
				beta = 2 / h;
				rhs_be(s, beta, u, r);
				if (!(rc = sys_solve(s, beta, r, x))) {
					rhs_be(s, beta, x, r);
					rc = sys_solve(s, beta, r, x);
				}
			} else if (op->scheme == TR_CN) {
				/* (2C/h + L) u1 = (2C/h - L) u0 + 2 f */
				beta = 2 / h;
				spd_mul(&s->A, u, Lu);
				for (i = 0; i < n; i++)
					r[i] = beta * s->c[i] * u[i] - Lu[i] + 2 * s->f[i];
				rc = sys_solve(s, beta, r, x);
			} else {
				/* variable-step BDF2, w = h/h_prev */
				double w = h / hprev, a1 = (1 + 2 * w) / (1 + w);
				beta = a1 / h;
				for (i = 0; i < n; i++)
					r[i] = s->c[i] / h * ((1 + w) * u[i] - w * w / (1 + w) * up[i]) + s->f[i];
				rc = sys_solve(s, beta, r, x);
			}
			memcpy(up, u, n * sizeof *u);
			memcpy(u, x, n * sizeof *u);
			have_prev = 1;
			hprev = h;
			t += h;
			nsteps++;
			s->st->steps++;
			if (!s->st->h0)
				s->st->h0 = h;
			s->st->hlast = h;
		}
		if (!rc)
			rc = put(o, u);
	}
	free(up); free(r); free(x); free(Lu);
	return rc;
}

/* the adaptive BDF2's last solutions hu at times ht, nh of them */
typedef struct {
	double *hu[3], ht[3];
	int nh;
} tr_hist;

/* the history's value at tb into Tb: a past solution at tb, else the
 * quadratic (or line) through the last solutions */
static void
hist_at(const tr_hist *H, double tb, double h, double t, size_t n, double *Tb)
{
	double w[3];
	size_t i;
	int j, found = -1;

	for (j = 0; j < H->nh; j++)
		if (fabs(H->ht[j] - tb) <= 1e-12 * fmax(h, fabs(t)))
			found = j;
	if (found >= 0) {
		memcpy(Tb, H->hu[found], n * sizeof *Tb);
	} else if (H->nh == 3) {
		lag3(H->ht[0], H->ht[1], H->ht[2], tb, w);
		for (i = 0; i < n; i++)
			Tb[i] = w[0] * H->hu[0][i] + w[1] * H->hu[1][i] + w[2] * H->hu[2][i];
	} else {
		double a = (tb - H->ht[0]) / (H->ht[1] - H->ht[0]);
		for (i = 0; i < n; i++)
			Tb[i] = (1 - a) * H->hu[0][i] + a * H->hu[1][i];
	}
}

/* h0: backward Euler's local error h^2/2 |T''(0)| = ltol, rounded down
 * to tend / 2^j; 0, -1 */
static int
first_step(tr_sys *s, const double *u, double *d1, double *d2, double tend,
    double ltol, double *hp)
{
	size_t n = s->nf, i;
	double m2 = 0, h;
	int j;

	spd_mul(&s->A, u, d1);
	for (i = 0; i < n; i++)
		d1[i] = (s->f[i] - d1[i]) / s->c[i];
	spd_mul(&s->A, d1, d2);
	for (i = 0; i < n; i++)
		m2 = fmax(m2, fabs(d2[i] / s->c[i]));
	h = m2 > 0 ? sqrt(2 * ltol / m2) : tend;
	h = fmin(h, tend);
	if (!(h > 0x1p-1000 * tend))     /* m2 inf or nan, or ltol underflowed */
		return gh_fail("the first step's error estimate is not finite or the step "
		    "underflows (times, temperatures or heat capacities beyond double "
		    "precision)");
	j = (int)fmax(0, ceil(log2(tend / h)));
	h = ldexp(tend, -j);
	s->st->h0 = h;
	*hp = h;
	return 0;
}

/* a BDF2 step with the fixed leading coefficient from t to tn = t + h
 * into x, and its error estimate (Milne's, with three solutions behind it;
 * 0 before); 0, -1 */
static int
bdf2_step(tr_sys *s, const tr_hist *H, const double *u, double t, double h,
    double *Tb, double *r, double *x, double *est)
{
	size_t n = s->nf, i;
	double beta = 1.5 / h, tn = t + h, w[3];
	int rc;

	hist_at(H, t - h, h, t, n, Tb);
	for (i = 0; i < n; i++)
		r[i] = s->c[i] / h * (2 * u[i] - 0.5 * Tb[i]) + s->f[i];
	if ((rc = sys_solve(s, beta, r, x)))
		return rc;
	if (H->nh == 3) {
		/* Milne: against the quadratic extrapolation */
		double c = 2.0 / 9.0, P, dmax = 0;
		lag3(H->ht[0], H->ht[1], H->ht[2], tn, w);
		for (i = 0; i < n; i++)
			dmax = fmax(dmax, fabs(x[i] - (w[0] * H->hu[0][i] + w[1] * H->hu[1][i] +
			    w[2] * H->hu[2][i])));
		P = (tn - H->ht[2]) * (tn - H->ht[1]) * (tn - H->ht[0]) / 6;
		*est = c * h * h * h / (P - c * h * h * h) * dmax;
	}
	return 0;
}

/* accepted: the history keeps the last three solutions */
static void
hist_push(tr_hist *H, const double *x, double tn, size_t n)
{
	if (H->nh == 3) {
		double *p = H->hu[0];
		H->hu[0] = H->hu[1]; H->hu[1] = H->hu[2]; H->hu[2] = p;
		H->ht[0] = H->ht[1]; H->ht[1] = H->ht[2];
		H->nh = 2;
	}
	memcpy(H->hu[H->nh], x, n * sizeof *x);
	H->ht[H->nh++] = tn;
}

/* the outputs up to tn, from the history (three solutions) or the line
 * from u at t to x at tn; 0, or put's status */
static int
outputs_to(tr_out *o, const tr_hist *H, const double *u, const double *x,
    double t, double h, double tn, size_t n, double *out)
{
	double w[3];
	size_t i;
	int rc = 0;

	while (!rc && o->q < o->nt && o->times[o->q] <= tn * (1 + 1e-13)) {
		double to = o->times[o->q];
		if (H->nh == 3) {
			lag3(H->ht[0], H->ht[1], H->ht[2], to, w);
			for (i = 0; i < n; i++)
				out[i] = w[0] * H->hu[0][i] + w[1] * H->hu[1][i] + w[2] * H->hu[2][i];
		} else {
			double a = (to - t) / h;
			for (i = 0; i < n; i++)
				out[i] = (1 - a) * u[i] + a * x[i];
		}
		rc = put(o, out);
		o->q++;
	}
	return rc;
}

/* the adaptive BDF2 (ghnet.System.adaptive_bdf2 with flc, F = 4, grow = 2) */
static int
run_adaptive(tr_sys *s, const gh_transient_opts *op, double *u, tr_out *o)
{
	size_t n = s->nf, nn = n ? n : 1, i;
	double tend = o->times[o->nt - 1], ltol, h = 0, t = 0, hprev = 0;
	double *d1 = emalloc(nn * sizeof *d1), *d2 = emalloc(nn * sizeof *d2),
	    *r = emalloc(nn * sizeof *r), *x = emalloc(nn * sizeof *x),
	    *Tb = emalloc(nn * sizeof *Tb), *out = emalloc(nn * sizeof *out);
	tr_hist H = { .nh = 0 };
	int rc = 0, j, halvings = 0;

	for (j = 0; j < 3; j++)
		H.hu[j] = emalloc(nn * sizeof *H.hu[j]);
	if (!(tend > 0))
		goto outputs;
	if (!(op->tol >= 1e-12 * op->span)) {
		rc = gh_fail("the tolerance %g K is below 1e-12 of the temperature span %g K: "
		    "double precision cannot resolve it", op->tol, op->span);
		goto outputs;
	}
	ltol = 4 * op->tol * sqrt(op->tol / op->span);
	if ((rc = first_step(s, u, d1, d2, tend, ltol, &h)))
		goto outputs;
	memcpy(H.hu[0], u, n * sizeof *u);
	H.ht[0] = 0;
	H.nh = 1;
	while (o->q < o->nt && o->times[o->q] <= 0 && !rc)
		rc = put(o, u), o->q++;
	while (!rc && t < tend * (1 - 1e-13)) {
		double est = 0, tn, beta;
		h = fmin(h, tend - t);
		tn = t + h;
		for (i = 0; i < n; i++)
			x[i] = H.nh > 1 ? u[i] + h / hprev * (u[i] - H.hu[H.nh - 2][i]) : u[i];
		if (H.nh == 1) {
			beta = 1 / h;
			rhs_be(s, beta, u, r);
			if ((rc = sys_solve(s, beta, r, x)))
				break;
		} else if ((rc = bdf2_step(s, &H, u, t, h, Tb, r, x, &est)))
			break;
		if (!(est < INFINITY)) {   /* nan or inf: the numbers overflowed */
			rc = gh_fail("the step error estimate is not finite at t = %g s "
			    "(times, temperatures or heat capacities beyond double precision)", t);
			break;
		}
		if (est > ltol) {   /* halved and redone, 40 times in a row at most */
			if (++halvings <= 40 && t + h / 2 > t) {
				h /= 2;
				s->st->rejected++;
				continue;
			}
			rc = gh_fail("the tolerance %g K cannot be met: the step fell to %g s "
			    "at t = %g s", op->tol, h, t);
			break;
		}
		halvings = 0;
		hist_push(&H, x, tn, n);
		rc = outputs_to(o, &H, u, x, t, h, tn, n, out);
		memcpy(u, x, n * sizeof *u);
		t = tn;
		hprev = h;
		s->st->steps++;
		s->st->hlast = h;
		if (h > s->st->hmax)
			s->st->hmax = h;
		if (H.nh == 3 && 16 * est < ltol)
			h *= 2;
	}
outputs:
	while (!rc && o->q < o->nt)     /* t = 0 only, or rounding left an output */
		rc = put(o, u), o->q++;
	for (j = 0; j < 3; j++)
		free(H.hu[j]);
	free(d1); free(d2); free(r); free(x); free(Tb); free(out);
	return rc;
}

int
gh_transient(const gh_net *N, const double *C, const unsigned char *fixed,
    double *T, const double *times, size_t nt, const gh_transient_opts *op,
    gh_transient_emit *emit, void *ctx, gh_transient_stats *st)
{
	size_t np = N->np ? N->np : 1, i, k, nf;
	signed char *role = emalloc(np);
	unsigned char *keep = emalloc(np);
	int32_t *fi = emalloc(np * sizeof *fi);
	double *Ts = emalloc(np * sizeof *Ts), *u, t0 = now_seconds();
	tr_sys s;
	tr_out o;
	int rc;

	memset(st, 0, sizeof *st);
	memset(&s, 0, sizeof s);
	memset(&o, 0, sizeof o);
	for (i = 0, k = 0; i < N->np; i++) {
		role[i] = fixed[i] ? 1 : 0;
		keep[i] = 1;
		if (!fixed[i] && !k++)
			o.Tref = T[i];
	}
	for (i = 0; i < N->np; i++)
		Ts[i] = T[i] - o.Tref;
	nf = gh_free_index(N->np, role, keep, fi, NULL);
	s.nf = nf;
	s.st = st;
	s.f = ecalloc(nf ? nf : 1, sizeof *s.f);
	s.c = emalloc((nf ? nf : 1) * sizeof *s.c);
	s.isq = emalloc((nf ? nf : 1) * sizeof *s.isq);
	s.y = emalloc((nf ? nf : 1) * sizeof *s.y);
	u = emalloc((nf ? nf : 1) * sizeof *u);
	gh_assemble_dirichlet(N, role, keep, Ts, fi, nf, &s.A, s.f);
	for (i = 0; i < N->np; i++)
		if ((k = (size_t)fi[i], fi[i] >= 0)) {
			s.c[k] = C[i];
			s.isq[k] = 1 / sqrt(C[i]);
			u[k] = Ts[i];
		}
	s.method = op->solve.method == SOLVE_CG ? SOLVE_CG : SOLVE_CHOLMOD;
	s.cgtol = op->solve.tol > 0 ? op->solve.tol : 1e-10;
	o.N = N;
	o.fi = fi;
	o.T = T;
	o.times = times;
	o.nt = nt;
	o.emit = emit;
	o.ctx = ctx;
	rc = 0;
	if (nf && s.method == SOLVE_CHOLMOD)
		rc = sys_start(&s);
	if (!rc)
		rc = op->dt > 0 ? run_fixed(&s, op, u, &o) : run_adaptive(&s, op, u, &o);
	st->seconds = now_seconds() - t0;
	if (gh_debug)
		weprintf("transient: factorisations %.3f s, solves %.3f s", s.tfac, s.tsolve);
	sys_free(&s);
	free(role); free(keep); free(fi); free(Ts); free(u);
	return rc;
}
