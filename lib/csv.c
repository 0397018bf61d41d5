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
 * Errors: "FILE:LINE: what is wrong", GH_PREAD_ERR, no frame. */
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
	char *msg;
	size_t msglen;
	long line;
} C;

static int
cerr(C *c, const char *fmt, ...)
{
	char m[400];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(m, sizeof m, fmt, ap);
	va_end(ap);
	if (c->line)
		snprintf(c->msg, c->msglen, "%s:%ld: %s", c->file, c->line, m);
	else
		snprintf(c->msg, c->msglen, "%s: %s", c->file, m);
	return GH_PREAD_ERR;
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
	*out = strtod(s, &end);
	if (end == s || *end || !isfinite(*out))
		return cerr(c, "column '%.60s': not a finite number: '%.40s'", col, s);
	return 0;
}

int
gh_csv_read(const char *path, const gh_pread_opts *o, gh_frame *f, char *msg,
    size_t msglen)
{
	C c = { path, msg, msglen, 0 };
	size_t n, np = 0, cap = 0, k;
	char *b, *s, *line, *fld[MAX_COLS + 1], canon[MAX_COLS][256];
	char *hnames[MAX_COLS];
	int quoted[MAX_COLS + 1], nh = 0, sep = ',', skipcol = -1, i, rc = GH_PREAD_ERR;
	double *v[MAX_COLS] = { 0 };
	long *rowline = NULL;
	gh_pcol cols[MAX_COLS];
	int ncols = 0;
	char step[32];

	gh_frame_init(f);
	if (!(b = (char *)gh_slurp(path, &n, msg, msglen)))
		return GH_PREAD_ERR;
	if (memchr(b, 0, n)) {
		free(b);
		return cerr(&c, "NUL byte: not a text file");
	}
	s = b;
	if (!strncmp(s, "\xef\xbb\xbf", 3))
		s += 3;
	for (;;) {
		char *nl, *e;
		int nf;
		if (!*s)
			break;
		line = s;
		nl = strchr(s, '\n');
		s = nl ? nl + 1 : s + strlen(s);
		if (nl)
			*nl = 0;
		c.line++;
		for (e = line + strlen(line); e > line && (e[-1] == '\r'); )
			*--e = 0;
		{
			char *t = line;
			while (*t == ' ' || *t == '\t')
				t++;
			if (!*t || *t == '#')
				continue;
		}
		if (!nh) {
			/* the header */
			int ncomma = count_outside_quotes(line, ','),
			    nsemi = count_outside_quotes(line, ';');
			{
				int nq = 0;
				for (e = line; *e; e++)
					nq += *e == '"';
				if (nq % 2) {
					rc = cerr(&c, "header: a quote does not close");
					goto out;
				}
			}
			if (!ncomma && !nsemi) {
				rc = cerr(&c, "header line without ',' or ';' (a CSV header "
				    "of column names expected)");
				goto out;
			}
			sep = nsemi > ncomma ? ';' : ',';
			nf = split(line, sep, fld, MAX_COLS, quoted);
			if (nf < 0) {
				rc = cerr(&c, "header: %s", nf == -1 ? "a quote does not close" :
				    "text after a closing quote");
				goto out;
			}
			if (nf > MAX_COLS) {
				rc = cerr(&c, "more than %d columns", MAX_COLS);
				goto out;
			}
			for (i = 0; i < nf; i++) {
				if (i == 0 && (!*fld[0] || !strncmp(fld[0], "Unnamed: 0", 10))) {
					skipcol = 0;
					hnames[i] = fld[i];
					continue;
				}
				if (!*fld[i]) {
					rc = cerr(&c, "header: column %d has no name", i + 1);
					goto out;
				}
				hnames[i] = fld[i];
				{
					char tmp[256];
					const char *cn = canonical(fld[i], tmp, sizeof tmp);
					if (strlen(cn) > 255) {
						rc = cerr(&c, "header: column name too long");
						goto out;
					}
					snprintf(canon[i], sizeof canon[i], "%s", cn);
				}
			}
			nh = nf;
			continue;
		}
		nf = split(line, sep, fld, nh, quoted);
		if (nf < 0) {
			rc = cerr(&c, "%s", nf == -1 ? "a quote does not close" :
			    "text after a closing quote");
			goto out;
		}
		if (nf != nh) {
			rc = cerr(&c, "expected %d fields, found %s%d", nh,
			    nf > nh ? "more than " : "", nf > nh ? nh : nf);
			goto out;
		}
		if (np == cap) {
			cap = cap ? 2 * cap : 1024;
			for (i = 0; i < nh; i++) {
				double *nv = realloc(v[i], cap * sizeof *nv);
				if (!nv) {
					rc = cerr(&c, "out of memory");
					goto out;
				}
				v[i] = nv;
			}
			{
				long *nr = realloc(rowline, cap * sizeof *nr);
				if (!nr) {
					rc = cerr(&c, "out of memory");
					goto out;
				}
				rowline = nr;
			}
		}
		for (i = 0; i < nh; i++) {
			if (i == skipcol)
				continue;
			if (number(&c, fld[i], sep, canon[i], &v[i][np]))
				goto out;
		}
		rowline[np++] = c.line;
	}
	c.line = 0;
	if (!nh) {
		rc = cerr(&c, "no header line");
		goto out;
	}
	if (!np) {
		rc = cerr(&c, "a frame with no particles (no rows under the header)");
		goto out;
	}
	if (o && o->periodic && !o->have_domain) {
		rc = cerr(&c, "--periodic needs the domain, which a CSV file does not "
		    "give");
		goto out;
	}
	for (i = 0; i < nh; i++) {
		if (i == skipcol)
			continue;
		cols[ncols].name = canon[i];
		cols[ncols].ncomp = 1;
		cols[ncols].isint = 0;
		cols[ncols].d = v[i];
		cols[ncols].i = NULL;
		ncols++;
	}
	(void)hnames;
	gh_step_from_name(path, step, sizeof step);
	rc = gh_particles_make(f, path, np, NULL, cols, ncols, step,
	    o && o->have_domain ? o->domain : NULL, o, rowline, msg, msglen);
out:
	for (k = 0; k < MAX_COLS; k++)
		free(v[k]);
	free(rowline);
	free(b);
	if (rc != GH_PREAD_OK)
		gh_frame_free(f);
	return rc;
}
