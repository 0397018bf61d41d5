/* api_solve.c: the API's gh-solve: its options, the table "solve" (an
 * axis a row) or "tensor", the warm start's state (granheat_solve,
 * granheat_solve_warm). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- gh-solve -------------------------------------------------------------- */
typedef gh_solve_stage_opts solve_ctx;

static const char *const solve_keys[] = { "axes", "tensor", "periodic", "walls",
	"boundary", "box", "length", "tin", "tout", "gradient", "solver", "tol",
	"maxit", "ordering", "mem-limit", "temps", "area", NULL };

/* gh-solve's main(): the options and their checks */
static int
solve_options(const char *const *o, solve_ctx *c)
{
	const char *s;
	double v;
	int n;

	memset(c, 0, sizeof *c);
	c->co.plates = (gh_plates)GH_PLATES_DEFAULT;
	c->co.tin = 293;
	c->co.gradient = 400;
	c->co.solve.method = SOLVE_AUTO;
	c->co.solve.tol = 1e-10;
	c->co.solve.ordering = 2;
	if (api_opts_check("solve", o, solve_keys))
		return -1;
	c->tensor = api_opt_flag(o, "tensor");
	c->temps = api_opt_flag(o, "temps");
	if (api_opt(o, "axes") && api_opt_axes(o, c->axes))
		return -1;
	if (!api_opt(o, "axes") && !c->tensor)
		return gh_fail("give the axes (axes=x, xz, xyz or a) or tensor=1");
	if (c->tensor && (api_opt(o, "axes") || c->temps))
		return gh_fail("tensor goes without axes and temps");
	if (api_opt_plates(o, &c->co.plates))
		return -1;
	if ((s = api_opt(o, "length"))) {
		if (!strcmp(s, "box")) c->co.length_centres = 0;
		else if (!strcmp(s, "centres") || !strcmp(s, "centers"))
			c->co.length_centres = 1;
		else return gh_fail("length: box or centres");
	}
	if (api_opt_num(o, "tin", &c->co.tin) < 0 || (n = api_opt_num(o, "tout", &c->co.tout)) < 0 ||
	    api_opt_num(o, "gradient", &c->co.gradient) < 0)
		return -1;
	c->co.have_tout = n;
	if ((s = api_opt(o, "solver"))) {
		if (!strcmp(s, "auto")) c->co.solve.method = SOLVE_AUTO;
		else if (!strcmp(s, "cholmod")) c->co.solve.method = SOLVE_CHOLMOD;
		else if (!strcmp(s, "cg")) c->co.solve.method = SOLVE_CG;
		else return gh_fail("solver: auto, cholmod or cg");
	}
	if ((n = api_opt_num(o, "tol", &c->co.solve.tol)) < 0)
		return -1;
	c->tol_given = n;
	if ((n = api_opt_num(o, "maxit", &v)) < 0)
		return -1;
	if (n) {
		if (!(v >= 1 && v == floor(v) && v < 1e18))
			return gh_fail("maxit: not an integer >= 1: '%s'", api_opt(o, "maxit"));
		c->co.solve.maxit = (long)v;
	}
	if ((s = api_opt(o, "ordering"))) {
		if (!strcmp(s, "amd")) c->co.solve.ordering = 0;
		else if (!strcmp(s, "metis")) c->co.solve.ordering = 1;
		else if (!strcmp(s, "auto")) c->co.solve.ordering = 2;
		else return gh_fail("ordering: amd, metis or auto");
	}
	if ((n = api_opt_num(o, "mem-limit", &c->co.solve.mem_limit)) < 0)
		return -1;
	if (n && !(c->co.solve.mem_limit > 0))
		return gh_fail("mem-limit: a positive number of bytes, not '%s'",
		    api_opt(o, "mem-limit"));
	if ((c->periodic = api_opt_periodic(o)) < -1)
		return -1;
	if (api_opt_flag(o, "walls"))
		c->periodic = 0;
	if ((n = api_opt_num(o, "area", &c->area)) < 0)
		return -1;
	if (n && !(c->area > 0))
		return gh_fail("area: a cross-section in m2 > 0, not '%s'", api_opt(o, "area"));
	if (c->area && (c->tensor || c->axes[0] + c->axes[1] + c->axes[2] != 1))
		return gh_fail("area goes with one axis (x, y or z): each axis has its own "
		    "cross-section");
	if (!(c->co.solve.tol > 0 && c->co.solve.tol < 1))
		return gh_fail("tol: a relative residual in (0, 1)");
	if (c->co.have_tout ? !(c->co.tout < c->co.tin) : !(c->co.gradient > 0))
		return gh_fail("need T_out < T_in (a positive gradient)");
	return 0;
}

/* the result table of gh-solve: one row an axis, its TSV's columns */
enum { S_AXIS, S_K, S_QIN, S_QOUT, S_NIN, S_NOUT, S_NREM, S_L, S_AREA, S_SOLVER,
	S_RES, S_SEC, S_ITER, S_STATUS, S_KBULK, S_NCOL };
static const struct { const char *name; int type; } solve_cols[S_NCOL] = {
	{ "axis", GH_I32 }, { "k_eff", GH_F64 }, { "q_in", GH_F64 },
	{ "q_out", GH_F64 }, { "n_inlet", GH_I64 }, { "n_outlet", GH_I64 },
	{ "n_removed", GH_I64 }, { "length", GH_F64 }, { "area", GH_F64 },
	{ "solver", GH_I32 }, { "residual", GH_F64 }, { "seconds", GH_F64 },
	{ "iterations", GH_I64 }, { "status", GH_I32 }, { "k_bulk", GH_F64 },
};

/* gh-solve's print_row: its guard, then the row */
static int
solve_row(gh_table *t, size_t row, int ax, const gh_axis_result *r, int method)
{
	if (gh_axis_finite(ax, r))
		return -1;
	((int32_t *)t->cols[S_AXIS].data)[row] = ax;
	((double *)t->cols[S_K].data)[row] = r->k;
	((double *)t->cols[S_QIN].data)[row] = r->qin;
	((double *)t->cols[S_QOUT].data)[row] = r->qout;
	((int64_t *)t->cols[S_NIN].data)[row] = (int64_t)r->nin;
	((int64_t *)t->cols[S_NOUT].data)[row] = (int64_t)r->nout;
	((int64_t *)t->cols[S_NREM].data)[row] = (int64_t)r->nremoved;
	((double *)t->cols[S_L].data)[row] = r->L;
	((double *)t->cols[S_AREA].data)[row] = r->area;
	((int32_t *)t->cols[S_SOLVER].data)[row] = method;
	((double *)t->cols[S_RES].data)[row] = r->residual;
	((double *)t->cols[S_SEC].data)[row] = r->seconds;
	((int64_t *)t->cols[S_ITER].data)[row] = r->iterations;
	((int32_t *)t->cols[S_STATUS].data)[row] = r->status;
	((double *)t->cols[S_KBULK].data)[row] = r->kbulk;
	return 0;
}

/* gh-solve's print_tensor: the table "tensor", one row */
static int
tensor_table(gh_frame *out, const gh_tensor_result *r, int method)
{
	static const char *const names[] = { "k_xx", "k_xy", "k_xz", "k_yy", "k_yz",
	    "k_zz", "k_1", "k_2", "k_3", "v1_x", "v1_y", "v1_z", "v2_x", "v2_y", "v2_z",
	    "v3_x", "v3_y", "v3_z", "anisotropy", "asymmetry", "residual", "seconds" };
	double val[22];
	gh_table *t;
	int64_t *nr;
	int32_t *so, *st;
	int k;

	if (gh_tensor_values(r, val))
		return -1;
	val[20] = r->residual;
	val[21] = r->seconds;
	if (!(t = gh_table_add(out, "tensor", 1)))
		return -1;
	for (k = 0; k < 22; k++) {
		double *d = gh_col_add(t, names[k], GH_F64);
		if (!d)
			return -1;
		*d = val[k];
	}
	if (!(nr = gh_col_add(t, "n_removed", GH_I64)) ||
	    !(so = gh_col_add(t, "solver", GH_I32)) || !(st = gh_col_add(t, "status", GH_I32)))
		return -1;
	*nr = (int64_t)r->nremoved;
	*so = method;
	*st = r->status;
	gh_meta_set(out, "tensor.method", r->method);
	return 0;
}

/* the stage's rows into the result frame, its warnings said (gh_warn) */
typedef struct {
	gh_frame *out;
	gh_table *rt;
	size_t row;
	const solve_ctx *c;
} solve_out;

static void
axis_warnings(const gh_solve_event *ev, const solve_ctx *c)
{
	const gh_axis_result *r = ev->res;
	int ax = ev->ax;

	if (r->status == AXIS_NO_PATH && ev->from_gradient)
		gh_warn("axis %c: no connected component spans the periodic cell: "
		    "k_eff = 0", 'x' + ax);
	else if (r->status == AXIS_NO_PATH)
		gh_warn("axis %c: no path from inlet to outlet (%zu inlet, %zu outlet "
		    "particles): k_eff = 0", 'x' + ax, r->nin, r->nout);
	else if (r->status == AXIS_MAXIT)
		gh_warn("axis %c: CG stopped at %ld iterations (maxit), residual %.3g "
		    "above tol %.3g: k_eff not converged", 'x' + ax, r->iterations,
		    r->residual, c->co.solve.tol);
}

static int
solved(void *arg, const gh_solve_event *ev)
{
	solve_out *o = arg;
	size_t k;

	switch (ev->what) {
	case GH_SOLVE_GRADIENT:
	case GH_SOLVE_TENSOR:
		if (ev->tr->nopath)
			gh_warn("no connected component spans the periodic cell along "
			    "some axes (mask %d): their k are 0", ev->tr->nopath);
		if (ev->tr->status == AXIS_MAXIT)
			gh_warn("the gradient solve: CG stopped at maxit, residual %.3g "
			    "above tol %.3g: not converged", ev->tr->residual,
			    o->c->co.solve.tol);
		return ev->what == GH_SOLVE_TENSOR ? tensor_table(o->out, ev->tr,
		    ev->method) : 0;
	case GH_SOLVE_AXIS:
		axis_warnings(ev, o->c);
		if (!o->rt) {
			if (!(o->rt = gh_table_add(o->out, "solve", (size_t)(o->c->axes[0] +
			    o->c->axes[1] + o->c->axes[2]))))
				return -1;
			for (k = 0; k < S_NCOL; k++)
				if (!gh_col_add(o->rt, solve_cols[k].name, solve_cols[k].type))
					return -1;
		}
		return solve_row(o->rt, o->row++, ev->ax, ev->res, ev->method);
	}
	return 0;
}

static int
solve(gh_frame *f, gh_frame *out, solve_ctx *c, gh_solve_state *st)
{
	solve_out o = { out, NULL, 0, c };
	solve_ctx so = *c;

	so.hook = solved;
	so.hook_ctx = &o;
	return gh_stage_solve(f, &so, st);
}

/* granheat_solve, with the warm start's state or without (NULL) */
static int
solve_call(const granheat_frame *in, const char *const *opts, gh_solve_state *st,
    granheat_frame **out)
{
	solve_ctx c;
	granheat_frame *g;
	gh_frame res;
	int rc;

	*out = NULL;
	api_begin("gh-solve");
	if (solve_options(opts, &c))
		return -1;
	if (st && c.tensor)
		return gh_fail("tensor solves unit gradients: a warm start does not apply");
	/* temps adds columns to a copy of the frame; without, solve only reads
	 * the frame (no copy) and the result is the table alone */
	if (!(g = c.temps ? api_copy_of(in, 1) : granheat_frame_new()))
		return -1;
	gh_frame_init(&res);
	rc = solve(c.temps ? &g->f : (gh_frame *)&in->f, &res, &c, st);
	if (!rc)
		rc = api_frame_copy(&g->f, &res, 1);
	gh_frame_free(&res);
	return api_finish(g, rc, out);
}

int
granheat_solve(const granheat_frame *in, const char *const *opts,
    granheat_frame **out)
{
	return solve_call(in, opts, NULL, out);
}

/* gh-solve --warm: the state a frame loop carries from solve to solve */
struct granheat_warm {
	gh_solve_state st;
};

granheat_warm *
granheat_warm_new(void)
{
	granheat_warm *w = ecalloc(1, sizeof *w);

	w->st.warm = 1;
	return w;
}

void
granheat_warm_free(granheat_warm *w)
{
	if (!w)
		return;
	gh_solve_state_free(&w->st);
	free(w);
}

int
granheat_solve_warm(const granheat_frame *in, const char *const *opts,
    granheat_warm *w, granheat_frame **out)
{
	return solve_call(in, opts, &w->st, out);
}
