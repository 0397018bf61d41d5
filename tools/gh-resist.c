/* gh-resist: the thermal resistance of every edge under a scene. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] = "[-v] [-s scene] [--set key=value] ...";

enum { O_VERBOSE = 1, O_SCENE };
static const gh_option options[] = {
	{ "-v", O_VERBOSE, NULL },
	{ "-s|--set", O_SCENE, "SCENE" },
	{ NULL, 0, NULL }
};

typedef struct {
	gh_scene_args scene;
	int verbose;
} ctx;

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_table *et;
	gh_net N;
	double *rpi, *rm, *rpj, *R, *rce, rmean = 0;
	size_t k, dropped = 0;
	unsigned char *keep;
	gh_scene s;
	gh_physics p;
	char eff[128];

	view(f, frameno, NET_EDGES | NET_GEOM, &N);
	frame_scene(f, frameno, &c->scene, &s);
	for (k = 0; k < N.np; k++)
		rmean += N.r[k] / N.np;
	if (scene_resolve(&s, rmean, &p))
		eprintf("frame %ld: %s", frameno, gh_error());
	et = need_table(f, frameno, GH_EDGES);
	rce = add_col(et, "rc_eff", GH_F64);
	rpi = add_col(et, "R_pi", GH_F64);
	rm = add_col(et, "R_m", GH_F64);
	rpj = add_col(et, "R_pj", GH_F64);
	R = add_col(et, "R", GH_F64);
	keep = emalloc(N.ne ? N.ne : 1);
	for (k = 0; k < N.ne; k++) {
		double ri = N.r[N.i[k]], rj = N.r[N.j[k]], rij = pair_rij(ri, rj);
		rce[k] = contact_radius(&p, N.d[k], N.h[k], ri, rj);
		rpi[k] = resist_particle(&p, ri, rij);
		rpj[k] = resist_particle(&p, rj, rij);
		rm[k] = resist_middle(&p, N.h[k], rce[k], rij);
		R[k] = rpi[k] + rm[k] + rpj[k];
		keep[k] = isfinite(R[k]) && R[k] > 0;
		dropped += !keep[k];
	}
	/* near-contacts across which the scene carries no heat (vacuum, no
	 * radiation) are not edges of the network */
	if (dropped)
		gh_table_keep_rows(et, keep);
	free(keep);
	gh_meta_set_scene(f, &s, &p);
	gh_meta_set_effects(f, &s, &p);
	effects_string(p.effects, eff, sizeof eff);
	gh_meta_setf(f, "resist", "edges=%zu dropped=%zu", et->nrows, dropped);
	gh_history_add(f, "effects=%s", eff);
	if (c->verbose)
		fprintf(stderr, "%s: frame %ld: effects %s (k_f %.6g W/(m K); "
		    "rarefaction criterion %.3g, radiation criterion %.3g, tol %.3g); "
		    "%zu edges, %zu dropped\n", argv0, frameno, eff, p.kf,
		    p.rare_ratio, p.rad_ratio, s.tol, et->nrows, dropped);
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
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
