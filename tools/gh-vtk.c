/* gh-vtk: the stream as VTK PolyData files for ParaView, one per frame, and
 * a .pvd series that plays a whole stress path as an animation.
 * ASCII (%.17g) by default; -b: binary, appended raw and zlib-compressed
 * (VTK's own format for large files, header_type UInt64). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "tool.h"

static const char usage[] = "[-b] [-o PREFIX] [--progress] [file]";

enum { O_OUT = 1, O_BINARY };
static const gh_option options[] = {
	{ "-o", O_OUT, "PREFIX" },
	{ "-b|--binary", O_BINARY, NULL },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

#define BLOCK 32768             /* uncompressed bytes per zlib block (VTK's) */

typedef struct {
	FILE *fp;
	const char *path;
	int binary;
	unsigned char *app;     /* the appended data, as written after '_' */
	size_t napp, capp;
} vtp;

/* XML attribute text: the five special characters as entities, control
 * characters (not allowed in XML 1.0) as '?' */
static void
put_xml(FILE *fp, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': fputs("&amp;", fp); break;
		case '<': fputs("&lt;", fp); break;
		case '>': fputs("&gt;", fp); break;
		case '"': fputs("&quot;", fp); break;
		case '\'': fputs("&apos;", fp); break;
		default:
			fputc((unsigned char)*s < 0x20 ? '?' : *s, fp);
		}
}

static const char *
vtk_type(int type)
{
	return type == GH_F64 ? "Float64" : type == GH_F32 ? "Float32" :
	    type == GH_I64 ? "Int64" : type == GH_I32 ? "Int32" : "UInt8";
}

static void
app_grow(vtp *w, size_t more)
{
	if (w->capp - w->napp >= more)
		return;
	while (w->capp - w->napp < more)
		w->capp = w->capp ? 2 * w->capp : 1 << 16;
	w->app = ereallocarray(w->app, w->capp, 1);
}

static void
app_word(vtp *w, size_t at, uint64_t v)
{
	int k;

	for (k = 0; k < 8; k++)          /* LittleEndian, as the file says */
		w->app[at + k] = (unsigned char)(v >> (8 * k));
}

/* n bytes appended as VTK's compressed block: nb, bs, last, the nb sizes,
 * then the deflated blocks; returns the block's offset */
static size_t
app_block(vtp *w, const unsigned char *b, size_t n)
{
	size_t off = w->napp, nb = (n + BLOCK - 1) / BLOCK, k, hdr;

	hdr = 8 * (3 + nb);
	app_grow(w, hdr);
	app_word(w, off, nb);
	app_word(w, off + 8, BLOCK);
	app_word(w, off + 16, n % BLOCK);
	w->napp += hdr;
	for (k = 0; k < nb; k++) {
		size_t len = k + 1 < nb || !(n % BLOCK) ? BLOCK : n % BLOCK;
		uLongf clen = compressBound((uLong)len);
		int rc;
		app_grow(w, clen);
		rc = compress2(w->app + w->napp, &clen, b + k * BLOCK, (uLong)len,
		    Z_BEST_SPEED);
		if (rc != Z_OK)
			eprintf("%s: zlib: %s", w->path, rc == Z_MEM_ERROR ?
			    "out of memory" : "compress failed");
		app_word(w, off + 24 + 8 * k, clen);
		w->napp += clen;
	}
	return off;
}

static int
little_endian(void)
{
	const uint16_t one = 1;

	return *(const unsigned char *)&one == 1;
}

/* the value v of a type as its bytes in the file (little-endian) */
static void
encode(unsigned char *b, int type, double v)
{
	union { double d; float f; int64_t l; int32_t i; uint64_t u; uint32_t w; } x;
	size_t k, sz = gh_type_size(type);
	uint64_t bits;

	switch (type) {
	case GH_F64: x.d = v; bits = x.u; break;
	case GH_F32: x.f = (float)v; bits = x.w; break;
	case GH_I64: x.l = (int64_t)v; bits = x.u; break;
	case GH_I32: x.i = (int32_t)v; bits = x.w; break;
	default: bits = (uint8_t)v;
	}
	for (k = 0; k < sz; k++)
		b[k] = (unsigned char)(bits >> (8 * k));
}

/* One DataArray of n values (ncomp a tuple) of a stream type; value(k) the
 * k-th value, a non-finite one written as 0.  ASCII: perline values a line.
 * name NULL: no Name attribute (the Points). */
typedef double getter(const void *ctx, size_t k);

static void
put_array(vtp *w, const char *name, int type, int ncomp, size_t n, getter *value,
    const void *ctx, int perline)
{
	FILE *fp = w->fp;
	int isf = type == GH_F64 || type == GH_F32;
	size_t i;

	fprintf(fp, "        <DataArray type=\"%s\"", vtk_type(type));
	if (name) {
		fputs(" Name=\"", fp);
		put_xml(fp, name);
		fputc('"', fp);
	}
	if (ncomp > 1)
		fprintf(fp, " NumberOfComponents=\"%d\"", ncomp);
	if (w->binary) {
		size_t sz = gh_type_size(type);
		unsigned char *b = emalloc(n > 0 ? n * sz : 1);
		for (i = 0; i < n; i++) {
			double v = value(ctx, i);
			encode(b + i * sz, type, isfinite(v) ? v : 0.0);
		}
		fprintf(fp, " format=\"appended\" offset=\"%zu\"/>\n", app_block(w, b, n * sz));
		free(b);
		return;
	}
	fprintf(fp, " format=\"ascii\">\n");
	for (i = 0; i < n; i++) {
		double v = value(ctx, i);
		if (isf)
			fprintf(fp, "%s%.17g", i % perline ? " " : "          ", isfinite(v) ? v : 0.0);
		else
			fprintf(fp, "%s%.0f", i % perline ? " " : "          ", v);
		if (i % perline == (size_t)perline - 1 || i + 1 == n)
			fputc('\n', fp);
	}
	fprintf(fp, "        </DataArray>\n");
}

/* the getters */
static double
col_value(const void *ctx, size_t k)
{
	return gh_col_value(ctx, k);
}

typedef struct { const gh_col *c; size_t np; } padded;

static double
padded_value(const void *ctx, size_t k)       /* verts 0, then the edges */
{
	const padded *p = ctx;

	return k < p->np ? 0.0 : gh_col_value(p->c, k - p->np);
}

static double
point_value(const void *ctx, size_t k)
{
	const gh_net *N = ctx;

	return N->xyz[k % 3][k / 3];
}

static double
index_value(const void *ctx, size_t k)        /* k + *ctx */
{
	return (double)(k + *(const size_t *)ctx);
}

static double
line_value(const void *ctx, size_t k)
{
	const gh_net *N = ctx;

	return k % 2 ? N->j[k / 2] : N->i[k / 2];
}

static double
twice_value(const void *ctx, size_t k)
{
	(void)ctx;
	return (double)(2 * k + 2);
}

static int
skipped(const char *name, const char *const *skip)
{
	for (; *skip; skip++)
		if (!strcmp(name, *skip))
			return 1;
	return 0;
}

static void
write_vtp(const char *path, gh_frame *f, long frameno, int binary, double time)
{
	static const char *pskip[] = { "x", "y", "z", NULL };
	static const char *eskip[] = { "i", "j", NULL };
	gh_table *pt, *et = gh_table_get(f, GH_EDGES);
	const char *ts = gh_meta_get(f, "timestep");
	size_t zero = 0, one = 1;
	gh_net N;
	vtp w;
	int c;

	view(f, frameno, et ? NET_EDGES : 0, &N);
	pt = need_table(f, frameno, GH_PARTICLES);
	memset(&w, 0, sizeof w);
	w.path = path;
	w.binary = binary;
	if (!(w.fp = fopen(path, "w")))
		eprintf("%s: cannot open:", path);
	fprintf(w.fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"%s\" "
	    "byte_order=\"%s\"%s>\n  <PolyData>\n", binary ? "1.0" : "0.1",
	    little_endian() ? "LittleEndian" : "BigEndian",
	    binary ? " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"" : "");
	if (binary) {
		/* the app words are little-endian; so must the data be */
		if (!little_endian())
			eprintf("-b: big-endian hosts not supported (use ASCII)");
	}
	/* the frame's time and timestep as field data (gh-read takes TIMESTEP back) */
	if (ts || !isnan(time)) {
		double step = ts ? atof(ts) : 0;
		fprintf(w.fp, "    <FieldData>\n");
		if (ts)
			fprintf(w.fp, "      <DataArray type=\"Int64\" Name=\"TIMESTEP\" "
			    "NumberOfTuples=\"1\" format=\"ascii\">%.0f</DataArray>\n", step);
		if (!isnan(time))
			fprintf(w.fp, "      <DataArray type=\"Float64\" Name=\"TimeValue\" "
			    "NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n", time);
		fprintf(w.fp, "    </FieldData>\n");
	}
	fprintf(w.fp, "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" "
	    "NumberOfLines=\"%zu\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
	    N.np, N.np, N.ne);
	fprintf(w.fp, "      <PointData Scalars=\"r\">\n");
	for (c = 0; c < pt->ncols; c++)
		if (!skipped(pt->cols[c].name, pskip))
			put_array(&w, pt->cols[c].name, pt->cols[c].type, 1, pt->nrows,
			    col_value, &pt->cols[c], 6);
	fprintf(w.fp, "      </PointData>\n      <CellData>\n");
	/* cells: the verts first (one per particle, no data of their own),
	 * then the lines; cell data runs over both, verts padded with 0 */
	for (c = 0; et && c < et->ncols; c++) {
		padded p;
		if (skipped(et->cols[c].name, eskip))
			continue;
		p.c = &et->cols[c];
		p.np = N.np;
		put_array(&w, p.c->name, GH_F64, 1, N.np + N.ne, padded_value, &p, 6);
	}
	fprintf(w.fp, "      </CellData>\n      <Points>\n");
	put_array(&w, NULL, GH_F64, 3, 3 * N.np, point_value, &N, 3);
	fprintf(w.fp, "      </Points>\n      <Verts>\n");
	put_array(&w, "connectivity", GH_I64, 1, N.np, index_value, &zero, 1);
	put_array(&w, "offsets", GH_I64, 1, N.np, index_value, &one, 1);
	fprintf(w.fp, "      </Verts>\n      <Lines>\n");
	put_array(&w, "connectivity", GH_I64, 1, 2 * N.ne, line_value, &N, 2);
	put_array(&w, "offsets", GH_I64, 1, N.ne, twice_value, NULL, 1);
	fprintf(w.fp, "      </Lines>\n    </Piece>\n  </PolyData>\n");
	if (binary) {
		fprintf(w.fp, "  <AppendedData encoding=\"raw\">\n   _");
		fwrite(w.app, 1, w.napp, w.fp);
		fprintf(w.fp, "\n  </AppendedData>\n");
	}
	fprintf(w.fp, "</VTKFile>\n");
	if (ferror(w.fp) | fclose(w.fp))
		eprintf("%s: write error:", path);
	free(w.app);
	gh_net_free(&N);
}

/* the frame's "time" metadata (gh-transient's), NaN when absent */
static double
frame_time(const gh_frame *f, long frameno)
{
	const char *s = gh_meta_get(f, "time");
	double t;

	if (!s)
		return NAN;
	if (!parse_double(s, &t))
		eprintf("frame %ld: metadata time '%.40s' is not a number", frameno, s);
	return t;
}

int
main(int argc, char **argv)
{
	const char *prefix = "frame", *in = NULL, *base;
	char path[4096], pvd[4096], tmp[4200], last[64] = "", now[64];
	int binary = 0, warned = 0;
	gh_reader rd;
	gh_frame f;
	FILE *fp, *series;
	gh_args a;
	int o, rc;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_OUT: prefix = a.arg; break;
		case O_BINARY: binary = 1; break;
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
		double t = frame_time(&f, n);
		snprintf(path, sizeof path, "%s_%04ld.vtp", prefix, n);
		write_vtp(path, &f, n, binary, t);
		/* ParaView's time: the frame's time when the stream has one
		 * (gh-transient), else the DEM timestep */
		if (isnan(t))
			snprintf(now, sizeof now, "%s", timestep(&f));
		else
			snprintf(now, sizeof now, "%.17g", t);
		if (!warned && n > 0 && !strcmp(now, last)) {
			weprintf("warning: frames %ld and %ld have the same %s %s: ParaView "
			    "shows them as one time step", n - 1, n, isnan(t) ? "timestep" :
			    "time", now);
			warned = 1;
		}
		snprintf(last, sizeof last, "%s", now);
		fprintf(series, "    <DataSet timestep=\"%s\" part=\"0\" file=\"", now);
		put_xml(series, base);
		fprintf(series, "_%04ld.vtp\"/>\n", n);
		printf("%s\n", path);
		gh_frame_free(&f);
		progress("%ld frame%s written", n + 1, n ? "s" : "");
	}
	if (rc < 0)
		eprintf("%s", tool_error());
	fprintf(series, "  </Collection>\n</VTKFile>\n");
	if (ferror(series) | fclose(series))
		eprintf("%s: write error:", tmp);
	if (rename(tmp, pvd))
		eprintf("%s: cannot rename:", pvd);
	printf("%s\n", pvd);
	progress_done("%ld frame%s written", rd.frameno, rd.frameno == 1 ? "" : "s");
	close_stdout();
	return 0;
}
