/* The solve stage (gh-solve, granheat_solve): k_eff along axes or the
 * tensor of a frame's network.  The choices are made here: between plates
 * or by the macroscopic gradient (a periodic axis), the tensor of a
 * periodic cell, between walls or of a mixed sample, the paper's network
 * or the element model (the frame's scene, gh-physics(7)), the solver for
 * the network's size, one ordering for several axes, and the warm start
 * (stage_warm.c).  The rows go to the caller's hook as they come. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stage.h"
#include "stage_solve.h"

/* network=element: each particle's conductivity, each contact's radius;
 * kp NULL when the frame's network is another model */
typedef struct { double *kp, *rc, kf, lam; } elem_in;

/* 1 when the frame's scene names the element model, 0 not, -1 */
static int
frame_element(const gh_frame *f, gh_physics *P)
{
	gh_scene_args none;
	gh_scene s;
	const char *sc = gh_meta_get(f, "scene");

	/* only a scene that names the model is resolved: the paper's frames
	 * go through gh-solve exactly as before */
	if (!sc || !strstr(sc, "network=element"))
		return 0;
	memset(&none, 0, sizeof none);
	if (gh_frame_physics(f, &none, &s, P, NULL, 0))
		return -1;
	return P->network == NETWORK_ELEMENT;
}

static int
element_inputs(gh_frame *f, const gh_net *N, elem_in *ei)
{
	gh_physics P;
	gh_table *pt, *et;
	int32_t *type;
	double *rce;
	size_t i;
	int el;

	memset(ei, 0, sizeof *ei);
	if ((el = frame_element(f, &P)) <= 0)
		return el;
	if (P.effects & EFF_RADIATION)
		return gh_fail("network=element: the model has no radiation yet "
		    "(gh-physics(7)); set effects=-radiation");
	ei->kf = P.effects & EFF_GAS ? P.kf : 0;
	ei->lam = P.effects & EFF_RAREFACTION ? 2 * P.M * P.mfp : 0;
	if (!(pt = gh_table_need(f, GH_PARTICLES)) || !(et = gh_table_need(f, GH_EDGES)) ||
	    !(type = particle_types(pt)))
		return -1;
	ei->kp = emalloc((N->np ? N->np : 1) * sizeof *ei->kp);
	for (i = 0; i < N->np; i++)
		ei->kp[i] = particle_k(&P, type[i]);
	free(type);
	ei->rc = emalloc((N->ne ? N->ne : 1) * sizeof *ei->rc);
	rce = gh_f64(et, "rc_eff");
	for (i = 0; i < N->ne; i++) {
		double ri = N->r[N->i[i]], rj = N->r[N->j[i]];
		ei->rc[i] = N->h[i] >= 0 ? 0 : rce ? rce[i] :
		    contact_radius(&P, N->d[i], N->h[i], ri, rj);
	}
	return 0;
}

/* the gradient solve: the periodic cell's or the walls' tensor, the mixed
 * sample's columns, or the element model's */
static int
gradient(const gh_net *N, const elem_in *ei, int pmask, const gh_plates *pl,
    const double box[6], double V, gh_solve_opts *so, gh_tensor_result *tr)
{
	if (!ei->kp)
		return pmask == 0 || pmask == 7 ? gh_conduct_tensor(N, pmask, pl, box, V, so, tr) :
		    gh_conduct_mixed(N, pmask, V, so, tr);
	return gh_element_gradient(N, ei->kp, ei->rc, ei->kf, ei->lam, pmask, V, so, tr);
}

/* Along a periodic axis that no connected component wraps around, nothing
 * carries heat across the cell: row and column a of K are 0, exactly (the
 * solve leaves rounding there, 1e-18 and the like) */
static int
span_check(const gh_net *N, int pmask, const double box[6], gh_tensor_result *tr)
{
	double L[3];
	int a, b, spans;

	for (a = 0; a < 3; a++)
		L[a] = box[2 * a + 1] - box[2 * a];
	if ((spans = gh_periodic_spans(N, pmask, L)) < 0)
		return -1;
	tr->nopath = pmask & ~spans;
	for (a = 0; a < 3; a++)
		if (tr->nopath >> a & 1)
			for (b = 0; b < 3; b++)
				tr->K[a][b] = tr->K[b][a] = 0;
	return 0;
}

static int
emit(const gh_solve_stage_opts *o, gh_solve_event *ev)
{
	return o->hook ? o->hook(o->hook_ctx, ev) : 0;
}

/* A periodic axis has no plates: k_eff along it is K_aa of the gradient
 * solve (the periodic tensor, or the mixed sample's with its walled faces
 * insulated), and q_in = q_out the heat through the box's face normal to
 * it for the gradient asked for.  k_bulk = k_eff: no plate, no edge layer. */
static int
gradient_row(const gh_solve_stage_opts *o, gh_solve_event ev, int ax,
    const gh_tensor_result *tr)
{
	const double *box = ev.box;
	gh_axis_result r;

	memset(&r, 0, sizeof r);
	r.k = r.kbulk = tr->K[ax][ax];
	r.L = box[2 * ax + 1] - box[2 * ax];
	r.area = (box[2 * ((ax + 1) % 3) + 1] - box[2 * ((ax + 1) % 3)]) *
	    (box[2 * ((ax + 2) % 3) + 1] - box[2 * ((ax + 2) % 3)]);
	r.qin = r.qout = heat_from_k(r.k, o->co.gradient, r.area);
	r.nremoved = tr->nremoved;
	r.residual = tr->residual;
	r.seconds = tr->seconds;
	r.status = tr->nopath >> ax & 1 ? AXIS_NO_PATH : tr->status;
	if (!isfinite(r.qin))
		return gh_fail("axis %c: q_in = k %g x gradient %g x area %g is not "
		    "finite", 'x' + ax, r.k, o->co.gradient, r.area);
	ev.what = GH_SOLVE_AXIS;
	ev.ax = ax;
	ev.res = &r;
	ev.from_gradient = 1;
	return emit(o, &ev);
}

static int
solve_tensor(const gh_solve_stage_opts *o, gh_solve_event ev, const elem_in *ei,
    gh_conduct_opts *co, double V)
{
	gh_tensor_result tr;

	if (gradient(ev.N, ei, ev.pmask, &co->plates, ev.box, V, &co->solve, &tr))
		return -1;
	if (ev.pmask && span_check(ev.N, ev.pmask, ev.box, &tr))
		return -1;
	ev.what = GH_SOLVE_TENSOR;
	ev.tr = &tr;
	ev.method = co->solve.method;
	return emit(o, &ev);
}

/* the frame's scratch for the walled axes */
typedef struct {
	gh_frame *f;
	gh_table *pt, *et;
	signed char *role;
	double *id;             /* warm: the particles' ids */
	int32_t *perm;          /* one ordering for the walled axes, or NULL */
	const elem_in *ei;
	gh_element_keep *keep;  /* network=element: the previous axis's elements */
} axis_work;

/* one walled axis between its plates */
static int
solve_axis(const gh_solve_stage_opts *o, gh_solve_state *st, gh_solve_event ev,
    gh_conduct_opts *co, axis_work *w, int ax)
{
	const gh_net *N = ev.N;
	gh_axis_result res;
	double *T = NULL, *q = NULL, *guess = NULL, *theta = NULL;
	char name[16];
	size_t k;
	int rc = -1;

	ev.what = GH_SOLVE_START;
	ev.ax = ax;
	if (emit(o, &ev))
		return -1;
	if (o->temps) {
		snprintf(name, sizeof name, "T_%c", 'x' + ax);
		if (!(T = gh_col_add(w->pt, name, GH_F64)))
			return -1;
		snprintf(name, sizeof name, "q_%c", 'x' + ax);
		if (!(q = gh_col_add(w->et, name, GH_F64)))
			return -1;
	} else {
		T = emalloc(N->np * sizeof *T);
	}
	if (st && st->warm && w->id) {
		if (co->solve.method == SOLVE_CG)
			guess = warm_guess(st, ax, w->id, N->np);
		theta = emalloc(N->np * sizeof *theta);
	}
	co->guess = guess;
	co->theta = theta;
	if (w->ei->kp ? gh_element_axis(N, w->ei->kp, w->ei->rc, w->ei->kf, w->ei->lam, ax,
	    ev.box, co, T, w->role, q, &res, &w->keep) :
	    gh_conduct_axis(N, ax, ev.box, co, w->perm, T, w->role, q, &res)) {
		char msg[1024];
		snprintf(msg, sizeof msg, "%s", gh_error());
		gh_fail("axis %c: %s", 'x' + ax, msg);
		goto done;
	}
	if (o->area) {  /* the container's cross-section, not the box's */
		res.k *= res.area / o->area;
		res.kbulk *= res.area / o->area;
		res.area = o->area;
	}
	if (theta)
		warm_keep(st, ax, w->id, theta, N->np);
	if (o->temps) {
		int32_t *rcol;
		snprintf(name, sizeof name, "role_%c", 'x' + ax);
		if (!(rcol = gh_col_add(w->pt, name, GH_I32)))
			goto done;
		for (k = 0; k < N->np; k++)
			rcol[k] = w->role[k];
		gh_meta_setf(w->f, ax == 0 ? "solve.x" : ax == 1 ? "solve.y" : "solve.z",
		    "k_eff=%.17g q_in=%.17g q_out=%.17g", res.k, res.qin, res.qout);
	}
	ev.what = GH_SOLVE_AXIS;
	ev.res = &res;
	ev.method = res.solver ? res.solver : co->solve.method;
	rc = emit(o, &ev);
done:
	if (!o->temps)
		free(T);
	free(guess);
	free(theta);
	return rc;
}

/* the walled axes' ordering: one for several axes (or, warm, the previous
 * frame's while the edges are the same); 0, -1 */
static int
walled_order(const gh_solve_stage_opts *o, gh_solve_state *st, const gh_net *N,
    const gh_conduct_opts *co, int nwall, axis_work *w)
{
	int warm = st && st->warm;

	w->perm = NULL;
	if (w->ei->kp || co->solve.method != SOLVE_CHOLMOD || !(nwall > 1 || (warm && nwall)))
		return 0;
	(void)o;
	if (warm && same_pattern(st, N, w->id)) {
		w->perm = st->pperm;
		st->reused++;
		return 0;
	}
	if (!(w->perm = gh_network_order(N, &co->solve)))
		return -1;
	if (st)
		st->ordered++;
	return 0;
}

/* the axes asked for: the periodic ones from one gradient solve, the
 * walled ones between their plates */
static int
solve_axes(const gh_solve_stage_opts *o, gh_solve_state *st, gh_solve_event ev,
    gh_conduct_opts *co, axis_work *w, double V)
{
	const gh_net *N = ev.N;
	gh_tensor_result tr;
	int ax, nwall = 0, warm = st && st->warm;

	if (ev.pmask & (o->axes[0] | o->axes[1] << 1 | o->axes[2] << 2)) {
		if (gradient(N, w->ei, ev.pmask, &co->plates, ev.box, V, &co->solve, &tr))
			return -1;
		if (span_check(N, ev.pmask, ev.box, &tr))
			return -1;
		ev.what = GH_SOLVE_GRADIENT;
		ev.tr = &tr;
		ev.method = co->solve.method;
		if (emit(o, &ev))
			return -1;
	}
	for (ax = 0; ax < 3; ax++)
		nwall += o->axes[ax] && !(ev.pmask >> ax & 1);
	if (!(w->pt = gh_table_need(w->f, GH_PARTICLES)) ||
	    !(w->et = gh_table_need(w->f, GH_EDGES)))
		return -1;
	if (warm)
		w->id = frame_ids(w->pt);
	if (walled_order(o, st, N, co, nwall, w))
		return -1;
	for (ax = 0; ax < 3; ax++) {
		if (!o->axes[ax])
			continue;
		ev.method = co->solve.method;
		if (ev.pmask >> ax & 1 ? gradient_row(o, ev, ax, &tr) :
		    solve_axis(o, st, ev, co, w, ax))
			return -1;
	}
	if (warm) {
		order_keep(st, N, w->id, w->perm);
		w->perm = NULL;     /* the state's now */
	}
	if (o->temps)
		gh_history_add(w->f, "temps");
	return 0;
}

int
gh_stage_solve(gh_frame *f, const gh_solve_stage_opts *o, gh_solve_state *st)
{
	gh_conduct_opts co = o->co;     /* this frame's: the solver chosen for it */
	gh_solve_event ev;
	gh_net N;
	gh_physics P;
	double box[6], V;
	int pmask = gh_frame_periodic(f), rc = -1, el = 0;
	elem_in ei;
	axis_work w;

	memset(&ev, 0, sizeof ev);
	memset(&w, 0, sizeof w);
	memset(&ei, 0, sizeof ei);
	if (o->periodic >= 0 && o->periodic != pmask) {
		char a[4], b[4];
		return gh_fail("the edges are periodic along %s, not along %s as asked "
		    "for: search them so", gh_axes_name(pmask, a),
		    gh_axes_name(o->periodic, b));
	}
	if (pmask && pmask != 7 && gh_refuse_tilt(f, NULL, "a sample periodic along some axes only"))
		return -1;
	if (!o->tensor && !pmask && (el = frame_element(f, &P)) < 0)
		return -1;
	if (gh_net_view(f, NET_R | (o->tensor || pmask || el ? NET_GEOM | NET_NORMAL : 0),
	    &N))
		return -1;
	if (element_inputs(f, &N, &ei))
		goto done;
	/* the element model's system: CG pays from GH_ELEMENT_CG_FROM particles
	 * (its dense elements fill a factor) */
	spd_choose(&co.solve, ei.kp && N.np >= GH_ELEMENT_CG_FROM ? GH_AUTO_CG_FROM : N.np,
	    o->tol_given);
	if (gh_sample_cell(f, pmask, &co.plates, &N, box))
		goto done;
	V = (box[1] - box[0]) * (box[3] - box[2]) * (box[5] - box[4]);
	if (!(isfinite(V) && V > 0)) {
		gh_fail("the sample box has volume %g m3: not a finite positive size", V);
		goto done;
	}
	ev.N = &N;
	ev.box = box;
	ev.pmask = pmask;
	if (o->tensor) {
		rc = solve_tensor(o, ev, &ei, &co, V);
		goto done;
	}
	w.f = f;
	w.ei = &ei;
	w.role = emalloc(N.np);
	rc = solve_axes(o, st, ev, &co, &w, V);
done:
	if (!st || !st->warm || w.perm != st->pperm)
		free(w.perm);
	free(w.id);
	free(w.role);
	gh_element_keep_free(w.keep);
	free(ei.kp);
	free(ei.rc);
	gh_net_free(&N);
	return rc;
}

int
gh_axis_finite(int ax, const gh_axis_result *r)
{
	const double v[] = { r->k, r->qin, r->qout, r->L, r->area, r->residual, r->kbulk };
	const char *vn[] = { "k_eff", "q_in", "q_out", "length", "area", "residual",
	    "k_bulk" };
	size_t k;

	for (k = 0; k < sizeof v / sizeof *v; k++)
		if (!isfinite(v[k]))
			return gh_fail("axis %c: %s = %g is not finite", 'x' + ax, vn[k], v[k]);
	return 0;
}

int
gh_tensor_values(const gh_tensor_result *r, double val[20])
{
	double S[3][3], w[3], v[3][3], asym = 0, kmax = 0;
	int i, j, k = 0;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++) {
			S[i][j] = 0.5 * (r->K[i][j] + r->K[j][i]);
			asym = fmax(asym, fabs(r->K[i][j] - r->K[j][i]));
			kmax = fmax(kmax, fabs(r->K[i][j]));
		}
	sym3_eigen(S, w, v);
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			if (!isfinite(r->K[i][j]))
				return gh_fail("tensor: k_%c%c = %g is not finite", 'x' + i,
				    'x' + j, r->K[i][j]);
	val[k++] = S[0][0]; val[k++] = S[0][1]; val[k++] = S[0][2];
	val[k++] = S[1][1]; val[k++] = S[1][2]; val[k++] = S[2][2];
	for (i = 0; i < 3; i++)
		val[k++] = w[i];
	for (j = 0; j < 3; j++)
		for (i = 0; i < 3; i++)
			val[k++] = v[i][j];
	val[k++] = w[2] > 0 ? w[0] / w[2] : 0;
	val[k++] = kmax > 0 ? asym / kmax : 0;
	return 0;
}
