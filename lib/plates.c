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

/* A --box is the sample's walls: every centre inside it along the walled
 * axes (a box inside the sample would put every particle on a plate, or
 * measure a slab of it as if it were the whole) */
int
gh_box_check(const gh_plates *p, int pmask, size_t np, double *const xyz[3])
{
	size_t i;
	int a;

	if (!p->have_box)
		return 0;
	for (a = 0; a < 3; a++) {
		if (pmask >> a & 1)
			continue;
		for (i = 0; i < np; i++)
			if (!(xyz[a][i] >= p->box[2 * a] && xyz[a][i] <= p->box[2 * a + 1]))
				return gh_fail_about(GH_ABOUT_BOX, "particle %zu's centre %c = %g is outside "
				    "the box [%g, %g]: the box is the sample's walls, around "
				    "every particle", i, 'x' + a, xyz[a][i], p->box[2 * a],
				    p->box[2 * a + 1]);
	}
	return 0;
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

/* particles within both plates (the rule of plates_roles without its
 * tie-break): the plates meet inside the sample */
static size_t
plates_both(const gh_plates *p, int a, const gh_net *N, const double box[6])
{
	double lo = box[2 * a], hi = box[2 * a + 1], skin = 0, cmin = INFINITY,
	    cmax = -INFINITY, rsum = 0;
	size_t i, both = 0;

	for (i = 0; i < N->np; i++) {
		rsum += N->r[i];
		cmin = fmin(cmin, N->xyz[a][i]);
		cmax = fmax(cmax, N->xyz[a][i]);
	}
	if (p->kind == BND_TOUCH)
		skin = p->value * rsum / N->np;
	for (i = 0; i < N->np; i++) {
		double x = N->xyz[a][i], r = N->r[i];
		if (p->kind == BND_TOUCH)
			both += x + r >= hi - skin && x - r <= lo + skin;
		else
			both += x >= cmax - p->value && x <= cmin + p->value;
	}
	return both;
}

int
gh_plates_check(const gh_plates *p, int ax, const gh_net *N, const double box[6],
    const signed char *role, size_t nin, size_t nout)
{
	size_t both;

	(void)role;
	if (!nin || !nout || nin + nout < N->np)
		return 0;
	if (!(both = plates_both(p, ax, N, box)))
		return 0;
	return gh_fail_about(GH_ABOUT_BOUNDARY, "%s:%g puts every particle on a plate (%zu inlet, %zu "
	    "outlet, %zu within both): nothing is left to conduct; use a thinner "
	    "%s", p->kind == BND_TOUCH ? "touch" : "layer", p->value, nin, nout, both,
	    p->kind == BND_TOUCH ? "skin" : "layer");
}

int
gh_sample_cell(const gh_frame *f, int pmask, const gh_plates *p, const gh_net *N,
    double box[6])
{
	double d[6];
	int a, st = gh_meta_domain(f, d);

	if (st < 0)
		return -1;
	if (st > 0)
		for (a = 0; a < 3; a++)
			if (!(isfinite(d[2 * a]) && isfinite(d[2 * a + 1]) &&
			    d[2 * a] < d[2 * a + 1]))
				return gh_fail("domain '%s': not a box (six finite numbers, "
				    "each low below its high)", gh_meta_get(f, "domain"));
	if (gh_box_check(p, pmask, N->np, N->xyz))
		return -1;
	sample_box(p, N->np, N->xyz, N->r, box);
	for (a = 0; a < 3; a++)
		if (pmask >> a & 1) {
			if (st == 0)
				return gh_fail("periodic axis %c needs the frame's domain "
				    "(metadata 'domain')", 'x' + a);
			box[2 * a] = d[2 * a];
			box[2 * a + 1] = d[2 * a + 1];
		}
	return 0;
}
