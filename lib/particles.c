/* The particles table of every reader: the rules they share (the roles of
 * the columns by name, a type as a 32-bit integer, the duplicate-id
 * check, the whole file read, the timestep from the file's name), the table built and checked from the named arrays of a VTK or
 * CSV file (gh_particles_make), and the check of a table a text reader
 * has built (text_check_particles). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>

#include "vtk.h"
#include "text.h"

#define MAX_ARRAYS GH_PCOLS_MAX

enum { R_OTHER = GH_ROLE_OTHER, R_ID = GH_ROLE_ID, R_TYPE = GH_ROLE_TYPE,
	R_X = GH_ROLE_X, R_Y = GH_ROLE_Y, R_Z = GH_ROLE_Z, R_R = GH_ROLE_R,
	R_D = GH_ROLE_D, R_SKIP };

/* the columns the particles table takes by name; every other is carried */
static const struct { const char *name; int role; } roles[] = {
	{ "id", GH_ROLE_ID }, { "type", GH_ROLE_TYPE }, { "x", GH_ROLE_X },
	{ "y", GH_ROLE_Y }, { "z", GH_ROLE_Z }, { "radius", GH_ROLE_R },
	{ "r", GH_ROLE_R }, { "diameter", GH_ROLE_D },
};

int
gh_particle_role(const char *name)
{
	size_t k;

	for (k = 0; k < sizeof roles / sizeof *roles; k++)
		if (!strcmp(name, roles[k].name))
			return roles[k].role;
	return GH_ROLE_OTHER;
}

int
gh_particle_type(double v, int32_t *type)
{
	if (!(v == floor(v) && v >= INT32_MIN && v <= INT32_MAX))
		return 0;
	*type = (int32_t)v;
	return 1;
}

/* A whole file (plain or gzip; "-" standard input) into memory, with a NUL
 * after its n bytes; NULL with "FILE: what is wrong" in gh_error() */
unsigned char *
gh_slurp(const char *path, size_t *n)
{
	int in = !strcmp(path, "-");
	const char *name = in ? "<stdin>" : path;
	gzFile gz = in ? gzdopen(dup(0), "rb") : gzopen(path, "rb");
	unsigned char *b = NULL, *nb;
	size_t cap = 0, len = 0;
	int got, errnum;

	if (!gz) {
		gh_fail("%s: cannot open: %s", name, strerror(errno));
		return NULL;
	}
	for (;;) {
		if (cap - len < 65537) {
			cap = cap ? 2 * cap : 1 << 20;
			if (!(nb = realloc(b, cap))) {
				free(b);
				gzclose(gz);
				gh_fail("%s: out of memory", name);
				return NULL;
			}
			b = nb;
		}
		got = gzread(gz, b + len, (unsigned)(cap - len - 1 > (1u << 30) ?
		    1u << 30 : cap - len - 1));
		if (got < 0) {
			const char *e = gzerror(gz, &errnum);
			gh_fail("%s: read error: %s", name,
			    errnum == Z_ERRNO ? strerror(errno) : e);
			free(b);
			gzclose(gz);
			return NULL;
		}
		if (got == 0)
			break;
		len += (size_t)got;
	}
	if (gzclose(gz) != Z_OK) {
		gh_fail("%s: truncated or corrupt compressed data", name);
		free(b);
		return NULL;
	}
	b[len] = 0;
	*n = len;
	return b;
}

void
gh_step_from_name(const char *path, char *step, size_t len)
{
	const char *base = strrchr(path, '/'), *e, *d;

	base = base ? base + 1 : path;
	e = base + strlen(base);
	if (e - base > 3 && !strcmp(e - 3, ".gz"))
		e -= 3;
	for (d = e; d > base && *(d - 1) != '.'; d--)
		;
	if (d > base)
		e = d - 1;      /* before the extension */
	for (d = e; d > base && isdigit((unsigned char)d[-1]); d--)
		;
	if (d == e || e - d > 18)
		snprintf(step, len, "0");
	else
		snprintf(step, len, "%.*s", (int)(e - d), d);
	/* strip leading zeros, keep one digit */
	while (step[0] == '0' && step[1])
		memmove(step, step + 1, strlen(step));
}

/* ids with their rows, sorted by id then row: no file-global key */
typedef struct { int64_t id; size_t row; } idrow;

static int
cmp_idrow(const void *a, const void *b)
{
	const idrow *x = a, *y = b;

	if (x->id != y->id)
		return (x->id > y->id) - (x->id < y->id);
	return (x->row > y->row) - (x->row < y->row);
}

size_t
gh_duplicate_id(const int64_t *id, size_t n)
{
	idrow *o;
	size_t i, dup = n;

	if (n < 2)
		return n;
	o = ereallocarray(NULL, n, sizeof *o);
	for (i = 0; i < n; i++) {
		o[i].id = id[i];
		o[i].row = i;
	}
	qsort(o, n, sizeof *o, cmp_idrow);
	for (i = 1; i < n && dup == n; i++)
		if (o[i].id == o[i - 1].id)
			dup = o[i].row;
	free(o);
	return dup;
}

/* where row k is: its line (rowline[k], else line0 + k when line0 > 0),
 * else "point K" */
static void
where(char *w, size_t len, const char *file, const long *rowline, long line0,
    size_t k)
{
	if (rowline)
		snprintf(w, len, "%s:%ld", file, rowline[k]);
	else if (line0 > 0)
		snprintf(w, len, "%s:%ld", file, line0 + (long)k);
	else
		snprintf(w, len, "%s: point %zu", file, k);
}

/* the one check of a value of a toolkit column, by its role, for every
 * reader: ids integral (exact in a double when they came as one), types
 * 32-bit integers, radii positive; 0, or -1 with "W: what is wrong" */
static int
value_check(int role, double v, int isint, const char *w)
{
	if (role == R_ID && !isint && (v != floor(v) || fabs(v) > 9e15))
		return gh_fail("%s: id %.17g is not an integer", w, v);
	if (role == R_TYPE && !gh_particle_type(v, &(int32_t){ 0 }))
		return gh_fail("%s: type %.17g is not a 32-bit integer", w, v);
	if ((role == R_R || role == R_D) && !(v > 0))
		return gh_fail("%s: radius must be positive, got %g", w,
		    role == R_D ? v / 2 : v);
	return 0;
}

/* the one duplicate-id check of every reader: 0, or -1 naming the row
 * of the second of the smallest id given twice */
static int
ids_check(const int64_t *ids, size_t n, const char *file, const long *rowline,
    long line0)
{
	char w[300];
	size_t i;

	if ((i = gh_duplicate_id(ids, n)) == n)
		return 0;
	where(w, sizeof w, file, rowline, line0, i);
	return gh_fail("%s: duplicate particle id %lld", w, (long long)ids[i]);
}

/* a column name the stream accepts: no white space, at most 255 bytes */
static void
col_name(char *out, size_t cap, const char *base, const char *suffix)
{
	size_t k;

	snprintf(out, cap, "%s%s", base, suffix);
	for (k = 0; out[k]; k++)
		if ((unsigned char)out[k] <= ' ')
			out[k] = '_';
}

/* the checks and the build of gh_particles_make, on one context */
typedef struct {
	const char *file;
	size_t n;
	const gh_pcol *c;
	int nc;
	const long *rowline;
	int role[MAX_ARRAYS + 1], have[R_SKIP + 1];
	char (*names)[260];     /* the carried columns' names */
	int nnames;
} pmake;

/* each column's role: toolkit columns once each, coordinates from the
 * points or the columns, a radius or diameter unless given; 0, -1 */
static int
pm_roles(pmake *m, const double *xyz, const gh_pread_opts *o)
{
	const char *file = m->file;
	int k, a;

	for (k = 0; k < m->nc; k++) {
		const gh_pcol *c = &m->c[k];
		m->role[k] = c->ncomp == 1 ? gh_particle_role(c->name) : R_OTHER;
		if (xyz && m->role[k] >= R_X && m->role[k] <= R_Z) {
			gh_fail("%s: array '%.60s' clashes with the "
			    "points", file, c->name);
			return -1;
		}
		if (m->role[k] != R_OTHER && m->have[m->role[k]]++) {
			gh_fail("%s: column '%.60s' given twice",
			    file, c->name);
			return -1;
		}
	}
	if (m->have[R_R] && m->have[R_D]) {
		gh_fail("%s: both radius and diameter columns",
		    file);
		return -1;
	}
	if (!xyz)
		for (a = R_X; a <= R_Z; a++)
			if (!m->have[a]) {
				gh_fail("%s: no %c coordinate column",
				    file, 'x' + a - R_X);
				return -1;
			}
	if (!m->have[R_R] && !m->have[R_D] && !(o && o->radius > 0)) {
		gh_fail_about(GH_ABOUT_RADIUS, "%s: no radius or diameter %s",
		    file, xyz ? "array" : "column");
		return -1;
	}
	return 0;
}

/* the name of component j of carried column k, checked: unique, not the
 * toolkit's; 0, -1 */
static int
pm_name(pmake *m, int k, int j)
{
	const gh_pcol *c = &m->c[k];
	char sfx[16], *nm = m->names[m->nnames];
	int q;

	if (c->ncomp == 1) sfx[0] = 0;
	else if (c->ncomp == 3) snprintf(sfx, sizeof sfx, "%c", 'x' + j);
	else snprintf(sfx, sizeof sfx, "[%d]", j + 1);
	col_name(nm, sizeof m->names[0], c->name, sfx);
	if (strlen(nm) > 255) {
		gh_fail("%s: column name too long: '%.40s...'",
		    m->file, nm);
		return -1;
	}
	for (q = 0; q < m->nnames; q++)
		if (!strcmp(m->names[q], nm))
			break;
	if (q < m->nnames || gh_particle_role(nm) != R_OTHER || !nm[0]) {
		gh_fail("%s: column '%.60s' %s", m->file, nm,
		    nm[0] ? (q < m->nnames ? "given twice" :
		    "clashes with a toolkit column") : "has no name");
		return -1;
	}
	m->nnames++;
	return 0;
}

/* the names of the carried columns: unique, not the toolkit's; their
 * count first, within the stream's columns (the pairwise check is then at
 * most 1018^2 / 2 comparisons); 0, -1 */
static int
pm_names(pmake *m)
{
	int k, j, cnt;

	for (k = 0, cnt = 0; k < m->nc; k++)
		cnt += m->role[k] == R_OTHER ? m->c[k].ncomp : 0;
	if (cnt > GH_CARRY_MAX) {
		gh_fail("%s: %d columns to carry, more than the "
		    "%d a particle table holds (1024 less the toolkit's 6)", m->file,
		    cnt, GH_CARRY_MAX);
		return -1;
	}
	m->names = malloc(((size_t)cnt + 1) * sizeof *m->names);
	if (!m->names) {
		gh_fail("%s: out of memory", m->file);
		return -1;
	}
	for (k = 0; k < m->nc; k++) {
		if (m->role[k] != R_OTHER)
			continue;
		for (j = 0; j < m->c[k].ncomp; j++)
			if (pm_name(m, k, j))
				return -1;
	}
	return 0;
}

/* the values: ids integral, types in range, radii > 0, all finite; 0, -1 */
static int
pm_values(pmake *m)
{
	char w[300];
	size_t i;
	int k;

	for (k = 0; k < m->nc; k++) {
		const gh_pcol *c = &m->c[k];
		int role = m->role[k];
		for (i = 0; i < m->n * (size_t)c->ncomp; i++) {
			double v = c->isint ? (double)c->i[i] : c->d[i];
			where(w, sizeof w, m->file, m->rowline, 0,
			    i / (size_t)c->ncomp);
			if (value_check(role, v, c->isint, w))
				return -1;
			if (!isfinite(v)) {
				gh_fail("%s: column '%.60s': not a "
				    "finite number", w, c->name);
				return -1;
			}
		}
	}
	return 0;
}

/* the ids unique; 0, -1 */
static int
pm_unique_ids(pmake *m)
{
	int64_t *ids;
	size_t i, n = m->n;
	int k, rc = 0;

	for (k = 0; k < m->nc && !rc; k++) {
		const gh_pcol *c = &m->c[k];
		if (m->role[k] != R_ID)
			continue;
		ids = ereallocarray(NULL, n, sizeof *ids);
		for (i = 0; i < n; i++)
			ids[i] = c->isint ? c->i[i] : (int64_t)c->d[i];
		rc = ids_check(ids, n, m->file, m->rowline, 0);
		free(ids);
	}
	return rc;
}

/* the toolkit's columns of the table being built */
typedef struct {
	int64_t *id;
	int32_t *type;
	double *x[3], *r;
} pm_cols;

/* column k of the file into the table t (id, type, x y z, r: their
 * columns; any other: one carried column a component) */
static void
pm_column(const pmake *m, gh_table *t, const pm_cols *tc, int k,
    int *nn)
{
	const gh_pcol *q = &m->c[k];
	size_t i, n = m->n;
	int j;

#define VAL(j) (q->isint ? (double)q->i[j] : q->d[j])
	switch (m->role[k]) {
	case R_ID:
		for (i = 0; i < n; i++)
			tc->id[i] = q->isint ? q->i[i] : (int64_t)q->d[i];
		break;
	case R_TYPE:
		for (i = 0; i < n; i++)
			tc->type[i] = (int32_t)VAL(i);
		break;
	case R_X: case R_Y: case R_Z:
		for (i = 0; i < n; i++)
			tc->x[m->role[k] - R_X][i] = VAL(i);
		break;
	case R_R:
		for (i = 0; i < n; i++)
			tc->r[i] = VAL(i);
		break;
	case R_D:
		for (i = 0; i < n; i++)
			tc->r[i] = 0.5 * VAL(i);
		break;
	default:
		for (j = 0; j < q->ncomp; j++) {
			double *d = gh_col_add(t, m->names[(*nn)++], GH_F64);
			for (i = 0; i < n; i++)
				d[i] = VAL(i * q->ncomp + j);
		}
	}
#undef VAL
}

/* everything checked: the frame's table and metadata */
static void
pm_build(const pmake *m, gh_frame *f, const double *xyz, const char *step,
    const double *domain, const gh_pread_opts *o)
{
	gh_table *t;
	pm_cols c;
	char bnd[16];
	size_t i, n = m->n;
	int a, k, nn = 0;

	t = gh_table_add(f, "particles", n);
	c.id = gh_col_add(t, "id", GH_I64);
	c.type = gh_col_add(t, "type", GH_I32);
	c.x[0] = gh_col_add(t, "x", GH_F64);
	c.x[1] = gh_col_add(t, "y", GH_F64);
	c.x[2] = gh_col_add(t, "z", GH_F64);
	c.r = gh_col_add(t, "r", GH_F64);
	for (i = 0; i < n; i++) {
		c.id[i] = (int64_t)i + 1;
		c.type[i] = 1;
		c.r[i] = o ? o->radius : 0;
		if (xyz)
			for (a = 0; a < 3; a++)
				c.x[a][i] = xyz[3 * i + a];
	}
	for (k = 0; k < m->nc; k++)
		pm_column(m, t, &c, k, &nn);
	gh_meta_set(f, "timestep", step);
	if (domain)
		gh_meta_setf(f, "domain", "%.17g %.17g %.17g %.17g %.17g %.17g",
		    domain[0], domain[1], domain[2], domain[3], domain[4],
		    domain[5]);
	snprintf(bnd, sizeof bnd, "%s %s %s",
	    o && o->periodic & 1 ? "pp" : "ff", o && o->periodic & 2 ? "pp" : "ff",
	    o && o->periodic & 4 ? "pp" : "ff");
	gh_meta_set(f, "boundary", bnd);
	gh_meta_set(f, "source", m->file);
}

int
gh_particles_make(gh_frame *f, const char *file, size_t n, const double *xyz,
    const gh_pcol *c, int nc, const char *step, const double *domain,
    const gh_pread_opts *o, const long *rowline)
{
	pmake m = { .file = file, .n = n, .c = c, .nc = nc, .rowline = rowline };
	int a, rc;

	if (nc > MAX_ARRAYS) {
		gh_fail("%s: more than %d columns", file, MAX_ARRAYS);
		return -1;
	}
	if (!n) {
		gh_fail("%s: a frame with no particles", file);
		return -1;
	}
	if (pm_roles(&m, xyz, o))
		return -1;
	rc = pm_names(&m);
	if (!rc)
		rc = pm_values(&m);
	if (!rc)
		rc = pm_unique_ids(&m);
	if (!rc && domain)
		for (a = 0; a < 3; a++)
			if (!(domain[2 * a + 1] > domain[2 * a])) {
				gh_fail("%s: domain: %c hi must exceed lo",
				    file, 'x' + a);
				rc = -1;
				break;
			}
	if (!rc)
		pm_build(&m, f, xyz, step, domain, o);
	free(m.names);
	return rc;
}

/* radius > 0, types 32-bit integers (stored as i32), ids unique, by the
 * checks gh_particles_make makes (value_check, ids_check); errors name the
 * row's line (line0 + row) */
void
text_check_particles(gh_text *t, gh_table *p, long line0)
{
	double *r = gh_f64(p, "r");
	gh_col *idc = gh_col_get(p, "id"), *tc = gh_col_get(p, "type");
	char w[300];
	int64_t *id;
	size_t i;

	if (!p->nrows)
		text_fail(t, "a frame with no particles");
	if (!r)
		text_fail(t, "%s", gh_error());
	for (i = 0; i < p->nrows; i++) {
		where(w, sizeof w, t->name, NULL, line0, i);
		if (value_check(R_R, r[i], 0, w))
			text_failed(t);
	}
	if (tc && tc->type != GH_I32) {   /* a tsv's type column: as i32 */
		int32_t *ty = text_hold(t, ereallocarray(NULL, p->nrows, sizeof *ty));
		for (i = 0; i < p->nrows; i++) {
			where(w, sizeof w, t->name, NULL, line0, i);
			if (value_check(R_TYPE, gh_col_value(tc, i), 0, w))
				text_failed(t);
			ty[i] = (int32_t)gh_col_value(tc, i);
		}
		text_unhold(t, ty);
		free(tc->data);
		tc->data = ty;
		tc->type = GH_I32;
	}
	if (!idc)
		return;
	if (idc->type == GH_I64)
		id = idc->data;
	else {                  /* a hand-made tsv's ids: doubles */
		id = text_hold(t, ereallocarray(NULL, p->nrows, sizeof *id));
		for (i = 0; i < p->nrows; i++) {
			where(w, sizeof w, t->name, NULL, line0, i);
			if (value_check(R_ID, gh_col_value(idc, i), 0, w))
				text_failed(t);
			id[i] = (int64_t)gh_col_value(idc, i);
		}
	}
	if (ids_check(id, p->nrows, t->name, NULL, line0))
		text_failed(t);
	if (id != idc->data) {
		text_unhold(t, id);
		free(id);
	}
}
