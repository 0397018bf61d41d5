/* The physics of ../spec (physics.md): scenes and the effects they call for,
 * the resistance of one edge, and the theoretical bounds.  Every formula
 * the tools print is here, and only here. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "gh.h"

#define SIGMA 5.670374419e-8     /* Stefan-Boltzmann, W/(m2 K4) */
#define KBOLTZ 1.380649e-23      /* J/K */
#define BETA_B 100.0             /* end of the contact blend, physics.md 2a */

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

/* Set one key; 1 ok, 0 with a message in err. */
int
scene_set(gh_scene *s, const char *key, const char *val, char *err, size_t n)
{
	if (!strcmp(key, "solid.k"))
		return num(val, &s->ks, 1e-300, err, n, key);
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
		return num(val, &s->emissivity, 0, err, n, key) &&
		    (s->emissivity <= 1 || (snprintf(err, n, "%s: at most 1", key), 0));
	if (!strcmp(key, "chi"))
		return num(val, &s->chi, 1e-300, err, n, key);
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

void
scene_load(gh_scene *s, const char *path)
{
	FILE *fp = fopen(path, "r");
	char line[1024], err[256], *eq, *h;
	long ln = 0;

	if (!fp)
		eprintf("%s: cannot open:", path);
	while (fgets(line, sizeof line, fp)) {
		ln++;
		if ((h = strchr(line, '#')))
			*h = 0;
		if (!*trim(line))
			continue;
		if (!(eq = strchr(line, '=')))
			eprintf("%s:%ld: expected 'key = value'", path, ln);
		*eq = 0;
		if (!scene_set(s, trim(line), trim(eq + 1), err, sizeof err))
			eprintf("%s:%ld: %s", path, ln, err);
	}
	if (ferror(fp))
		eprintf("%s: read error:", path);
	fclose(fp);
}

/* Resolve a scene for a frame of mean radius rmean: which effects are
 * included, and the numbers the formulas need. */
void
scene_resolve(const gh_scene *s, double rmean, gh_physics *p)
{
	const struct gas *g = gas_find(s->gas);
	double kf, accom, eps;
	int eff = 0;

	memset(p, 0, sizeof *p);
	kf = s->kf >= 0 ? s->kf : g->k0 >= 0 ? g->k0 * pow(s->temperature / g->t0, g->n) : -1;
	if (kf < 0)
		eprintf("scene: gas = custom needs gas.k");
	if (!strcmp(s->gas, "vacuum"))
		kf = 0;
	if (kf > 0)
		eff |= EFF_GAS;
	eff = (eff | (s->force_on & EFF_GAS)) & ~(s->force_off & EFF_GAS);
	if ((eff & EFF_GAS) && !(kf > 0))
		eprintf("scene: effect gas forced on, but the gas conductivity is 0");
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
		eprintf("scene: rarefaction needs a gas with a mean free path");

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

void
scene_describe(const gh_scene *s, const gh_physics *p, gh_frame *f)
{
	char e[128];

	gh_meta_setf(f, "scene", "solid.k=%.17g gas=%s gas.k=%.17g gas.pressure=%.17g "
	    "temperature=%.17g emissivity=%.17g chi=%.17g cutoff=%.17g "
	    "contact.radius=%s young.sim=%.17g young.real=%.17g",
	    s->ks, s->gas, p->kf, s->pressure, s->temperature, s->emissivity,
	    s->chi, s->cutoff, s->rc_model == RC_HERTZ ? "hertz" : "geometric",
	    s->young_sim, s->young_real);
	gh_meta_set(f, "effects", effects_string(p->effects, e, sizeof e));
	gh_meta_setf(f, "effects.criteria", "rarefaction=%.6g radiation=%.6g tol=%.6g",
	    p->rare_ratio, p->rad_ratio, s->tol);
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

/* gas conductance of a contact (physics.md 2a) */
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

/* gas conductance of a near-contact (physics.md 2b) */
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
double
resist_middle(const gh_physics *p, double h, double rc, double rij)
{
	double g = 0, kf = p->kf;

	if (kf > 0 && (p->effects & EFF_RAREFACTION)) {
		double delta = (h > 0 ? h : 0) + p->chi * p->chi * rij / 2;
		kf /= 1 + 2 * p->M * p->mfp / delta;
	}
	if (h < 0)
		g = kf > 0 ? g_contact(kf, p->ks, rc, rij) : 2 * p->ks * rc;
	else if (kf > 0)
		g = g_near(kf, p->ks, h, p->chi, rij);
	if (p->hrad > 0)
		g += p->hrad * M_PI * p->chi * p->chi * rij * rij;
	return g > 0 ? 1 / g : INFINITY;
}

/* ---- bounds (physics.md 5) --------------------------------------------- */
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
