/* The scene's own header, not the library's (gh.h has scene_*): what
 * scene.c, resolve.c and scenemeta.c share. */
#ifndef GH_SCENE_H
#define GH_SCENE_H

#include <stddef.h>

#include "gh.h"

/* a gas of the table (resolve.c) */
struct gas {
	const char *name;
	double k0, t0, n, dmol, gamma, prandtl, accom;
};

/* ---- scene.c: the keys ------------------------------------------------- */
enum { SK_REAL, SK_WORD, SK_TYPED, SK_OTHER };  /* a key's kind */
enum { SR_GE = 1, SR_POS = 2, SR_IN = 3, SR_OPEN = 4 }; /* a number's range */
enum { REC_NEVER, REC_ALWAYS, REC_CHANGED };    /* in the stream's record */
typedef struct gh_scene_key gh_scene_key;
struct gh_scene_key {           /* one key of gh-scene(5): see scene.c */
	const char *name;
	int kind;               /* SK_* */
	size_t off;             /* its field: in gh_scene (SK_TYPED: gh_material) */
	int range;              /* SR_*, with lo and hi (SK_REAL, SK_TYPED) */
	double lo, hi;
	double dflt;            /* SK_REAL: the default; SK_WORD: its index */
	const char *unset;      /* shown while not given; NULL: the number */
	const char *const *words; /* SK_WORD: the values, NULL-terminated */
	/* NULL: the kind's own; 1 set, 0 with a message in err */
	int (*parse)(gh_scene *, const gh_scene_key *, const char *val,
	    char *err, size_t errlen);
	/* NULL: the kind's own; kf the conductivity in use, or < 0 */
	void (*print)(const gh_scene *, const gh_scene_key *, double kf,
	    char *v, size_t n);
	int record;             /* REC_* */
};
extern const gh_scene_key scene_keys[];
extern const size_t scene_nkeys;
/* the row of key (KEY.TYPE: *type the text after the dot), NULL if none */
const gh_scene_key *scene_key(const char *key, const char **type);
/* the value of one key as the stream writes it; kf the conductivity in
 * use (gas.k), or < 0 for the scene's own; "?" for no such key */
void scene_value(const gh_scene *, double kf, const char *key, char *v,
    size_t n);

/* resolve.c: the gas of a name, NULL if none */
const struct gas *scene_gas(const char *name);

/* the material entry of a type, created when asked */
gh_material *scene_material(gh_material *mat, int *nmat, int32_t type,
    int create);
/* the effects by bit: gas, rarefaction, radiation */
extern const char *scene_effect_names[3];

#endif
