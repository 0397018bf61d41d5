/* gh-resist: the thermal resistance of every edge under a scene
 * (lib/stage_resist.c). */
#include <stdio.h>

#include "tool.h"

static const char usage[] = "[-v] [-s scene] [--set key=value] ...\n"
    "       [--keep COLS | --drop COLS] [FILE]";

enum { O_VERBOSE = 1, O_SCENE };
static const gh_option options[] = {
	{ "-v", O_VERBOSE, NULL },
	{ "-s|--set", O_SCENE, "SCENE" },
	OPT_COLUMNS_ENTRIES,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_scene_args scene;
	int verbose;
} ctx;

static int
process(gh_frame *f, long frameno, void *arg)
{
	static unsigned once;
	ctx *c = arg;
	gh_net N;
	gh_scene s;
	gh_physics p;
	gh_resist_info r;
	char eff[128];

	view(f, frameno, NET_EDGES | NET_GEOM, &N);   /* before the scene */
	frame_physics(f, frameno, &c->scene, &s, &p);
	if (gh_stage_resist(f, &s, &p, &once, &r))
		eprintf("frame %ld: %s", frameno, tool_error());
	if (!c->verbose)
		return 0;
	effects_string(p.effects, eff, sizeof eff);
	if (p.network == NETWORK_PAPER)
		fprintf(stderr, "%s: frame %ld: effects %s (k_f %.6g W/(m K); "
		    "rarefaction criterion %.3g, radiation criterion %.3g, tol %.3g); "
		    "%zu edges, %zu dropped\n", argv0, frameno, eff, p.kf,
		    p.rare_ratio, p.rad_ratio, s.tol, r.edges, r.dropped);
	else
		fprintf(stderr, "%s: frame %ld: network %s: contacts only, h = 4 k_i "
		    "k_j / (k_i + k_j) sqrt(A), no R_p, no gas; %zu edges, %zu "
		    "near-contacts dropped\n", argv0, frameno, network_name(p.network),
		    r.edges, r.dropped);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c = { { 0 }, 0 };
	gh_args a;
	int o;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_VERBOSE: c.verbose = 1; break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_KEEP: case OPT_DROP: opt_columns(&a); break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
