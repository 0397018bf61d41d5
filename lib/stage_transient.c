/* stage_transient.c: the transient stage (gh-transient and the API): a
 * frame's capacities, its held particles (holds or plates) and initial
 * field, the adaptive tolerance's span, the solver's choice (CG from
 * GH_TRANSIENT_CG_FROM free particles), the columns T and held, and the
 * integration, each output time's row handed to the caller's hook. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stage.h"

/* solver auto: CG from this many free particles (bench/transient/solver.sh:
 * CG 2 to 7 times faster from 1000 particles, the same field to 1e-8 K) */
#define GH_TRANSIENT_CG_FROM 1000

/* output times at most (gh-transient(1)): each is a row per frame, and the
 * list is allocated before the first step */
#define MAX_TIMES 1000000

/* one time, or FIRST:LAST:N, appended */
static int
times_item(char *p, double **times, size_t *nt)
{
	char *a = p, *b = strchr(p, ':'), *m = b ? strchr(b + 1, ':') : NULL;
	double lo, hi;
	long n, k;

	if (b && m) {
		*b++ = 0;
		*m++ = 0;
		if (!parse_double(a, &lo) || !parse_double(b, &hi) || !parse_long(m, &n) || n < 1)
			return gh_fail("times: '%s:%s:%s' is not FIRST:LAST:N", a, b, m);
		if (n > MAX_TIMES || *nt + (size_t)n > MAX_TIMES)
			return gh_fail("times: %ld times and more: at most %d output times",
			    (long)(*nt + (size_t)n), MAX_TIMES);
		*times = ereallocarray(*times, *nt + n, sizeof **times);
		for (k = 0; k < n; k++)
			(*times)[(*nt)++] = n > 1 ? lo + (hi - lo) * k / (n - 1) : lo;
		return 0;
	}
	if (!parse_double(p, &lo))
		return gh_fail("times: '%s' is not a number", p);
	if (*nt + 1 > MAX_TIMES)
		return gh_fail("times: %ld times and more: at most %d output times",
		    (long)(*nt + 1), MAX_TIMES);
	*times = ereallocarray(*times, *nt + 1, sizeof **times);
	(*times)[(*nt)++] = lo;
	return 0;
}

int
gh_parse_times(const char *s, double **times, size_t *nt)
{
	char *buf = estrdup(s), *p, *save = NULL;
	size_t i;

	*nt = 0;
	for (p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save))
		if (times_item(p, times, nt)) {
			free(buf);
			return -1;
		}
	free(buf);
	if (!*nt)
		return gh_fail("times: no time given");
	for (i = 0; i < *nt; i++)
		if ((*times)[i] < 0 || (i && !((*times)[i] > (*times)[i - 1])))
			return gh_fail("times: times must be >= 0 and increasing");
	return 0;
}

int
gh_parse_hold(const char *s, gh_hold *h)
{
	char *buf, *colon;
	int bad;

	h->text = s;
	h->axis = axis_parse(s[0]);
	h->op = s[0] ? s[1] : 0;
	if (h->axis < 0 || (h->op != '<' && h->op != '>'))
		return gh_fail("hold '%s': expected AXIS<VALUE[:T] or AXIS>VALUE[:T]", s);
	buf = estrdup(s + 2);
	h->T = NAN;             /* no :T: held at the initial temperature */
	if ((colon = strchr(s, ':')))
		buf[colon - s - 2] = 0;
	bad = !parse_double(buf, &h->value) || (colon && !parse_double(colon + 1, &h->T));
	free(buf);
	if (bad)
		return gh_fail("hold '%s': expected AXIS<VALUE[:T] or AXIS>VALUE[:T]", s);
	return 0;
}

int
gh_transient_key(const char *kv)
{
	size_t n = strcspn(kv, "=");

	return (n == 9 && !strncmp(kv, "solid.rho", 9)) || (n == 8 &&
	    !strncmp(kv, "solid.cp", 8)) || !strncmp(kv, "solid.rho.", 10) ||
	    !strncmp(kv, "solid.cp.", 9);
}

void
gh_transient_stage_free(gh_transient_stage *o)
{
	free(o->wC);
	free(o->wT);
	free(o->wT0);
	free(o->wheld);
	free(o->wfixed);
	free(o->wrole);
	o->wC = o->wT = o->wT0 = NULL;
	o->wheld = o->wfixed = NULL;
	o->wrole = NULL;
}

/* t0col: every particle's initial temperature from the column (any
 * numeric type), checked as t0 is; *mean its mean (what the span of the
 * adaptive tolerance is measured from) */
static int
t0_column(const gh_transient_stage *o, gh_table *pt, double *T, double *mean)
{
	gh_col *col = gh_col_get(pt, o->t0col);
	double s = 0;
	size_t i;

	if (!col) {
		char names[512] = "";
		int k;
		for (k = 0; k < pt->ncols; k++)
			if ((size_t)snprintf(names + strlen(names), sizeof names - strlen(names),
			    "%s%s", k ? " " : "", pt->cols[k].name) >= sizeof names - strlen(names))
				break;
		return gh_fail_about(GH_ABOUT_T0_COLUMN, "the initial-temperature "
		    "column %s: the particles have no column '%s' "
		    "(columns: %s)", o->t0col, o->t0col, names);
	}
	for (i = 0; i < pt->nrows; i++) {
		T[i] = gh_col_value(col, i);
		if (!(T[i] > 0 && T[i] <= 1e9))
			return gh_fail_about(GH_ABOUT_T0_COLUMN, "particle %zu: the "
			    "initial-temperature column %s: temperature %g K is "
			    "outside (0, 1e9] K (a temperature in K? LIGGGHTS' f_Temp is)",
			    i, o->t0col, T[i]);
		s += T[i];
	}
	if (pt->nrows)
		*mean = s / pt->nrows;
	return 0;
}

/* the holds' particles held (at their T, or the initial field's) on the
 * initial field t0 (or the column's); *span the largest departure */
static int
held_by_holds(const gh_transient_stage *o, const gh_net *N, gh_table *pt, double *T,
    unsigned char *held, double *span)
{
	double t0 = o->have_t0 ? o->t0 : 293;
	size_t i, np = N->np;
	int h;

	for (i = 0; i < np; i++)
		T[i] = t0;
	if (o->t0col && t0_column(o, pt, T, &t0))
		return -1;
	for (h = 0; h < o->nholds; h++) {
		const gh_hold *H = &o->holds[h];
		size_t n = 0;
		for (i = 0; i < np; i++) {
			double x = N->xyz[H->axis][i];
			if (H->op == '<' ? x - N->r[i] < H->value : x + N->r[i] > H->value) {
				held[i] = 1;
				if (!isnan(H->T))
					T[i] = H->T;
				*span = fmax(*span, fabs(T[i] - t0));
				n++;
			}
		}
		if (!n)
			return gh_fail_about(GH_ABOUT_HOLD, "the hold %s selects no "
			    "particle", H->text);
	}
	return 0;
}

/* the plates of o->axis held at T_in and T_out, the rest at t0 (default
 * T_out, or the column's); *span the larger step */
static int
held_by_plates(gh_transient_stage *o, const gh_net *N, gh_table *pt, double *T,
    unsigned char *held, double *span)
{
	size_t i, np = N->np, nin, nout;
	double box[6], L, tout, t0;
	signed char *role;
	int ax = o->axis;

	if (gh_box_check(&o->plates, 0, np, N->xyz))
		return -1;
	sample_box(&o->plates, np, N->xyz, N->r, box);
	L = box[2 * ax + 1] - box[2 * ax];
	tout = o->have_tout ? o->tout : o->tin - o->gradient * L;
	if (!(tout > 0))
		return gh_fail_about(GH_ABOUT_TOUT, "axis %c: T_out = %g K is not above "
		    "0 K (T_in %g K - %g K/m x L %g m): give T_out or a smaller "
		    "gradient", 'x' + ax, tout,
		    o->tin, o->gradient, L);
	role = o->wrole = ereallocarray(o->wrole, np ? np : 1, 1);
	plates_roles(&o->plates, ax, np, N->xyz, N->r, box, role, &nin, &nout);
	if (!nin || !nout)
		return gh_fail("axis %c: no inlet or no outlet particle (%zu, %zu)",
		    'x' + ax, nin, nout);
	for (i = 0; i < np; i++)
		T[i] = o->have_t0 ? o->t0 : tout;
	t0 = o->have_t0 ? o->t0 : tout;
	if (o->t0col && t0_column(o, pt, T, &t0))
		return -1;
	for (i = 0; i < np; i++) {
		held[i] = role[i] != 0;
		if (held[i])
			T[i] = role[i] > 0 ? o->tin : tout;
	}
	*span = fmax(fabs(o->tin - t0), fabs(tout - t0));
	return 0;
}

/* every particle's heat capacity (J/K) under the scene */
static int
capacities(gh_transient_stage *o, const gh_physics *ph, const gh_net *N,
    gh_table *pt, double *C)
{
	int32_t *type;
	size_t i;

	if (!(type = particle_types(pt)))      /* any integer column, as gh-resist */
		return -1;
	if (!(o->once & 1))
		o->once |= gh_check_types(ph, type, N->np, gh_col_get(pt, "type") != NULL,
		    "rc");
	for (i = 0; i < N->np; i++) {
		int ty = type[i];
		C[i] = particle_capacity(ph, ty, N->r[i]);
		if (!(C[i] > 0) || !isfinite(C[i])) {
			free(type);
			return gh_fail("particle %zu (type %d): heat capacity %g: solid.rho "
			    "and solid.cp must be positive", i, ty, C[i]);
		}
	}
	free(type);
	return 0;
}

/* what the integration's output hands on */
typedef struct {
	gh_transient_stage *o;
	gh_frame *f;
	const gh_net *N;
	const double *C, *T0;
	const unsigned char *held;
	double *Tcol;
	gh_transient_stats *st;
	const char *desc;
} run;

/* the output of time k: T into the column, the row's values, the metadata,
 * then the caller's hook */
static int
emit(size_t k, double t, const double *T, void *arg)
{
	run *r = arg;
	const gh_net *N = r->N;
	double sc = 0, sT = 0, scf = 0, sTf = 0, heat = 0, q = 0;
	gh_transient_event ev;
	size_t i;

	memcpy(r->Tcol, T, N->np * sizeof *T);
	for (i = 0; i < N->np; i++) {
		sc += r->C[i];
		sT += r->C[i] * T[i];
		heat += r->C[i] * (T[i] - r->T0[i]);
		if (!r->held[i]) {
			scf += r->C[i];
			sTf += r->C[i] * T[i];
		}
	}
	for (i = 0; i < N->ne; i++) {
		int32_t a = N->i[i], b = N->j[i];
		if (r->held[a] && !r->held[b])
			q += N->g[i] * (T[a] - T[b]);
		else if (r->held[b] && !r->held[a])
			q += N->g[i] * (T[b] - T[a]);
	}
	gh_meta_setf(r->f, "time", "%.17g", t);
	gh_meta_setf(r->f, "transient", "%s steps=%ld factorisations=%ld", r->desc,
	    r->st->steps, r->st->factorisations);
	ev.k = k;
	ev.t = t;
	ev.mean_T = sc > 0 ? sT / sc : 0;
	ev.mean_T_free = scf > 0 ? sTf / scf : 0;
	ev.heat = heat;
	ev.q_held = q;
	ev.st = r->st;
	ev.T = T;
	ev.np = N->np;
	return r->o->emit(r->o->ctx, r->f, &ev);
}

/* the particles free to change: an edge, not held; the span's floor, the
 * tolerance and the solver of auto (CG from GH_TRANSIENT_CG_FROM free) */
static void
run_options(gh_transient_stage *o, const gh_net *N, const unsigned char *held,
    unsigned char *fixed, double span, gh_transient_opts *op)
{
	size_t i, k, nf = 0;

	/* a particle with no edge is not integrated: it keeps its temperature */
	for (i = 0; i < N->np; i++)
		fixed[i] = 1;
	for (k = 0; k < N->ne; k++)
		fixed[N->i[k]] = fixed[N->j[k]] = 0;
	for (i = 0; i < N->np; i++)
		fixed[i] |= held[i];
	if (!(span > 0))
		span = 1;
	*op = o->op;
	op->span = span;
	if (op->dt <= 0 && !o->have_tol)
		op->tol = 1e-3 * span;
	if (op->solve.method == SOLVE_AUTO) {
		for (i = 0; i < N->np; i++)
			nf += !fixed[i];
		op->solve.method = nf < GH_TRANSIENT_CG_FROM ? SOLVE_CHOLMOD : SOLVE_CG;
	}
}

/* the run's description, in the history and the metadata transient */
static void
describe(const gh_transient_opts *op, char *desc, size_t len)
{
	if (op->dt > 0)
		snprintf(desc, len, "scheme=%s dt=%.17g solver=%s",
		    op->scheme == TR_BE ? "be" : op->scheme == TR_CN ? "cn" : "bdf2", op->dt,
		    spd_method_name(op->solve.method));
	else
		snprintf(desc, len, "scheme=bdf2 tol=%.17g solver=%s", op->tol,
		    spd_method_name(op->solve.method));
}

/* the frame's initial field and held particles, then the columns and the
 * integration (N viewed with NET_R, its conductances g) */
static int
integrate(gh_frame *f, gh_transient_stage *o, const gh_physics *ph, gh_net *N,
    gh_transient_stats *st)
{
	gh_table *pt = gh_table_get(f, GH_PARTICLES);
	size_t i, np = N->np;
	double *C, *T, *T0, span = 0;
	unsigned char *held, *fixed;
	gh_transient_opts op;
	char desc[128];
	uint8_t *hc;
	run r = { o, f, N, NULL, NULL, NULL, NULL, st, desc };

	C = o->wC = ereallocarray(o->wC, np ? np : 1, sizeof *C);
	if (capacities(o, ph, N, pt, C))
		return -1;
	T = o->wT = ereallocarray(o->wT, np ? np : 1, sizeof *T);
	T0 = o->wT0 = ereallocarray(o->wT0, np ? np : 1, sizeof *T0);
	held = o->wheld = ereallocarray(o->wheld, np ? np : 1, 1);
	fixed = o->wfixed = ereallocarray(o->wfixed, np ? np : 1, 1);
	memset(held, 0, np ? np : 1);
	memset(fixed, 0, np ? np : 1);
	if (o->nholds || o->axis < 0) {   /* holds, or (t0 column) none */
		if (held_by_holds(o, N, pt, T, held, &span))
			return -1;
	} else if (held_by_plates(o, N, pt, T, held, &span)) {
		return -1;
	}
	if (o->t0col)           /* the field's own spread counts too */
		for (i = 0; i < np; i++)
			span = fmax(span, fabs(T[i] - T[0]));
	memcpy(T0, T, (np ? np : 1) * sizeof *T);
	run_options(o, N, held, fixed, span, &op);
	describe(&op, desc, sizeof desc);
	if (!(r.Tcol = gh_col_add(pt, "T", GH_F64)) || !(hc = gh_col_add(pt, "held", GH_U8)))
		return -1;
	for (i = 0; i < np; i++)
		hc[i] = held[i];
	gh_history_add(f, "%s", desc);
	r.C = C;
	r.T0 = T0;
	r.held = held;
	o->start = now_seconds();
	return gh_transient(N, C, fixed, T, o->times, o->nt, &op, emit, &r, st);
}

int
gh_stage_transient(gh_frame *f, gh_transient_stage *o, gh_transient_stats *st)
{
	gh_scene sc;
	gh_physics ph;
	gh_net N;
	char changed[1024];
	int rc;

	memset(st, 0, sizeof *st);
	if (gh_net_view(f, NET_R, &N))
		return -1;
	if ((o->said && o->said(o->ctx, f)) ||
	    gh_frame_physics(f, o->scene, &sc, &ph, changed, sizeof changed)) {
		gh_net_free(&N);
		return -1;
	}
	/* the element model's unknowns are its contact disks, massless, not
	 * the particles (gh-transient(1)): refused, not integrated as R */
	if (ph.network == NETWORK_ELEMENT) {
		gh_net_free(&N);
		return gh_fail("network=element: no transient model (its contact "
		    "disks are massless nodes, not particles); set network=paper");
	}
	rc = integrate(f, o, &ph, &N, st);
	gh_net_free(&N);
	return rc;
}
