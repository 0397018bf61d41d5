/* Frames in memory: init and free, the metadata with its hash index, the
 * tables and their typed columns.  The stream (stream.c) reads and writes
 * them. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "frame.h"

#define MAX_TABLES GH_MAX_TABLES
#define MAX_COLS GH_MAX_COLS
void
gh_frame_init(gh_frame *f)
{
	memset(f, 0, sizeof *f);
}

static void
table_free(gh_table *t)
{
	int c;

	for (c = 0; c < t->ncols; c++) {
		free(t->cols[c].name);
		free(t->cols[c].data);
	}
	free(t->cols);
	free(t->name);
}

void
gh_frame_free(gh_frame *f)
{
	int i;

	for (i = 0; i < f->nmeta; i++) {
		free(f->keys[i]);
		free(f->vals[i]);
	}
	for (i = 0; i < f->ntables; i++)
		table_free(&f->tables[i]);
	free(f->keys);
	free(f->vals);
	free(f->mslot);
	free(f->tables);
	gh_frame_init(f);
}

/* FNV-1a of a key */
static uint32_t
key_hash(const char *s)
{
	uint32_t h = 2166136261u;

	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

/* the slot of key in the hash index: its entry, or the empty slot where
 * it would go */
static int *
meta_slot(const gh_frame *f, const char *key)
{
	uint32_t m = (uint32_t)f->mcap - 1, h = key_hash(key) & m;

	while (f->mslot[h] && strcmp(f->keys[f->mslot[h] - 1], key))
		h = (h + 1) & m;
	return &f->mslot[h];
}

/* the index of key, -1 if absent: a linear search while there are few
 * keys, the hash index past 16 */
int
frame_meta_find(const gh_frame *f, const char *key)
{
	int i;

	if (!f->mcap) {
		for (i = 0; i < f->nmeta; i++)
			if (!strcmp(f->keys[i], key))
				return i;
		return -1;
	}
	return *meta_slot(f, key) - 1;
}

/* (re)build the index at twice the keys' count or more: load below 1/2 */
void
frame_meta_index(gh_frame *f, int nkeys)
{
	int i, cap = 32;

	while (cap < 2 * nkeys)
		cap *= 2;
	free(f->mslot);
	f->mslot = ecalloc(cap, sizeof *f->mslot);
	f->mcap = cap;
	for (i = 0; i < f->nmeta; i++)
		*meta_slot(f, f->keys[i]) = i + 1;
}

const char *
gh_meta_get(const gh_frame *f, const char *key)
{
	int i = frame_meta_find(f, key);

	return i < 0 ? NULL : f->vals[i];
}

/* append a key known to be absent */
void
frame_meta_append(gh_frame *f, const char *key, const char *val)
{
	if (f->mcap ? 2 * (f->nmeta + 1) > f->mcap : f->nmeta + 1 > 16)
		frame_meta_index(f, f->nmeta + 1);
	/* the arrays double at each power of two (capacity max(8, 2 nmeta)):
	 * a realloc per key made n keys cost n^2 / 2 copies (fuzz: 4011 keys,
	 * 336 MB and 6 s under ASan, #23) */
	if (!(f->nmeta & (f->nmeta - 1))) {
		size_t cap = f->nmeta < 4 ? 8 : 2 * (size_t)f->nmeta;
		f->keys = ereallocarray(f->keys, cap, sizeof *f->keys);
		f->vals = ereallocarray(f->vals, cap, sizeof *f->vals);
	}
	f->keys[f->nmeta] = estrdup(key);
	f->vals[f->nmeta] = estrdup(val);
	f->nmeta++;
	if (f->mcap)
		*meta_slot(f, key) = f->nmeta;
}

void
gh_meta_set(gh_frame *f, const char *key, const char *val)
{
	int i = frame_meta_find(f, key);

	if (i >= 0) {
		free(f->vals[i]);
		f->vals[i] = estrdup(val);
		return;
	}
	frame_meta_append(f, key, val);
}

void
gh_meta_setf(gh_frame *f, const char *key, const char *fmt, ...)
{
	char s[4096];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(s, sizeof s, fmt, ap);
	va_end(ap);
	gh_meta_set(f, key, s);
}

/* history: "stage args; stage args; ..." -- which stage added what */
void
gh_history_add(gh_frame *f, const char *fmt, ...)
{
	char s[2048], *all;
	const char *old = gh_meta_get(f, "history");
	va_list ap;
	size_t n;

	va_start(ap, fmt);
	vsnprintf(s, sizeof s, fmt, ap);
	va_end(ap);
	n = (old ? strlen(old) + 2 : 0) + strlen(argv0) + strlen(s) + 2;
	all = emalloc(n);
	snprintf(all, n, "%s%s%s%s%s", old ? old : "", old ? "; " : "", argv0,
	    *s ? " " : "", s);
	gh_meta_set(f, "history", all);
	free(all);
}

gh_table *
gh_table_get(gh_frame *f, const char *name)
{
	int i;

	for (i = 0; i < f->ntables; i++)
		if (!strcmp(f->tables[i].name, name))
			return &f->tables[i];
	return NULL;
}

gh_table *
gh_table_need(gh_frame *f, const char *name)
{
	gh_table *t = gh_table_get(f, name);

	if (!t)
		gh_fail_about(!strcmp(name, "edges") ? GH_ABOUT_EDGES :
		    GH_ABOUT_TABLE, "frame has no '%s' table", name);
	return t;
}

void
gh_table_remove(gh_frame *f, const char *name)
{
	gh_table *t = gh_table_get(f, name);
	int i;

	if (!t)
		return;
	i = (int)(t - f->tables);
	table_free(t);
	memmove(&f->tables[i], &f->tables[i + 1],
	    (f->ntables - i - 1) * sizeof *f->tables);
	f->ntables--;
}

gh_table *
gh_table_add(gh_frame *f, const char *name, size_t nrows)
{
	gh_table *t;

	gh_table_remove(f, name);
	if (f->ntables >= MAX_TABLES) {
		gh_fail("too many tables in a frame (at most %d)", MAX_TABLES);
		return NULL;
	}
	f->tables = ereallocarray(f->tables, f->ntables + 1, sizeof *f->tables);
	t = &f->tables[f->ntables++];
	memset(t, 0, sizeof *t);
	t->name = estrdup(name);
	t->nrows = nrows;
	return t;
}

gh_col *
gh_col_get(gh_table *t, const char *name)
{
	int i;

	for (i = 0; i < t->ncols; i++)
		if (!strcmp(t->cols[i].name, name))
			return &t->cols[i];
	return NULL;
}

void *
gh_col_add(gh_table *t, const char *name, int type)
{
	gh_col *c = gh_col_get(t, name);

	if (c) {
		free(c->data);
	} else {
		if (t->ncols >= MAX_COLS) {
			gh_fail("too many columns in table '%s' (at most %d)", t->name,
			    MAX_COLS);
			return NULL;
		}
		t->cols = ereallocarray(t->cols, t->ncols + 1, sizeof *t->cols);
		c = &t->cols[t->ncols++];
		c->name = estrdup(name);
	}
	c->type = type;
	c->data = ecalloc(t->nrows, gh_type_size(type));
	return c->data;
}

static void *
col_typed(gh_table *t, const char *name, int type)
{
	gh_col *c = gh_col_get(t, name);

	if (!c) {
		if (!strcmp(t->name, "edges") && !strcmp(name, "R"))
			gh_fail_about(GH_ABOUT_R, "table '%s' has no column '%s'",
			    t->name, name);
		else
			gh_fail("table '%s' has no column '%s'", t->name, name);
		return NULL;
	}
	if (c->type != type) {
		gh_fail("table '%s': column '%s' is %s, expected %s", t->name,
		    name, gh_type_name(c->type), gh_type_name(type));
		return NULL;
	}
	return c->data;
}

double *gh_f64(gh_table *t, const char *n) { return col_typed(t, n, GH_F64); }
int32_t *gh_i32(gh_table *t, const char *n) { return col_typed(t, n, GH_I32); }
uint8_t *gh_u8(gh_table *t, const char *n) { return col_typed(t, n, GH_U8); }

double
gh_col_value(const gh_col *c, size_t i)
{
	switch (c->type) {
	case GH_F64: return ((double *)c->data)[i];
	case GH_F32: return ((float *)c->data)[i];
	case GH_I64: return (double)((int64_t *)c->data)[i];
	case GH_I32: return ((int32_t *)c->data)[i];
	case GH_U8: return ((uint8_t *)c->data)[i];
	}
	return 0;
}

static int
named(char *const *names, int n, const char *s)
{
	int i;

	for (i = 0; i < n; i++)
		if (!strcmp(names[i], s))
			return 1;
	return 0;
}

/* Columns by name (gh-read, gh-neighbors, gh-resist --keep and --drop): keep
 * 1, every table keeps only the named columns; keep 0, the named columns
 * leave every table that has them.  A table left without columns leaves
 * the frame.  The data are freed, the other columns untouched.  0, or -1
 * (gh_error()) when a name is no column of any of the frame's tables (a
 * typo would otherwise keep or drop nothing, silently). */
int
gh_frame_select_cols(gh_frame *f, char *const *names, int n, int keep)
{
	gh_table *t;
	int i, k, c, hit;

	for (i = 0; i < n; i++) {
		for (hit = k = 0; k < f->ntables && !hit; k++)
			hit = gh_col_get(&f->tables[k], names[i]) != NULL;
		if (!hit)
			return gh_fail("no column '%s' in the frame's tables", names[i]);
	}
	for (k = 0; k < f->ntables; ) {
		t = &f->tables[k];
		for (c = 0; c < t->ncols; ) {
			if (named(names, n, t->cols[c].name) == keep) {
				c++;
				continue;
			}
			free(t->cols[c].name);
			free(t->cols[c].data);
			memmove(&t->cols[c], &t->cols[c + 1],
			    (t->ncols - c - 1) * sizeof *t->cols);
			t->ncols--;
		}
		if (t->ncols)
			k++;
		else
			gh_table_remove(f, t->name);
	}
	return 0;
}

void
gh_table_keep_rows(gh_table *t, const unsigned char *keep)
{
	size_t i, n, sz;
	unsigned char *d;
	int c;

	for (c = 0; c < t->ncols; c++) {
		sz = gh_type_size(t->cols[c].type);
		d = t->cols[c].data;
		for (i = n = 0; i < t->nrows; i++)
			if (keep[i])
				memmove(d + n++ * sz, d + i * sz, sz);
	}
	for (i = n = 0; i < t->nrows; i++)
		n += keep[i] != 0;
	t->nrows = n;
}
