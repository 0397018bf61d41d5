/* gh-resist: the thermal resistance of every edge under a scene. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] = "[-v] [-s scene] [--set key=value] ... [FILE]";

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
	double *rpi, *rm, *rpj, *R, *rce;
	size_t k, dropped = 0;
	unsigned char *keep;
	int32_t *type;
	gh_scene s;
	gh_physics p;
	char eff[128];

	view(f, frameno, NET_EDGES | NET_GEOM, &N);
	frame_physics(f, frameno, &c->scene, &s, &p);
	if (!(type = particle_types(need_table(f, frameno, GH_PARTICLES))))
		eprintf("frame %ld: %s", frameno, gh_error());
	check_types(&p, type, N.np, gh_col_get(need_table(f, frameno, GH_PARTICLES),
	    "type") != NULL, frameno, "k");
	et = need_table(f, frameno, GH_EDGES);
	rce = add_col(et, "rc_eff", GH_F64);
	rpi = add_col(et, "R_pi", GH_F64);
	rm = add_col(et, "R_m", GH_F64);
	rpj = add_col(et, "R_pj", GH_F64);
	R = add_col(et, "R", GH_F64);
	keep = emalloc(N.ne ? N.ne : 1);
	for (k = 0; k < N.ne; k++) {
		int32_t i = N.i[k], j = N.j[k];
		gh_edge_r e;
		keep[k] = (unsigned char)edge_resistance(&p, particle_k(&p, type[i]),
		    particle_k(&p, type[j]), N.r[i], N.r[j], N.d[k], N.h[k], &e);
		if (!keep[k]) {
			/* a near-contact the scene carries nothing across
			 * (vacuum, no radiation; network=liggghts): not an
			 * edge of the network */
			dropped++;
			rce[k] = rpi[k] = rm[k] = rpj[k] = R[k] = 0;
			continue;
		}
		if (!(isfinite(e.R) && e.R > 0))
			eprintf("frame %ld: edge %zu (particles %ld and %ld, gap %.17g m): "
			    "R = %g K/W (R_p %g + R_m %g + R_p %g) is not a finite positive "
			    "resistance", frameno, k, (long)i, (long)j, N.h[k], e.R, e.Rpi,
			    e.Rm, e.Rpj);
		rce[k] = e.rc;
		rpi[k] = e.Rpi;
		rm[k] = e.Rm;
		rpj[k] = e.Rpj;
		R[k] = e.R;
	}
	if (dropped)
		gh_table_keep_rows(et, keep);
	free(keep);
	free(type);
	gh_net_free(&N);
	gh_meta_set_scene(f, &s, &p);
	gh_meta_set_effects(f, &s, &p);
	effects_string(p.effects, eff, sizeof eff);
	if (p.network == NETWORK_PAPER)
		gh_meta_setf(f, "resist", "edges=%zu dropped=%zu", et->nrows, dropped);
	else
		gh_meta_setf(f, "resist", "edges=%zu dropped=%zu network=%s (contacts only: "
		    "near-contacts dropped)", et->nrows, dropped, network_name(p.network));
	gh_history_add(f, "effects=%s", eff);
	if (c->verbose) {
		if (p.network == NETWORK_PAPER)
			fprintf(stderr, "%s: frame %ld: effects %s (k_f %.6g W/(m K); "
			    "rarefaction criterion %.3g, radiation criterion %.3g, tol %.3g); "
			    "%zu edges, %zu dropped\n", argv0, frameno, eff, p.kf,
			    p.rare_ratio, p.rad_ratio, s.tol, et->nrows, dropped);
		else
			fprintf(stderr, "%s: frame %ld: network %s: contacts only, h = 4 k_i "
			    "k_j / (k_i + k_j) sqrt(A), no R_p, no gas; %zu edges, %zu "
			    "near-contacts dropped\n", argv0, frameno, network_name(p.network),
			    et->nrows, dropped);
	}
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
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
