/* Fields of a text line: white space, splitting in place, and numbers
 * (a fast exact path for short decimals, else strtod; integers through
 * strtoll), with the error naming the column. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "text.h"

char *
text_skipws(char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return s;
}

/* s split in place into at most max whitespace-separated fields */
int
text_split(char *s, char **f, int max)
{
	int n = 0;

	for (;;) {
		s = text_skipws(s);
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

int
text_blank(const char *s)
{
	return !*text_skipws((char *)s);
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
text_decimal(const char *s, double *out)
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

double
text_double(gh_text *t, const char *s, const char *col)
{
	double v;

	if (text_decimal(s, &v))
		return v;
	if (!parse_double(s, &v))
		text_fail(t, "column '%s': not a finite number: '%.40s'", col, s);
	return v;
}

int64_t
text_int(gh_text *t, const char *s, const char *col)
{
	char *end;
	long long v;

	errno = 0;
	v = strtoll(s, &end, 10);
	if (end == s || *end || errno)
		text_fail(t, "column '%s': not an integer: '%.40s'", col, s);
	return v;
}
