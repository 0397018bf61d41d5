/* Text readers: LIGGGHTS/LAMMPS dumps, plain xyzr columns, and the
 * toolkit's own tsv view.  gzip or plain, through zlib's gzopen.
 * Every error is "FILE:LINE: what is wrong" (gh_error()): gh_text_next
 * returns -1 and hands out no part of the bad frame. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "gh.h"

struct gh_text {
	gzFile gz;
	const char *name;
	int format;
	long lineno;
	char *line;             /* current line, NUL-terminated, no newline */
	size_t cap;
	int pushed;             /* current line not consumed yet */
	int eof;
	long frames;
	double radius;          /* default radius for dumps without one */
	long prow0;             /* tsv: line of the first particle row */
	jmp_buf fail;           /* back to gh_text_next */
	void *tmp[4];           /* blocks of the frame being read */
	unsigned char **data;   /* tsv: the columns being read */
	int ndata;
};

/* a block freed if the frame fails */
static void *
hold(gh_text *t, void *p)
{
	int k;

	for (k = 0; k < 4; k++)
		if (!t->tmp[k]) {
			t->tmp[k] = p;
			break;
		}
	return p;
}

static void
unhold(gh_text *t, void *p)
{
	int k;

	for (k = 0; k < 4; k++)
		if (p && t->tmp[k] == p)
			t->tmp[k] = NULL;
}

static void
release(gh_text *t, void *p)
{
	unhold(t, p);
	free(p);
}

static _Noreturn void
terr(gh_text *t, const char *fmt, ...)
{
	char msg[512];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	gh_fail("%s:%ld: %s", t->name, t->lineno, msg);
	longjmp(t->fail, 1);
}

static gh_table *
table_add(gh_text *t, gh_frame *f, const char *name, size_t n)
{
	gh_table *p = gh_table_add(f, name, n);

	if (!p)
		terr(t, "%s", gh_error());
	return p;
}

static void *
col_add(gh_text *t, gh_table *p, const char *name, int type)
{
	void *d = gh_col_add(p, name, type);

	if (!d)
		terr(t, "%s", gh_error());
	return d;
}

/* Next line into t->line; 0 at end of input.  Checks zlib's status, so a
 * truncated or corrupt gzip member is an error, not a short file. */
static int
next_line(gh_text *t)
{
	size_t n = 0;
	int errnum;

	if (t->pushed) {
		t->pushed = 0;
		return 1;
	}
	if (t->eof)
		return 0;
	for (;;) {
		if (t->cap - n < 2) {
			t->cap = t->cap ? 2 * t->cap : 4096;
			t->line = ereallocarray(t->line, t->cap, 1);
		}
		if (!gzgets(t->gz, t->line + n, (int)(t->cap - n > INT32_MAX ?
		    INT32_MAX : t->cap - n))) {
			const char *e = gzerror(t->gz, &errnum);
			if (errnum != Z_OK && errnum != Z_STREAM_END)
				terr(t, "read error: %s", errnum == Z_ERRNO ?
				    strerror(errno) : e);
			if (!n) {
				t->eof = 1;
				return 0;
			}
			break;
		}
		n += strlen(t->line + n);
		if (n && t->line[n - 1] == '\n')
			break;
	}
	/* a gzip member cut short reads as end of file; gzerror says so */
	gzerror(t->gz, &errnum);
	if (errnum != Z_OK && errnum != Z_STREAM_END)
		terr(t, "read error: truncated or corrupt compressed data");
	t->lineno++;
	while (n && (t->line[n - 1] == '\n' || t->line[n - 1] == '\r'))
		t->line[--n] = 0;
	if (memchr(t->line, 0, n) || strlen(t->line) != n)
		terr(t, "NUL byte in text");
	return 1;
}

gh_text *
gh_text_open(const char *path, int format)
{
	gh_text *t = ecalloc(1, sizeof *t);

	t->name = strcmp(path, "-") ? path : "<stdin>";
	t->gz = strcmp(path, "-") ? gzopen(path, "rb") : gzdopen(0, "rb");
	if (!t->gz) {
		gh_fail("%s: cannot open: %s", path, strerror(errno));
		free(t);
		return NULL;
	}
	gzbuffer(t->gz, 1 << 17);
	t->format = format;
	return t;
}

int
gh_text_close(gh_text *t)
{
	int rc = gzclose(t->gz), st = 0;

	if (rc != Z_OK && rc != Z_BUF_ERROR)
		st = gh_fail("%s: close failed (zlib error %d)", t->name, rc);
	if (rc == Z_BUF_ERROR)
		st = gh_fail("%s: truncated compressed data", t->name);
	free(t->line);
	free(t);
	return st;
}

/* ---- small parsing helpers ------------------------------------------ */
static char *
skipws(char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return s;
}

/* split s in place into at most max whitespace-separated fields */
static int
split(char *s, char **f, int max)
{
	int n = 0;

	for (;;) {
		s = skipws(s);
		if (!*s)
			return n;
		if (n == max)
			return max + 1;
		f[n++] = s;
		while (*s && *s != ' ' && *s != '\t')
			s++;
		if (*s)
			*s++ = 0;
	}
}

static int
is_blank(const char *s)
{
	return !*skipws((char *)s);
}

/* Clinger's fast path: a decimal of at most 15 significant digits and a
 * power of ten within 1e22 is m * 10^e or m / 10^-e with m and 10^|e| both
 * exact doubles: one correctly rounded operation, the same double as
 * strtod gives.  DEM dumps print 11 digits, so nearly every field takes
 * it; anything else goes to strtod. */
static const double pow10tab[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };

static int
fast_decimal(const char *s, double *out)
{
	const char *p = s;
	uint64_t m = 0;
	int neg = 0, digits = 0, e = 0, ex = 0, eneg = 0, any = 0;

	if (*p == '-' || *p == '+')
		neg = *p++ == '-';
	for (; *p >= '0' && *p <= '9'; p++, any = 1)
		if (m || *p != '0') {
			if (++digits > 15)
				return 0;
			m = 10 * m + (uint64_t)(*p - '0');
		}
	if (*p == '.')
		for (p++; *p >= '0' && *p <= '9'; p++, any = 1) {
			e--;
			if (m || *p != '0') {
				if (++digits > 15)
					return 0;
				m = 10 * m + (uint64_t)(*p - '0');
			}
		}
	if (!any)
		return 0;
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '-' || *p == '+')
			eneg = *p++ == '-';
		if (*p < '0' || *p > '9')
			return 0;
		for (; *p >= '0' && *p <= '9'; p++)
			if ((ex = 10 * ex + (*p - '0')) > 400)
				return 0;
		e += eneg ? -ex : ex;
	}
	if (*p)
		return 0;
	if (e < -22 || e > 22)
		return 0;
	*out = e < 0 ? (double)m / pow10tab[-e] : (double)m * pow10tab[e];
	if (neg)
		*out = -*out;
	return 1;
}

static double
field_double(gh_text *t, const char *s, const char *col)
{
	double v;

	if (fast_decimal(s, &v))
		return v;
	if (!parse_double(s, &v))
		terr(t, "column '%s': not a finite number: '%.40s'", col, s);
	return v;
}

static int64_t
field_int(gh_text *t, const char *s, const char *col)
{
	char *end;
	long long v;

	errno = 0;
	v = strtoll(s, &end, 10);
	if (end == s || *end || errno)
		terr(t, "column '%s': not an integer: '%.40s'", col, s);
	return v;
}

/* ---- particle table checks (shared by all formats) ------------------ */
static const int64_t *id_key;

static int
cmp_by_id(const void *a, const void *b)
{
	size_t i = *(const size_t *)a, j = *(const size_t *)b;
	int64_t x = id_key[i], y = id_key[j];

	if (x != y)
		return (x > y) - (x < y);
	return (i > j) - (i < j);
}

/* radius > 0 and ids unique; errors name the row's line (line0 + row) */
static void
check_particles(gh_text *t, gh_table *p, long line0)
{
	double *r = gh_f64(p, "r");
	gh_col *idc = gh_col_get(p, "id");
	size_t i, *ord;

	if (!p->nrows)
		terr(t, "a frame with no particles");
	if (!r)
		terr(t, "%s", gh_error());
	for (i = 0; i < p->nrows; i++)
		if (!(r[i] > 0)) {
			t->lineno = line0 + (long)i;
			terr(t, "radius must be positive, got %g", r[i]);
		}
	if (!idc || idc->type != GH_I64 || p->nrows < 2)
		return;
	ord = hold(t, ereallocarray(NULL, p->nrows, sizeof *ord));
	for (i = 0; i < p->nrows; i++)
		ord[i] = i;
	id_key = idc->data;
	qsort(ord, p->nrows, sizeof *ord, cmp_by_id);
	for (i = 1; i < p->nrows; i++)
		if (id_key[ord[i]] == id_key[ord[i - 1]]) {
			long long dup = id_key[ord[i]];
			t->lineno = line0 + (long)ord[i];
			terr(t, "duplicate particle id %lld", dup);
		}
	release(t, ord);
}

/* ---- LIGGGHTS / LAMMPS dump ------------------------------------------ */
enum { C_OTHER, C_ID, C_TYPE, C_X, C_Y, C_Z, C_R, C_D };

static int
dump_item(gh_text *t, const char *want)
{
	if (!next_line(t))
		return 0;
	if (strncmp(t->line, "ITEM: ", 6) || strncmp(t->line + 6, want, strlen(want)))
		terr(t, "expected 'ITEM: %s'", want);
	return 1;
}

static char *
need_line(gh_text *t, const char *what)
{
	if (!next_line(t))
		terr(t, "unexpected end of input: missing %s", what);
	return t->line;
}

/* every column of p to nrows = cap rows (the new rows zero) */
static void
grow_table(gh_table *p, size_t cap)
{
	int c;

	for (c = 0; c < p->ncols; c++) {
		size_t sz = gh_type_size(p->cols[c].type);
		p->cols[c].data = ereallocarray(p->cols[c].data, cap, sz);
		memset((char *)p->cols[c].data + p->nrows * sz, 0, (cap - p->nrows) * sz);
	}
	p->nrows = cap;
}

static int
dump_frame(gh_text *t, gh_frame *f)
{
	char *fld[4096], *s;
	int nf, i, role[4096], scaled[3] = { 0 }, unwrapped = 0, have[8] = { 0 };
	double box[6];
	long long step, natoms;
	gh_table *p;
	double *col[4096], *xyz[3], *r;
	int64_t *id;
	int32_t *type;
	size_t k, n;
	long line0;
	char pairs[3][3];

	do {
		if (!next_line(t))
			return 0;
	} while (is_blank(t->line));
	t->pushed = 1;
	dump_item(t, "TIMESTEP");
	step = field_int(t, skipws(need_line(t, "timestep")), "TIMESTEP");
	dump_item(t, "NUMBER OF ATOMS");
	natoms = field_int(t, skipws(need_line(t, "atom count")), "NUMBER OF ATOMS");
	if (natoms < 0)
		terr(t, "negative number of atoms");
	if (natoms == 0)
		terr(t, "a frame with no particles");
	dump_item(t, "BOX BOUNDS");
	nf = split(t->line + 16, fld, 8);
	if (nf > 3 || (nf >= 1 && !strcmp(fld[0], "xy")))
		terr(t, "triclinic boxes are not supported");
	for (i = 0; i < 3; i++) {
		if (nf == 3 && strlen(fld[i]) == 2)
			memcpy(pairs[i], fld[i], 3);
		else
			memcpy(pairs[i], "pp", 3);
	}
	for (i = 0; i < 3; i++) {
		if (split(need_line(t, "box bounds"), fld, 3) != 2)
			terr(t, "box bounds: expected 'lo hi'");
		box[2 * i] = field_double(t, fld[0], "box lo");
		box[2 * i + 1] = field_double(t, fld[1], "box hi");
		if (!(box[2 * i + 1] > box[2 * i]))
			terr(t, "box bounds: hi must exceed lo");
	}
	dump_item(t, "ATOMS");
	nf = split(t->line + 12, fld, 4096);
	if (nf > 4096)
		terr(t, "too many columns");
	for (i = 0; i < nf; i++) {
		static const char *names[][3] = {
			{ "x", "xs", "xu" }, { "y", "ys", "yu" }, { "z", "zs", "zu" } };
		int a;
		role[i] = C_OTHER;
		if (!strcmp(fld[i], "id")) role[i] = C_ID;
		else if (!strcmp(fld[i], "type")) role[i] = C_TYPE;
		else if (!strcmp(fld[i], "radius")) role[i] = C_R;
		else if (!strcmp(fld[i], "diameter")) role[i] = C_D;
		for (a = 0; a < 3; a++) {
			if (!strcmp(fld[i], names[a][0]) || !strcmp(fld[i], names[a][2]))
				role[i] = C_X + a;
			if (!strcmp(fld[i], names[a][1])) {
				role[i] = C_X + a;
				scaled[a] = 1;
			}
			unwrapped |= !strcmp(fld[i], names[a][2]);
		}
		if (role[i] != C_OTHER && have[role[i]]++)
			terr(t, "column '%s' given twice", fld[i]);
	}
	if (have[C_R] && have[C_D])
		terr(t, "both radius and diameter columns");
	for (i = C_X; i <= C_Z; i++)
		if (!have[i])
			terr(t, "ITEM: ATOMS has no %c coordinate column", 'x' + i - C_X);
	if (!have[C_R] && !have[C_D] && !(t->radius > 0))
		terr(t, "ITEM: ATOMS has no radius or diameter column "
		    "(give gh-read --radius R)");

	/* columns grow as the rows arrive: NUMBER OF ATOMS far above the rows
	 * is an error on the line where they end, not a huge allocation */
	n = (size_t)natoms;
	p = table_add(t, f, GH_PARTICLES, n < 65536 ? n : 65536);
	id = col_add(t, p, "id", GH_I64);
	type = col_add(t, p, "type", GH_I32);
	for (i = 0; i < 3; i++)
		xyz[i] = col_add(t, p, gh_xyz_col[i], GH_F64);
	r = col_add(t, p, "r", GH_F64);
	for (i = 0; i < nf; i++) {
		col[i] = NULL;
		if (role[i] == C_OTHER) {
			if (gh_col_get(p, fld[i]))
				terr(t, "column '%s' clashes with a toolkit column", fld[i]);
			col[i] = col_add(t, p, fld[i], GH_F64);
		}
	}
	/* copy the names now: fld points into the line buffer */
	{
		char *names[4096], *nb;
		size_t len = 0;
		for (i = 0; i < nf; i++)
			len += strlen(fld[i]) + 1;
		nb = hold(t, emalloc(len));
		for (i = 0, len = 0; i < nf; i++) {
			names[i] = strcpy(nb + len, fld[i]);
			len += strlen(fld[i]) + 1;
		}
		line0 = t->lineno + 1;
		for (k = 0; k < n; k++) {
			s = need_line(t, "atom rows");
			if (k == p->nrows) {
				size_t cap = k < n / 2 ? 2 * k : n;
				grow_table(p, cap);
				id = gh_col_get(p, "id")->data;
				type = gh_col_get(p, "type")->data;
				for (i = 0; i < 3; i++)
					xyz[i] = gh_col_get(p, gh_xyz_col[i])->data;
				r = gh_col_get(p, "r")->data;
				for (i = 0; i < nf; i++)
					if (role[i] == C_OTHER)
						col[i] = gh_col_get(p, names[i])->data;
			}
			if (!strncmp(s, "ITEM:", 5))
				terr(t, "fewer atom rows than NUMBER OF ATOMS (%lld)", natoms);
			int got = split(s, fld, nf);
			if (got != nf)
				terr(t, "expected %d columns, found %s%d", nf,
				    got > nf ? "more than " : "", got > nf ? nf : got);
			for (i = 0; i < nf; i++) {
				switch (role[i]) {
				case C_ID: id[k] = field_int(t, fld[i], "id"); break;
				case C_TYPE: type[k] = (int32_t)field_int(t, fld[i], "type"); break;
				case C_R: r[k] = field_double(t, fld[i], names[i]); break;
				case C_D: r[k] = 0.5 * field_double(t, fld[i], names[i]); break;
				case C_OTHER: col[i][k] = field_double(t, fld[i], names[i]); break;
				default:
					xyz[role[i] - C_X][k] = field_double(t, fld[i], names[i]);
				}
			}
			if (!have[C_ID]) id[k] = (int64_t)k + 1;
			if (!have[C_TYPE]) type[k] = 1;
			if (!have[C_R] && !have[C_D]) r[k] = t->radius;
		}
		release(t, nb);
	}
	if (next_line(t)) {
		if (strncmp(t->line, "ITEM: TIMESTEP", 14) && !is_blank(t->line))
			terr(t, "more atom rows than NUMBER OF ATOMS (%lld)", natoms);
		t->pushed = 1;
	}
	for (i = 0; i < 3; i++)
		if (scaled[i])
			for (k = 0; k < n; k++)
				xyz[i][k] = box[2 * i] + xyz[i][k] * (box[2 * i + 1] - box[2 * i]);
	check_particles(t, p, line0);
	gh_meta_setf(f, "timestep", "%lld", step);
	gh_meta_set_domain(f, box);
	{
		const char *flags[3] = { pairs[0], pairs[1], pairs[2] };
		gh_meta_set_boundary(f, flags);
	}
	if (unwrapped)
		gh_meta_set(f, "coordinates", "unwrapped");
	return 1;
}

/* ---- plain x y z r ----------------------------------------------------- */
static int
xyzr_frame(gh_text *t, gh_frame *f)
{
	size_t n = 0, cap = 0, k;
	double *v = NULL;
	char *fld[8];
	gh_table *p;
	int64_t *id;
	int32_t *type;
	double *c[4];
	long line0 = 0;
	int i;

	if (t->frames)
		return 0;
	while (next_line(t)) {
		char *s = skipws(t->line), *h = strchr(s, '#');
		if (h)
			*h = 0;
		if (is_blank(s))
			continue;
		if (!line0)
			line0 = t->lineno;
		if (split(s, fld, 4) != 4)
			terr(t, "expected 4 columns: x y z r");
		if (n == cap) {
			cap = cap ? 2 * cap : 1024;
			unhold(t, v);
			v = hold(t, ereallocarray(v, cap, 4 * sizeof *v));
		}
		for (i = 0; i < 4; i++)
			v[4 * n + i] = field_double(t, fld[i], i == 3 ? "r" : i == 0 ?
			    "x" : i == 1 ? "y" : "z");
		if (!(v[4 * n + 3] > 0))
			terr(t, "radius must be positive, got %g", v[4 * n + 3]);
		n++;
	}
	if (!n)
		terr(t, "no particles");
	p = table_add(t, f, GH_PARTICLES, n);
	id = col_add(t, p, "id", GH_I64);
	type = col_add(t, p, "type", GH_I32);
	for (i = 0; i < 3; i++)
		c[i] = col_add(t, p, gh_xyz_col[i], GH_F64);
	c[3] = col_add(t, p, "r", GH_F64);
	for (k = 0; k < n; k++) {
		id[k] = (int64_t)k + 1;
		type[k] = 1;
		for (i = 0; i < 4; i++)
			c[i][k] = v[4 * k + i];
	}
	release(t, v);
	gh_meta_set(f, "timestep", "0");
	{
		static const char *ff[3] = { "ff", "ff", "ff" };
		gh_meta_set_boundary(f, ff);
	}
	return 1;
}

/* ---- the toolkit's tsv view (gh-cat) --------------------------------- */
static int
tsv_meta_line(char *s, char **key, char **val)
{
	char *eq;

	if (s[0] != '#' || s[1] != ' ' || !(eq = strstr(s + 2, " = ")))
		return 0;
	*key = s + 2;
	*eq = 0;
	*val = eq + 3;
	return !strchr(*key, ' ') && **key;
}

static void
tsv_table(gh_text *t, gh_frame *f, const char *name)
{
	char *fld[1024], *types[1024];
	int ntypes = -1, nf, i, typ[1024];
	char *tline = NULL;
	size_t n = 0, cap = 0;
	unsigned char **data;
	gh_table *tab;

	if (gh_table_get(f, name))
		terr(t, "table '%s' given twice in one frame", name);
	if (!next_line(t))
		terr(t, "table '%s': missing header line", name);
	if (!strncmp(t->line, "# types", 7)) {
		tline = hold(t, estrdup(t->line + 7));
		ntypes = split(tline, types, 1024);
		if (!next_line(t))
			terr(t, "table '%s': missing header line", name);
	}
	if (t->line[0] == '#')
		terr(t, "table '%s': expected a header line of column names", name);
	tab = table_add(t, f, name, 0);
	nf = split(t->line, fld, 1024);
	if (nf < 1 || nf > 1024)
		terr(t, "table '%s': bad header line", name);
	if (ntypes >= 0 && ntypes != nf)
		terr(t, "table '%s': %d types for %d columns", name, ntypes, nf);
	for (i = 0; i < nf; i++) {
		typ[i] = ntypes >= 0 ? gh_type_parse(types[i]) : GH_F64;
		if (!typ[i])
			terr(t, "table '%s': unknown column type '%s'", name, types[i]);
		if (gh_col_get(tab, fld[i]))
			terr(t, "table '%s': duplicate column '%s'", name, fld[i]);
		col_add(t, tab, fld[i], typ[i]);
	}
	release(t, tline);
	if (!strcmp(name, "particles"))
		t->prow0 = t->lineno + 1;
	data = t->data = emalloc(nf * sizeof *data);
	for (i = 0; i < nf; i++)
		data[i] = NULL;
	t->ndata = nf;
	while (next_line(t)) {
		if (t->line[0] == '#') {
			t->pushed = 1;
			break;
		}
		if (is_blank(t->line))
			continue;
		if (split(t->line, fld, nf) != nf)
			terr(t, "table '%s': expected %d columns", name, nf);
		if (n == cap) {
			cap = cap ? 2 * cap : 1024;
			for (i = 0; i < nf; i++)
				data[i] = ereallocarray(data[i], cap, 8);
		}
		for (i = 0; i < nf; i++) {
			const char *cn = tab->cols[i].name;
			unsigned char *d = data[i] + n * gh_type_size(typ[i]);
			double dv;
			int64_t iv;
			switch (typ[i]) {
			case GH_F64:
				if (!parse_double(fld[i], &dv) && strcmp(fld[i], "inf") &&
				    strcmp(fld[i], "-inf"))
					terr(t, "column '%s': not a number: '%.40s'", cn, fld[i]);
				dv = strtod(fld[i], NULL);
				memcpy(d, &dv, 8);
				break;
			case GH_F32: {
				float fv;
				if (!parse_double(fld[i], &dv))
					terr(t, "column '%s': not a number: '%.40s'", cn, fld[i]);
				fv = strtof(fld[i], NULL);
				memcpy(d, &fv, 4);
				break;
			}
			default:
				iv = field_int(t, fld[i], cn);
				if ((typ[i] == GH_I32 && (iv < INT32_MIN || iv > INT32_MAX)) ||
				    (typ[i] == GH_U8 && (iv < 0 || iv > 255)))
					terr(t, "column '%s': integer out of range", cn);
				if (typ[i] == GH_I64) memcpy(d, &iv, 8);
				else if (typ[i] == GH_I32) { int32_t v = (int32_t)iv; memcpy(d, &v, 4); }
				else { uint8_t v = (uint8_t)iv; memcpy(d, &v, 1); }
			}
		}
		n++;
	}
	tab->nrows = n;
	for (i = 0; i < nf; i++) {
		free(tab->cols[i].data);
		tab->cols[i].data = data[i] ? data[i] : emalloc(1);
	}
	free(data);
	t->data = NULL;
	t->ndata = 0;
}

static int
tsv_frame(gh_text *t, gh_frame *f)
{
	char *key, *val;
	int started = 0;

	while (next_line(t)) {
		if (is_blank(t->line))
			continue;
		if (!strncmp(t->line, "# frame", 7)) {
			if (started) {
				t->pushed = 1;
				break;
			}
			started = 1;
		} else if (!strncmp(t->line, "# table ", 8)) {
			char *name = hold(t, estrdup(skipws(t->line + 8)));
			started = 1;
			tsv_table(t, f, name);
			release(t, name);
		} else if (tsv_meta_line(t->line, &key, &val)) {
			started = 1;
			gh_meta_set(f, key, val);
		} else if (t->line[0] != '#') {
			terr(t, "row outside a table (missing '# table NAME' line)");
		}
	}
	if (!started)
		return 0;
	if (gh_table_get(f, GH_PARTICLES))
		check_particles(t, gh_table_get(f, GH_PARTICLES), t->prow0);
	return 1;
}

int
gh_text_next(gh_text *t, gh_frame *f)
{
	int ok, k;

	gh_frame_init(f);
	if (setjmp(t->fail)) {      /* t is on the heap: defined here */
		for (k = 0; k < 4; k++) {
			free(t->tmp[k]);
			t->tmp[k] = NULL;
		}
		for (k = 0; t->data && k < t->ndata; k++)
			free(t->data[k]);
		free(t->data);
		t->data = NULL;
		t->ndata = 0;
		gh_frame_free(f);
		return -1;
	}
	if (t->format == FMT_AUTO) {
		while (next_line(t) && is_blank(t->line))
			;
		if (t->eof)
			terr(t, "empty input");
		t->pushed = !t->eof;
		if (!strncmp(t->line, "ITEM:", 5))
			t->format = FMT_DUMP;
		else if (!strncmp(t->line, "# frame", 7) || !strncmp(t->line, "# table", 7))
			t->format = FMT_TSV;
		else
			t->format = FMT_XYZR;
	}
	switch (t->format) {
	case FMT_DUMP: ok = dump_frame(t, f); break;
	case FMT_TSV: ok = tsv_frame(t, f); break;
	default: ok = xyzr_frame(t, f); break;
	}
	if (!ok && !t->frames)
		terr(t, "no frames in input");
	if (ok) {
		t->frames++;
		if (t->format != FMT_TSV)
			gh_meta_set(f, "source", t->name);
	}
	return ok;
}

void
gh_text_set_radius(gh_text *t, double r)
{
	t->radius = r;
}
