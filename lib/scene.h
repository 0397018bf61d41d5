/* The scene's own header, not the library's (gh.h has scene_*): what
 * scene.c, resolve.c and scenemeta.c share. */
#ifndef GH_SCENE_H
#define GH_SCENE_H

#include "gh.h"

/* a gas of the table (resolve.c) */
struct gas {
	const char *name;
	double k0, t0, n, dmol, gamma, prandtl, accom;
};

/* resolve.c: the gas of a name, NULL if none */
const struct gas *scene_gas(const char *name);

/* scene.c: the material entry of a type, created when asked */
gh_material *scene_material(gh_material *mat, int *nmat, int32_t type,
    int create);
/* the effects by bit: gas, rarefaction, radiation */
extern const char *scene_effect_names[3];

#endif
