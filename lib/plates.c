/* The sample box and the Dirichlet particles of an axis (physics.md 3):
 * inlet at the high face, outlet at the low face. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

int
axis_parse(int c)
{
	return c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
}

/* -x, -y, -z, -a, or several at once (-xz): 1 if arg is such an option */
int
axes_option(const char *arg, int axes[3])
{
	if (arg[0] != '-' || !arg[1] || arg[1] == '-' ||
	    strspn(arg + 1, "xyza") != strlen(arg + 1))
		return 0;
	for (arg++; *arg; arg++) {
		if (*arg == 'a')
			axes[0] = axes[1] = axes[2] = 1;
		else
			axes[axis_parse(*arg)] = 1;
	}
	return 1;
}

void
plates_option(gh_plates *p, const char *opt, const char *arg)
{
	char *end;
	int i;

	if (!arg)
		usage_error("%s needs an argument", opt);
	if (!strcmp(opt, "--boundary")) {
		const char *v = strchr(arg, ':');
		if (!strncmp(arg, "touch", 5) && (!arg[5] || v == arg + 5)) {
			p->kind = BND_TOUCH;
			p->value = v ? opt_double(opt, v + 1) : 0.5;
		} else if (!strncmp(arg, "layer:", 6)) {
			p->kind = BND_LAYER;
			p->value = opt_double(opt, v + 1);
		} else {
			usage_error("--boundary: touch:SKIN or layer:DEPTH, not '%s'", arg);
		}
		if (p->value < 0)
			usage_error("--boundary: negative skin or depth");
		return;
	}
	/* --box xlo,xhi,ylo,yhi,zlo,zhi */
	for (i = 0; i < 6; i++) {
		p->box[i] = strtod(arg, &end);
		if (end == arg || (i < 5 && *end != ',') || (i == 5 && *end) ||
		    !isfinite(p->box[i]))
			usage_error("--box: expected xlo,xhi,ylo,yhi,zlo,zhi");
		arg = end + 1;
	}
	for (i = 0; i < 3; i++)
		if (!(p->box[2 * i + 1] > p->box[2 * i]))
			usage_error("--box: hi must exceed lo");
	p->have_box = 1;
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

/* the frame's periodic axes (bit a for axis a): gh-neighbors' record of what
 * it searched, else the dump's boundary flags */
int
frame_periodic(gh_frame *f)
{
	const char *nb = gh_meta_get(f, "neighbors"), *p, *b;
	int m = 0, a;

	if (nb && (p = strstr(nb, "periodic=")) && strlen(p) >= 12) {
		for (a = 0; a < 3; a++)
			m |= (p[9 + a] == '1') << a;
		return m;
	}
	b = gh_meta_get(f, "boundary");
	for (a = 0; b && a < 3 && strlen(b) >= 8; a++)
		m |= (b[3 * a] == 'p') << a;
	return m;
}

/* the frame's simulation domain (the dump's BOX BOUNDS, xlo xhi ... zhi):
 * 1 if the frame has one */
int
frame_domain(gh_frame *f, double d[6])
{
	const char *dom = gh_meta_get(f, "domain");

	return dom && sscanf(dom, "%lf %lf %lf %lf %lf %lf", &d[0], &d[1], &d[2],
	    &d[3], &d[4], &d[5]) == 6;
}
