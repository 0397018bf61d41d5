/* The scene's record in the stream: the "scene" and "effects" metadata
 * written and read back, and a frame's scene with a tool's options
 * applied (scene_for_frame, with what they changed). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "scene.h"

/* ---- the scene in the stream ------------------------------------------
 * "scene" holds the keys of gh-scene(5) as key=value words.  The first
 * eleven always (gas.k the conductivity in use: the gas table's value at
 * the temperature reads back as "from the table"); gas.accommodation,
 * effects and effects.tol only when they differ from the defaults. */
static const char *const base_keys[] = { "solid.k", "gas", "gas.k",
	"gas.pressure", "temperature", "emissivity", "chi", "cutoff",
	"contact.radius", "young.sim", "young.real" };

/* the value of one key, as written in the stream; kf the conductivity in
 * use (gas.k), or < 0 for the scene's own */
static void
scene_value(const gh_scene *s, double kf, const char *key, char *v, size_t n)
{
	if (!strcmp(key, "solid.k")) snprintf(v, n, "%.17g", s->ks);
	else if (!strcmp(key, "gas")) snprintf(v, n, "%s", s->gas);
	else if (!strcmp(key, "gas.k")) {
		if (kf >= 0 || s->kf >= 0) snprintf(v, n, "%.17g", kf >= 0 ? kf : s->kf);
		else snprintf(v, n, "(gas table)");
	}
	else if (!strcmp(key, "gas.pressure")) snprintf(v, n, "%.17g", s->pressure);
	else if (!strcmp(key, "temperature")) snprintf(v, n, "%.17g", s->temperature);
	else if (!strcmp(key, "emissivity")) snprintf(v, n, "%.17g", s->emissivity);
	else if (!strcmp(key, "chi")) snprintf(v, n, "%.17g", s->chi);
	else if (!strcmp(key, "cutoff")) snprintf(v, n, "%.17g", s->cutoff);
	else if (!strcmp(key, "contact.radius"))
		snprintf(v, n, "%s", s->rc_model == RC_HERTZ ? "hertz" : "geometric");
	else if (!strcmp(key, "young.sim")) snprintf(v, n, "%.17g", s->young_sim);
	else if (!strcmp(key, "young.real")) snprintf(v, n, "%.17g", s->young_real);
	else if (!strcmp(key, "gas.accommodation")) {
		if (s->accommodation > 0) snprintf(v, n, "%.17g", s->accommodation);
		else snprintf(v, n, "(gas table)");
	}
	else if (!strcmp(key, "effects.tol")) snprintf(v, n, "%.17g", s->tol);
	else if (!strcmp(key, "network")) snprintf(v, n, "%s", network_name(s->network));
	else if (!strcmp(key, "particle.model"))
		snprintf(v, n, "%s", s->particle_model == PARTICLE_NONE ? "none" : "batchelor");
	else if (!strcmp(key, "particle.chi")) {
		if (s->particle_chi > 0) snprintf(v, n, "%.17g", s->particle_chi);
		else snprintf(v, n, "(chi)");
	}
	else if (!strcmp(key, "solid.rho")) snprintf(v, n, "%.17g", s->rho);
	else if (!strcmp(key, "solid.cp")) snprintf(v, n, "%.17g", s->cp);
	else if (!strncmp(key, "solid.", 6) && strchr(key + 6, '.')) {
		/* solid.k.TYPE and the like: "(solid.k)" when not given */
		const char *t = strchr(key + 6, '.');
		gh_material *m = NULL;
		gh_scene c = *s;
		long type;
		double x = 0;
		if (parse_long(t + 1, &type) && type >= INT32_MIN && type <= INT32_MAX)
			m = scene_material(c.mat, &c.nmat, (int32_t)type, 0);
		if (m)
			x = key[6] == 'k' ? m->k : key[6] == 'r' ? m->rho : m->cp;
		if (x > 0) snprintf(v, n, "%.17g", x);
		else snprintf(v, n, "(%.*s)", (int)(t - key), key);
	}
	else if (!strcmp(key, "effects")) {
		size_t k, m = 0;
		v[0] = 0;
		for (k = 0; k < 3; k++)
			if ((s->force_on | s->force_off) & (1 << k)) {
				snprintf(v + m, n - m, "%s%c%s", m ? "," : "",
				    s->force_off & (1 << k) ? '-' : '+', scene_effect_names[k]);
				m = strlen(v);
			}
		if (!m)
			snprintf(v, n, "auto");
	} else snprintf(v, n, "?");
}

void
gh_meta_set_scene(gh_frame *f, const gh_scene *s, const gh_physics *p)
{
	char buf[2048 + GH_MAX_TYPES * 3 * 48], v[256];
	size_t k, m = 0;
	gh_scene d;

	scene_default(&d);
	for (k = 0; k < sizeof base_keys / sizeof *base_keys; k++) {
		scene_value(s, p->network == NETWORK_LIGGGHTS ? p->kf_gas : p->kf,
		    base_keys[k], v, sizeof v);
		m += snprintf(buf + m, sizeof buf - m, "%s%s=%s", k ? " " : "",
		    base_keys[k], v);
	}
	if (s->accommodation > 0) {
		scene_value(s, -1, "gas.accommodation", v, sizeof v);
		m += snprintf(buf + m, sizeof buf - m, " gas.accommodation=%s", v);
	}
	if (s->force_on || s->force_off) {
		scene_value(s, -1, "effects", v, sizeof v);
		m += snprintf(buf + m, sizeof buf - m, " effects=%s", v);
	}
	if (s->tol != d.tol) {
		scene_value(s, -1, "effects.tol", v, sizeof v);
		m += snprintf(buf + m, sizeof buf - m, " effects.tol=%s", v);
	}
	/* the keys of several materials and of the transient, only when
	 * given: a scene without them is recorded as it always was */
	if (s->network != NETWORK_PAPER)
		m += snprintf(buf + m, sizeof buf - m, " network=%s", network_name(s->network));
	if (s->particle_model != PARTICLE_BATCHELOR)
		m += snprintf(buf + m, sizeof buf - m, " particle.model=none");
	if (s->particle_chi > 0)
		m += snprintf(buf + m, sizeof buf - m, " particle.chi=%.17g", s->particle_chi);
	if (s->rho != d.rho)
		m += snprintf(buf + m, sizeof buf - m, " solid.rho=%.17g", s->rho);
	if (s->cp != d.cp)
		m += snprintf(buf + m, sizeof buf - m, " solid.cp=%.17g", s->cp);
	for (k = 0; k < (size_t)s->nmat; k++) {
		const gh_material *t = &s->mat[k];
		if (t->k > 0)
			m += snprintf(buf + m, sizeof buf - m, " solid.k.%ld=%.17g", (long)t->type, t->k);
		if (t->rho > 0)
			m += snprintf(buf + m, sizeof buf - m, " solid.rho.%ld=%.17g", (long)t->type, t->rho);
		if (t->cp > 0)
			m += snprintf(buf + m, sizeof buf - m, " solid.cp.%ld=%.17g", (long)t->type, t->cp);
	}
	gh_meta_set(f, "scene", buf);
}

void
gh_meta_set_effects(gh_frame *f, const gh_scene *s, const gh_physics *p)
{
	char e[128];

	gh_meta_set(f, "effects", effects_string(p->effects, e, sizeof e));
	gh_meta_setf(f, "effects.criteria", "rarefaction=%.6g radiation=%.6g tol=%.6g",
	    p->rare_ratio, p->rad_ratio, s->tol);
}

int
gh_meta_scene(const gh_frame *f, gh_scene *s)
{
	const char *m = gh_meta_get(f, "scene");
	char *copy, *tok, *save = NULL, *eq, err[256];
	const struct gas *g;
	double kf = -1, table;
	int have_kf = 0;

	scene_default(s);
	if (!m)
		return 0;
	copy = estrdup(m);
	for (tok = strtok_r(copy, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
		if (!(eq = strchr(tok, '='))) {
			free(copy);
			return gh_fail("'scene' metadata: expected key=value, got '%.40s'", tok);
		}
		*eq++ = 0;
		if (!strcmp(tok, "gas.k")) {          /* decided below */
			if (!parse_double(eq, &kf) || kf < 0) {
				free(copy);
				return gh_fail("'scene' metadata: gas.k: not a conductivity");
			}
			have_kf = 1;
			continue;
		}
		if ((!strcmp(tok, "young.sim") || !strcmp(tok, "young.real")) &&
		    !strcmp(eq, "0"))
			continue;                          /* 0: not given */
		if (!scene_set(s, tok, eq, err, sizeof err)) {
			free(copy);
			return gh_fail("'scene' metadata: %s", err);
		}
	}
	free(copy);
	g = scene_gas(s->gas);
	table = g->k0 >= 0 ? g->k0 * pow(s->temperature / g->t0, g->n) : -1;
	if (have_kf && kf != table && !(kf == 0 && (s->force_off & EFF_GAS)))
		s->kf = kf;
	return 1;
}

int
scene_for_frame(const gh_frame *f, const gh_scene_args *a, gh_scene *s,
    char *changed, size_t len)
{
	gh_scene before;
	char err[256], v0[256], v1[256];
	int had, k, j;
	size_t m = 0;

	if (changed && len)
		changed[0] = 0;
	if ((had = gh_meta_scene(f, s)) < 0)
		return -1;
	before = *s;
	for (k = 0; k < a->n; k++)
		if (!scene_set(s, a->key[k], a->val[k], err, sizeof err))
			return gh_fail("%s", err);
	if (!had || !changed)
		return had;
	for (k = 0; k < a->n; k++) {          /* each key once, its final value */
		for (j = k + 1; j < a->n && strcmp(a->key[j], a->key[k]); j++)
			;
		if (j < a->n)
			continue;
		scene_value(&before, -1, a->key[k], v0, sizeof v0);
		scene_value(s, -1, a->key[k], v1, sizeof v1);
		if (strcmp(v0, v1) && m < len)
			m += snprintf(changed + m, len - m, "%s%s %s -> %s", m ? ", " : "",
			    a->key[k], v0, v1);
	}
	return had;
}
