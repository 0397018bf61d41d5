/* api_frame.c: the API's frames in memory: new, copy, free, their
 * metadata, tables and columns (granheat(3)), and the copy a stage runs on. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- frames --------------------------------------------------------------- */
granheat_frame *
granheat_frame_new(void)
{
	granheat_frame *g = ecalloc(1, sizeof *g);

	gh_frame_init(&g->f);
	return g;
}

void
granheat_frame_free(granheat_frame *g)
{
	if (!g)
		return;
	gh_frame_free(&g->f);
	free(g);
}

/* dst := src's metadata and tables, in order; 0, -1 */
int
api_frame_copy(gh_frame *dst, const gh_frame *src, int tables)
{
	int t, c, m;

	for (m = 0; m < src->nmeta; m++)
		gh_meta_set(dst, src->keys[m], src->vals[m]);
	for (t = 0; tables && t < src->ntables; t++) {
		const gh_table *st = &src->tables[t];
		gh_table *dt = gh_table_add(dst, st->name, st->nrows);
		if (!dt)
			return -1;
		for (c = 0; c < st->ncols; c++) {
			void *d = gh_col_add(dt, st->cols[c].name, st->cols[c].type);
			if (!d)
				return -1;
			memcpy(d, st->cols[c].data, st->nrows * gh_type_size(st->cols[c].type));
		}
	}
	return 0;
}

granheat_frame *
api_copy_of(const granheat_frame *in, int tables)
{
	granheat_frame *g = granheat_frame_new();

	if (api_frame_copy(&g->f, &in->f, tables)) {
		granheat_frame_free(g);
		return NULL;
	}
	return g;
}

/* a stage on a copy of in: *out on success */
int
api_finish(granheat_frame *g, int rc, granheat_frame **out)
{
	if (rc) {
		granheat_frame_free(g);
		*out = NULL;
		return -1;
	}
	*out = g;
	return 0;
}

/* the frame's scene resolved for it (tools/tool.c's frame_physics, without
 * the override note) */
int
api_frame_physics(gh_frame *f, const gh_scene_args *a, gh_scene *s, gh_physics *p)
{
	char changed[1024];

	return gh_frame_physics(f, a, s, p, changed, sizeof changed);
}

granheat_frame *
granheat_frame_copy(const granheat_frame *in)
{
	return api_copy_of(in, 1);
}

int
granheat_meta_count(const granheat_frame *g)
{
	return g->f.nmeta;
}

const char *
granheat_meta_key(const granheat_frame *g, int k)
{
	return k >= 0 && k < g->f.nmeta ? g->f.keys[k] : NULL;
}

const char *
granheat_meta_value(const granheat_frame *g, int k)
{
	return k >= 0 && k < g->f.nmeta ? g->f.vals[k] : NULL;
}

const char *
granheat_meta_get(const granheat_frame *g, const char *key)
{
	return gh_meta_get(&g->f, key);
}

int
granheat_meta_set(granheat_frame *g, const char *key, const char *val)
{
	const char *p;

	if (!*key || strlen(key) > 255)
		return gh_fail("metadata key '%.40s': empty or longer than 255 bytes", key);
	for (p = key; *p; p++)
		if (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
			return gh_fail("metadata key '%.40s': white space", key);
	if (strchr(val, '\n'))
		return gh_fail("metadata '%.40s': a newline in the value", key);
	gh_meta_set(&g->f, key, val);
	return 0;
}

int
granheat_table_count(const granheat_frame *g)
{
	return g->f.ntables;
}

static const gh_table *
table_at(const granheat_frame *g, int t)
{
	return t >= 0 && t < g->f.ntables ? &g->f.tables[t] : NULL;
}

const char *
granheat_table_name(const granheat_frame *g, int t)
{
	return table_at(g, t) ? table_at(g, t)->name : NULL;
}

size_t
granheat_table_rows(const granheat_frame *g, int t)
{
	return table_at(g, t) ? table_at(g, t)->nrows : 0;
}

int
granheat_col_count(const granheat_frame *g, int t)
{
	return table_at(g, t) ? table_at(g, t)->ncols : 0;
}

static const gh_col *
col_at(const granheat_frame *g, int t, int c)
{
	const gh_table *tb = table_at(g, t);

	return tb && c >= 0 && c < tb->ncols ? &tb->cols[c] : NULL;
}

const char *
granheat_col_name(const granheat_frame *g, int t, int c)
{
	return col_at(g, t, c) ? col_at(g, t, c)->name : NULL;
}

int
granheat_col_type(const granheat_frame *g, int t, int c)
{
	return col_at(g, t, c) ? col_at(g, t, c)->type : 0;
}

void *
granheat_col_data(const granheat_frame *g, int t, int c)
{
	return col_at(g, t, c) ? col_at(g, t, c)->data : NULL;
}

int
granheat_table_add(granheat_frame *g, const char *name, size_t nrows)
{
	if (!*name || strlen(name) > 255 || strpbrk(name, " \t\r\n"))
		return gh_fail("table name '%.40s': empty, too long or with white space",
		    name);
	if (!gh_table_add(&g->f, name, nrows))
		return -1;
	return g->f.ntables - 1;
}

void *
granheat_col_add(granheat_frame *g, int t, const char *name, int type)
{
	if (t < 0 || t >= g->f.ntables) {
		gh_fail("no table %d", t);
		return NULL;
	}
	if (!gh_type_size(type)) {
		gh_fail("column '%.40s': unknown type %d", name, type);
		return NULL;
	}
	if (!*name || strlen(name) > 255 || strpbrk(name, " \t\r\n")) {
		gh_fail("column name '%.40s': empty, too long or with white space", name);
		return NULL;
	}
	return gh_col_add(&g->f.tables[t], name, type);
}
