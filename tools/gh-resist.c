/* gh-resist: the thermal resistance of every edge under a scene. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "scene_opts.h"

static const char usage[] = "[-v] [-s scene] [--set key=value] ...";

static gh_scene scene;
static int verbose;

static void
process(gh_frame *f, long frameno)
{
	gh_table *pt = gh_table_need(f, "particles"), *et = gh_table_need(f, "edges");
	double *r = gh_f64(pt, "r"), *d = gh_f64(et, "d"), *h = gh_f64(et, "h");
	int32_t *ei = gh_i32(et, "i"), *ej = gh_i32(et, "j");
	double *rpi, *rm, *rpj, *R, *rce, rmean = 0;
	size_t np = pt->nrows, ne = et->nrows, k, dropped = 0;
	unsigned char *keep;
	gh_physics p;
	char eff[128];

	for (k = 0; k < np; k++)
		rmean += r[k] / np;
	scene_resolve(&scene, rmean, &p);
	rce = gh_col_add(et, "rc_eff", GH_F64);
	rpi = gh_col_add(et, "R_pi", GH_F64);
	rm = gh_col_add(et, "R_m", GH_F64);
	rpj = gh_col_add(et, "R_pj", GH_F64);
	R = gh_col_add(et, "R", GH_F64);
	keep = emalloc(ne ? ne : 1);
	for (k = 0; k < ne; k++) {
		double ri, rj, rij;
		if (ei[k] < 0 || ej[k] < 0 || (size_t)ei[k] >= np || (size_t)ej[k] >= np ||
		    ei[k] == ej[k])
			eprintf("frame %ld: edge %zu: particle index out of range", frameno, k);
		ri = r[ei[k]];
		rj = r[ej[k]];
		rij = pair_rij(ri, rj);
		rce[k] = contact_radius(&p, d[k], h[k], ri, rj);
		rpi[k] = resist_particle(&p, ri, rij);
		rpj[k] = resist_particle(&p, rj, rij);
		rm[k] = resist_middle(&p, h[k], rce[k], rij);
		R[k] = rpi[k] + rm[k] + rpj[k];
		keep[k] = isfinite(R[k]) && R[k] > 0;
		dropped += !keep[k];
	}
	/* near-contacts across which the scene carries no heat (vacuum, no
	 * radiation) are not edges of the network */
	if (dropped)
		gh_table_keep_rows(et, keep);
	free(keep);
	scene_describe(&scene, &p, f);
	effects_string(p.effects, eff, sizeof eff);
	gh_meta_setf(f, "resist", "edges=%zu dropped=%zu", et->nrows, dropped);
	gh_history_add(f, "effects=%s", eff);
	if (verbose)
		fprintf(stderr, "%s: frame %ld: effects %s (k_f %.6g W/(m K); "
		    "rarefaction criterion %.3g, radiation criterion %.3g, tol %.3g); "
		    "%zu edges, %zu dropped\n", argv0, frameno, eff, p.kf,
		    p.rare_ratio, p.rad_ratio, scene.tol, et->nrows, dropped);
}

int
main(int argc, char **argv)
{
	int i;

	std_options(argc, argv, usage);
	scene_default(&scene);
	for (i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-v")) verbose = 1;
		else if (scene_option(&scene, argc, argv, &i)) continue;
		else usage_error("unknown option '%s'", argv[i]);
	}
	refuse_tty_stdout();
	gh_filter(process, 1, NULL);
	close_stdout();
	return 0;
}
