/* api_opts.c: the API's options, "key=value" strings named like the
 * tools' long options, and the scene's entries (granheat(3)). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- options: "key=value" ------------------------------------------------ */

/* the value of the last key=value for key, or NULL */
const char *
api_opt(const char *const *o, const char *key)
{
	const char *v = NULL;
	size_t n = strlen(key);

	for (; o && *o; o++)
		if (!strncmp(*o, key, n) && (*o)[n] == '=')
			v = *o + n + 1;
	return v;
}

/* every option is key=value with a key of known (NULL-terminated) */
int
api_opts_check(const char *stage, const char *const *o, const char *const *known)
{
	for (; o && *o; o++) {
		const char *eq = strchr(*o, '=');
		size_t n = eq ? (size_t)(eq - *o) : strlen(*o);
		const char *const *k;
		for (k = known; *k; k++)
			if (strlen(*k) == n && !strncmp(*k, *o, n))
				break;
		if (!*k)
			return gh_fail("%s: unknown option '%.*s'", stage, (int)n, *o);
		if (!eq)
			return gh_fail("%s: option '%s' needs a value (%s=...)", stage, *o, *o);
	}
	return 0;
}

/* 0 absent, 1 set, -1 not a number */
int
api_opt_num(const char *const *o, const char *key, double *v)
{
	const char *s = api_opt(o, key);

	if (!s)
		return 0;
	if (!parse_double(s, v))
		return gh_fail("%s: not a number: '%s'", key, s);
	return 1;
}

int
api_opt_flag(const char *const *o, const char *key)
{
	const char *s = api_opt(o, key);

	return s && strcmp(s, "0") && strcmp(s, "false") && strcmp(s, "no");
}

/* axes=x|xz|a|xyz into a[3]; 0, -1 */
int
api_opt_axes(const char *const *o, int a[3])
{
	const char *s = api_opt(o, "axes"), *p;

	a[0] = a[1] = a[2] = 0;
	if (!s)
		return gh_fail("give the axes (axes=x, xz, xyz or a)");
	if (!strcmp(s, "a")) {
		a[0] = a[1] = a[2] = 1;
		return 0;
	}
	for (p = s; *p; p++) {
		if (axis_parse(*p) < 0)
			return gh_fail("axes: x, y, z, or a, not '%s'", s);
		a[axis_parse(*p)] = 1;
	}
	if (!*s)
		return gh_fail("axes: x, y, z, or a, not ''");
	return 0;
}

/* boundary=touch:SKIN|layer:DEPTH, box=xlo,...,zhi (tools/tool.c's
 * opt_plates, as statuses) */
int
api_opt_plates(const char *const *o, gh_plates *p)
{
	const char *arg, *v;
	char *end;
	int i;

	if ((arg = api_opt(o, "boundary"))) {
		v = strchr(arg, ':');
		if (!strncmp(arg, "touch", 5) && (!arg[5] || v == arg + 5)) {
			p->kind = BND_TOUCH;
			v = v ? v + 1 : "0.5";
		} else if (!strncmp(arg, "layer:", 6)) {
			p->kind = BND_LAYER;
			v++;
		} else {
			return gh_fail("boundary: touch:SKIN or layer:DEPTH, not '%s'", arg);
		}
		if (!parse_double(v, &p->value))
			return gh_fail("boundary: not a number: '%s'", v);
		if (p->value < 0)
			return gh_fail("boundary: negative skin or depth");
	}
	if (!(arg = api_opt(o, "box")))
		return 0;
	for (i = 0; i < 6; i++) {
		p->box[i] = strtod(arg, &end);
		if (end == arg || (i < 5 && *end != ',') || (i == 5 && *end) ||
		    !isfinite(p->box[i]) || strpbrk(arg, "xX"))
			return gh_fail("box: expected xlo,xhi,ylo,yhi,zlo,zhi");
		arg = end + 1;
	}
	for (i = 0; i < 3; i++)
		if (!(p->box[2 * i + 1] > p->box[2 * i]))
			return gh_fail("box: hi must exceed lo");
	p->have_box = 1;
	return 0;
}

/* periodic=AXES|none: the mask, or -1 when absent; -2 bad */
int
api_opt_periodic(const char *const *o)
{
	const char *s = api_opt(o, "periodic");
	int m;

	if (!s)
		return -1;
	if ((m = axes_parse(s)) < 0) {
		gh_fail("periodic: axes from xyz (e.g. xy), or none, not '%s'", s);
		return -2;
	}
	return m;
}

/* the scene's "key=value" and "@FILE" entries */
int
api_scene_args(const char *const *scene, gh_scene_args *a)
{
	memset(a, 0, sizeof *a);
	for (; scene && *scene; scene++)
		if ((**scene == '@' ? scene_args_load(a, *scene + 1) :
		    scene_args_set(a, *scene)) < 0) {
			scene_args_free(a);
			return -1;
		}
	return 0;
}
