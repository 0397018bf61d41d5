/* api_net.c: the API's network stages, gh-neighbors and gh-resist, on a
 * copy of the frame (granheat_neighbors, granheat_resist). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- gh-neighbors ------------------------------------------------------- */

static const char *const nb_keys[] = { "cutoff", "contacts-only", "periodic", NULL };

static int
neighbors(gh_frame *f, const gh_scene_args *sa, int contacts_only, int periodic)
{
	gh_neighbors_opts o = { contacts_only, periodic, sa->n > 0 };
	gh_scene s;
	gh_physics phys;
	gh_nbinfo nb;

	if (api_frame_physics(f, sa, &s, &phys))
		return -1;
	return gh_stage_neighbors(f, &s, &phys, &o, &nb);
}

int
granheat_neighbors(const granheat_frame *in, const char *const *opts,
    const char *const *scene, granheat_frame **out)
{
	gh_scene_args sa;
	const char *cutoff;
	granheat_frame *g;
	double v;
	int rc, periodic;

	*out = NULL;
	api_begin("gh-neighbors");
	if (api_opts_check("neighbors", opts, nb_keys) || api_scene_args(scene, &sa))
		return -1;
	rc = -1;
	if ((periodic = api_opt_periodic(opts)) < -1)
		goto done;
	if ((cutoff = api_opt(opts, "cutoff"))) {  /* wins over any scene's cutoff */
		char kv[128];
		if (api_opt_num(opts, "cutoff", &v) < 0)
			goto done;
		if (v < 0) {
			gh_fail("cutoff must be >= 0");
			goto done;
		}
		snprintf(kv, sizeof kv, "cutoff=%s", cutoff);
		if (scene_args_set(&sa, kv))
			goto done;
	}
	if (!(g = api_copy_of(in, 1)))
		goto done;
	rc = api_finish(g, neighbors(&g->f, &sa, api_opt_flag(opts, "contacts-only"), periodic),
	    out);
done:
	scene_args_free(&sa);
	return rc;
}

/* ---- gh-resist ------------------------------------------------------------ */
static int
resist(gh_frame *f, const gh_scene_args *sa)
{
	unsigned once = 0;
	gh_scene s;
	gh_physics p;
	gh_resist_info r;

	if (api_frame_physics(f, sa, &s, &p))
		return -1;
	return gh_stage_resist(f, &s, &p, &once, &r);
}

int
granheat_resist(const granheat_frame *in, const char *const *opts,
    const char *const *scene, granheat_frame **out)
{
	static const char *const keys[] = { NULL };
	gh_scene_args sa;
	granheat_frame *g;
	int rc = -1;

	*out = NULL;
	api_begin("gh-resist");
	if (api_opts_check("resist", opts, keys) || api_scene_args(scene, &sa))
		return -1;
	if ((g = api_copy_of(in, 1)))
		rc = api_finish(g, resist(&g->f, &sa), out);
	scene_args_free(&sa);
	return rc;
}
