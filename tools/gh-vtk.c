/* gh-vtk: the stream as VTK PolyData files for ParaView, one per frame, and
 * a .pvd series that plays a whole stress path as an animation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] = "[-o PREFIX] [file]";

enum { O_OUT = 1 };
static const gh_option options[] = {
	{ "-o", O_OUT, "PREFIX" },
	{ NULL, 0, NULL }
};

static void
put_array(FILE *fp, const gh_col *c, size_t n)
{
	const char *vt = c->type == GH_F64 ? "Float64" : c->type == GH_F32 ? "Float32" :
	    c->type == GH_I64 ? "Int64" : c->type == GH_I32 ? "Int32" : "UInt8";
	size_t i;

	fprintf(fp, "        <DataArray type=\"%s\" Name=\"%s\" format=\"ascii\">\n", vt, c->name);
	for (i = 0; i < n; i++) {
		double v = gh_col_value(c, i);
		if (c->type == GH_F64 || c->type == GH_F32)
			fprintf(fp, "%s%.17g", i % 6 ? " " : "          ", isfinite(v) ? v : 0.0);
		else
			fprintf(fp, "%s%.0f", i % 6 ? " " : "          ", v);
		if (i % 6 == 5 || i + 1 == n)
			fputc('\n', fp);
	}
	fprintf(fp, "        </DataArray>\n");
}

/* every column of a table but the ones that make the geometry */
static void
put_data(FILE *fp, gh_table *t, const char *const *skip)
{
	int c, k, hit;

	for (c = 0; c < t->ncols; c++) {
		for (k = 0, hit = 0; skip[k]; k++)
			hit |= !strcmp(t->cols[c].name, skip[k]);
		if (!hit)
			put_array(fp, &t->cols[c], t->nrows);
	}
}

static void
write_vtp(const char *path, gh_frame *f, long frameno)
{
	static const char *pskip[] = { "x", "y", "z", NULL };
	static const char *eskip[] = { "i", "j", NULL };
	gh_table *pt, *et = gh_table_get(f, GH_EDGES);
	gh_net N;
	size_t np, ne, k;
	double *x, *y, *z;
	int32_t *ei, *ej;
	FILE *fp;

	view(f, frameno, et ? NET_EDGES : 0, &N);
	pt = need_table(f, frameno, GH_PARTICLES);
	np = N.np; ne = N.ne;
	x = N.xyz[0]; y = N.xyz[1]; z = N.xyz[2];
	ei = N.i; ej = N.j;
	if (!(fp = fopen(path, "w")))
		eprintf("%s: cannot open:", path);
	fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
	    "byte_order=\"LittleEndian\">\n  <PolyData>\n    <Piece NumberOfPoints=\"%zu\" "
	    "NumberOfVerts=\"%zu\" NumberOfLines=\"%zu\" NumberOfStrips=\"0\" "
	    "NumberOfPolys=\"0\">\n", np, np, ne);
	fprintf(fp, "      <PointData Scalars=\"r\">\n");
	put_data(fp, pt, pskip);
	fprintf(fp, "      </PointData>\n      <CellData>\n");
	/* cells: the verts first (one per particle, no data of their own),
	 * then the lines; cell data runs over both, verts padded with 0 */
	if (et) {
		int c, kk, hit;
		for (c = 0; c < et->ncols; c++) {
			gh_col col = et->cols[c], pad;
			for (kk = 0, hit = 0; eskip[kk]; kk++)
				hit |= !strcmp(col.name, eskip[kk]);
			if (hit)
				continue;
			pad.name = col.name;
			pad.type = GH_F64;
			pad.data = ecalloc(np + ne, sizeof(double));
			for (k = 0; k < ne; k++)
				((double *)pad.data)[np + k] = gh_col_value(&col, k);
			put_array(fp, &pad, np + ne);
			free(pad.data);
		}
	}
	fprintf(fp, "      </CellData>\n      <Points>\n        <DataArray type=\"Float64\" "
	    "NumberOfComponents=\"3\" format=\"ascii\">\n");
	for (k = 0; k < np; k++)
		fprintf(fp, "          %.17g %.17g %.17g\n", x[k], y[k], z[k]);
	fprintf(fp, "        </DataArray>\n      </Points>\n      <Verts>\n"
	    "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
	for (k = 0; k < np; k++)
		fprintf(fp, "          %zu\n", k);
	fprintf(fp, "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
	    "format=\"ascii\">\n");
	for (k = 0; k < np; k++)
		fprintf(fp, "          %zu\n", k + 1);
	fprintf(fp, "        </DataArray>\n      </Verts>\n      <Lines>\n"
	    "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
	for (k = 0; k < ne; k++)
		fprintf(fp, "          %d %d\n", ei[k], ej[k]);
	fprintf(fp, "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
	    "format=\"ascii\">\n");
	for (k = 0; k < ne; k++)
		fprintf(fp, "          %zu\n", 2 * k + 2);
	fprintf(fp, "        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n"
	    "</VTKFile>\n");
	if (ferror(fp) | fclose(fp))
		eprintf("%s: write error:", path);
}

int
main(int argc, char **argv)
{
	const char *prefix = "frame", *in = NULL, *base;
	char path[4096], pvd[4096], tmp[4200];
	gh_reader rd;
	gh_frame f;
	FILE *fp, *series;
	gh_args a;
	int o, rc;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_OUT: prefix = a.arg; break;
		default:
			if (in)
				usage_error("one input at most");
			in = a.arg;
		}
	fp = in && strcmp(in, "-") ? fopen(in, "rb") : stdin;
	if (!fp)
		eprintf("%s: cannot open:", in);
	gh_reader_open(&rd, fp, fp == stdin ? "<stdin>" : in);
	snprintf(pvd, sizeof pvd, "%s.pvd", prefix);
	snprintf(tmp, sizeof tmp, "%s.pvd.tmp", prefix);
	if (!(series = fopen(tmp, "w")))     /* renamed into place when complete */
		eprintf("%s: cannot open:", tmp);
	base = strrchr(prefix, '/') ? strrchr(prefix, '/') + 1 : prefix;
	fprintf(series, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
	    "  <Collection>\n");
	while ((rc = gh_frame_read(&rd, &f)) > 0) {
		long n = rd.frameno - 1;
		snprintf(path, sizeof path, "%s_%04ld.vtp", prefix, n);
		write_vtp(path, &f, n);
		fprintf(series, "    <DataSet timestep=\"%s\" part=\"0\" file=\"%s_%04ld.vtp\"/>\n",
		    timestep(&f), base, n);
		printf("%s\n", path);
		gh_frame_free(&f);
	}
	if (rc < 0)
		eprintf("%s", gh_error());
	fprintf(series, "  </Collection>\n</VTKFile>\n");
	if (ferror(series) | fclose(series))
		eprintf("%s: write error:", tmp);
	if (rename(tmp, pvd))
		eprintf("%s: cannot rename:", pvd);
	printf("%s\n", pvd);
	close_stdout();
	return 0;
}
