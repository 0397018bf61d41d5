/* api_directed.c: the API's gh-directed: the table "directed", an axis
 * a row, and with paths the tables paths and path_nodes. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- gh-directed ------------------------------------------------------- */

enum { D_AXIS, D_R, D_NRES, D_NIN, D_NOUT, D_NUNR, D_HOPS, D_SEC, D_MODE, D_NCOL };
static const struct { const char *name; int type; } dir_cols[D_NCOL] = {
	{ "axis", GH_I32 }, { "R", GH_F64 }, { "n_resistors", GH_I64 },
	{ "n_inlet", GH_I64 }, { "n_outlet", GH_I64 }, { "n_unreached", GH_I64 },
	{ "mean_hops", GH_F64 }, { "seconds", GH_F64 }, { "mode", GH_I32 },
};

/* the row of an axis' result */
static void
dir_put(gh_table *t, size_t row, int ax, const gh_directed_result *res, int mode)
{
	((int32_t *)t->cols[D_AXIS].data)[row] = ax;
	((double *)t->cols[D_R].data)[row] = res->R;
	((int64_t *)t->cols[D_NRES].data)[row] = (int64_t)res->nres;
	((int64_t *)t->cols[D_NIN].data)[row] = (int64_t)res->nin;
	((int64_t *)t->cols[D_NOUT].data)[row] = (int64_t)res->nout;
	((int64_t *)t->cols[D_NUNR].data)[row] = (int64_t)res->nunreached;
	((double *)t->cols[D_HOPS].data)[row] = res->mean_hops;
	((double *)t->cols[D_SEC].data)[row] = res->seconds;
	((int32_t *)t->cols[D_MODE].data)[row] = mode;
}

/* the table "directed" as the stage fills it */
typedef struct {
	gh_table *t;
	size_t row;
	int mode;
} dir_out;

/* the stage's hook: the guard, then the row */
static int
dir_row(void *arg, const gh_directed_event *ev)
{
	dir_out *o = arg;

	if (gh_directed_check(ev->ax, ev->res))
		return -1;
	dir_put(o->t, o->row++, ev->ax, ev->res, o->mode);
	return 0;
}

static int
directed(gh_frame *f, gh_frame *out, gh_directed_opts *o)
{
	dir_out d = { NULL, 0, o->mode };
	int k;

	if (!(d.t = gh_table_add(out, "directed", (size_t)(o->axes[0] + o->axes[1] +
	    o->axes[2]))))
		return -1;
	for (k = 0; k < D_NCOL; k++)
		if (!gh_col_add(d.t, dir_cols[k].name, dir_cols[k].type))
			return -1;
	o->hook = dir_row;
	o->hook_ctx = &d;
	return gh_stage_directed(f, o);
}

int
granheat_directed(const granheat_frame *in, const char *const *opts,
    granheat_frame **out)
{
	static const char *const keys[] = { "axes", "mode", "boundary", "box", "paths",
	    NULL };
	gh_directed_opts o = { { 0, 0, 0 }, R_PAIRED, 0, GH_PLATES_DEFAULT, NULL, NULL, 0 };
	const char *s;
	granheat_frame *g;
	gh_frame res;
	int rc;

	*out = NULL;
	api_begin("gh-directed");
	if (api_opts_check("directed", opts, keys) || api_opt_axes(opts, o.axes) ||
	    api_opt_plates(opts, &o.plates))
		return -1;
	if ((s = api_opt(opts, "mode"))) {
		if (!strcmp(s, "paired")) o.mode = R_PAIRED;
		else if (!strcmp(s, "all")) o.mode = R_ALL;
		else return gh_fail("mode: paired or all");
	}
	o.paths = api_opt_flag(opts, "paths");
	/* as granheat_solve: a copy only for the tables paths adds */
	if (!(g = o.paths ? api_copy_of(in, 1) : granheat_frame_new()))
		return -1;
	gh_frame_init(&res);
	rc = directed(o.paths ? &g->f : (gh_frame *)&in->f, &res, &o);
	if (!rc)
		rc = api_frame_copy(&g->f, &res, 1);
	gh_frame_free(&res);
	return api_finish(g, rc, out);
}
