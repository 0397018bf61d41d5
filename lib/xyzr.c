/* Plain x y z r columns: one frame, '#' comments and blank lines skipped,
 * ids 1..n and type 1. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "text.h"

int
text_xyzr_frame(gh_text *t, gh_frame *f)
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
	while (text_line(t)) {
		char *s = text_skipws(t->line), *h = strchr(s, '#');
		if (h)
			*h = 0;
		if (text_blank(s))
			continue;
		if (!line0)
			line0 = t->lineno;
		if (text_split(s, fld, 4) != 4)
			text_fail(t, "expected 4 columns: x y z r");
		if (n == cap) {
			cap = cap ? 2 * cap : 1024;
			text_unhold(t, v);
			v = text_hold(t, ereallocarray(v, cap, 4 * sizeof *v));
		}
		for (i = 0; i < 4; i++)
			v[4 * n + i] = text_double(t, fld[i], i == 3 ? "r" : i == 0 ?
			    "x" : i == 1 ? "y" : "z");
		if (!(v[4 * n + 3] > 0))
			text_fail(t, "radius must be positive, got %g", v[4 * n + 3]);
		n++;
	}
	if (!n)
		text_fail(t, "no particles");
	p = text_table_add(t, f, GH_PARTICLES, n);
	id = text_col_add(t, p, "id", GH_I64);
	type = text_col_add(t, p, "type", GH_I32);
	for (i = 0; i < 3; i++)
		c[i] = text_col_add(t, p, gh_xyz_col[i], GH_F64);
	c[3] = text_col_add(t, p, "r", GH_F64);
	for (k = 0; k < n; k++) {
		id[k] = (int64_t)k + 1;
		type[k] = 1;
		for (i = 0; i < 4; i++)
			c[i][k] = v[4 * k + i];
	}
	text_release(t, v);
	gh_meta_set(f, "timestep", "0");
	{
		static const char *ff[3] = { "ff", "ff", "ff" };
		gh_meta_set_boundary(f, ff);
	}
	return 1;
}
