/* gh-solve: effective thermal conductivity by the thermal network model. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static const char usage[] =
    "-x | -y | -z | -a [--boundary touch:SKIN|layer:DEPTH] [--box xlo,...,zhi]\n"
    "       [--length box|centres] [--tin T] [--tout T | --gradient G]\n"
    "       [--solver cholmod|cg] [--tol T] [--maxit N] [--ordering auto|amd|metis]\n"
    "       [--mem-limit BYTES] [--temps] [-o FILE]";

static int axes[3], length_centres, temps, have_tout;
static double tin = 293, tout, gradient = 400;
static gh_plates plates = { BND_TOUCH, 0.5, 0, { 0 } };
static gh_solve_opts sopt = { .method = SOLVE_CHOLMOD, .tol = 1e-10, .ordering = 2 };
static FILE *out;
static int header_done;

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
	for (i = 0; i < N->np; i++) {
		fi[i] = -1;
		T[i] = role[i] > 0 ? tin : Tout;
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
			x[fi[i]] = Tout + (tin - Tout) * fmin(1, fmax(0, u));
		}
	sopt.guess = 1;
	spd_solve(&A, b, x, 1, &sopt);
	for (i = 0; i < N->np; i++)
		if (fi[i] >= 0)
			T[i] = x[fi[i]];
	/* heat into the inlet particles' neighbours, out of the outlet's */
	for (k = 0; k < N->ne; k++) {
		int32_t a = N->ei[k], c = N->ej[k];
		double flow = keep[a] && keep[c] ? N->g[k] * (T[a] - T[c]) : 0;
		if (q) q[k] = flow;
		if (role[a] > 0 && role[c] <= 0) res->qin += flow;
		if (role[c] > 0 && role[a] <= 0) res->qin -= flow;
		if (role[c] < 0 && role[a] >= 0) res->qout += flow;
		if (role[a] < 0 && role[c] >= 0) res->qout -= flow;
	}
	res->k = res->qin / res->area / (dT / res->L);
	res->residual = sopt.residual;
	res->iterations = sopt.iterations;
	res->seconds = now_seconds() - t0;
	free(A.colp); free(A.rowi); free(A.val);
	free(b); free(x); free(keep); free(fi);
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

static void
process(gh_frame *f, long frameno)
{
	gh_table *pt = gh_table_need(f, "particles"), *et = gh_table_need(f, "edges");
	double *R = gh_f64(et, "R"), box[6];
	net N;
	size_t k;
	int ax;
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
	role = emalloc(N.np);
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
	if (temps)
		gh_history_add(f, "temps");
}

int
main(int argc, char **argv)
{
	gh_reader rd;
	gh_frame f;
	int i, any = 0;
	const char *ofile = NULL;

	std_options(argc, argv, usage);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (a[0] == '-' && a[1] && a[1] != '-' && strspn(a + 1, "xyza") == strlen(a + 1)) {
			for (a++; *a; a++) {
				if (*a == 'a') axes[0] = axes[1] = axes[2] = 1;
				else axes[axis_parse(*a)] = 1;
			}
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
		else if (!strcmp(a, "-o") && v) { ofile = v; i++; }
		else usage_error("unknown option '%s'", a);
	}
	if (!any)
		usage_error("give an axis: -x, -y, -z or -a");
	if (!(sopt.tol > 0))
		usage_error("--tol must be positive");
	if (have_tout ? !(tout < tin) : !(gradient > 0))
		usage_error("need T_out < T_in (a positive gradient)");
	if (temps)
		refuse_tty_stdout();
	out = ofile ? fopen(ofile, "w") : temps ? stderr : stdout;
	if (!out)
		eprintf("%s: cannot open:", ofile);
	gh_reader_open(&rd, stdin, "<stdin>");
	while (gh_frame_read(&rd, &f)) {
		process(&f, rd.frameno - 1);
		if (temps)
			gh_frame_write(stdout, &f);
		gh_frame_free(&f);
		if (fflush(out) == EOF)
			eprintf("write error:");
	}
	if (ofile && fclose(out) == EOF)
		eprintf("%s: write error:", ofile);
	close_stdout();
	return 0;
}
