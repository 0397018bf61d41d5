/* A C program of the API (granheat(3)): every frame of the files through
 * neighbors, resist (the scene "key=value" arguments after "--"), solve and
 * directed along z, the fabric's stats and a transient between z's plates
 * to t = 0.05 s; prints "frame k_eff R anisotropy mean_T" (%.17g) per
 * frame, or the library's message and exit 1.  tests/t_api_c.sh. */
#include <stdio.h>
#include <string.h>

#include "granheat.h"

static int
col(const granheat_frame *f, const char *table, const char *name, int *t)
{
	int c;

	for (*t = 0; *t < granheat_table_count(f); (*t)++)
		if (!strcmp(granheat_table_name(f, *t), table))
			for (c = 0; c < granheat_col_count(f, *t); c++)
				if (!strcmp(granheat_col_name(f, *t, c), name))
					return c;
	return -1;
}

static double
value(const granheat_frame *f, const char *table, const char *name)
{
	int t, c = col(f, table, name, &t);

	return c < 0 ? -1 : ((const double *)granheat_col_data(f, t, c))[0];
}

int
main(int argc, char **argv)
{
	const char *files[64], *scene[64];
	const char *zopts[] = { "axes=z", NULL };
	const char *sopts[] = { "tables=fabric", NULL };
	const char *topts[] = { "axis=z", "tout=283", "times=0.05", NULL };
	int nf = 0, ns = 0, i, rc;
	long n = 0;
	granheat_reader *r;
	granheat_frame *f, *nb, *net, *k, *R, *st, *tr;

	for (i = 1; i < argc && strcmp(argv[i], "--") && nf < 63; i++)
		files[nf++] = argv[i];
	for (i++; i < argc && ns < 63; i++)
		scene[ns++] = argv[i];
	files[nf] = NULL;
	scene[ns] = NULL;
	if (!(r = granheat_open(files, NULL))) {
		fprintf(stderr, "api_driver: %s\n", granheat_error());
		return 1;
	}
	while ((rc = granheat_next(r, &f)) > 0) {
		nb = net = k = R = st = tr = NULL;
		if (granheat_neighbors(f, NULL, scene, &nb) ||
		    granheat_resist(nb, NULL, scene, &net) ||
		    granheat_solve(net, zopts, &k) || granheat_directed(net, zopts, &R) ||
		    granheat_stats(net, sopts, NULL, &st) ||
		    granheat_transient(net, topts, NULL, &tr)) {
			fprintf(stderr, "api_driver: frame %ld: %s\n", n, granheat_error());
			rc = -1;
		} else {
			printf("%ld %.17g %.17g %.17g %.17g\n", n++, value(k, "solve", "k_eff"),
			    value(R, "directed", "R"), value(st, "fabric", "anisotropy"),
			    value(tr, "transient", "mean_T"));
		}
		granheat_frame_free(tr);
		granheat_frame_free(st);
		granheat_frame_free(R);
		granheat_frame_free(k);
		granheat_frame_free(net);
		granheat_frame_free(nb);
		granheat_frame_free(f);
		if (rc < 0) {
			granheat_close(r);
			return 1;
		}
	}
	if (rc < 0)
		fprintf(stderr, "api_driver: %s\n", granheat_error());
	granheat_close(r);
	return rc < 0;
}
