/* Scenes (gh-scene(5)): the defaults, one key=value into a scene with its
 * value checked, scene files, and a tool's scene options (--scene FILE,
 * --set key=value) kept to be applied to each frame's scene. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "scene.h"

void
scene_default(gh_scene *s)
{
	memset(s, 0, sizeof *s);
	s->ks = 3;
	strcpy(s->gas, "air");
	s->kf = -1;               /* from the table: 0.025 at 293 K */
	s->pressure = 101325;
	s->temperature = 293;
	s->emissivity = 0.9;
	s->chi = 0.5;
	s->cutoff = 0.5;
	s->rc_model = RC_GEOMETRIC;
	s->accommodation = -1;
	s->tol = 0.01;
	s->network = NETWORK_PAPER;
	s->rho = 2500;
	s->cp = 800;
}

static const char *const network_names[] = { "paper", "liggghts" };

const char *
network_name(int network)
{
	return network == NETWORK_LIGGGHTS ? network_names[1] : network_names[0];
}

const char *scene_effect_names[3] = { "gas", "rarefaction", "radiation" };

static int
parse_effects(gh_scene *s, const char *val, char *err, size_t errlen)
{
	char *copy = estrdup(val), *tok, *save = NULL;
	int on = 0, off = 0, k, bit;

	for (tok = strtok_r(copy, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
		int minus = *tok == '-';
		const char *n = tok + (*tok == '-' || *tok == '+');
		if (!strcmp(n, "auto") || !strcmp(n, "contact"))
			continue;
		for (k = 0, bit = 0; k < 3; k++)
			if (!strcmp(n, scene_effect_names[k]))
				bit = 1 << k;
		if (!bit) {
			snprintf(err, errlen, "effects: unknown effect '%s' "
			    "(gas, rarefaction, radiation, auto)", n);
			free(copy);
			return 0;
		}
		if (minus) off |= bit; else on |= bit;
	}
	free(copy);
	s->force_on = on;
	s->force_off = off;
	return 1;
}

static int
num(const char *val, double *out, double min, char *err, size_t errlen, const char *key)
{
	if (!parse_double(val, out) || *out < min) {
		snprintf(err, errlen, "%s: expected a number >= %g, got '%s'", key, min, val);
		return 0;
	}
	return 1;
}

/* a number in (lo, hi] (open_lo) or [lo, hi] */
static int
num_in(const char *val, double *out, double lo, int open_lo, double hi, char *err,
    size_t errlen, const char *key)
{
	double v;

	if (!parse_double(val, &v) || (open_lo ? !(v > lo) : !(v >= lo)) || !(v <= hi)) {
		snprintf(err, errlen, "%s: expected a number in %c%g, %g], got '%s'", key,
		    open_lo ? '(' : '[', lo, hi, val);
		return 0;
	}
	*out = v;
	return 1;
}

/* a number > 0 */
static int
positive(const char *val, double *out, char *err, size_t errlen, const char *key)
{
	double v;

	if (!parse_double(val, &v) || !(v > 0)) {
		snprintf(err, errlen, "%s: expected a number > 0, got '%s'", key, val);
		return 0;
	}
	*out = v;
	return 1;
}

/* the material entry of a type, created (kept sorted by type) when asked */
gh_material *
scene_material(gh_material *mat, int *nmat, int32_t type, int create)
{
	int k, m;

	for (k = 0; k < *nmat && mat[k].type < type; k++)
		;
	if (k < *nmat && mat[k].type == type)
		return &mat[k];
	if (!create || *nmat >= GH_MAX_TYPES)
		return NULL;
	for (m = *nmat; m > k; m--)
		mat[m] = mat[m - 1];
	memset(&mat[k], 0, sizeof mat[k]);
	mat[k].type = type;
	(*nmat)++;
	return &mat[k];
}

/* "solid.k.TYPE", "solid.rho.TYPE", "solid.cp.TYPE": 1 set, 0 error, -1
 * not such a key */
static int
scene_set_type(gh_scene *s, const char *key, const char *val, char *err, size_t n)
{
	static const char *const base[] = { "solid.k.", "solid.rho.", "solid.cp." };
	const char *t = NULL;
	gh_material *m;
	long type;
	double v;
	int q;

	for (q = 0; q < 3; q++)
		if (!strncmp(key, base[q], strlen(base[q]))) {
			t = key + strlen(base[q]);
			break;
		}
	if (!t)
		return -1;
	if (!parse_long(t, &type) || type < INT32_MIN || type > INT32_MAX) {
		snprintf(err, n, "%s: the type after '%s' must be an integer (the dump's "
		    "type column), got '%s'", key, base[q], t);
		return 0;
	}
	if (!positive(val, &v, err, n, key))
		return 0;
	if (!(m = scene_material(s->mat, &s->nmat, (int32_t)type, 1))) {
		snprintf(err, n, "%s: at most %d particle types in a scene", key, GH_MAX_TYPES);
		return 0;
	}
	if (q == 0) m->k = v;
	else if (q == 1) m->rho = v;
	else m->cp = v;
	return 1;
}

/* Set one key; 1 ok, 0 with a message in err. */
int
scene_set(gh_scene *s, const char *key, const char *val, char *err, size_t n)
{
	int t;

	if (!strcmp(key, "solid.k"))
		return num(val, &s->ks, 1e-300, err, n, key);
	if (!strcmp(key, "solid.rho"))
		return positive(val, &s->rho, err, n, key);
	if (!strcmp(key, "solid.cp"))
		return positive(val, &s->cp, err, n, key);
	if ((t = scene_set_type(s, key, val, err, n)) >= 0)
		return t;
	if (!strcmp(key, "particle.model")) {
		if (!strcmp(val, "batchelor")) s->particle_model = PARTICLE_BATCHELOR;
		else if (!strcmp(val, "none")) s->particle_model = PARTICLE_NONE;
		else {
			snprintf(err, n, "particle.model: batchelor or none, not '%s'", val);
			return 0;
		}
		return 1;
	}
	if (!strcmp(key, "particle.chi"))
		return num_in(val, &s->particle_chi, 0, 1, 100, err, n, key);
	if (!strcmp(key, "network")) {
		if (!strcmp(val, "paper")) s->network = NETWORK_PAPER;
		else if (!strcmp(val, "liggghts")) s->network = NETWORK_LIGGGHTS;
		else {
			snprintf(err, n, "network: paper or liggghts, not '%s'", val);
			return 0;
		}
		return 1;
	}
	if (!strcmp(key, "gas")) {
		if (!scene_gas(val)) {
			snprintf(err, n, "gas: unknown gas '%s' (air, helium, nitrogen, "
			    "argon, vacuum, custom)", val);
			return 0;
		}
		snprintf(s->gas, sizeof s->gas, "%s", val);
		s->kf = -1;
		return 1;
	}
	if (!strcmp(key, "gas.k"))
		return num(val, &s->kf, 0, err, n, key);
	if (!strcmp(key, "gas.pressure"))
		return num(val, &s->pressure, 1e-300, err, n, key);
	if (!strcmp(key, "gas.accommodation"))
		return num(val, &s->accommodation, 1e-6, err, n, key) &&
		    (s->accommodation <= 1 || (snprintf(err, n, "%s: at most 1", key), 0));
	if (!strcmp(key, "temperature"))
		return num(val, &s->temperature, 1e-300, err, n, key);
	if (!strcmp(key, "emissivity"))
		return num_in(val, &s->emissivity, 0, 0, 1, err, n, key);
	if (!strcmp(key, "chi"))
		return num_in(val, &s->chi, 0, 1, 1, err, n, key);
	if (!strcmp(key, "cutoff"))
		return num(val, &s->cutoff, 0, err, n, key);
	if (!strcmp(key, "young.sim"))
		return num(val, &s->young_sim, 1e-300, err, n, key);
	if (!strcmp(key, "young.real"))
		return num(val, &s->young_real, 1e-300, err, n, key);
	if (!strcmp(key, "effects.tol"))
		return num(val, &s->tol, 0, err, n, key);
	if (!strcmp(key, "effects"))
		return parse_effects(s, val, err, n);
	if (!strcmp(key, "contact.radius")) {
		if (!strcmp(val, "geometric")) s->rc_model = RC_GEOMETRIC;
		else if (!strcmp(val, "hertz")) s->rc_model = RC_HERTZ;
		else {
			snprintf(err, n, "contact.radius: geometric or hertz, not '%s'", val);
			return 0;
		}
		return 1;
	}
	snprintf(err, n, "unknown scene key '%s'", key);
	return 0;
}

static char *
trim(char *s)
{
	char *e;

	while (*s == ' ' || *s == '\t')
		s++;
	e = s + strlen(s);
	while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\n' || e[-1] == '\r'))
		*--e = 0;
	return s;
}

/* Read a scene file: "key = value" lines, '#' comments; each pair to
 * fn(arg, key, value), which returns 0 or a message in err. */
static int
scene_file(const char *path, int (*fn)(void *, const char *, const char *, char *,
    size_t), void *arg)
{
	FILE *fp = fopen(path, "r");
	char *line = NULL, err[256], *eq, *h, *l;
	size_t cap = 0;
	ssize_t len;
	long ln = 0;
	int rc = 0;

	if (!fp)
		return gh_fail("%s: cannot open: %s", path, strerror(errno));
	for (;;) {                 /* lines of any length */
		errno = 0;
		if ((len = getline(&line, &cap, fp)) == -1) {
			if (errno == ENOMEM)
				rc = gh_fail("%s:%ld: out of memory for the line", path, ln + 1);
			break;
		}
		ln++;
		if (strlen(line) != (size_t)len) {
			rc = gh_fail("%s:%ld: a NUL byte in the line", path, ln);
			break;
		}
		if ((h = strchr(line, '#')))
			*h = 0;
		if (!*(l = trim(line)))
			continue;
		if (!(eq = strchr(l, '='))) {
			rc = gh_fail("%s:%ld: expected 'key = value'", path, ln);
			break;
		}
		*eq = 0;
		if (!fn(arg, trim(l), trim(eq + 1), err, sizeof err)) {
			rc = gh_fail("%s:%ld: %s", path, ln, err);
			break;
		}
	}
	if (!rc && ferror(fp))
		rc = gh_fail("%s: read error", path);
	free(line);
	fclose(fp);
	return rc;
}

static int
set_one(void *s, const char *key, const char *val, char *err, size_t n)
{
	return scene_set(s, key, val, err, n);
}

int
scene_load(gh_scene *s, const char *path)
{
	return scene_file(path, set_one, s);
}

/* ---- a tool's scene options ------------------------------------------- */
static void
args_add(gh_scene_args *a, const char *key, const char *val)
{
	a->key = ereallocarray(a->key, a->n + 1, sizeof *a->key);
	a->val = ereallocarray(a->val, a->n + 1, sizeof *a->val);
	a->key[a->n] = estrdup(key);
	a->val[a->n] = estrdup(val);
	a->n++;
}

int
scene_args_set(gh_scene_args *a, const char *kv)
{
	const char *eq = strchr(kv, '=');
	char key[128], err[256];
	gh_scene scratch;

	if (!eq || eq == kv || (size_t)(eq - kv) >= sizeof key)
		return gh_fail("--set: expected key=value, got '%s'", kv);
	memcpy(key, kv, eq - kv);
	key[eq - kv] = 0;
	scene_default(&scratch);
	if (!scene_set(&scratch, key, eq + 1, err, sizeof err))
		return gh_fail("--set: %s", err);
	args_add(a, key, eq + 1);
	return 0;
}

static int
args_one(void *arg, const char *key, const char *val, char *err, size_t n)
{
	gh_scene scratch;

	scene_default(&scratch);
	if (!scene_set(&scratch, key, val, err, n))
		return 0;
	args_add(arg, key, val);
	return 1;
}

int
scene_args_load(gh_scene_args *a, const char *path)
{
	return scene_file(path, args_one, a);
}

void
scene_args_free(gh_scene_args *a)
{
	int k;

	for (k = 0; k < a->n; k++) {
		free(a->key[k]);
		free(a->val[k]);
	}
	free(a->key);
	free(a->val);
	memset(a, 0, sizeof *a);
}
