/* LIGGGHTS/LAMMPS VTK particle files into a granheat frame: a small,
 * strict parser for what `dump custom/vtk` writes, not a VTK library.
 *
 * Legacy (.vtk): ASCII or BINARY (big-endian), DATASET POLYDATA or
 * UNSTRUCTURED_GRID: POINTS, VERTICES/CELLS in the 5.1 form (OFFSETS +
 * CONNECTIVITY) or the older "n size" form, CELL_TYPES, POINT_DATA with
 * FIELD arrays, SCALARS, VECTORS, NORMALS, TENSORS; METADATA blocks skipped.
 * XML (.vtp PolyData, .vtu UnstructuredGrid): DataArrays in format ascii,
 * binary (base64, zlib-compressed or not, header_type UInt32 or UInt64) and
 * appended (raw or base64), either byte order.
 * RECTILINEAR_GRID / RectilinearGrid: the LIGGGHTS bounding-box companion.
 *
 * Errors: every failure jumps back to the entry point with a message
 * "FILE: what is wrong"; the temporary memory is on one list freed there,
 * and the frame is built only once all of the file has been checked. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vtk.h"

#define MAX_ARRAYS 256
#define ZLIB_MAX_RATIO 1040     /* deflate cannot beat about 1032:1 */

/* ---- parser state, errors, memory ------------------------------------- */
typedef union mblk { union mblk *next; max_align_t align; } mblk;

typedef struct {
	char *name;             /* the array's name */
	int ncomp;
	size_t ntup;
	int isint;
	double *d;
	int64_t *i;
} arr;

typedef struct {
	const char *file;       /* for messages */
	const unsigned char *b; /* the whole file */
	size_t n, pos;
	jmp_buf jb;
	char *msg;
	size_t msglen;
	mblk *mem;
	/* results */
	int isbox;              /* a bounding-box file */
	double box[6];
	int have_box;
	size_t np;
	int have_points;
	double *xyz;            /* np * 3 */
	int single;
	arr a[MAX_ARRAYS];
	int na;
	int have_step;
	long long step;
} P;

static _Noreturn void
fail(P *p, const char *fmt, ...)
{
	char m[400];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(m, sizeof m, fmt, ap);
	va_end(ap);
	snprintf(p->msg, p->msglen, "%s: %s", p->file, m);
	longjmp(p->jb, 1);
}

static void *
palloc(P *p, size_t n)
{
	mblk *b;

	if (n > SIZE_MAX - sizeof *b || !(b = malloc(sizeof *b + n)))
		fail(p, "out of memory");
	b->next = p->mem;
	p->mem = b;
	return b + 1;
}

static void *
palloc_n(P *p, size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		fail(p, "count %zu too large", n);
	return palloc(p, n && size ? n * size : 1);
}

static char *
pstrdup(P *p, const char *s, size_t n)
{
	char *d = palloc(p, n + 1);

	memcpy(d, s, n);
	d[n] = 0;
	return d;
}

static void
pfree_all(P *p)
{
	mblk *b, *nx;

	for (b = p->mem; b; b = nx) {
		nx = b->next;
		free(b);
	}
	p->mem = NULL;
}

/* ---- value types ------------------------------------------------------ */
enum { T_INT, T_UINT, T_FLOAT };
typedef struct { const char *legacy, *xml; int size, kind; } vtype;
static const vtype vtypes[] = {
	{ "char", "Int8", 1, T_INT }, { "unsigned_char", "UInt8", 1, T_UINT },
	{ "short", "Int16", 2, T_INT }, { "unsigned_short", "UInt16", 2, T_UINT },
	{ "int", "Int32", 4, T_INT }, { "unsigned_int", "UInt32", 4, T_UINT },
	{ "long", NULL, 8, T_INT }, { "unsigned_long", NULL, 8, T_UINT },
	{ "vtktypeint64", "Int64", 8, T_INT }, { "vtktypeuint64", "UInt64", 8, T_UINT },
	{ "vtkIdType", NULL, 8, T_INT },
	{ "float", "Float32", 4, T_FLOAT }, { "double", "Float64", 8, T_FLOAT },
};

static const vtype *
type_legacy(P *p, const char *s)
{
	size_t k;

	for (k = 0; k < sizeof vtypes / sizeof *vtypes; k++)
		if (!strcmp(s, vtypes[k].legacy))
			return &vtypes[k];
	fail(p, "unknown data type '%.40s'", s);
}

static const vtype *
type_xml(P *p, const char *s, const char *name)
{
	size_t k;

	for (k = 0; k < sizeof vtypes / sizeof *vtypes; k++)
		if (vtypes[k].xml && !strcmp(s, vtypes[k].xml))
			return &vtypes[k];
	fail(p, "array '%.60s': unknown type '%.40s'", name, s);
}

/* one value of type t from bytes, big- or little-endian, into d or i */
static void
convert(P *p, const vtype *t, const unsigned char *src, int big, size_t count,
    double *d, int64_t *iv, const char *name)
{
	size_t k;
	int b;

	for (k = 0; k < count; k++, src += t->size) {
		uint64_t u = 0;
		for (b = 0; b < t->size; b++)
			u |= (uint64_t)src[big ? b : t->size - 1 - b] <<
			    (8 * (t->size - 1 - b));
		if (t->kind == T_FLOAT) {
			double v;
			if (t->size == 4) {
				uint32_t u32 = (uint32_t)u;
				float f;
				memcpy(&f, &u32, 4);
				v = f;
			} else
				memcpy(&v, &u, 8);
			if (!isfinite(v))
				fail(p, "array '%.60s': value %zu is not a finite number",
				    name, k);
			d[k] = v;
		} else if (t->kind == T_UINT) {
			if (u > INT64_MAX)
				fail(p, "array '%.60s': value %zu out of range", name, k);
			iv[k] = (int64_t)u;
		} else {
			int shift = 64 - 8 * t->size;
			/* sign-extend without implementation-defined shifts */
			if (shift && (u >> (8 * t->size - 1)) & 1)
				u |= ~(uint64_t)0 << (8 * t->size);
			memcpy(&iv[k], &u, 8);
		}
	}
}

/* a decimal token as the value of type t */
static void
parse_token(P *p, const vtype *t, const char *s, size_t k, double *d,
    int64_t *iv, const char *name)
{
	char *end;

	errno = 0;
	if (t->kind == T_FLOAT) {
		double v = strtod(s, &end);
		if (end == s || *end || !isfinite(v))
			fail(p, "array '%.60s': value %zu is not a finite number: "
			    "'%.30s'", name, k, s);
		d[k] = v;
	} else {
		long long v = strtoll(s, &end, 10);
		if (end == s || *end || errno)
			fail(p, "array '%.60s': value %zu is not an integer: '%.30s'",
			    name, k, s);
		if (t->kind == T_UINT && v < 0)
			fail(p, "array '%.60s': value %zu is negative", name, k);
		iv[k] = v;
	}
}

static arr *
new_array(P *p, const char *name, int ncomp, size_t ntup, const vtype *t)
{
	arr *a;

	if (p->na >= MAX_ARRAYS)
		fail(p, "more than %d arrays", MAX_ARRAYS);
	a = &p->a[p->na++];
	a->name = pstrdup(p, name, strlen(name));
	a->ncomp = ncomp;
	a->ntup = ntup;
	a->isint = t->kind != T_FLOAT;
	if (ncomp < 1 || (ntup && (size_t)ncomp > SIZE_MAX / 16 / ntup))
		fail(p, "array '%.60s': bad size %d x %zu", name, ncomp, ntup);
	if (a->isint)
		a->i = palloc_n(p, ntup * ncomp, sizeof *a->i);
	else
		a->d = palloc_n(p, ntup * ncomp, sizeof *a->d);
	return a;
}

/* ======================================================================
 * Legacy format
 * ====================================================================== */
static int
is_ws(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* next white-space separated token into out; 0 at the end of the file */
static int
ltok(P *p, char *out, size_t cap)
{
	size_t k = 0;

	while (p->pos < p->n && is_ws(p->b[p->pos]))
		p->pos++;
	if (p->pos >= p->n)
		return 0;
	while (p->pos < p->n && !is_ws(p->b[p->pos])) {
		if (!p->b[p->pos])
			fail(p, "NUL byte in text at byte %zu", p->pos);
		if (k + 1 >= cap)
			fail(p, "token too long at byte %zu", p->pos);
		out[k++] = (char)p->b[p->pos++];
	}
	out[k] = 0;
	return 1;
}

static void
ltok_need(P *p, char *out, size_t cap, const char *what)
{
	if (!ltok(p, out, cap))
		fail(p, "truncated: end of file where %s was expected", what);
}

static size_t
lcount(P *p, const char *what)
{
	char t[64], *end;
	unsigned long long v;

	ltok_need(p, t, sizeof t, what);
	errno = 0;
	v = strtoull(t, &end, 10);
	if (end == t || *end || errno || t[0] == '-' || v > SIZE_MAX / 64)
		fail(p, "%s: not a count: '%.30s'", what, t);
	return (size_t)v;
}

/* binary data starts after the end of the line that announces it */
static void
lline_end(P *p)
{
	while (p->pos < p->n && (p->b[p->pos] == ' ' || p->b[p->pos] == '\t' ||
	    p->b[p->pos] == '\r'))
		p->pos++;
	if (p->pos >= p->n)
		fail(p, "truncated: binary data missing");
	if (p->b[p->pos] != '\n')
		fail(p, "unexpected text '%c' after a section header at byte %zu",
		    isprint(p->b[p->pos]) ? p->b[p->pos] : '?', p->pos);
	p->pos++;
}

/* can count values of type t still be in the file?  Checked before any
 * allocation, so that a hostile count cannot allocate terabytes */
static void
lroom(P *p, int binary, const vtype *t, size_t count, const char *name)
{
	size_t left = p->n - p->pos;

	if (binary ? count > left / t->size : count > left / 2 + 1)
		fail(p, "truncated: array '%.60s' has %zu values, the file is "
		    "shorter", name, count);
}

/* count values of type t (ASCII tokens or big-endian binary) into d or iv */
static void
lvalues(P *p, int binary, const vtype *t, size_t count, double *d,
    int64_t *iv, const char *name)
{
	size_t k;
	char tok[128];

	if (binary) {
		lline_end(p);
		if (count > (p->n - p->pos) / t->size)
			fail(p, "truncated: array '%.60s' needs %zu bytes, %zu left",
			    name, count * t->size, p->n - p->pos);
		convert(p, t, p->b + p->pos, 1, count, d, iv, name);
		p->pos += count * t->size;
		return;
	}
	if (count > (p->n - p->pos) / 2 + 1)
		fail(p, "truncated: array '%.60s' has %zu values, the file is "
		    "shorter", name, count);
	for (k = 0; k < count; k++) {
		if (!ltok(p, tok, sizeof tok))
			fail(p, "truncated: array '%.60s' ends after %zu of %zu "
			    "values", name, k, count);
		parse_token(p, t, tok, k, d, iv, name);
	}
}

/* values we only skip over (cells): integers, checked */
static int64_t *
lints(P *p, int binary, const vtype *t, size_t count, const char *name)
{
	int64_t *iv;
	double *d = NULL;

	if (t->kind == T_FLOAT)
		fail(p, "%s: integer type expected, got floating point", name);
	lroom(p, binary, t, count, name);
	iv = palloc_n(p, count, sizeof *iv);
	lvalues(p, binary, t, count, d, iv, name);
	return iv;
}

static int
lpeek(P *p, const char *word)
{
	size_t q = p->pos, n = strlen(word);

	while (q < p->n && is_ws(p->b[q]))
		q++;
	return p->n - q >= n && !memcmp(p->b + q, word, n) &&
	    (q + n == p->n || is_ws(p->b[q + n]));
}

/* VERTICES / LINES / POLYGONS / TRIANGLE_STRIPS / CELLS m size */
static void
lcells(P *p, int binary, const char *kw)
{
	size_t m = lcount(p, kw), size = lcount(p, kw), k, save = p->pos;
	char t[64];
	int64_t *v;
	int form51;

	if (binary) {
		lline_end(p);
		form51 = p->n - p->pos >= 7 && !memcmp(p->b + p->pos, "OFFSETS", 7);
		p->pos = save;
	} else
		form51 = lpeek(p, "OFFSETS");
	if (form51) {
		/* 5.1: m offsets (cells + 1), then size connectivity entries */
		int64_t *off;
		ltok(p, t, sizeof t);
		ltok_need(p, t, sizeof t, "the OFFSETS type");
		off = lints(p, binary, type_legacy(p, t), m, "OFFSETS");
		ltok_need(p, t, sizeof t, "CONNECTIVITY");
		if (strcmp(t, "CONNECTIVITY"))
			fail(p, "%s: expected CONNECTIVITY, got '%.30s'", kw, t);
		ltok_need(p, t, sizeof t, "the CONNECTIVITY type");
		v = lints(p, binary, type_legacy(p, t), size, "CONNECTIVITY");
		if (m < 1 || off[0] != 0 || off[m - 1] != (int64_t)size)
			fail(p, "%s %zu %zu: offsets do not match the connectivity",
			    kw, m, size);
		for (k = 1; k < m; k++)
			if (off[k] < off[k - 1])
				fail(p, "%s: offsets decrease", kw);
	} else {
		/* the older form: m cells, size integers in all (n i1 .. in) */
		size_t c = 0, q = 0;
		v = lints(p, binary, type_legacy(p, "int"), size, kw);
		while (q < size) {
			if (v[q] < 0 || (uint64_t)v[q] >= size - q)
				fail(p, "%s %zu %zu: cell %zu runs past the list", kw,
				    m, size, c);
			q += (size_t)v[q] + 1;
			c++;
		}
		if (c != m)
			fail(p, "%s %zu %zu: the list holds %zu cells", kw, m, size, c);
	}
	for (k = 0; k < size; k++)
		if (v[k] < 0)
			fail(p, "%s: negative point index", kw);
}

/* an attribute array of the POINT_DATA (or CELL_DATA: keep = 0) */
static void
lattr(P *p, int binary, const char *name, int ncomp, size_t ntup,
    const char *type, int keep)
{
	const vtype *t = type_legacy(p, type);
	arr *a;

	if (ntup && (size_t)ncomp > SIZE_MAX / 16 / ntup)
		fail(p, "array '%.60s': bad size %d x %zu", name, ncomp, ntup);
	lroom(p, binary, t, ntup * (size_t)ncomp, name);
	if (!keep) {
		size_t cnt = ntup * (size_t)ncomp;
		double *d = t->kind == T_FLOAT ? palloc_n(p, cnt, 8) : NULL;
		int64_t *iv = t->kind != T_FLOAT ? palloc_n(p, cnt, 8) : NULL;
		lvalues(p, binary, t, cnt, d, iv, name);
		return;
	}
	a = new_array(p, name, ncomp, ntup, t);
	lvalues(p, binary, t, ntup * (size_t)ncomp, a->d, a->i, name);
}

/* METADATA: lines up to an empty one */
static void
lmetadata(P *p)
{
	while (p->pos < p->n && p->b[p->pos] != '\n')
		p->pos++;
	while (p->pos < p->n) {
		size_t q = p->pos + 1;
		while (q < p->n && (p->b[q] == '\r' || p->b[q] == ' ' || p->b[q] == '\t'))
			q++;
		if (q >= p->n || p->b[q] == '\n') {
			p->pos = q;
			return;
		}
		p->pos = q;
		while (p->pos < p->n && p->b[p->pos] != '\n')
			p->pos++;
	}
}

/* FIELD name k: k arrays "name ncomp ntuples type" (dataset level: TIME,
 * CYCLE; attribute level: per-point arrays) */
static void
lfield(P *p, int binary, int where, size_t n)
{
	char name[256], t[64];
	size_t k, nar, nc;

	ltok_need(p, name, sizeof name, "the FIELD name");
	nar = lcount(p, "FIELD array count");
	for (k = 0; k < nar; k++) {
		int ncomp;
		size_t ntup;
		if (lpeek(p, "METADATA")) {
			/* VTK 9 writes one after an array: component names, ranges */
			ltok(p, name, sizeof name);
			lmetadata(p);
			k--;
			continue;
		}
		ltok_need(p, name, sizeof name, "a FIELD array name");
		if (!strcmp(name, "NULL_ARRAY"))
			continue;
		nc = lcount(p, "FIELD array components");
		if (nc < 1 || nc > 1024)
			fail(p, "array '%.60s': %zu components", name, nc);
		ncomp = (int)nc;
		ntup = lcount(p, "FIELD array tuples");
		ltok_need(p, t, sizeof t, "a FIELD array type");
		if (where == 1 && ntup != n)
			fail(p, "array '%.60s' has %zu tuples for %zu points", name,
			    ntup, n);
		if (where == 0) {
			/* dataset level: the step in CYCLE, time values ignored */
			int before = p->na;
			lattr(p, binary, name, ncomp, ntup, t, 1);
			if ((!strcmp(name, "CYCLE") || !strcmp(name, "TIMESTEP")) &&
			    ncomp * ntup == 1) {
				arr *a = &p->a[before];
				p->step = a->isint ? a->i[0] : (long long)a->d[0];
				p->have_step = 1;
			}
			p->na = before;
		} else
			lattr(p, binary, name, ncomp, ntup, t, where == 1);
	}
}

/* a header line of the first three: its text without the line end */
static char *
lline(P *p, char *buf, size_t cap, const char *what)
{
	size_t k = 0;

	if (p->pos >= p->n)
		fail(p, "truncated: no %s line", what);
	while (p->pos < p->n && p->b[p->pos] != '\n') {
		if (k + 1 < cap)
			buf[k++] = (char)p->b[p->pos];
		p->pos++;
	}
	if (p->pos < p->n)
		p->pos++;
	while (k && (buf[k - 1] == '\r' || buf[k - 1] == ' '))
		k--;
	buf[k] = 0;
	return buf;
}

static void
parse_legacy(P *p)
{
	char line[300], kw[64], t[64], name[256];
	int binary, where = 0;  /* 0 dataset, 1 point data, 2 cell data */
	size_t npd = 0, ncd = 0, nbox = 0;
	int polydata;

	lline(p, line, sizeof line, "header");
	if (strncmp(line, "# vtk DataFile Version", 22))
		fail(p, "not a legacy VTK file (no '# vtk DataFile Version' line)");
	lline(p, line, sizeof line, "title");
	lline(p, line, sizeof line, "ASCII/BINARY");
	if (!strcmp(line, "ASCII"))
		binary = 0;
	else if (!strcmp(line, "BINARY"))
		binary = 1;
	else
		fail(p, "third line must be ASCII or BINARY, got '%.30s'", line);
	ltok_need(p, kw, sizeof kw, "DATASET");
	if (strcmp(kw, "DATASET"))
		fail(p, "expected DATASET, got '%.30s'", kw);
	ltok_need(p, t, sizeof t, "the dataset type");
	if (!strcmp(t, "RECTILINEAR_GRID"))
		p->isbox = 1;
	else if (strcmp(t, "POLYDATA") && strcmp(t, "UNSTRUCTURED_GRID"))
		fail(p, "DATASET %.30s: not particles (POLYDATA or "
		    "UNSTRUCTURED_GRID expected)", t);
	polydata = !strcmp(t, "POLYDATA");
	while (ltok(p, kw, sizeof kw)) {
		if (!strcmp(kw, "FIELD")) {
			lfield(p, binary, where, where == 1 ? npd : ncd);
		} else if (!strcmp(kw, "POINTS")) {
			const vtype *ty;
			if (p->have_points)
				fail(p, "POINTS given twice");
			p->np = lcount(p, "POINTS count");
			ltok_need(p, t, sizeof t, "the POINTS type");
			ty = type_legacy(p, t);
			if (ty->kind != T_FLOAT)
				fail(p, "POINTS must be float or double, got %s", t);
			p->single = ty->size == 4;
			lroom(p, binary, ty, 3 * p->np, "POINTS");
			p->xyz = palloc_n(p, p->np, 3 * sizeof *p->xyz);
			lvalues(p, binary, ty, 3 * p->np, p->xyz, NULL, "POINTS");
			p->have_points = 1;
		} else if (!strcmp(kw, "VERTICES") || !strcmp(kw, "LINES") ||
		    !strcmp(kw, "POLYGONS") || !strcmp(kw, "TRIANGLE_STRIPS")) {
			if (!polydata)
				fail(p, "%s in a dataset that is not POLYDATA", kw);
			lcells(p, binary, kw);
		} else if (!strcmp(kw, "CELLS")) {
			if (polydata || p->isbox)
				fail(p, "CELLS in a dataset that is not UNSTRUCTURED_GRID");
			lcells(p, binary, kw);
		} else if (!strcmp(kw, "CELL_TYPES")) {
			size_t m = lcount(p, "CELL_TYPES count");
			lints(p, binary, type_legacy(p, "int"), m, "CELL_TYPES");
		} else if (!strcmp(kw, "POINT_DATA")) {
			npd = lcount(p, "POINT_DATA count");
			if (!p->isbox && (!p->have_points || npd != p->np))
				fail(p, "POINT_DATA %zu but %zu points", npd, p->np);
			where = 1;
		} else if (!strcmp(kw, "CELL_DATA")) {
			ncd = lcount(p, "CELL_DATA count");
			where = 2;
		} else if (!strcmp(kw, "SCALARS") || !strcmp(kw, "VECTORS") ||
		    !strcmp(kw, "NORMALS") || !strcmp(kw, "TENSORS")) {
			int ncomp = kw[0] == 'V' || kw[0] == 'N' ? 3 : kw[0] == 'T' ? 9 : 1;
			if (!where)
				fail(p, "%s outside POINT_DATA/CELL_DATA", kw);
			ltok_need(p, name, sizeof name, "an array name");
			ltok_need(p, t, sizeof t, "an array type");
			if (kw[0] == 'S') {
				/* SCALARS name type [ncomp] LOOKUP_TABLE table */
				char w[256];
				ltok_need(p, w, sizeof w, "LOOKUP_TABLE");
				if (strcmp(w, "LOOKUP_TABLE")) {
					ncomp = (int)strtol(w, NULL, 10);
					if (ncomp < 1 || ncomp > 4)
						fail(p, "SCALARS %.60s: bad component count '%.20s'",
						    name, w);
					ltok_need(p, w, sizeof w, "LOOKUP_TABLE");
					if (strcmp(w, "LOOKUP_TABLE"))
						fail(p, "SCALARS %.60s: expected LOOKUP_TABLE", name);
				}
				ltok_need(p, w, sizeof w, "the lookup table name");
			}
			lattr(p, binary, name, ncomp, where == 1 ? npd : ncd, t,
			    where == 1);
		} else if (!strcmp(kw, "LOOKUP_TABLE")) {
			size_t m;
			ltok_need(p, name, sizeof name, "the lookup table name");
			m = lcount(p, "LOOKUP_TABLE size");
			if (binary)
				lints(p, 1, type_legacy(p, "unsigned_char"), 4 * m, kw);
			else
				lattr(p, 0, kw, 4, m, "float", 0);
		} else if (!strcmp(kw, "METADATA")) {
			lmetadata(p);
		} else if (p->isbox && !strcmp(kw, "DIMENSIONS")) {
			lcount(p, "DIMENSIONS");
			lcount(p, "DIMENSIONS");
			lcount(p, "DIMENSIONS");
		} else if (p->isbox && !strcmp(kw + 1, "_COORDINATES") &&
		    kw[0] >= 'X' && kw[0] <= 'Z') {
			int ax = kw[0] - 'X', before = p->na;
			size_t m = lcount(p, kw), k;
			arr *a;
			ltok_need(p, t, sizeof t, "the coordinates type");
			lattr(p, binary, kw, 1, m, t, 1);
			a = &p->a[before];
			if (!m)
				fail(p, "%s: no values", kw);
			p->box[2 * ax] = p->box[2 * ax + 1] = a->isint ?
			    (double)a->i[0] : a->d[0];
			for (k = 0; k < m; k++) {
				double v = a->isint ? (double)a->i[k] : a->d[k];
				if (v < p->box[2 * ax]) p->box[2 * ax] = v;
				if (v > p->box[2 * ax + 1]) p->box[2 * ax + 1] = v;
			}
			p->na = before;
			nbox |= 1u << ax;
		} else {
			fail(p, "unexpected keyword '%.30s' at byte %zu", kw, p->pos);
		}
	}
	if (p->isbox) {
		if (nbox != 7)
			fail(p, "bounding box: X_, Y_ and Z_COORDINATES needed");
		p->have_box = 1;
		return;
	}
	if (!p->have_points)
		fail(p, "no POINTS");
	if (p->na && !npd)
		fail(p, "arrays outside POINT_DATA");
}

/* ======================================================================
 * XML format
 * ====================================================================== */
typedef struct {
	char name[64];
	int end, selfclose;
	int nattr;
	char *an[40], *av[40];
} xtag;

static const char *
xattr(const xtag *t, const char *name)
{
	int k;

	for (k = 0; k < t->nattr; k++)
		if (!strcmp(t->an[k], name))
			return t->av[k];
	return NULL;
}

/* attribute value with the five XML entities decoded */
static char *
xunescape(P *p, const unsigned char *s, size_t n)
{
	static const char *ent[][2] = { { "&lt;", "<" }, { "&gt;", ">" },
		{ "&amp;", "&" }, { "&quot;", "\"" }, { "&apos;", "'" } };
	char *d = palloc(p, n + 1);
	size_t i = 0, k = 0, e;

	while (i < n) {
		if (s[i] == '&') {
			for (e = 0; e < 5; e++) {
				size_t L = strlen(ent[e][0]);
				if (n - i >= L && !memcmp(s + i, ent[e][0], L)) {
					d[k++] = ent[e][1][0];
					i += L;
					break;
				}
			}
			if (e == 5)
				fail(p, "unknown XML entity at byte %zu", (size_t)(s - p->b) + i);
			continue;
		}
		d[k++] = (char)s[i++];
	}
	d[k] = 0;
	return d;
}

static const unsigned char *
xfind(P *p, size_t from, const char *what)
{
	size_t L = strlen(what), q;

	for (q = from; q + L <= p->n; q++)
		if (p->b[q] == (unsigned char)what[0] && !memcmp(p->b + q, what, L))
			return p->b + q;
	return NULL;
}

/* the next tag from p->pos; 0 at the end.  Comments, <?...?> skipped. */
static int
xnext(P *p, xtag *t)
{
	const unsigned char *b = p->b, *s;
	size_t q, k;

	for (;;) {
		while (p->pos < p->n && b[p->pos] != '<')
			p->pos++;
		if (p->pos >= p->n)
			return 0;
		if (p->n - p->pos >= 4 && !memcmp(b + p->pos, "<!--", 4)) {
			if (!(s = xfind(p, p->pos + 4, "-->")))
				fail(p, "truncated: unterminated XML comment");
			p->pos = (size_t)(s - b) + 3;
			continue;
		}
		if (p->n - p->pos >= 2 && (b[p->pos + 1] == '?' || b[p->pos + 1] == '!')) {
			if (!(s = xfind(p, p->pos, ">")))
				fail(p, "truncated XML declaration");
			p->pos = (size_t)(s - b) + 1;
			continue;
		}
		break;
	}
	memset(t, 0, sizeof *t);
	q = p->pos + 1;
	if (q < p->n && b[q] == '/') {
		t->end = 1;
		q++;
	}
	for (k = 0; q < p->n && (isalnum(b[q]) || b[q] == '_' || b[q] == ':'); q++)
		if (k + 1 < sizeof t->name)
			t->name[k++] = (char)b[q];
	if (!k)
		fail(p, "malformed XML tag at byte %zu", p->pos);
	for (;;) {
		size_t n0, v0;
		int quote;
		while (q < p->n && is_ws(b[q]))
			q++;
		if (q >= p->n)
			fail(p, "truncated: XML tag <%s> does not end", t->name);
		if (b[q] == '>') {
			q++;
			break;
		}
		if (b[q] == '/' && q + 1 < p->n && b[q + 1] == '>') {
			t->selfclose = 1;
			q += 2;
			break;
		}
		if (t->end)
			fail(p, "malformed end tag </%s>", t->name);
		n0 = q;
		while (q < p->n && (isalnum(b[q]) || b[q] == '_' || b[q] == ':' ||
		    b[q] == '-'))
			q++;
		if (q == n0 || q >= p->n || b[q] != '=')
			fail(p, "malformed attribute in <%s> at byte %zu", t->name, q);
		if (t->nattr >= 40)
			fail(p, "too many attributes in <%s>", t->name);
		t->an[t->nattr] = pstrdup(p, (const char *)b + n0, q - n0);
		q++;
		if (q >= p->n || (b[q] != '"' && b[q] != '\''))
			fail(p, "attribute %s of <%s>: value not quoted",
			    t->an[t->nattr], t->name);
		quote = b[q++];
		v0 = q;
		while (q < p->n && b[q] != quote)
			q++;
		if (q >= p->n)
			fail(p, "truncated: attribute %s of <%s>", t->an[t->nattr],
			    t->name);
		t->av[t->nattr++] = xunescape(p, b + v0, q - v0);
		q++;
	}
	p->pos = q;
	return 1;
}

/* a byte source: raw bytes or base64 text (concatenated encodings, i.e.
 * padding inside the text, allowed: VTK may encode header and data apart) */
typedef struct {
	P *p;
	const unsigned char *s, *e;
	int b64;
	unsigned char pend[3];
	int npend, ipend;
	const char *name;
} src;

static int
b64val(int c)
{
	if (c >= 'A' && c <= 'Z') return c - 'A';
	if (c >= 'a' && c <= 'z') return c - 'a' + 26;
	if (c >= '0' && c <= '9') return c - '0' + 52;
	if (c == '+') return 62;
	if (c == '/') return 63;
	return -1;
}

static size_t
src_left(const src *s)
{
	size_t n = (size_t)(s->e - s->s);

	return s->b64 ? n / 4 * 3 + 3 : n;
}

static void
src_get(src *s, unsigned char *dst, size_t n)
{
	P *p = s->p;

	if (!s->b64) {
		if ((size_t)(s->e - s->s) < n)
			fail(p, "truncated: array '%.60s' needs %zu more bytes, %zu left",
			    s->name, n, (size_t)(s->e - s->s));
		memcpy(dst, s->s, n);
		s->s += n;
		return;
	}
	while (n) {
		int c[4], k, v, npad = 0;
		if (s->ipend < s->npend) {
			*dst++ = s->pend[s->ipend++];
			n--;
			continue;
		}
		for (k = 0; k < 4; k++) {
			while (s->s < s->e && is_ws(*s->s))
				s->s++;
			if (s->s >= s->e || *s->s == '<')
				fail(p, "truncated: array '%.60s': base64 data ends early",
				    s->name);
			c[k] = *s->s++;
		}
		for (k = 0; k < 4; k++) {
			if (c[k] == '=') {
				if (k < 2)
					fail(p, "array '%.60s': bad base64 padding", s->name);
				npad++;
				c[k] = 0;
				continue;
			}
			if (npad || (v = b64val(c[k])) < 0)
				fail(p, "array '%.60s': bad base64 character '%c'", s->name,
				    isprint(c[k]) ? c[k] : '?');
			c[k] = v;
		}
		v = c[0] << 18 | c[1] << 12 | c[2] << 6 | c[3];
		s->pend[0] = (unsigned char)(v >> 16);
		s->pend[1] = (unsigned char)(v >> 8);
		s->pend[2] = (unsigned char)v;
		s->npend = 3 - npad;
		s->ipend = 0;
	}
}

typedef struct {
	int big;                /* byte_order BigEndian */
	int hdr64;              /* header_type UInt64 */
	int zlib;               /* compressor vtkZLibDataCompressor */
} xfile;

static uint64_t
src_word(src *s, const xfile *x)
{
	unsigned char w[8];
	int k, n = x->hdr64 ? 8 : 4;
	uint64_t v = 0;

	src_get(s, w, n);
	for (k = 0; k < n; k++)
		v |= (uint64_t)w[x->big ? k : n - 1 - k] << (8 * (n - 1 - k));
	return v;
}

/* one binary data block of want bytes (header, then data or zlib blocks) */
static unsigned char *
xblock(src *s, const xfile *x, size_t want)
{
	P *p = s->p;
	unsigned char *out;
	uint64_t nb, bs, last, total, k, *cs;

	if (!x->zlib) {
		uint64_t got = src_word(s, x);
		if (got != want)
			fail(p, "array '%.60s': block of %llu bytes, %zu expected",
			    s->name, (unsigned long long)got, want);
		if (want > src_left(s))
			fail(p, "truncated: array '%.60s' needs %zu bytes", s->name, want);
		out = palloc(p, want ? want : 1);
		src_get(s, out, want);
		return out;
	}
	nb = src_word(s, x);
	bs = src_word(s, x);
	last = src_word(s, x);
	if (nb && !bs)
		fail(p, "array '%.60s': zlib header with block size 0", s->name);
	if (last > bs)
		fail(p, "array '%.60s': zlib header: last block larger than the "
		    "block size", s->name);
	total = nb ? (nb - 1) * bs + (last ? last : bs) : 0;
	if (nb > (uint64_t)want + 1 || total != want)
		fail(p, "array '%.60s': zlib header gives %llu bytes, %zu expected",
		    s->name, (unsigned long long)(nb > (uint64_t)want + 1 ? 0 : total),
		    want);
	if (nb > src_left(s) / 4)
		fail(p, "truncated: array '%.60s': zlib header", s->name);
	cs = palloc_n(p, nb, sizeof *cs);
	for (k = 0; k < nb; k++)
		cs[k] = src_word(s, x);
	out = palloc(p, want ? want : 1);
	for (k = 0; k < nb; k++) {
		uLongf dlen = (uLongf)(k + 1 < nb || !last ? bs : last), exp = dlen;
		unsigned char *cbuf;
		int rc;
		if (cs[k] > src_left(s))
			fail(p, "truncated: array '%.60s': zlib block %llu", s->name,
			    (unsigned long long)k);
		cbuf = palloc(p, cs[k] ? cs[k] : 1);
		src_get(s, cbuf, cs[k]);
		rc = uncompress(out + k * bs, &dlen, cbuf, (uLong)cs[k]);
		if (rc != Z_OK || dlen != exp)
			fail(p, "array '%.60s': zlib block %llu does not inflate (%s)",
			    s->name, (unsigned long long)k,
			    rc == Z_OK ? "wrong length" : rc == Z_BUF_ERROR ?
			    "too long or truncated" : rc == Z_DATA_ERROR ? "corrupt" :
			    "zlib error");
	}
	return out;
}

typedef struct {
	const char *name;
	const vtype *t;
	int ncomp;
	size_t ntup;
	int fmt;                /* 0 ascii, 1 binary, 2 appended */
	size_t c0, c1;          /* inline content */
	size_t offset;          /* appended */
	arr *dst;
	double *pts;            /* for Points: into p->xyz */
	int kind;               /* 0 point array, 1 points, 2 coordinates, 3 field */
	int axis;
} xarr;

static void
src_setup(P *p, src *s, const xarr *a, const unsigned char *app0,
    const unsigned char *app1, int app_b64)
{
	memset(s, 0, sizeof *s);
	s->p = p;
	s->name = a->name;
	if (a->fmt == 1) {
		s->s = p->b + a->c0;
		s->e = p->b + a->c1;
		s->b64 = 1;
	} else {
		if (!app0)
			fail(p, "array '%.60s': format appended, but no AppendedData",
			    a->name);
		if (a->offset > (size_t)(app1 - app0))
			fail(p, "array '%.60s': offset %zu beyond the appended data",
			    a->name, a->offset);
		s->s = app0 + a->offset;
		s->e = app1;
		s->b64 = app_b64;
	}
}

/* a bounding box's Coordinates array: its length from the text or from
 * the block header (uncompressed size / value size) */
static void
coords_count(P *p, xarr *a, const xfile *x, const unsigned char *app0,
    const unsigned char *app1, int app_b64)
{
	size_t cnt = 0, q = a->c0;

	if (a->fmt == 0) {
		while (q < a->c1) {
			while (q < a->c1 && is_ws(p->b[q]))
				q++;
			if (q < a->c1)
				cnt++;
			while (q < a->c1 && !is_ws(p->b[q]))
				q++;
		}
	} else {
		src s;
		uint64_t w0, w1, w2;
		src_setup(p, &s, a, app0, app1, app_b64);
		w0 = src_word(&s, x);
		if (x->zlib) {
			w1 = src_word(&s, x);
			w2 = src_word(&s, x);
			w0 = w0 ? (w0 - 1) * w1 + (w2 ? w2 : w1) : 0;
		}
		if (w0 % a->t->size || w0 / a->t->size > 64)
			fail(p, "bounding box: Coordinates block of %llu bytes",
			    (unsigned long long)w0);
		cnt = (size_t)(w0 / a->t->size);
	}
	if (!cnt)
		fail(p, "bounding box: empty Coordinates array");
	a->ntup = cnt;
	a->dst = new_array(p, a->name, 1, cnt, a->t);
}

static void
xdecode(P *p, xarr *a, const xfile *x, const unsigned char *app0,
    const unsigned char *app1, int app_b64)
{
	size_t cnt;
	double *d;
	int64_t *iv;

	if (a->kind == 2)
		coords_count(p, a, x, app0, app1, app_b64);
	cnt = a->ntup * (size_t)a->ncomp;
	if (a->ntup && (size_t)a->ncomp > SIZE_MAX / 16 / a->ntup)
		fail(p, "array '%.60s': bad size %d x %zu", a->name, a->ncomp, a->ntup);
	/* can the values be in the file?  Checked before allocating them */
	if (a->fmt == 0) {
		if (cnt > (a->c1 - a->c0) / 2 + 1)
			fail(p, "array '%.60s': %zu values expected, the text is "
			    "shorter", a->name, cnt);
	} else {
		src s;
		src_setup(p, &s, a, app0, app1, app_b64);
		if ((!x->zlib && cnt * a->t->size > src_left(&s)) ||
		    cnt * a->t->size / ZLIB_MAX_RATIO > src_left(&s))
			fail(p, "truncated: array '%.60s': %zu values cannot be in the "
			    "file", a->name, cnt);
	}
	if (a->kind == 0)
		a->dst = new_array(p, a->name, a->ncomp, a->ntup, a->t);
	else if (a->kind == 1)
		a->pts = p->xyz = palloc_n(p, p->np, 3 * sizeof *p->xyz);
	d = a->dst ? a->dst->d : a->pts;
	iv = a->dst ? a->dst->i : NULL;

	if (a->fmt == 0) {
		size_t k = 0, q = a->c0;
		char tok[128];
		if (cnt > (a->c1 - a->c0) / 2 + 1)
			fail(p, "array '%.60s': %zu values expected, the text is "
			    "shorter", a->name, cnt);
		for (;;) {
			size_t L = 0;
			while (q < a->c1 && is_ws(p->b[q]))
				q++;
			if (q >= a->c1)
				break;
			while (q < a->c1 && !is_ws(p->b[q])) {
				if (L + 1 >= sizeof tok)
					fail(p, "array '%.60s': token too long", a->name);
				tok[L++] = (char)p->b[q++];
			}
			tok[L] = 0;
			if (k >= cnt)
				fail(p, "array '%.60s': more than %zu values", a->name, cnt);
			parse_token(p, a->t, tok, k++, d, iv, a->name);
		}
		if (k < cnt)
			fail(p, "array '%.60s': %zu values, %zu expected (%zu tuples x %d)",
			    a->name, k, cnt, a->ntup, a->ncomp);
		return;
	} else {
		src s;
		unsigned char *raw;
		src_setup(p, &s, a, app0, app1, app_b64);
		if (cnt > SIZE_MAX / 8 || (!x->zlib && cnt * a->t->size > src_left(&s)) ||
		    cnt * a->t->size / ZLIB_MAX_RATIO > src_left(&s))
			fail(p, "truncated: array '%.60s': %zu values cannot be in the "
			    "file", a->name, cnt);
		raw = xblock(&s, x, cnt * a->t->size);
		if (a->fmt == 1) {
			/* inline: nothing but white space may follow */
			while (s.ipend < s.npend || s.s < s.e) {
				if (s.ipend < s.npend || !is_ws(*s.s))
					fail(p, "array '%.60s': data after the block", a->name);
				s.s++;
			}
		}
		convert(p, a->t, raw, x->big, cnt, d, iv, a->name);
	}
}

static void
parse_xml(P *p)
{
	xtag t;
	xfile x = { 0 };
	enum { S_NONE, S_POINTDATA, S_POINTS, S_COORDS, S_FIELD, S_OTHER } sec = S_NONE;
	xarr xa[MAX_ARRAYS + 8];
	int nxa = 0, pieces = 0, dataset = 0, npts_set = 0, k, ncoords = 0;
	const unsigned char *app0 = NULL, *app1 = NULL;
	int app_b64 = 0;
	const char *v;

	if (!xnext(p, &t) || strcmp(t.name, "VTKFile") || t.end)
		fail(p, "not a VTK XML file (no <VTKFile>)");
	if (!(v = xattr(&t, "type")))
		fail(p, "<VTKFile> without a type");
	if (!strcmp(v, "RectilinearGrid"))
		p->isbox = 1;
	else if (strcmp(v, "PolyData") && strcmp(v, "UnstructuredGrid"))
		fail(p, "VTKFile type %.40s: not particles (PolyData or "
		    "UnstructuredGrid expected)", v);
	v = xattr(&t, "byte_order");
	if (v && strcmp(v, "LittleEndian") && strcmp(v, "BigEndian"))
		fail(p, "unknown byte_order '%.30s'", v);
	x.big = v && !strcmp(v, "BigEndian");
	v = xattr(&t, "header_type");
	if (v && strcmp(v, "UInt32") && strcmp(v, "UInt64"))
		fail(p, "header_type %.30s not supported (UInt32 or UInt64)", v);
	x.hdr64 = v && !strcmp(v, "UInt64");
	v = xattr(&t, "compressor");
	if (v && *v && strcmp(v, "vtkZLibDataCompressor"))
		fail(p, "compressor %.40s not supported (only vtkZLibDataCompressor)", v);
	x.zlib = v && *v;
	while (xnext(p, &t)) {
		if (t.end) {
			if (!strcmp(t.name, "PointData") || !strcmp(t.name, "Points") ||
			    !strcmp(t.name, "Coordinates") || !strcmp(t.name, "FieldData") ||
			    !strcmp(t.name, "CellData") || !strcmp(t.name, "Verts") ||
			    !strcmp(t.name, "Cells") || !strcmp(t.name, "Lines") ||
			    !strcmp(t.name, "Strips") || !strcmp(t.name, "Polys"))
				sec = S_NONE;
			continue;
		}
		if (!strcmp(t.name, "PolyData") || !strcmp(t.name, "UnstructuredGrid") ||
		    !strcmp(t.name, "RectilinearGrid")) {
			dataset = 1;
		} else if (!strcmp(t.name, "Piece")) {
			if (!dataset)
				fail(p, "<Piece> outside the dataset");
			if (++pieces > 1)
				fail(p, "several <Piece>s: not supported (one per file)");
			if (!p->isbox) {
				char *end;
				unsigned long long n;
				if (!(v = xattr(&t, "NumberOfPoints")))
					fail(p, "<Piece> without NumberOfPoints");
				errno = 0;
				n = strtoull(v, &end, 10);
				if (end == v || *end || errno || *v == '-' || n > SIZE_MAX / 64)
					fail(p, "NumberOfPoints: not a count: '%.30s'", v);
				p->np = (size_t)n;
				npts_set = 1;
			}
		} else if (!strcmp(t.name, "PointData")) {
			sec = t.selfclose ? S_NONE : S_POINTDATA;
		} else if (!strcmp(t.name, "Points")) {
			sec = t.selfclose ? S_NONE : S_POINTS;
		} else if (!strcmp(t.name, "Coordinates")) {
			sec = t.selfclose ? S_NONE : S_COORDS;
		} else if (!strcmp(t.name, "FieldData")) {
			sec = t.selfclose ? S_NONE : pieces ? S_OTHER : S_FIELD;
		} else if (!strcmp(t.name, "CellData") || !strcmp(t.name, "Verts") ||
		    !strcmp(t.name, "Cells") || !strcmp(t.name, "Lines") ||
		    !strcmp(t.name, "Strips") || !strcmp(t.name, "Polys")) {
			sec = t.selfclose ? S_NONE : S_OTHER;
		} else if (!strcmp(t.name, "DataArray")) {
			xarr *a;
			const char *f, *nc, *name;
			char *end;
			long ncomp = 1;
			xtag st = t;        /* the start tag: t is reused below */
			if (!t.selfclose) {
				/* the content: text up to the first child or end tag */
				size_t c0 = p->pos;
				const unsigned char *e = xfind(p, c0, "</DataArray");
				const unsigned char *lt;
				if (!e)
					fail(p, "truncated: <DataArray> without </DataArray>");
				lt = memchr(p->b + c0, '<', (size_t)(e - p->b) - c0 + 1);
				p->pos = (size_t)(e - p->b);
				xnext(p, &t);   /* the end tag */
				if (sec == S_NONE || sec == S_OTHER)
					continue;
				a = &xa[nxa];
				memset(a, 0, sizeof *a);
				a->c0 = c0;
				a->c1 = (size_t)(lt - p->b);
			} else {
				if (sec == S_NONE || sec == S_OTHER)
					continue;
				a = &xa[nxa];
				memset(a, 0, sizeof *a);
			}
			t = st;
			if (nxa >= MAX_ARRAYS)
				fail(p, "more than %d arrays", MAX_ARRAYS);
			name = xattr(&t, "Name");
			if (!(v = xattr(&t, "type")))
				fail(p, "<DataArray> without a type");
			a->name = name ? name : sec == S_POINTS ? "Points" : "?";
			if (sec == S_POINTDATA && !name)
				fail(p, "a point <DataArray> without a Name");
			a->t = type_xml(p, v, a->name);
			if ((nc = xattr(&t, "NumberOfComponents"))) {
				ncomp = strtol(nc, &end, 10);
				if (end == nc || *end || ncomp < 1 || ncomp > 1024)
					fail(p, "array '%.60s': bad NumberOfComponents '%.20s'",
					    a->name, nc);
			}
			a->ncomp = (int)ncomp;
			f = xattr(&t, "format");
			if (!f || !strcmp(f, "ascii"))
				a->fmt = 0;
			else if (!strcmp(f, "binary"))
				a->fmt = 1;
			else if (!strcmp(f, "appended"))
				a->fmt = 2;
			else
				fail(p, "array '%.60s': unknown format '%.20s'", a->name, f);
			if (t.selfclose && a->fmt != 2)
				fail(p, "array '%.60s': no data", a->name);
			if (a->fmt == 2) {
				unsigned long long o;
				if (!(v = xattr(&t, "offset")))
					fail(p, "array '%.60s': appended without an offset", a->name);
				errno = 0;
				o = strtoull(v, &end, 10);
				if (end == v || *end || errno || *v == '-')
					fail(p, "array '%.60s': bad offset '%.30s'", a->name, v);
				a->offset = (size_t)o;
			}
			if (sec == S_FIELD) {
				const char *nm = name ? name : "";
				if (strcmp(nm, "CYCLE") && strcmp(nm, "TimeStep") &&
				    strcmp(nm, "TIMESTEP") && strcmp(nm, "timestep"))
					continue;
				if ((v = xattr(&t, "NumberOfTuples")))
					a->ntup = strtoul(v, NULL, 10);
				else
					a->ntup = 1;
				if (a->ntup * a->ncomp != 1)
					continue;
				a->kind = 3;
				a->dst = new_array(p, a->name, 1, 1, a->t);
			} else if (sec == S_POINTDATA) {
				if (!npts_set)
					fail(p, "point data before <Piece>");
				a->ntup = p->np;
				a->kind = 0;
			} else if (sec == S_POINTS) {
				if (p->have_points)
					fail(p, "two Points arrays");
				if (a->ncomp != 3)
					fail(p, "Points with %d components, 3 expected", a->ncomp);
				if (a->t->kind != T_FLOAT)
					fail(p, "Points must be Float32 or Float64");
				if (!npts_set)
					fail(p, "<Points> before <Piece>");
				p->single = a->t->size == 4;
				a->ntup = p->np;
				a->kind = 1;
				p->have_points = 1;
			} else if (sec == S_COORDS) {
				if (ncoords >= 3)
					fail(p, "more than three Coordinates arrays");
				if (a->ncomp != 1)
					fail(p, "Coordinates with %d components", a->ncomp);
				a->kind = 2;
				a->axis = ncoords++;
			}
			nxa++;
		} else if (!strcmp(t.name, "AppendedData")) {
			const unsigned char *u;
			v = xattr(&t, "encoding");
			if (!v || !strcmp(v, "raw"))
				app_b64 = 0;
			else if (!strcmp(v, "base64"))
				app_b64 = 1;
			else
				fail(p, "AppendedData encoding '%.20s' unknown", v);
			u = memchr(p->b + p->pos, '_', p->n - p->pos);
			if (!u)
				fail(p, "truncated: AppendedData without its '_' mark");
			for (const unsigned char *w = p->b + p->pos; w < u; w++)
				if (!is_ws(*w))
					fail(p, "text before the '_' of AppendedData");
			app0 = u + 1;
			/* the end: the last </AppendedData> of the file */
			app1 = p->b + p->n;
			{
				size_t q = p->n;
				while (q > (size_t)(app0 - p->b) + 14) {
					q--;
					if (p->b[q] == '<' && p->n - q >= 15 &&
					    !memcmp(p->b + q, "</AppendedData", 14)) {
						app1 = p->b + q;
						break;
					}
				}
				if (app1 == p->b + p->n)
					fail(p, "truncated: AppendedData without "
					    "</AppendedData>");
			}
			break;
		}
	}
	if (!dataset || !pieces)
		fail(p, "no dataset <Piece>");
	for (k = 0; k < nxa; k++)
		xdecode(p, &xa[k], &x, app0, app1, app_b64);
	for (k = 0; k < nxa; k++) {
		arr *a = xa[k].dst;
		if (xa[k].kind == 3) {
			p->step = a->isint ? a->i[0] : (long long)a->d[0];
			p->have_step = 1;
		} else if (xa[k].kind == 2) {
			int ax = xa[k].axis;
			size_t q;
			p->box[2 * ax] = p->box[2 * ax + 1] = a->isint ? (double)a->i[0] :
			    a->d[0];
			for (q = 0; q < a->ntup; q++) {
				double w = a->isint ? (double)a->i[q] : a->d[q];
				if (w < p->box[2 * ax]) p->box[2 * ax] = w;
				if (w > p->box[2 * ax + 1]) p->box[2 * ax + 1] = w;
			}
		}
	}
	/* keep the point arrays only, in the file's order */
	{
		arr *keep = palloc_n(p, MAX_ARRAYS, sizeof *keep);
		int w = 0;
		for (k = 0; k < nxa; k++)
			if (xa[k].kind == 0)
				keep[w++] = *xa[k].dst;
		memcpy(p->a, keep, (size_t)w * sizeof *keep);
		p->na = w;
	}
	if (p->isbox) {
		if (ncoords != 3)
			fail(p, "bounding box: three Coordinates arrays needed");
		p->have_box = 1;
		return;
	}
	if (!p->have_points)
		fail(p, "no <Points>");
}

/* ======================================================================
 * Entry points
 * ====================================================================== */
int
gh_vtk_sniff(const unsigned char *h, size_t n)
{
	size_t q = 0;

	if (n >= 22 && !memcmp(h, "# vtk DataFile Version", 22))
		return 1;
	if (n >= 3 && !memcmp(h, "\xef\xbb\xbf", 3))
		q = 3;
	while (q < n && is_ws(h[q]))
		q++;
	if (n - q >= 5 && (!memcmp(h + q, "<?xml", 5) || !memcmp(h + q, "<VTKF", 5))) {
		size_t k;
		for (k = q; k + 8 <= n && k < 2048; k++)
			if (!memcmp(h + k, "<VTKFile", 8))
				return 2;
	}
	return 0;
}

/* parse a whole file; 0 ok, -1 error (message set) */
static int
parse_any(P *p)
{
	int kind = gh_vtk_sniff(p->b, p->n);

	if (setjmp(p->jb))
		return -1;
	if (kind == 1)
		parse_legacy(p);
	else if (kind == 2) {
		if (p->n >= 3 && !memcmp(p->b, "\xef\xbb\xbf", 3))
			p->pos = 3;
		parse_xml(p);
	} else
		fail(p, "not a VTK file (neither '# vtk DataFile Version' nor "
		    "<VTKFile>)");
	return 0;
}

void
gh_step_from_name(const char *path, char *step, size_t len)
{
	const char *base = strrchr(path, '/'), *e, *d;

	base = base ? base + 1 : path;
	e = base + strlen(base);
	if (e - base > 3 && !strcmp(e - 3, ".gz"))
		e -= 3;
	for (d = e; d > base && *(d - 1) != '.'; d--)
		;
	if (d > base)
		e = d - 1;      /* before the extension */
	for (d = e; d > base && isdigit((unsigned char)d[-1]); d--)
		;
	if (d == e || e - d > 18)
		snprintf(step, len, "0");
	else
		snprintf(step, len, "%.*s", (int)(e - d), d);
	/* strip leading zeros, keep one digit */
	while (step[0] == '0' && step[1])
		memmove(step, step + 1, strlen(step));
}

static unsigned char *
slurp(const char *path, size_t *n, char *msg, size_t msglen)
{
	gzFile gz = gzopen(path, "rb");
	unsigned char *b = NULL, *nb;
	size_t cap = 0, len = 0;
	int got, errnum;

	if (!gz) {
		snprintf(msg, msglen, "%s: cannot open: %s", path, strerror(errno));
		return NULL;
	}
	for (;;) {
		if (cap - len < 65536) {
			cap = cap ? 2 * cap : 1 << 20;
			if (!(nb = realloc(b, cap))) {
				free(b);
				gzclose(gz);
				snprintf(msg, msglen, "%s: out of memory", path);
				return NULL;
			}
			b = nb;
		}
		got = gzread(gz, b + len, (unsigned)(cap - len > (1u << 30) ?
		    1u << 30 : cap - len));
		if (got < 0) {
			const char *e = gzerror(gz, &errnum);
			snprintf(msg, msglen, "%s: read error: %s", path,
			    errnum == Z_ERRNO ? strerror(errno) : e);
			free(b);
			gzclose(gz);
			return NULL;
		}
		if (got == 0)
			break;
		len += (size_t)got;
	}
	if (gzclose(gz) != Z_OK) {
		snprintf(msg, msglen, "%s: truncated or corrupt compressed data", path);
		free(b);
		return NULL;
	}
	*n = len;
	return b;
}

static int
finish(P *p, const char *name, const gh_pread_opts *o, const double *domain,
    gh_frame *f, int *flags)
{
	gh_pcol cols[MAX_ARRAYS];
	char step[32];
	int k, rc;

	for (k = 0; k < p->na; k++) {
		cols[k].name = p->a[k].name;
		cols[k].ncomp = p->a[k].ncomp;
		cols[k].isint = p->a[k].isint;
		cols[k].d = p->a[k].d;
		cols[k].i = p->a[k].i;
	}
	if (p->have_step)
		snprintf(step, sizeof step, "%lld", p->step);
	else
		gh_step_from_name(name, step, sizeof step);
	if (o && o->have_domain)
		domain = o->domain;
	if (o && o->periodic && !domain) {
		snprintf(p->msg, p->msglen, "%s: --periodic needs the domain, and no "
		    "bounding box (NAME_boundingBox_STEP.vtk or .vtr) is beside the "
		    "file", name);
		return GH_PREAD_ERR;
	}
	rc = gh_particles_make(f, name, p->np, p->xyz, cols, p->na, step, domain,
	    o, NULL, p->msg, p->msglen);
	if (rc == GH_PREAD_OK && flags && p->single)
		*flags |= GH_PREAD_SINGLE;
	return rc;
}

int
gh_vtk_parse(const char *name, const unsigned char *buf, size_t n,
    const gh_pread_opts *o, gh_frame *f, int *flags, char *msg, size_t msglen)
{
	P p;
	int rc;

	memset(&p, 0, sizeof p);
	p.file = name;
	p.b = buf;
	p.n = n;
	p.msg = msg;
	p.msglen = msglen;
	gh_frame_init(f);
	if (flags)
		*flags = 0;
	if (parse_any(&p)) {
		pfree_all(&p);
		return GH_PREAD_ERR;
	}
	if (p.isbox) {
		pfree_all(&p);
		return GH_PREAD_SKIP;
	}
	rc = finish(&p, name, o, NULL, f, flags);
	pfree_all(&p);
	return rc;
}

/* the companion: NAME_boundingBox_STEP.vtk / .vtr, or STEM_boundingBox.ext */
static int
companion_box(const char *path, double box[6], char *msg, size_t msglen)
{
	const char *base = strrchr(path, '/'), *dot, *d;
	size_t L = strlen(path) + 64, k;
	char *cand = malloc(L), stem[4096];
	static const char *exts[] = { ".vtk", ".vtr" };
	int e, form;

	if (!cand)
		return 0;
	base = base ? base + 1 : path;
	dot = strrchr(base, '.');
	if (!dot || (size_t)(dot - path) >= sizeof stem) {
		free(cand);
		return 0;
	}
	memcpy(stem, path, (size_t)(dot - path));
	stem[dot - path] = 0;
	/* the digits before the extension */
	for (d = dot; d > base && isdigit((unsigned char)d[-1]); d--)
		;
	for (form = 0; form < 2; form++)
		for (e = 0; e < 2; e++) {
			/* legacy files have a .vtk box, XML ones a .vtr; try both */
			int ext = !strcmp(dot, ".vtk") ? e : 1 - e;
			P p;
			unsigned char *b;
			size_t n;
			FILE *fp;
			if (form == 0) {
				if (d == dot)
					continue;
				snprintf(cand, L, "%.*sboundingBox_%.*s%s", (int)(d - path),
				    path, (int)(dot - d), d, exts[ext]);
			} else
				snprintf(cand, L, "%s_boundingBox%s", stem, exts[ext]);
			if (!(fp = fopen(cand, "rb")))
				continue;
			fclose(fp);
			if (!(b = slurp(cand, &n, msg, msglen))) {
				free(cand);
				return -1;
			}
			memset(&p, 0, sizeof p);
			p.file = cand;
			p.b = b;
			p.n = n;
			p.msg = msg;
			p.msglen = msglen;
			if (parse_any(&p) || !p.isbox) {
				char inner[600];
				if (!p.isbox && !msg[0])
					snprintf(inner, sizeof inner, "%s: not a bounding box", cand);
				else
					snprintf(inner, sizeof inner, "%s", msg);
				snprintf(msg, msglen, "%s: bounding box %s", path, inner);
				pfree_all(&p);
				free(b);
				free(cand);
				return -1;
			}
			for (k = 0; k < 6; k++)
				box[k] = p.box[k];
			pfree_all(&p);
			free(b);
			free(cand);
			for (k = 0; k < 3; k++)
				if (!(box[2 * k + 1] > box[2 * k])) {
					snprintf(msg, msglen, "%s: bounding box: %c hi must exceed "
					    "lo", path, 'x' + (int)k);
					return -1;
				}
			return 1;
		}
	free(cand);
	return 0;
}

int
gh_vtk_read(const char *path, const gh_pread_opts *o, gh_frame *f, int *flags,
    char *msg, size_t msglen)
{
	unsigned char *b;
	size_t n;
	P p;
	double box[6];
	int rc, hb = 0;

	gh_frame_init(f);
	if (flags)
		*flags = 0;
	msg[0] = 0;
	if (!(b = slurp(path, &n, msg, msglen)))
		return GH_PREAD_ERR;
	memset(&p, 0, sizeof p);
	p.file = path;
	p.b = b;
	p.n = n;
	p.msg = msg;
	p.msglen = msglen;
	if (parse_any(&p)) {
		pfree_all(&p);
		free(b);
		return GH_PREAD_ERR;
	}
	if (p.isbox) {
		pfree_all(&p);
		free(b);
		return GH_PREAD_SKIP;
	}
	if (!(o && o->have_domain) && (hb = companion_box(path, box, msg, msglen)) < 0) {
		pfree_all(&p);
		free(b);
		return GH_PREAD_ERR;
	}
	rc = finish(&p, path, o, hb > 0 ? box : NULL, f, flags);
	pfree_all(&p);
	free(b);
	return rc;
}

/* ======================================================================
 * The particles table (shared with csv.c)
 * ====================================================================== */
enum { R_OTHER, R_ID, R_TYPE, R_X, R_Y, R_Z, R_R, R_D, R_SKIP };

static int
role_of(const char *s)
{
	if (!strcmp(s, "id")) return R_ID;
	if (!strcmp(s, "type")) return R_TYPE;
	if (!strcmp(s, "x")) return R_X;
	if (!strcmp(s, "y")) return R_Y;
	if (!strcmp(s, "z")) return R_Z;
	if (!strcmp(s, "radius") || !strcmp(s, "r")) return R_R;
	if (!strcmp(s, "diameter")) return R_D;
	return R_OTHER;
}

static const int64_t *sort_key;

static int
cmp_id(const void *a, const void *b)
{
	size_t i = *(const size_t *)a, j = *(const size_t *)b;

	if (sort_key[i] != sort_key[j])
		return (sort_key[i] > sort_key[j]) - (sort_key[i] < sort_key[j]);
	return (i > j) - (i < j);
}

static void
where(char *w, size_t len, const char *file, const long *rowline, size_t k)
{
	if (rowline)
		snprintf(w, len, "%s:%ld", file, rowline[k]);
	else
		snprintf(w, len, "%s: point %zu", file, k);
}

/* a column name the stream accepts: no white space, at most 255 bytes */
static void
col_name(char *out, size_t cap, const char *base, const char *suffix)
{
	size_t k;

	snprintf(out, cap, "%s%s", base, suffix);
	for (k = 0; out[k]; k++)
		if ((unsigned char)out[k] <= ' ')
			out[k] = '_';
}

int
gh_particles_make(gh_frame *f, const char *file, size_t n, const double *xyz,
    const gh_pcol *c, int nc, const char *step, const double *domain,
    const gh_pread_opts *o, const long *rowline, char *msg, size_t msglen)
{
	int role[MAX_ARRAYS + 1], have[R_SKIP + 1] = { 0 }, k, a, m;
	char w[300];
	size_t i, *ord;
	int64_t *ids = NULL;
	char (*names)[260];
	int nnames = 0;
	gh_table *t;

	if (nc > MAX_ARRAYS) {
		snprintf(msg, msglen, "%s: more than %d columns", file, MAX_ARRAYS);
		return GH_PREAD_ERR;
	}
	if (!n) {
		snprintf(msg, msglen, "%s: a frame with no particles", file);
		return GH_PREAD_ERR;
	}
	for (k = 0; k < nc; k++) {
		role[k] = c[k].ncomp == 1 ? role_of(c[k].name) : R_OTHER;
		if (xyz && role[k] >= R_X && role[k] <= R_Z) {
			snprintf(msg, msglen, "%s: array '%.60s' clashes with the points",
			    file, c[k].name);
			return GH_PREAD_ERR;
		}
		if (role[k] != R_OTHER && have[role[k]]++) {
			snprintf(msg, msglen, "%s: column '%.60s' given twice", file,
			    c[k].name);
			return GH_PREAD_ERR;
		}
	}
	if (have[R_R] && have[R_D]) {
		snprintf(msg, msglen, "%s: both radius and diameter columns", file);
		return GH_PREAD_ERR;
	}
	if (!xyz)
		for (a = R_X; a <= R_Z; a++)
			if (!have[a]) {
				snprintf(msg, msglen, "%s: no %c coordinate column", file,
				    'x' + a - R_X);
				return GH_PREAD_ERR;
			}
	if (!have[R_R] && !have[R_D] && !(o && o->radius > 0)) {
		snprintf(msg, msglen, "%s: no radius or diameter %s (give gh-read "
		    "--radius R)", file, xyz ? "array" : "column");
		return GH_PREAD_ERR;
	}
	/* the names of the carried columns: unique, not the toolkit's */
	for (k = 0, m = 0; k < nc; k++)
		m += role[k] == R_OTHER ? c[k].ncomp : 0;
	names = malloc(((size_t)m + 1) * sizeof *names);
	if (!names) {
		snprintf(msg, msglen, "%s: out of memory", file);
		return GH_PREAD_ERR;
	}
	for (k = 0; k < nc; k++) {
		if (role[k] != R_OTHER)
			continue;
		for (m = 0; m < c[k].ncomp; m++) {
			char sfx[16];
			int j;
			if (c[k].ncomp == 1) sfx[0] = 0;
			else if (c[k].ncomp == 3) snprintf(sfx, sizeof sfx, "%c", 'x' + m);
			else snprintf(sfx, sizeof sfx, "[%d]", m + 1);
			col_name(names[nnames], sizeof names[0], c[k].name, sfx);
			if (strlen(names[nnames]) > 255) {
				snprintf(msg, msglen, "%s: column name too long: '%.40s...'",
				    file, names[nnames]);
				free(names);
				return GH_PREAD_ERR;
			}
			for (j = 0; j < nnames; j++)
				if (!strcmp(names[j], names[nnames]))
					break;
			if (j < nnames || role_of(names[nnames]) != R_OTHER ||
			    !names[nnames][0]) {
				snprintf(msg, msglen, "%s: column '%.60s' %s", file,
				    names[nnames], names[nnames][0] ? (j < nnames ?
				    "given twice" : "clashes with a toolkit column") :
				    "has no name");
				free(names);
				return GH_PREAD_ERR;
			}
			nnames++;
		}
	}
	/* the values: ids integral and unique, types in range, radii > 0 */
	for (k = 0; k < nc; k++) {
		for (i = 0; i < n * (size_t)c[k].ncomp; i++) {
			double v = c[k].isint ? (double)c[k].i[i] : c[k].d[i];
			where(w, sizeof w, file, rowline, i / (size_t)c[k].ncomp);
			if (role[k] == R_ID && !c[k].isint && (v != floor(v) ||
			    fabs(v) > 9e15)) {
				snprintf(msg, msglen, "%s: id %.17g is not an integer", w, v);
				free(names);
				return GH_PREAD_ERR;
			}
			if (role[k] == R_TYPE && ((!c[k].isint && v != floor(v)) ||
			    v < INT32_MIN || v > INT32_MAX)) {
				snprintf(msg, msglen, "%s: type %.17g is not a 32-bit integer",
				    w, v);
				free(names);
				return GH_PREAD_ERR;
			}
			if ((role[k] == R_R || role[k] == R_D) && !(v > 0)) {
				snprintf(msg, msglen, "%s: radius must be positive, got %g", w,
				    role[k] == R_D ? v / 2 : v);
				free(names);
				return GH_PREAD_ERR;
			}
			if (!isfinite(v)) {
				snprintf(msg, msglen, "%s: column '%.60s': not a finite "
				    "number", w, c[k].name);
				free(names);
				return GH_PREAD_ERR;
			}
		}
	}
	for (k = 0; k < nc; k++)
		if (role[k] == R_ID) {
			ids = malloc(n * sizeof *ids);
			ord = malloc(n * sizeof *ord);
			if (!ids || !ord) {
				free(ids);
				free(ord);
				free(names);
				snprintf(msg, msglen, "%s: out of memory", file);
				return GH_PREAD_ERR;
			}
			for (i = 0; i < n; i++) {
				ids[i] = c[k].isint ? c[k].i[i] : (int64_t)c[k].d[i];
				ord[i] = i;
			}
			sort_key = ids;
			qsort(ord, n, sizeof *ord, cmp_id);
			for (i = 1; i < n; i++)
				if (ids[ord[i]] == ids[ord[i - 1]]) {
					where(w, sizeof w, file, rowline, ord[i]);
					snprintf(msg, msglen, "%s: duplicate particle id %lld", w,
					    (long long)ids[ord[i]]);
					free(ids);
					free(ord);
					free(names);
					return GH_PREAD_ERR;
				}
			free(ord);
			free(ids);
		}
	if (domain)
		for (a = 0; a < 3; a++)
			if (!(domain[2 * a + 1] > domain[2 * a])) {
				snprintf(msg, msglen, "%s: domain: %c hi must exceed lo", file,
				    'x' + a);
				free(names);
				return GH_PREAD_ERR;
			}

	/* everything checked: build the frame */
	{
		int64_t *id;
		int32_t *type;
		double *x[3], *r;
		char bnd[16];
		int nn = 0;
		t = gh_table_add(f, "particles", n);
		id = gh_col_add(t, "id", GH_I64);
		type = gh_col_add(t, "type", GH_I32);
		x[0] = gh_col_add(t, "x", GH_F64);
		x[1] = gh_col_add(t, "y", GH_F64);
		x[2] = gh_col_add(t, "z", GH_F64);
		r = gh_col_add(t, "r", GH_F64);
		for (i = 0; i < n; i++) {
			id[i] = (int64_t)i + 1;
			type[i] = 1;
			r[i] = o ? o->radius : 0;
			if (xyz)
				for (a = 0; a < 3; a++)
					x[a][i] = xyz[3 * i + a];
		}
		for (k = 0; k < nc; k++) {
			const gh_pcol *q = &c[k];
#define VAL(j) (q->isint ? (double)q->i[j] : q->d[j])
			switch (role[k]) {
			case R_ID:
				for (i = 0; i < n; i++)
					id[i] = q->isint ? q->i[i] : (int64_t)q->d[i];
				break;
			case R_TYPE:
				for (i = 0; i < n; i++)
					type[i] = (int32_t)VAL(i);
				break;
			case R_X: case R_Y: case R_Z:
				for (i = 0; i < n; i++)
					x[role[k] - R_X][i] = VAL(i);
				break;
			case R_R:
				for (i = 0; i < n; i++)
					r[i] = VAL(i);
				break;
			case R_D:
				for (i = 0; i < n; i++)
					r[i] = 0.5 * VAL(i);
				break;
			default:
				for (m = 0; m < q->ncomp; m++) {
					double *d = gh_col_add(t, names[nn++], GH_F64);
					for (i = 0; i < n; i++)
						d[i] = VAL(i * q->ncomp + m);
				}
			}
#undef VAL
		}
		gh_meta_set(f, "timestep", step);
		if (domain)
			gh_meta_setf(f, "domain", "%.17g %.17g %.17g %.17g %.17g %.17g",
			    domain[0], domain[1], domain[2], domain[3], domain[4],
			    domain[5]);
		snprintf(bnd, sizeof bnd, "%s %s %s",
		    o && o->periodic & 1 ? "pp" : "ff", o && o->periodic & 2 ? "pp" : "ff",
		    o && o->periodic & 4 ? "pp" : "ff");
		gh_meta_set(f, "boundary", bnd);
		gh_meta_set(f, "source", file);
	}
	free(names);
	return GH_PREAD_OK;
}
