/* Scene files ("key = value" lines, gh-scene(5)) and a tool's scene
 * options (-s FILE, --set key=value), kept in command-line order to be
 * applied to each frame's scene. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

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
		return gh_fail_about(GH_ABOUT_SCENE_ARG, "expected key=value, got "
		    "'%s'", kv);
	memcpy(key, kv, eq - kv);
	key[eq - kv] = 0;
	scene_default(&scratch);
	if (!scene_set(&scratch, key, eq + 1, err, sizeof err))
		return gh_fail_about(GH_ABOUT_SCENE_ARG, "%s", err);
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
