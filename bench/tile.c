/* tile: mirror-tile one frame's particles n1 x n2 x n3 times about the
 * faces of a box, so that faces meet faces, to make large realistic
 * packings from a real DEM sample.  Give the sample's wall box: particles
 * that pressed into a wall then press into their mirror images, as into
 * the wall (the tight box would leave them only touching).  Reads the
 * stream, writes the stream (particles only). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

int
main(int argc, char **argv)
{
	gh_reader rd;
	gh_frame f, g;
	gh_table *pt, *qt;
	double *x[3], *r, *y[3], *s, lo[3], hi[3];
	int64_t *id;
	int32_t *type;
	long n[3];
	size_t np, k, m = 0;
	int a, i, j, l;
	gh_plates pl = { 0 };
	double box[6];

	setprogname(argv[0]);
	if (argc != 4 && argc != 5)
		usage_error("usage: tile NX NY NZ [xlo,xhi,ylo,yhi,zlo,zhi] < stream > stream");
	for (a = 0; a < 3; a++)
		if (!parse_long(argv[a + 1], &n[a]) || n[a] < 1)
			usage_error("count: not an integer >= 1: '%s'", argv[a + 1]);
	gh_reader_open(&rd, stdin, "<stdin>");
	if ((a = gh_frame_read(&rd, &f)) <= 0)
		eprintf("%s", a < 0 ? gh_error() : "no frame");
	pt = need_table(&f, 0, GH_PARTICLES);
	np = pt->nrows;
	for (a = 0; a < 3; a++)
		x[a] = need_col(gh_f64(pt, gh_xyz_col[a]), 0);
	r = need_col(gh_f64(pt, "r"), 0);
	/* the tight box of the spheres, or the walls' box given */
	if (argc == 5) {
		gh_args box_arg = { 0 };
		box_arg.name = "--box";
		box_arg.arg = argv[4];
		opt_plates(&box_arg, &pl);
	}
	sample_box(&pl, np, x, r, box);
	for (a = 0; a < 3; a++) {
		lo[a] = box[2 * a];
		hi[a] = box[2 * a + 1];
	}
	gh_frame_init(&g);
	gh_meta_set(&g, "timestep", gh_meta_get(&f, "timestep") ? gh_meta_get(&f, "timestep") : "0");
	gh_meta_set(&g, "boundary", "ff ff ff");
	gh_meta_setf(&g, "source", "tile %ld %ld %ld of %s", n[0], n[1], n[2],
	    gh_meta_get(&f, "source") ? gh_meta_get(&f, "source") : "?");
	qt = gh_table_add(&g, "particles", np * n[0] * n[1] * n[2]);
	id = gh_col_add(qt, "id", GH_I64);
	type = gh_col_add(qt, "type", GH_I32);
	y[0] = gh_col_add(qt, "x", GH_F64);
	y[1] = gh_col_add(qt, "y", GH_F64);
	y[2] = gh_col_add(qt, "z", GH_F64);
	s = gh_col_add(qt, "r", GH_F64);
	for (i = 0; i < n[0]; i++)
	for (j = 0; j < n[1]; j++)
	for (l = 0; l < n[2]; l++) {
		long c[3] = { i, j, l };
		for (k = 0; k < np; k++, m++) {
			for (a = 0; a < 3; a++) {
				double L = hi[a] - lo[a], u = x[a][k] - lo[a];
				y[a][m] = lo[a] + c[a] * L + (c[a] % 2 ? L - u : u);
			}
			s[m] = r[k];
			id[m] = (int64_t)m + 1;
			type[m] = 1;
		}
	}
	if (gh_frame_write(stdout, &g))
		eprintf("%s", gh_error());
	gh_frame_free(&f);
	gh_frame_free(&g);
	close_stdout();
	return 0;
}
