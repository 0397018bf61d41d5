/* CSV particle files (EDEM and Yade exports, pandas' to_csv) into a frame.
 *
 * One frame per file.  Leading lines that start with '#' and blank lines
 * are skipped; the first other line is the header.  The separator is ','
 * or ';', whichever the header holds more of (outside quotes); with ';'
 * a decimal comma is accepted (1,5 is 1.5).  Fields may be quoted with
 * "..." ("" inside is a quote).  Column names as in dumps: x y z, radius
 * or r, diameter, id, type (any case; "Position X", pos_x and position_x
 * are x); an unnamed first column (pandas' index: "" or "Unnamed: 0") is
 * ignored; every other column is carried along as f64 under its name
 * (white space turned into '_').  Every value must be a finite number.
 * The timestep is the digits before the extension (NAME_STEP.csv).
 * Errors: -1 with "FILE:LINE: what is wrong" in gh_error(), no frame. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vtk.h"

#define MAX_COLS 256

typedef struct {
	const char *file;
	long line;
} C;

static int
cerr(C *c, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	gh_vfail_at(c->file, c->line ? c->line : -1, fmt, ap);
	va_end(ap);
	return -1;
}

/* split one line in place into fields; -1: a quote does not close */
static int
split(char *s, int sep, char **f, int max, int *quoted)
{
	int n = 0;

	for (;;) {
		char *w;
		while (*s == ' ' || *s == '\t')
			s++;
		if (n == max)
			return max + 1;
		quoted[n] = 0;
		if (*s == '"') {
			quoted[n] = 1;
			w = f[n] = ++s;
			for (;;) {
				if (!*s)
					return -1;
				if (*s == '"') {
					if (s[1] == '"') {
						*w++ = '"';
						s += 2;
						continue;
					}
					s++;
					break;
				}
				*w++ = *s++;
			}
			*w = 0;
			while (*s == ' ' || *s == '\t')
				s++;
			n++;
			if (!*s)
				return n;
			if (*s != sep)
				return -2;
			s++;
			continue;
		}
		f[n++] = s;
		while (*s && *s != sep)
			s++;
		w = s;
		while (w > f[n - 1] && (w[-1] == ' ' || w[-1] == '\t'))
			w--;
		if (!*s) {
			*w = 0;
			return n;
		}
		*w = 0;
		s++;
	}
}

static int
count_outside_quotes(const char *s, int ch)
{
	int n = 0, q = 0;

	for (; *s; s++) {
		if (*s == '"')
			q = !q;
		else if (!q && *s == ch)
			n++;
	}
	return n;
}

/* the dump name of a header field: x y z radius diameter id type, or the
 * name itself */
static const char *
canonical(const char *h, char *buf, size_t cap)
{
	static const char *alias[][2] = {
		{ "x", "x" }, { "posx", "x" }, { "positionx", "x" },
		{ "y", "y" }, { "posy", "y" }, { "positiony", "y" },
		{ "z", "z" }, { "posz", "z" }, { "positionz", "z" },
		{ "r", "radius" }, { "radius", "radius" }, { "diameter", "diameter" },
		{ "id", "id" }, { "type", "type" },
	};
	size_t k, j = 0;

	for (k = 0; h[k] && j + 1 < cap; k++)
		if (h[k] != ' ' && h[k] != '_' && h[k] != '\t')
			buf[j++] = (char)tolower((unsigned char)h[k]);
	buf[j] = 0;
	for (k = 0; k < sizeof alias / sizeof *alias; k++)
		if (!strcmp(buf, alias[k][0]))
			return alias[k][1];
	return h;
}

static int
number(C *c, char *s, int sep, const char *col, double *out)
{
	char *end, *q;

	if (!*s)
		return cerr(c, "column '%.60s': empty field", col);
	if (sep == ';' && !strchr(s, '.') && (q = strchr(s, ',')) &&
	    !strchr(q + 1, ','))
		*q = '.';
	errno = 0;
	*out = strtod(s, &end);   /* decimal only: no hex floats (#23) */
	if (end == s || *end || !isfinite(*out) || strpbrk(s, "xX"))
		return cerr(c, "column '%.60s': not a finite number: '%.40s'", col, s);
	return 0;
}

/* the file as gh_csv_read reads it */
typedef struct {
	C c;
	char *fld[MAX_COLS + 1], canon[MAX_COLS][256];
	int quoted[MAX_COLS + 1], nh, sep, skipcol;
	double *v[MAX_COLS];
	long *rowline;
	size_t np, cap;
} csv;

/* the next line at *s, its newline and CRs cut; NULL at the end */
static char *
next_line(csv *r, char **s)
{
	char *line = *s, *nl, *e;

	if (!*line)
		return NULL;
	nl = strchr(line, '\n');
	*s = nl ? nl + 1 : line + strlen(line);
	if (nl)
		*nl = 0;
	r->c.line++;
	for (e = line + strlen(line); e > line && (e[-1] == '\r'); )
		*--e = 0;
	return line;
}

/* a line with nothing but blanks, or a '#' comment */
static int
skipped(const char *t)
{
	while (*t == ' ' || *t == '\t')
		t++;
	return !*t || *t == '#';
}

/* the header: the separator, the columns' dump names; 0, -1 */
static int
header(csv *r, char *line)
{
	int ncomma = count_outside_quotes(line, ','),
	    nsemi = count_outside_quotes(line, ';'), nq = 0, nf, i;
	char **fld = r->fld, *e;

	for (e = line; *e; e++)
		nq += *e == '"';
	if (nq % 2)
		return cerr(&r->c, "header: a quote does not close");
	if (!ncomma && !nsemi)
		return cerr(&r->c, "header line without ',' or ';' (a CSV header "
		    "of column names expected)");
	r->sep = nsemi > ncomma ? ';' : ',';
	nf = split(line, r->sep, fld, MAX_COLS, r->quoted);
	if (nf < 0)
		return cerr(&r->c, "header: %s", nf == -1 ? "a quote does not close" :
		    "text after a closing quote");
	if (nf > MAX_COLS)
		return cerr(&r->c, "more than %d columns", MAX_COLS);
	for (i = 0; i < nf; i++) {
		char tmp[256];
		const char *cn;
		if (i == 0 && (!*fld[0] || !strncmp(fld[0], "Unnamed: 0", 10))) {
			r->skipcol = 0;
			continue;
		}
		if (!*fld[i])
			return cerr(&r->c, "header: column %d has no name", i + 1);
		cn = canonical(fld[i], tmp, sizeof tmp);
		if (strlen(cn) > 255)
			return cerr(&r->c, "header: column name too long");
		snprintf(r->canon[i], sizeof r->canon[i], "%s", cn);
	}
	r->nh = nf;
	return 0;
}

/* room for twice the rows; 0, -1 */
static int
grow(csv *r)
{
	long *nr;
	int i;

	r->cap = r->cap ? 2 * r->cap : 1024;
	for (i = 0; i < r->nh; i++) {
		double *nv = realloc(r->v[i], r->cap * sizeof *nv);
		if (!nv)
			return cerr(&r->c, "out of memory");
		r->v[i] = nv;
	}
	nr = realloc(r->rowline, r->cap * sizeof *nr);
	if (!nr)
		return cerr(&r->c, "out of memory");
	r->rowline = nr;
	return 0;
}

/* a row of values; 0, -1 */
static int
row(csv *r, char *line)
{
	int nf, i, nh = r->nh;

	nf = split(line, r->sep, r->fld, nh, r->quoted);
	if (nf < 0)
		return cerr(&r->c, "%s", nf == -1 ? "a quote does not close" :
		    "text after a closing quote");
	if (nf != nh)
		return cerr(&r->c, "expected %d fields, found %s%d", nh,
		    nf > nh ? "more than " : "", nf > nh ? nh : nf);
	if (r->np == r->cap && grow(r))
		return -1;
	for (i = 0; i < nh; i++) {
		if (i == r->skipcol)
			continue;
		if (number(&r->c, r->fld[i], r->sep, r->canon[i], &r->v[i][r->np]))
			return -1;
	}
	r->rowline[r->np++] = r->c.line;
	return 0;
}

/* the header and the rows of the text s; 0, -1 */
static int
lines(csv *r, char *s)
{
	char *line;

	while ((line = next_line(r, &s))) {
		if (skipped(line))
			continue;
		if (!r->nh) {
			if (header(r, line))
				return -1;
		} else if (row(r, line))
			return -1;
	}
	r->c.line = 0;
	if (!r->nh)
		return cerr(&r->c, "no header line");
	if (!r->np)
		return cerr(&r->c, "a frame with no particles (no rows under the "
		    "header)");
	return 0;
}

/* the columns read into the particles table */
static int
make(csv *r, const char *path, const gh_pread_opts *o, gh_frame *f)
{
	gh_pcol cols[MAX_COLS];
	int ncols = 0, i;
	char step[32];

	for (i = 0; i < r->nh; i++) {
		if (i == r->skipcol)
			continue;
		cols[ncols].name = r->canon[i];
		cols[ncols].ncomp = 1;
		cols[ncols].isint = 0;
		cols[ncols].d = r->v[i];
		cols[ncols].i = NULL;
		ncols++;
	}
	gh_step_from_name(path, step, sizeof step);
	return gh_particles_make(f, path, r->np, NULL, cols, ncols, step,
	    o && o->have_domain ? o->domain : NULL, o, r->rowline);
}

int
gh_csv_read(const char *path, const gh_pread_opts *o, gh_frame *f)
{
	csv rd, *r = &rd;
	size_t n, k;
	char *b, *s;
	int rc = -1;

	gh_frame_init(f);
	if (!(b = (char *)gh_slurp(path, &n)))
		return -1;
	memset(r, 0, sizeof *r);
	r->c = (C){ path, 0 };
	r->sep = ',';
	r->skipcol = -1;
	if (memchr(b, 0, n)) {
		rc = cerr(&r->c, "NUL byte: not a text file");
		goto out;
	}
	s = b;
	if (!strncmp(s, "\xef\xbb\xbf", 3))
		s += 3;
	if (lines(r, s))
		goto out;
	if (o && o->periodic && !o->have_domain) {
		rc = cerr(&r->c, "a periodic axis needs the domain, which a CSV file "
		    "does not give");
		goto out;
	}
	rc = make(r, path, o, f);
out:
	for (k = 0; k < MAX_COLS; k++)
		free(r->v[k]);
	free(r->rowline);
	free(b);
	if (rc < 0) {
		gh_frame_free(f);
		return -1;
	}
	return 1;
}
