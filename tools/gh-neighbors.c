/* gh-neighbors: contacts and near-contacts of every frame, by cell list. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "[--cutoff C] [--contacts-only] [--periodic AXES|none] [-s scene] "
    "[--set key=value] ... [--progress] [FILE]";

enum { O_CUTOFF = 1, O_CONTACTS, O_PERIODIC, O_SCENE };
static const gh_option options[] = {
	{ "--cutoff", O_CUTOFF, "C" },
	{ "--contacts-only", O_CONTACTS, NULL },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "-s|--set", O_SCENE, "SCENE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_scene_args scene;    /* --cutoff is the last of them */
	int contacts_only;
	int periodic;           /* -1: from the dump */
} ctx;

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_table *et;
	gh_net N;
	size_t k;
	double lo[3], hi[3], cut;
	int per[3], a, pmask;
	gh_scene s;
	gh_physics phys;
	gh_pairs E;
	gh_nbinfo nb = { 0 };
	int32_t *ci, *cj;
	double *cd, *ch, *crc, *cn[3];
	uint8_t *kind;
	int had;

	view(f, frameno, 0, &N);
	had = gh_meta_get(f, "scene") != NULL;
	frame_physics(f, frameno, &c->scene, &s, &phys);
	cut = c->contacts_only || !scene_wants_near(&phys) ? 0 : s.cutoff;
	if (gh_meta_boundary(f, &pmask) < 0)
		eprintf("frame %ld: %s", frameno, gh_error());
	if (c->periodic >= 0)
		pmask = c->periodic;
	for (a = 0; a < 3; a++)
		per[a] = pmask >> a & 1;
	if (gh_search_box(f, per, N.np, N.xyz, lo, hi) ||
	    gh_neighbors(N.np, N.xyz, N.r, lo, hi, per, cut, &E))
		eprintf("frame %ld: %s", frameno, gh_error());

	et = add_table(f, GH_EDGES, E.n);
	ci = add_col(et, "i", GH_I32);
	cj = add_col(et, "j", GH_I32);
	cd = add_col(et, "d", GH_F64);
	ch = add_col(et, "h", GH_F64);
	crc = add_col(et, "rc", GH_F64);
	for (a = 0; a < 3; a++)
		cn[a] = add_col(et, gh_normal_col[a], GH_F64);
	kind = add_col(et, "kind", GH_U8);
	/* the particle columns: gh_table_add may have moved the tables */
	view(f, frameno, 0, &N);
	for (k = 0; k < E.n; k++) {
		const gh_pair *e = &E.e[k];
		ci[k] = e->i; cj[k] = e->j;
		cd[k] = e->d; ch[k] = e->h;
		crc[k] = contact_radius_geom(e->d, N.r[e->i], N.r[e->j]);
		for (a = 0; a < 3; a++)
			cn[a][k] = e->n[a];
		kind[k] = e->h < 0 ? 1 : 2;
		nb.contacts += e->h < 0;
	}
	if (E.skipped)
		weprintf("frame %ld: skipped %zu pairs of coincident or nested spheres",
		    frameno, E.skipped);
	nb.cutoff = cut;
	nb.periodic = per[0] | per[1] << 1 | per[2] << 2;
	nb.near = E.n - nb.contacts;
	nb.skipped = E.skipped;
	gh_meta_set_neighbors(f, &nb);
	/* the scene searched for travels on when it was given (or came) */
	if (had || c->scene.n)
		gh_meta_set_scene(f, &s, &phys);
	gh_history_add(f, "cutoff=%g%s", cut, c->contacts_only ? " contacts-only" : "");
	progress("frame %ld: %zu particles, %zu contacts, %zu near-contacts",
	    frameno, N.np, nb.contacts, nb.near);
	gh_pairs_free(&E);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c = { { 0 }, 0, -1 };
	const char *cutoff = NULL;
	gh_args a;
	int o;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_CUTOFF:
			if (opt_double(&a) < 0)
				usage_error("--cutoff must be >= 0");
			cutoff = a.arg;
			break;
		case O_CONTACTS: c.contacts_only = 1; break;
		case O_PERIODIC:
			if ((c.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (cutoff) {             /* --cutoff wins over any scene's cutoff */
		char kv[128];
		snprintf(kv, sizeof kv, "cutoff=%s", cutoff);
		if (scene_args_set(&c.scene, kv))
			usage_error("%s", gh_error());
	}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
