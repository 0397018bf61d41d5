/* The scene's keys (gh-scene(5)) as one table: for each key its name, its
 * kind and field, the range of its value, its default, how it is parsed
 * and printed, and whether the stream's record carries it.  scene_default,
 * scene_set, scene_value and the record (scenemeta.c) all read the table;
 * none of them names a key. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

const char *scene_effect_names[3] = { "gas", "rarefaction", "radiation" };
static const char *const network_words[] = { "paper", "liggghts", "element", NULL };
static const char *const rc_words[] = { "geometric", "hertz", NULL };
static const char *const particle_words[] = { "batchelor", "none", NULL };

static int parse_gas(gh_scene *, const gh_scene_key *, const char *, char *,
    size_t);
static int parse_effects(gh_scene *, const gh_scene_key *, const char *,
    char *, size_t);
static void print_gas_k(const gh_scene *, const gh_scene_key *, double,
    char *, size_t);
static void print_effects(const gh_scene *, const gh_scene_key *, double,
    char *, size_t);

#define F(field) offsetof(gh_scene, field)
#define M(field) offsetof(gh_material, field)
/* The keys, in the order of the record (gh-format(5), "scene").
 *
 * To add a key: a field in gh_scene (gh.h) and one row here.  A number is
 * SK_REAL with its range (SR_GE: >= lo, and <= hi unless hi is 0; SR_POS:
 * > 0; SR_IN: [lo, hi], or (lo, hi] with SR_OPEN) and its default; a choice of words is SK_WORD, an
 * int field holding the index in its NULL-terminated list (the default
 * an index too); a value per particle type (KEY.TYPE) is SK_TYPED, a
 * double of gh_material.  The generic parser and printer do the rest; a
 * key they do not fit gets its own parse or print function in the row.
 * unset: what scene_value prints while the value is not given (not > 0),
 * and what the record's reader takes for the default; NULL: the number.
 * REC_ALWAYS: the record always carries it; REC_CHANGED: only when its
 * value differs from the default (so that a scene without the key is
 * recorded as it was before the key existed); REC_NEVER: not at all.
 * Then use the field where it acts (resolve.c, edge.c) and document the
 * key in gh-scene(5).  Example, a length in (0, 1] of r_ij, default 0.1,
 * recorded when given:
 *	{ "element.gap", SK_REAL, F(element_gap), SR_IN | SR_OPEN, 0, 1, 0.1,
 *	    .record = REC_CHANGED },
 * The fields are those of gh_scene_key (scene.h), in its order. */
const gh_scene_key scene_keys[] = {
	{ "solid.k", SK_REAL, F(ks), SR_GE, 1e-300, 0, 3, .record = REC_ALWAYS },
	{ "gas", SK_OTHER, F(gas), .parse = parse_gas, .record = REC_ALWAYS },
	{ "gas.k", SK_REAL, F(kf), SR_GE, 0, 0, -1, "(gas table)",
	    .print = print_gas_k, .record = REC_ALWAYS },
	{ "gas.pressure", SK_REAL, F(pressure), SR_GE, 1e-300, 0, 101325,
	    .record = REC_ALWAYS },
	{ "temperature", SK_REAL, F(temperature), SR_GE, 1e-300, 0, 293,
	    .record = REC_ALWAYS },
	{ "emissivity", SK_REAL, F(emissivity), SR_IN, 0, 1, 0.9,
	    .record = REC_ALWAYS },
	{ "chi", SK_REAL, F(chi), SR_IN | SR_OPEN, 0, 1, 0.5, .record = REC_ALWAYS },
	/* at most GH_MAX_CUTOFF r_ij (gh-scene(5)): beyond, the pair formula
	 * counts the gas between farther neighbours again */
	{ "cutoff", SK_REAL, F(cutoff), SR_IN, 0, GH_MAX_CUTOFF, 0.5,
	    .record = REC_ALWAYS },
	{ "contact.radius", SK_WORD, F(rc_model), .dflt = RC_GEOMETRIC,
	    .words = rc_words, .record = REC_ALWAYS },
	{ "young.sim", SK_REAL, F(young_sim), SR_GE, 1e-300, 0, 0, "0",
	    .record = REC_ALWAYS },
	{ "young.real", SK_REAL, F(young_real), SR_GE, 1e-300, 0, 0, "0",
	    .record = REC_ALWAYS },
	{ "gas.accommodation", SK_REAL, F(accommodation), SR_GE, 1e-6, 1, -1,
	    "(gas table)", .record = REC_CHANGED },
	{ "effects", SK_OTHER, .parse = parse_effects, .print = print_effects,
	    .record = REC_CHANGED },
	{ "effects.tol", SK_REAL, F(tol), SR_GE, 0, 0, 0.01, .record = REC_CHANGED },
	{ "network", SK_WORD, F(network), .dflt = NETWORK_PAPER,
	    .words = network_words, .record = REC_CHANGED },
	{ "particle.model", SK_WORD, F(particle_model), .dflt = PARTICLE_BATCHELOR,
	    .words = particle_words, .record = REC_CHANGED },
	{ "particle.chi", SK_REAL, F(particle_chi), SR_IN | SR_OPEN, 0, 100, 0,
	    "(chi)", .record = REC_CHANGED },
	{ "solid.rho", SK_REAL, F(rho), SR_POS, 0, 0, 2500, .record = REC_CHANGED },
	{ "solid.cp", SK_REAL, F(cp), SR_POS, 0, 0, 800, .record = REC_CHANGED },
	/* per type: recorded for each type that gives them, after the rest */
	{ "solid.k", SK_TYPED, M(k), SR_POS, 0, 0, 0, "(solid.k)",
	    .record = REC_CHANGED },
	{ "solid.rho", SK_TYPED, M(rho), SR_POS, 0, 0, 0, "(solid.rho)",
	    .record = REC_CHANGED },
	{ "solid.cp", SK_TYPED, M(cp), SR_POS, 0, 0, 0, "(solid.cp)",
	    .record = REC_CHANGED },
};
const size_t scene_nkeys = sizeof scene_keys / sizeof *scene_keys;
#undef F
#undef M

static double *
real_field(gh_scene *s, const gh_scene_key *k)
{
	return (double *)((char *)s + k->off);
}

static double
real_value(const gh_scene *s, const gh_scene_key *k)
{
	return *(const double *)((const char *)s + k->off);
}

static int *
word_field(gh_scene *s, const gh_scene_key *k)
{
	return (int *)((char *)s + k->off);
}

/* the row of a key; for KEY.TYPE the SK_TYPED row with *type the type
 * text after the dot.  NULL: no such key. */
const gh_scene_key *
scene_key(const char *key, const char **type)
{
	size_t k, L;

	for (k = 0; k < scene_nkeys; k++)
		if (scene_keys[k].kind != SK_TYPED && !strcmp(key, scene_keys[k].name))
			return &scene_keys[k];
	for (k = 0; k < scene_nkeys; k++) {
		L = strlen(scene_keys[k].name);
		if (scene_keys[k].kind == SK_TYPED &&
		    !strncmp(key, scene_keys[k].name, L) && key[L] == '.') {
			if (type)
				*type = key + L + 1;
			return &scene_keys[k];
		}
	}
	return NULL;
}

void
scene_default(gh_scene *s)
{
	size_t k;

	memset(s, 0, sizeof *s);
	strcpy(s->gas, "air");
	for (k = 0; k < scene_nkeys; k++)
		if (scene_keys[k].kind == SK_REAL)
			*real_field(s, &scene_keys[k]) = scene_keys[k].dflt;
		else if (scene_keys[k].kind == SK_WORD)
			*word_field(s, &scene_keys[k]) = (int)scene_keys[k].dflt;
}

/* a number within the row's range into *out; 1, or 0 with a message */
static int
parse_real(const gh_scene_key *k, const char *val, double *out, char *err,
    size_t n)
{
	double v;
	int ok = parse_double(val, &v);

	switch (k->range & ~SR_OPEN) {
	case SR_GE:
		if (!ok || v < k->lo) {
			snprintf(err, n, "%s: expected a number >= %g, got '%s'",
			    k->name, k->lo, val);
			return 0;
		}
		if (k->hi && !(v <= k->hi)) {
			snprintf(err, n, "%s: at most %g", k->name, k->hi);
			return 0;
		}
		break;
	case SR_POS:
		if (!ok || !(v > 0)) {
			snprintf(err, n, "%s: expected a number > 0, got '%s'",
			    k->name, val);
			return 0;
		}
		break;
	default:
		if (!ok || (k->range & SR_OPEN ? !(v > k->lo) : !(v >= k->lo)) ||
		    !(v <= k->hi)) {
			snprintf(err, n, "%s: expected a number in %c%g, %g], got '%s'",
			    k->name, k->range & SR_OPEN ? '(' : '[', k->lo, k->hi, val);
			return 0;
		}
	}
	*out = v;
	return 1;
}

/* one of the row's words: "KEY: a, b or c, not 'VAL'" when not */
static int
parse_word(gh_scene *s, const gh_scene_key *k, const char *val, char *err,
    size_t n)
{
	size_t w, m;

	for (w = 0; k->words[w]; w++)
		if (!strcmp(val, k->words[w])) {
			*word_field(s, k) = (int)w;
			return 1;
		}
	m = (size_t)snprintf(err, n, "%s: ", k->name);
	for (w = 0; k->words[w] && m < n; w++)
		m += (size_t)snprintf(err + m, n - m, "%s%s", w ? (k->words[w + 1] ?
		    ", " : " or ") : "", k->words[w]);
	if (m < n)
		snprintf(err + m, n - m, ", not '%s'", val);
	return 0;
}

/* KEY.TYPE: the type an integer (the dump's type column), the value > 0 */
static int
parse_typed(gh_scene *s, const gh_scene_key *k, const char *key,
    const char *type, const char *val, char *err, size_t n)
{
	gh_material *m;
	long t;
	double v;

	if (!parse_long(type, &t) || t < INT32_MIN || t > INT32_MAX) {
		snprintf(err, n, "%s: the type after '%s.' must be an integer (the "
		    "dump's type column), got '%s'", key, k->name, type);
		return 0;
	}
	if (!parse_real(&(gh_scene_key){ key, SK_REAL, 0, k->range, k->lo, k->hi,
	    0, NULL, NULL, NULL, NULL, 0 }, val, &v, err, n))
		return 0;
	if (!(m = scene_material(s->mat, &s->nmat, (int32_t)t, 1))) {
		snprintf(err, n, "%s: at most %d particle types in a scene", key,
		    GH_MAX_TYPES);
		return 0;
	}
	*(double *)((char *)m + k->off) = v;
	return 1;
}

/* Set one key; 1 ok, 0 with a message in err. */
int
scene_set(gh_scene *s, const char *key, const char *val, char *err, size_t n)
{
	const char *type = NULL;
	const gh_scene_key *k = scene_key(key, &type);

	if (!k) {
		snprintf(err, n, "unknown scene key '%s'", key);
		return 0;
	}
	if (k->parse)
		return k->parse(s, k, val, err, n);
	if (k->kind == SK_TYPED)
		return parse_typed(s, k, key, type, val, err, n);
	if (k->kind == SK_WORD)
		return parse_word(s, k, val, err, n);
	return parse_real(k, val, real_field(s, k), err, n);
}

/* the value of one key, as written in the stream; kf the conductivity in
 * use (gas.k), or < 0 for the scene's own; "?" for no such key */
void
scene_value(const gh_scene *s, double kf, const char *key, char *v, size_t n)
{
	const char *type = NULL;
	const gh_scene_key *k = scene_key(key, &type);

	if (!k)
		snprintf(v, n, "?");
	else if (k->print)
		k->print(s, k, kf, v, n);
	else if (k->kind == SK_TYPED) {
		const gh_material *m = NULL;
		gh_scene c = *s;
		long t;
		double x = 0;
		if (parse_long(type, &t) && t >= INT32_MIN && t <= INT32_MAX)
			m = scene_material(c.mat, &c.nmat, (int32_t)t, 0);
		if (m)
			x = *(const double *)((const char *)m + k->off);
		if (x > 0) snprintf(v, n, "%.17g", x);
		else snprintf(v, n, "%s", k->unset);
	} else if (k->kind == SK_WORD)
		snprintf(v, n, "%s", k->words[*(const int *)((const char *)s + k->off)]);
	else if (k->kind == SK_OTHER)   /* gas: its name */
		snprintf(v, n, "%s", (const char *)s + k->off);
	else if (k->unset && !(real_value(s, k) > 0))
		snprintf(v, n, "%s", k->unset);
	else
		snprintf(v, n, "%.17g", real_value(s, k));
}

const char *
network_name(int network)
{
	return network == NETWORK_LIGGGHTS ? network_words[1] :
	    network == NETWORK_ELEMENT ? network_words[2] : network_words[0];
}

/* gas: a name of the gas table; its conductivity from the table again */
static int
parse_gas(gh_scene *s, const gh_scene_key *k, const char *val, char *err,
    size_t n)
{
	(void)k;
	if (!scene_gas(val)) {
		snprintf(err, n, "gas: unknown gas '%s' (air, helium, nitrogen, "
		    "argon, vacuum, custom)", val);
		return 0;
	}
	snprintf(s->gas, sizeof s->gas, "%s", val);
	s->kf = -1;
	return 1;
}

/* gas.k: the conductivity in use when the record gives one */
static void
print_gas_k(const gh_scene *s, const gh_scene_key *k, double kf, char *v,
    size_t n)
{
	if (kf >= 0 || s->kf >= 0) snprintf(v, n, "%.17g", kf >= 0 ? kf : s->kf);
	else snprintf(v, n, "%s", k->unset);
}

/* effects: "auto", or a list of +EFFECT and -EFFECT (contact, auto ignored) */
static int
parse_effects(gh_scene *s, const gh_scene_key *key, const char *val,
    char *err, size_t errlen)
{
	char *copy = estrdup(val), *tok, *save = NULL;
	int on = 0, off = 0, k, bit;

	(void)key;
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
		if ((minus ? on : off) & bit) {   /* both: which one would win? */
			snprintf(err, errlen, "effects: '%s' both added and removed", n);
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

static void
print_effects(const gh_scene *s, const gh_scene_key *key, double kf, char *v,
    size_t n)
{
	size_t k, m = 0;

	(void)key;
	(void)kf;
	v[0] = 0;
	for (k = 0; k < 3; k++)
		if ((s->force_on | s->force_off) & (1 << k)) {
			snprintf(v + m, n - m, "%s%c%s", m ? "," : "",
			    s->force_off & (1 << k) ? '-' : '+', scene_effect_names[k]);
			m = strlen(v);
		}
	if (!m)
		snprintf(v, n, "auto");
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
