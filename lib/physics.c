/* The physics (man/gh-physics.7): scenes and the effects they call for,
 * the scene's record in the stream, the resistance of one edge, the
 * network's answers (k from heat, the directed resistances), the sample's
 * geometry (porosity, coordination, fabric) and the theoretical bounds.
 * Every formula the tools print is here, and only here. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "gh.h"

#define SIGMA 5.670374419e-8     /* Stefan-Boltzmann, W/(m2 K4) */
#define KBOLTZ 1.380649e-23      /* J/K */
#define BETA_B 100.0             /* end of the contact blend (gh-physics(7)) */

/* Gas properties.  k(T) = k0 (T / T0)^n, a power law fitted to the
 * tables of Incropera et al., Fundamentals of Heat and Mass Transfer,
 * Table A.4 (250-1000 K, within about 3 %); air is anchored at the
 * paper's 0.025 W/(m K) at 293 K.  Kinetic diameters (mean free path),
 * heat capacity ratio and Prandtl number for the Smoluchowski factor;
 * accommodation coefficients typical of ceramic surfaces (Kaganer 1969). */
static const struct gas {
	const char *name;
	double k0, t0, n, dmol, gamma, prandtl, accom;
} gases[] = {
	{ "air",      0.025,  293.0,  0.81, 3.66e-10, 1.40,  0.71, 0.9 },
	{ "nitrogen", 0.0240, 273.15, 0.80, 3.75e-10, 1.40,  0.72, 0.9 },
	{ "argon",    0.0164, 273.15, 0.80, 3.64e-10, 5.0 / 3, 0.67, 0.9 },
	{ "helium",   0.1422, 273.15, 0.71, 2.19e-10, 5.0 / 3, 0.67, 0.3 },
	{ "custom",   -1,     293.0,  0,    3.66e-10, 1.40,  0.71, 0.9 },
	{ "vacuum",   0,      293.0,  0,    0,        1.40,  0.71, 0.9 },
};

static const struct gas *
gas_find(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof gases / sizeof *gases; i++)
		if (!strcmp(gases[i].name, name))
			return &gases[i];
	return NULL;
}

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

static const char *effect_names[] = { "gas", "rarefaction", "radiation" };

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
			if (!strcmp(n, effect_names[k]))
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
static gh_material *
material(gh_material *mat, int *nmat, int32_t type, int create)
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
	if (!(m = material(s->mat, &s->nmat, (int32_t)type, 1))) {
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
		if (!gas_find(val)) {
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

/* Resolve a scene for a frame of mean radius rmean: which effects are
 * included, and the numbers the formulas need. */
int
scene_resolve(const gh_scene *s, double rmean, gh_physics *p)
{
	const struct gas *g = gas_find(s->gas);
	double kf, accom, eps;
	int eff = 0;

	memset(p, 0, sizeof *p);
	kf = s->kf >= 0 ? s->kf : g->k0 >= 0 ? g->k0 * pow(s->temperature / g->t0, g->n) : -1;
	if (kf < 0)
		return gh_fail("scene: gas = custom needs gas.k");
	if (!strcmp(s->gas, "vacuum"))
		kf = 0;
	if (kf > 0)
		eff |= EFF_GAS;
	eff = (eff | (s->force_on & EFF_GAS)) & ~(s->force_off & EFF_GAS);
	if ((eff & EFF_GAS) && !(kf > 0))
		return gh_fail("scene: effect gas forced on, but the gas conductivity is 0");
	p->network = s->network;
	p->kf_gas = kf;
	p->rho = s->rho;
	p->cp = s->cp;
	p->nmat = s->nmat;
	memcpy(p->mat, s->mat, sizeof p->mat);
	p->particle_model = s->particle_model;
	p->particle_chi = s->particle_chi > 0 ? s->particle_chi : s->chi;
	if (s->network == NETWORK_LIGGGHTS) {
		/* LIGGGHTS' conductance: its own contact area, no gas, nothing
		 * across a gap (gh-physics(7), the LIGGGHTS model) */
		if (s->force_on)
			return gh_fail("scene: network=liggghts has contact conduction only: "
			    "effects=+%s does not apply", effect_names[s->force_on & EFF_GAS ? 0 :
			    s->force_on & EFF_RAREFACTION ? 1 : 2]);
		if (s->particle_model != PARTICLE_BATCHELOR || s->particle_chi > 0)
			return gh_fail("scene: network=liggghts has no particle resistance: "
			    "particle.model and particle.chi do not apply");
		if (s->rc_model != RC_GEOMETRIC || s->young_sim > 0 || s->young_real > 0)
			return gh_fail("scene: network=liggghts takes LIGGGHTS' contact area "
			    "(contact_area overlap): contact.radius=hertz, young.sim and "
			    "young.real do not apply");
		p->ks = s->ks;
		p->chi = s->chi;
		p->rc_model = RC_GEOMETRIC;
		p->rc_scale = 1;
		return 0;
	}
	if (eff & EFF_GAS) {       /* the models' range: k_s > k_f */
		int k;
		if (!(s->ks > kf))
			return gh_fail("scene: solid.k = %g is not above the gas conductivity "
			    "k_f = %g W/(m K): the contact and gap models need k_s > k_f "
			    "(gh-physics(7)); use gas=vacuum or effects=-gas to leave the gas out",
			    s->ks, kf);
		for (k = 0; k < s->nmat; k++)
			if (s->mat[k].k > 0 && !(s->mat[k].k > kf))
				return gh_fail("scene: solid.k.%ld = %g is not above the gas "
				    "conductivity k_f = %g W/(m K): the contact and gap models "
				    "need k_s > k_f (gh-physics(7))", (long)s->mat[k].type,
				    s->mat[k].k, kf);
	}
	p->ks = s->ks;
	p->kf = eff & EFF_GAS ? kf : 0;
	p->chi = s->chi;
	p->rc_model = s->rc_model;
	p->rc_scale = s->young_sim > 0 && s->young_real > 0 ?
	    cbrt(s->young_sim / s->young_real) : 1;

	/* rarefaction: Smoluchowski, 2 M l against the typical gap
	 * chi^2 r / 2 (mean surface separation over the chi r disc) */
	if (eff & EFF_GAS && g->dmol > 0) {
		accom = s->accommodation > 0 ? s->accommodation : g->accom;
		p->mfp = KBOLTZ * s->temperature /
		    (sqrt(2.0) * M_PI * g->dmol * g->dmol * s->pressure);
		p->M = (2 - accom) / accom * 2 * g->gamma / (g->gamma + 1) / g->prandtl;
		p->rare_ratio = 2 * p->M * p->mfp / (s->chi * s->chi * rmean / 2);
		if (p->rare_ratio > s->tol)
			eff |= EFF_RAREFACTION;
	}
	if (eff & EFF_GAS)
		eff = (eff | (s->force_on & EFF_RAREFACTION)) & ~(s->force_off & EFF_RAREFACTION);
	else
		eff &= ~EFF_RAREFACTION;
	if ((eff & EFF_RAREFACTION) && !(p->M > 0))
		return gh_fail("scene: rarefaction needs a gas with a mean free path");

	/* radiation: two grey plates, 4 sigma eps' T^3 over the chi r disc,
	 * against the conduction through the two particles */
	eps = s->emissivity / (2 - s->emissivity);
	p->rad_ratio = 8 * SIGMA * eps * pow(s->temperature, 3) * rmean / s->ks;
	if (p->rad_ratio > s->tol)
		eff |= EFF_RADIATION;
	eff = (eff | (s->force_on & EFF_RADIATION)) & ~(s->force_off & EFF_RADIATION);
	if (eff & EFF_RADIATION)
		p->hrad = 4 * SIGMA * eps * pow(s->temperature, 3);
	p->effects = eff;
	return 0;
}

char *
effects_string(int effects, char *buf, size_t len)
{
	int k;

	snprintf(buf, len, "contact");
	for (k = 0; k < 3; k++)
		if (effects & (1 << k)) {
			size_t n = strlen(buf);
			snprintf(buf + n, len - n, ",%s", effect_names[k]);
		}
	return buf;
}

int
scene_wants_near(const gh_physics *p)
{
	return (p->effects & (EFF_GAS | EFF_RADIATION)) != 0;
}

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
			m = material(c.mat, &c.nmat, (int32_t)type, 0);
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
				    s->force_off & (1 << k) ? '-' : '+', effect_names[k]);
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
	g = gas_find(s->gas);
	table = g->k0 >= 0 ? g->k0 * pow(s->temperature / g->t0, g->n) : -1;
	if (have_kf && kf != table && !(kf == 0 && (s->force_off & EFF_GAS)))
		s->kf = kf;
	return 1;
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

/* ---- one edge ---------------------------------------------------------- */
double
pair_rij(double ri, double rj)
{
	return 2 * ri * rj / (ri + rj);
}

/* Radius of the intersection circle of two spheres, written with the gap
 * h = d - ri - rj as one factor so that tiny overlaps keep their digits:
 * 4 d^2 rc^2 = (-h)(d - ri + rj)(d + ri - rj)(d + ri + rj). */
double
contact_radius_geom(double d, double ri, double rj)
{
	double h = d - ri - rj, q;

	if (h >= 0)
		return 0;
	q = -h * (d - ri + rj) * (d + ri - rj) * (d + ri + rj);
	return q > 0 ? sqrt(q) / (2 * d) : 0;
}

double
contact_radius(const gh_physics *p, double d, double h, double ri, double rj)
{
	double rc;

	if (h >= 0)
		return 0;
	if (p->rc_model == RC_HERTZ)
		rc = sqrt(-h * ri * rj / (ri + rj));
	else
		rc = contact_radius_geom(d, ri, rj);
	return rc * p->rc_scale;
}

double
resist_particle(const gh_physics *p, double rn, double rij)
{
	double a = p->chi * rij;

	return rn / (M_PI * p->ks * a * a);
}

static double
blend(double beta, double at1, double atB)
{
	return at1 + (beta - 1) / (BETA_B - 1) * (atB - at1);
}

/* gas conductance of a contact (gh-physics(7), gas in a contact) */
static double
g_contact(double kf, double ks, double rc, double rij)
{
	double alpha = ks / kf, beta = alpha * rc / rij, lc, dl;

	if (beta < 1) {
		lc = 0.22 * beta * beta;
		dl = -0.05 * beta * beta;
	} else if (beta >= BETA_B) {
		lc = 2 * beta / M_PI;
		dl = -2 * log(beta);
	} else {
		lc = blend(beta, 0.22, 2 * BETA_B / M_PI);
		dl = blend(beta, -0.05, -2 * log(BETA_B));
	}
	return M_PI * kf * rij * (lc + dl + 2 * log(alpha));
}

/* gas conductance of a near-contact (gh-physics(7), near-contacts) */
static double
g_near(double kf, double ks, double h, double chi, double rij)
{
	double alpha = ks / kf, a2 = alpha * alpha, kappa = a2 * h / rij;

	if (kappa >= 1)
		return M_PI * kf * rij * log1p(chi * chi * rij / h);
	return M_PI * kf * rij * ((1 - kappa) * log(a2) + kappa * log1p(chi * chi * a2));
}

/* R_m of an edge: h the gap (< 0 contact), rc the contact radius.  Gas
 * (reduced by rarefaction) and radiation are conductances in parallel;
 * INFINITY when nothing crosses a gap. */
static double
resist_middle_k(const gh_physics *p, double ks, double h, double rc, double rij)
{
	double g = 0, kf = p->kf;

	if (kf > 0 && (p->effects & EFF_RAREFACTION)) {
		double delta = (h > 0 ? h : 0) + p->chi * p->chi * rij / 2;
		kf /= 1 + 2 * p->M * p->mfp / delta;
	}
	if (h < 0)
		g = kf > 0 ? g_contact(kf, ks, rc, rij) : 2 * ks * rc;
	else if (kf > 0)
		g = g_near(kf, ks, h, p->chi, rij);
	if (p->hrad > 0)
		g += p->hrad * M_PI * p->chi * p->chi * rij * rij;
	return g > 0 ? 1 / g : INFINITY;
}

double
resist_middle(const gh_physics *p, double h, double rc, double rij)
{
	return resist_middle_k(p, p->ks, h, rc, rij);
}

/* ---- several materials (gh-physics(7)) -------------------------------- */
static const gh_material *
material_of(const gh_physics *p, int type)
{
	int lo = 0, hi = p->nmat - 1;

	while (lo <= hi) {         /* sorted by type */
		int mid = (lo + hi) / 2;
		if (p->mat[mid].type == type)
			return &p->mat[mid];
		if (p->mat[mid].type < type) lo = mid + 1;
		else hi = mid - 1;
	}
	return NULL;
}

double
particle_k(const gh_physics *p, int type)
{
	const gh_material *m = material_of(p, type);

	return m && m->k > 0 ? m->k : p->ks;
}

double
particle_rho(const gh_physics *p, int type)
{
	const gh_material *m = material_of(p, type);

	return m && m->rho > 0 ? m->rho : p->rho;
}

double
particle_cp(const gh_physics *p, int type)
{
	const gh_material *m = material_of(p, type);

	return m && m->cp > 0 ? m->cp : p->cp;
}

double
particle_capacity(const gh_physics *p, int type, double r)
{
	return particle_rho(p, type) * particle_cp(p, type) * 4.0 / 3.0 * M_PI * (r * r * r);
}

double
pair_k(double ki, double kj)
{
	return ki == kj ? ki : 2 * ki * kj / (ki + kj);
}

double
scene_mean_ks(const gh_physics *p, size_t np, const int32_t *type, const double *r)
{
	double num = 0, den = 0, k0 = particle_k(p, type && np ? type[0] : 1);
	int same = 1;
	size_t i;

	for (i = 0; i < np; i++) {
		double k = type ? particle_k(p, type[i]) : k0, v = r[i] * r[i] * r[i];
		same &= k == k0;
		num += k * v;
		den += v;
	}
	return same || !(den > 0) ? k0 : num / den;
}

int32_t *
particle_types(gh_table *t)
{
	gh_col *c = gh_col_get(t, "type");
	int32_t *type = emalloc((t->nrows ? t->nrows : 1) * sizeof *type);
	size_t i;

	for (i = 0; i < t->nrows; i++) {
		double v = c ? gh_col_value(c, i) : 1;
		if (!(v == floor(v) && v >= INT32_MIN && v <= INT32_MAX)) {
			free(type);
			gh_fail("particle %zu: type %g is not an integer", i, v);
			return NULL;
		}
		type[i] = (int32_t)v;
	}
	return type;
}

/* LIGGGHTS 3.8.0 fix heat/gran/conduction, contact_area overlap
 * (src/fix_heat_gran_conduction.cpp lines 442-488, gh-physics(7)): the
 * contact area A = pi min(r_i, r_j)^2 when the centre distance is below
 * the larger radius, else the intersection circle's, in LIGGGHTS' own
 * expression; h = 4 k_i k_j / (k_i + k_j) sqrt(A) */
static double
liggghts_area(double d, double ri, double rj)
{
	double rmin = ri < rj ? ri : rj;

	if (d < fmax(ri, rj))
		return M_PI * rmin * rmin;
	return -M_PI / 4.0 * ((d - ri - rj) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj)) /
	    (d * d);
}

int
edge_resistance(const gh_physics *p, double ki, double kj, double ri, double rj,
    double d, double h, gh_edge_r *e)
{
	double rij = pair_rij(ri, rj), a, kij;

	if (p->network == NETWORK_LIGGGHTS) {
		double A, hc;
		if (!(h < 0))      /* contacts only: d < r_i + r_j */
			return 0;
		A = liggghts_area(d, ri, rj);
		hc = 4 * ki * kj / (ki + kj) * sqrt(A);
		e->rc = sqrt(A / M_PI);
		e->Rpi = e->Rpj = 0;
		e->Rm = e->R = 1 / hc;
		return 1;
	}
	if (h >= 0 && !scene_wants_near(p))
		return 0;          /* nothing crosses the gap */
	e->rc = contact_radius(p, d, h, ri, rj);
	if (p->particle_model == PARTICLE_NONE) {
		e->Rpi = e->Rpj = 0;
	} else {
		a = p->particle_chi * rij;
		e->Rpi = ri / (M_PI * ki * a * a);
		e->Rpj = rj / (M_PI * kj * a * a);
	}
	kij = pair_k(ki, kj);
	e->Rm = resist_middle_k(p, kij, h, e->rc, rij);
	e->R = e->Rpi + e->Rm + e->Rpj;
	return 1;
}

/* ---- bounds (gh-physics(7), bounds) ------------------------------------ */
double
bound_series(double n, double ks, double kf)
{
	return 1 / ((1 - n) / ks + n / kf);
}

double
bound_parallel(double n, double ks, double kf)
{
	return (1 - n) * ks + n * kf;
}

double
bound_geometric(double n, double ks, double kf)
{
	return pow(ks, 1 - n) * pow(kf, n);
}

/* Hashin-Shtrikman with phase 1 (fraction f1, conductivity k1) as matrix */
double
bound_hs(double f1, double k1, double k2)
{
	double f2 = 1 - f1;

	return k1 * (1 + 3 * f2 * (k2 - k1) / (3 * k1 + f1 * (k2 - k1)));
}

/* k = (1/3) ((1-n)/(2k+ks) + n/(2k+kf))^-1, by bisection on [kmin, kmax] */
double
bound_self_consistent(double n, double ks, double kf)
{
	double lo = fmin(ks, kf), hi = fmax(ks, kf), mid = lo;
	int i;

	for (i = 0; i < 200 && hi - lo > 0; i++) {
		mid = 0.5 * (lo + hi);
		if (mid == lo || mid == hi)
			break;
		if (mid - 1 / (3 * ((1 - n) / (2 * mid + ks) + n / (2 * mid + kf))) > 0)
			hi = mid;
		else
			lo = mid;
	}
	return mid;
}

/* ---- the network's answers (gh-physics(7), the network) ---------------- */
/* Fourier's law over the sample: heat q through area A under dT over L */
double
k_from_heat(double q, double area, double dT, double L)
{
	return q / area / (dT / L);
}

/* the heat through area A under gradient G in a medium of conductivity k */
double
heat_from_k(double k, double gradient, double area)
{
	return k * gradient * area;
}

/* an edge's resistance seen along an axis: R_d = R |cos theta| */
double
directed_edge_resistance(double R, double cos_axis)
{
	return R * fabs(cos_axis);
}

/* the local resistance of a node, its in-edges in parallel (Eq. 4 of the
 * paper); INFINITY for a node no edge enters */
double
resist_local(double sum_in_conductance)
{
	return sum_in_conductance > 0 ? 1 / sum_in_conductance : INFINITY;
}

/* the resistors (least paths inlet -> outlet) in parallel */
double
resist_parallel(double sum_conductance)
{
	return sum_conductance > 0 ? 1 / sum_conductance : INFINITY;
}

/* ---- the sample (gh-physics(7), the sample) ---------------------------- */
/* volume of the cap of a sphere (radius r) beyond a plane at distance c
 * from its centre (c may be negative) */
double
sphere_cap_volume(double r, double c)
{
	double hgt;

	if (c >= r)
		return 0;
	if (c <= -r)
		return 4.0 / 3 * M_PI * r * r * r;
	hgt = r - c;
	return M_PI * hgt * hgt * (3 * r - hgt) / 3;
}

/* lens of two overlapping spheres at centre distance d */
double
lens_volume(double r1, double r2, double d)
{
	double t = r1 + r2 - d;

	if (t <= 0)
		return 0;
	return M_PI * t * t * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 +
	    6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
}

/* mechanical coordination, Thornton (2000): Z_m = (2C - N1) / (N - N0 - N1),
 * N0 and N1 the particles with no and with one contact */
double
z_mech(size_t np, size_t nc, size_t n0, size_t n1)
{
	return np > n0 + n1 ? (2.0 * nc - n1) / (double)(np - n0 - n1) : 0;
}

/* scalar anisotropy of a fabric tensor F (trace 1): a = sqrt(3/2 a_ij a_ij),
 * a_ij = 15/2 dev(F) (Ouadfel and Rothenburg 2001); 0 when isotropic */
double
fabric_anisotropy(double F[3][3])
{
	double dd = 0, dev;
	int a, b;

	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++) {
			dev = 7.5 * (F[a][b] - (a == b) / 3.0);
			dd += dev * dev;
		}
	return sqrt(1.5 * dd);
}

/* Porosity of the box: sphere volumes less the caps beyond each face
 * (exact for a sphere crossing one face; a sphere crossing two faces has
 * their common corner removed twice), less the lens of every contact
 * (when the view has edges with their geometry). */
double
sample_porosity(const gh_net *N, const double box[6])
{
	double solid = 0, vbox = 1;
	size_t i;
	int a;

	for (a = 0; a < 3; a++)
		vbox *= box[2 * a + 1] - box[2 * a];
	for (i = 0; i < N->np; i++) {
		double v = 4.0 / 3 * M_PI * N->r[i] * N->r[i] * N->r[i];
		for (a = 0; a < 3; a++) {
			v -= sphere_cap_volume(N->r[i], box[2 * a + 1] - N->xyz[a][i]);
			v -= sphere_cap_volume(N->r[i], N->xyz[a][i] - box[2 * a]);
		}
		solid += v > 0 ? v : 0;
	}
	if (N->h)
		for (i = 0; i < N->ne; i++)
			if (N->h[i] < 0)
				solid -= lens_volume(N->r[N->i[i]], N->r[N->j[i]], N->d[i]);
	return 1 - solid / vbox;
}
