/* Plain x y z r columns: one frame, '#' comments and blank lines skipped,
 * ids 1..n and type 1; the table built and checked by particles.c, as the
 * VTK and CSV readers' are. */
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "vtk.h"

int
text_xyzr_frame(gh_text *t, gh_frame *f)
{
	static const char *names[4] = { "x", "y", "z", "r" };
	size_t n = 0, cap = 0;
	double *v[4] = { NULL, NULL, NULL, NULL };
	long *line = NULL;
	gh_pcol cols[4];
	char *fld[8];
	int i;

	if (t->frames)
		return 0;
	while (text_line(t)) {
		char *s = text_skipws(t->line), *h = strchr(s, '#');
		if (h)
			*h = 0;
		if (text_blank(s))
			continue;
		if (text_split(s, fld, 4) != 4)
			text_fail(t, "expected 4 columns: x y z r");
		if (n == cap) {
			cap = cap ? 2 * cap : 1024;
			for (i = 0; i < 4; i++) {
				text_unhold(t, v[i]);
				v[i] = text_hold(t, ereallocarray(v[i], cap, sizeof *v[i]));
			}
			text_unhold(t, line);
			line = text_hold(t, ereallocarray(line, cap, sizeof *line));
		}
		for (i = 0; i < 4; i++)
			v[i][n] = text_double(t, fld[i], names[i]);
		line[n++] = t->lineno;
	}
	for (i = 0; i < 4; i++)
		cols[i] = (gh_pcol){ names[i], 1, 0, v[i], NULL };
	if (gh_particles_make(f, t->name, n, NULL, cols, 4, "0", NULL, NULL, line))
		text_failed(t);
	for (i = 0; i < 4; i++)
		text_release(t, v[i]);
	text_release(t, line);
	return 1;
}
