/* What the stages (stage.h) share: warnings routed per thread, a frame's
 * scene resolved for it, and its tilt. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stage.h"

static _Thread_local gh_warn_fn *warn_fn;
static _Thread_local void *warn_ctx;

void
gh_warn_to(gh_warn_fn *fn, void *ctx)
{
	warn_fn = fn;
	warn_ctx = ctx;
}

void
gh_warn(const char *fmt, ...)
{
	char msg[2048];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (warn_fn)
		warn_fn(warn_ctx, msg);
	else
		weprintf("%s", msg);
}

double
gh_mean_radius(const gh_frame *f)
{
	gh_table *pt = gh_table_get((gh_frame *)f, GH_PARTICLES);
	double *r = pt ? gh_f64(pt, "r") : NULL, rmean = 0;
	size_t i;

	for (i = 0; r && i < pt->nrows; i++)
		rmean += r[i] / pt->nrows;
	return rmean;
}

int
gh_frame_physics(const gh_frame *f, const gh_scene_args *a, gh_scene *s,
    gh_physics *p, char *changed, size_t len)
{
	if (scene_for_frame(f, a, s, changed, len) < 0)
		return -1;
	return scene_resolve(s, gh_mean_radius(f), p);
}

int
gh_meta_tilt(const gh_frame *f, double t[3])
{
	const char *s = gh_meta_get(f, "tilt");
	char *end;
	int a;

	t[0] = t[1] = t[2] = 0;
	if (!s)
		return 0;
	for (a = 0; a < 3; a++) {
		t[a] = strtod(s, &end);
		if (end == s || !isfinite(t[a]) || strpbrk(s, "xX"))
			return gh_fail("metadata tilt '%.60s': three numbers xy xz yz "
			    "expected", s);
		s = end;
	}
	if (*s)
		return gh_fail("metadata tilt: junk after xy xz yz");
	return t[0] != 0 || t[1] != 0 || t[2] != 0;
}

int
gh_refuse_tilt(const gh_frame *f, const char *about, const char *what)
{
	double t[3];
	int rc = gh_meta_tilt(f, t);

	if (rc > 0)
		return gh_fail_about(about, "a tilted (triclinic) cell, tilt xy xz "
		    "yz = %g %g %g: "
		    "%s supports only orthogonal boxes (gh-format(5), TILTED CELLS)",
		    t[0], t[1], t[2], what);
	return rc;
}

const char *
gh_axes_name(int mask, char buf[4])
{
	int a, n = 0;

	for (a = 0; a < 3; a++)
		if (mask >> a & 1)
			buf[n++] = 'x' + a;
	buf[n] = 0;
	return n ? buf : "none";
}
