/* gh-neighbors: contacts and near-contacts of every frame, by cell list
 * (lib/stage_neighbors.c). */
#include <stdio.h>

#include "tool.h"

static const char usage[] =
    "[--cutoff C] [--contacts-only] [--periodic AXES|none] [-s scene] "
    "[--set key=value] ... [--keep COLS | --drop COLS] [--progress] [FILE]";

enum { O_CUTOFF = 1, O_CONTACTS, O_PERIODIC, O_SCENE };
static const gh_option options[] = {
	{ "--cutoff", O_CUTOFF, "C" },
	{ "--contacts-only", O_CONTACTS, NULL },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "-s|--set", O_SCENE, "SCENE" },
	OPT_COLUMNS_ENTRIES,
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
	gh_neighbors_opts o = { c->contacts_only, c->periodic, c->scene.n > 0 };
	gh_net N;
	gh_scene s;
	gh_physics phys;
	gh_nbinfo nb;

	view(f, frameno, 0, &N);        /* the particles, before the scene */
	frame_physics(f, frameno, &c->scene, &s, &phys);
	if (gh_stage_neighbors(f, &s, &phys, &o, &nb))
		eprintf("frame %ld: %s", frameno, tool_error());
	progress("frame %ld: %zu particles, %zu contacts, %zu near-contacts",
	    frameno, N.np, nb.contacts, nb.near);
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
			if (!(opt_double(&a) >= 0 && opt_double(&a) <= GH_MAX_CUTOFF))
				usage_error("--cutoff must be in [0, %d] (r_ij)", GH_MAX_CUTOFF);
			cutoff = a.arg;
			break;
		case O_CONTACTS: c.contacts_only = 1; break;
		case O_PERIODIC:
			if ((c.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_KEEP: case OPT_DROP: opt_columns(&a); break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (cutoff) {             /* --cutoff wins over any scene's cutoff */
		char kv[128];
		snprintf(kv, sizeof kv, "cutoff=%s", cutoff);
		if (scene_args_set(&c.scene, kv))
			usage_error("%s", tool_error());
	}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
