/* A scene resolved for a frame: which effects are included (gh-physics(7),
 * effects) and the numbers the formulas need, from the gas table. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "scene.h"

#define SIGMA 5.670374419e-8     /* Stefan-Boltzmann, W/(m2 K4) */
#define KBOLTZ 1.380649e-23      /* J/K */

/* Gas properties.  k(T) = k0 (T / T0)^n, a power law fitted to the
 * tables of Incropera et al., Fundamentals of Heat and Mass Transfer,
 * Table A.4 (250-1000 K, within about 3 %); air is anchored at the
 * paper's 0.025 W/(m K) at 293 K.  Kinetic diameters (mean free path),
 * heat capacity ratio and Prandtl number for the Smoluchowski factor;
 * accommodation coefficients typical of ceramic surfaces (Kaganer 1969). */
static const struct gas gases[] = {
	{ "air",      0.025,  293.0,  0.81, 3.66e-10, 1.40,  0.71, 0.9 },
	{ "nitrogen", 0.0240, 273.15, 0.80, 3.75e-10, 1.40,  0.72, 0.9 },
	{ "argon",    0.0164, 273.15, 0.80, 3.64e-10, 5.0 / 3, 0.67, 0.9 },
	{ "helium",   0.1422, 273.15, 0.71, 2.19e-10, 5.0 / 3, 0.67, 0.3 },
	{ "custom",   -1,     293.0,  0,    3.66e-10, 1.40,  0.71, 0.9 },
	{ "vacuum",   0,      293.0,  0,    0,        1.40,  0.71, 0.9 },
};

const struct gas *
scene_gas(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof gases / sizeof *gases; i++)
		if (!strcmp(gases[i].name, name))
			return &gases[i];
	return NULL;
}

/* Resolve a scene for a frame of mean radius rmean: which effects are
 * included, and the numbers the formulas need. */
int
scene_resolve(const gh_scene *s, double rmean, gh_physics *p)
{
	const struct gas *g = scene_gas(s->gas);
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
			    "effects=+%s does not apply", scene_effect_names[s->force_on & EFF_GAS ? 0 :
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
			snprintf(buf + n, len - n, ",%s", scene_effect_names[k]);
		}
	return buf;
}

int
scene_wants_near(const gh_physics *p)
{
	return (p->effects & (EFF_GAS | EFF_RADIATION)) != 0;
}
