/* api_transient.c: the API's gh-transient (granheat_transient): the
 * frame at the last output time with T and held, the table "transient"
 * (gh-transient's TSV, a row an output time) and, with fields=1, the
 * table "fields" (T at every output time, a column each). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

static const char *const tr_keys[] = { "times", "t0", "hold", "scheme", "dt", "tol",
	"solver", "cg-tol", "axis", "boundary", "box", "tin", "tout", "gradient",
	"fields", NULL };

/* the rows of the table "transient" */
enum { R_TIME, R_MEAN, R_MEANF, R_HEAT, R_Q, R_STEPS, R_REJ, R_FACT, R_SEC, R_NCOL };
static const char *const tr_cols[R_NCOL] = { "time", "mean_T", "mean_T_free",
	"heat", "q_held", "steps", "rejected", "factorisations", "seconds" };

typedef struct {
	gh_transient_stage st;
	double *times;
	gh_hold *holds;
	gh_scene_args sa;
	int fields;
	gh_frame res;           /* the tables transient and fields */
} tr_call;

/* a number option that must be positive (or, kelvin, a temperature in
 * (0, 1e9] K): 0 absent, 1, -1 */
static int
tr_num(const char *const *o, const char *key, double *v, int kelvin)
{
	int n = api_opt_num(o, key, v);

	if (n > 0 && !(*v > 0 && (!kelvin || *v <= 1e9)))
		return gh_fail(kelvin ? "%s: temperature %g K is outside (0, 1e9] K" :
		    "%s must be positive, not %g", key, *v);
	return n;
}

/* the holds: every hold= entry, in order */
static int
tr_holds(const char *const *o, tr_call *c)
{
	for (; o && *o; o++) {
		gh_hold h;
		if (strncmp(*o, "hold=", 5))
			continue;
		if (gh_parse_hold(*o + 5, &h))
			return -1;
		if (!isnan(h.T) && !(h.T > 0 && h.T <= 1e9))
			return gh_fail("hold %s: temperature %g K is outside (0, 1e9] K",
			    h.text, h.T);
		c->holds = ereallocarray(c->holds, c->st.nholds + 1, sizeof *c->holds);
		c->holds[c->st.nholds++] = h;
	}
	c->st.holds = c->holds;
	return 0;
}

/* scheme= and solver= by name */
static int
tr_names(const char *const *o, gh_transient_opts *op)
{
	const char *s;

	if ((s = api_opt(o, "scheme"))) {
		if (!strcmp(s, "bdf2")) op->scheme = TR_BDF2;
		else if (!strcmp(s, "cn")) op->scheme = TR_CN;
		else if (!strcmp(s, "be")) op->scheme = TR_BE;
		else return gh_fail("scheme: bdf2, cn or be");
	}
	if ((s = api_opt(o, "solver"))) {
		if (!strcmp(s, "auto")) op->solve.method = SOLVE_AUTO;
		else if (!strcmp(s, "cholmod")) op->solve.method = SOLVE_CHOLMOD;
		else if (!strcmp(s, "cg")) op->solve.method = SOLVE_CG;
		else return gh_fail("solver: auto, cholmod or cg");
	}
	return 0;
}

/* the initial field: t0=T or t0=column:NAME; the plates' axis=x|y|z */
static int
tr_start(const char *const *o, gh_transient_stage *st)
{
	const char *s = api_opt(o, "t0");

	if (s && !strncmp(s, "column:", 7)) {
		if (!s[7])
			return gh_fail("t0 column:NAME: a column name after 'column:'");
		st->t0col = s + 7;
	} else if ((st->have_t0 = tr_num(o, "t0", &st->t0, 1)) < 0) {
		return -1;
	}
	if ((s = api_opt(o, "axis"))) {
		if (strlen(s) != 1 || axis_parse(*s) < 0)
			return gh_fail("axis: x, y or z, not '%s'", s);
		st->axis = axis_parse(*s);
	}
	return 0;
}

/* gh-transient's options and their conflicts */
static int
tr_options(const char *const *o, tr_call *c)
{
	gh_transient_stage *st = &c->st;
	int dt, cgtol, plate_opt;

	st->axis = -1;
	st->plates = (gh_plates)GH_PLATES_DEFAULT;
	st->tin = 293;
	st->gradient = 400;
	st->op.scheme = TR_BDF2;
	st->op.solve.method = SOLVE_AUTO;
	st->op.solve.tol = 1e-10;
	if (api_opts_check("transient", o, tr_keys) || tr_holds(o, c) ||
	    tr_names(o, &st->op) || tr_start(o, st) || api_opt_plates(o, &st->plates))
		return -1;
	if (!api_opt(o, "times"))
		return gh_fail("times=LIST is required");
	if (gh_parse_times(api_opt(o, "times"), &c->times, &st->nt))
		return -1;
	st->times = c->times;
	if ((dt = tr_num(o, "dt", &st->op.dt, 0)) < 0 ||
	    (st->have_tol = tr_num(o, "tol", &st->op.tol, 0)) < 0 ||
	    (cgtol = tr_num(o, "cg-tol", &st->op.solve.tol, 0)) < 0 ||
	    tr_num(o, "tin", &st->tin, 1) < 0 ||
	    (st->have_tout = tr_num(o, "tout", &st->tout, 1)) < 0 ||
	    api_opt_num(o, "gradient", &st->gradient) < 0)
		return -1;
	plate_opt = api_opt(o, "tin") || api_opt(o, "tout") || api_opt(o, "gradient") ||
	    api_opt(o, "boundary") || api_opt(o, "box");
	if (!st->nholds && st->axis < 0 && !st->t0col)
		return gh_fail("hold some particles: hold=, or the plates of axis= (or "
		    "start from a field, t0=column:NAME)");
	if (st->nholds && (st->axis >= 0 || plate_opt))
		return gh_fail("hold= and the plates (axis=, tin, tout, gradient, "
		    "boundary, box) exclude each other");
	if ((st->have_tout && api_opt(o, "gradient")) || (dt && st->have_tol))
		return gh_fail("tout and gradient, dt and tol exclude each other");
	if (cgtol && st->op.solve.method == SOLVE_CHOLMOD)
		return gh_fail("cg-tol is CG's: solver=cholmod is direct");
	if (st->op.scheme != TR_BDF2 && !dt)
		return gh_fail("scheme %s needs dt", st->op.scheme == TR_CN ? "cn" : "be");
	if (st->axis >= 0 && (st->have_tout ? !(st->tout < st->tin) : !(st->gradient > 0)))
		return gh_fail("need T_out < T_in (a positive gradient)");
	c->fields = api_opt_flag(o, "fields");
	return 0;
}

/* an output time's row into the table transient, its T into fields */
static int
tr_emit(void *arg, gh_frame *f, const gh_transient_event *ev)
{
	tr_call *c = arg;
	gh_table *t = &c->res.tables[0];
	const gh_transient_stats *st = ev->st;
	double v[R_NCOL] = { ev->t, ev->mean_T, ev->mean_T_free, ev->heat, ev->q_held,
	    (double)st->steps, (double)st->rejected, (double)st->factorisations,
	    now_seconds() - c->st.start };
	int k;

	(void)f;
	for (k = 0; k < R_NCOL; k++)
		if (t->cols[k].type == GH_I64)
			((int64_t *)t->cols[k].data)[ev->k] = (int64_t)v[k];
		else
			((double *)t->cols[k].data)[ev->k] = v[k];
	if (c->fields)
		memcpy(c->res.tables[1].cols[ev->k].data, ev->T, ev->np * sizeof *ev->T);
	return 0;
}

/* the result tables, made before the run */
static int
tr_tables(tr_call *c, const gh_frame *f)
{
	gh_table *t;
	size_t k;

	if (!(t = gh_table_add(&c->res, "transient", c->st.nt)))
		return -1;
	for (k = 0; k < R_NCOL; k++)
		if (!gh_col_add(t, tr_cols[k], k >= R_STEPS && k < R_SEC ? GH_I64 : GH_F64))
			return -1;
	if (!c->fields)
		return 0;
	t = gh_table_get((gh_frame *)f, GH_PARTICLES);
	if (!t)
		return gh_fail("no particles table");
	if (!(t = gh_table_add(&c->res, "fields", t->nrows)))
		return -1;
	for (k = 0; k < c->st.nt; k++) {
		char name[32];
		snprintf(name, sizeof name, "T_%zu", k);
		if (!gh_col_add(t, name, GH_F64))
			return -1;
	}
	return 0;
}

int
granheat_transient(const granheat_frame *in, const char *const *opts,
    const char *const *scene, granheat_frame **out)
{
	tr_call c;
	gh_transient_stats st;
	granheat_frame *g = NULL;
	int rc = -1, k;

	*out = NULL;
	api_begin("gh-transient");
	memset(&c, 0, sizeof c);
	gh_frame_init(&c.res);
	if (tr_options(opts, &c) || api_scene_args(scene, &c.sa))
		goto done;
	for (k = 0; scene && scene[k]; k++)
		if (*scene[k] != '@' && !gh_transient_key(scene[k])) {
			gh_fail("scene %.*s: the transient takes the conductances from the "
			    "edges' R (give it to neighbors and resist); here only "
			    "solid.rho, solid.cp and their per-type keys apply",
			    (int)strcspn(scene[k], "="), scene[k]);
			goto done;
		}
	c.st.scene = &c.sa;
	c.st.emit = tr_emit;
	c.st.ctx = &c;
	if (tr_tables(&c, &in->f) || !(g = api_copy_of(in, 1)))
		goto done;
	rc = gh_stage_transient(&g->f, &c.st, &st);
	if (!rc)
		rc = api_frame_copy(&g->f, &c.res, 1);
	rc = api_finish(g, rc, out);
done:
	gh_frame_free(&c.res);
	gh_transient_stage_free(&c.st);
	scene_args_free(&c.sa);
	free(c.times);
	free(c.holds);
	return rc;
}
