/* The sample box and the Dirichlet particles of an axis
 * (man/gh-physics.7, the boundary conditions): inlet at the high face,
 * outlet at the low face. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

int
axis_parse(int c)
{
	return c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
}

/* "xz" -> bits 0 and 2; "none" -> 0; -1 if not axes */
int
axes_parse(const char *s)
{
	int m = 0;

	if (!strcmp(s, "none"))
		return 0;
	if (!*s)
		return -1;
	for (; *s; s++) {
		if (axis_parse(*s) < 0)
			return -1;
		m |= 1 << axis_parse(*s);
	}
	return m;
}

void
sample_box(const gh_plates *p, size_t np, double *const xyz[3],
    const double *r, double box[6])
{
	size_t i;
	int a;

	if (p->have_box) {
		memcpy(box, p->box, 6 * sizeof *box);
		return;
	}
	for (a = 0; a < 3; a++) {
		box[2 * a] = INFINITY;
		box[2 * a + 1] = -INFINITY;
		for (i = 0; i < np; i++) {
			box[2 * a] = fmin(box[2 * a], xyz[a][i] - r[i]);
			box[2 * a + 1] = fmax(box[2 * a + 1], xyz[a][i] + r[i]);
		}
	}
}

/* A particle on both plates (a sample one particle thick) goes to the
 * face its centre is nearer to; an exact tie goes to the inlet. */
void
plates_roles(const gh_plates *p, int a, size_t np, double *const xyz[3],
    const double *r, const double box[6], signed char *role,
    size_t *nin, size_t *nout)
{
	double lo = box[2 * a], hi = box[2 * a + 1], skin = 0, cmin = INFINITY,
	    cmax = -INFINITY, rsum = 0;
	const double *x = xyz[a];
	size_t i;

	for (i = 0; i < np; i++) {
		rsum += r[i];
		cmin = fmin(cmin, x[i]);
		cmax = fmax(cmax, x[i]);
	}
	if (p->kind == BND_TOUCH)
		skin = p->value * (np ? rsum / np : 0);
	*nin = *nout = 0;
	for (i = 0; i < np; i++) {
		int in, out;
		if (p->kind == BND_TOUCH) {
			in = x[i] + r[i] >= hi - skin;
			out = x[i] - r[i] <= lo + skin;
		} else {
			in = x[i] >= cmax - p->value;
			out = x[i] <= cmin + p->value;
		}
		if (in && out) {
			in = hi - x[i] <= x[i] - lo;
			out = !in;
		}
		role[i] = in ? 1 : out ? -1 : 0;
		*nin += in;
		*nout += out;
	}
}
