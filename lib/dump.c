/* LIGGGHTS/LAMMPS text dumps (dump custom / atom): ITEM: TIMESTEP,
 * NUMBER OF ATOMS, BOX BOUNDS, ATOMS with its columns, frame after frame,
 * into the particles table and the frame's metadata. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "text.h"

/* the columns' roles: particles.c's, by name */
enum { C_OTHER = GH_ROLE_OTHER, C_ID = GH_ROLE_ID, C_TYPE = GH_ROLE_TYPE,
	C_X = GH_ROLE_X, C_Y = GH_ROLE_Y, C_Z = GH_ROLE_Z, C_R = GH_ROLE_R,
	C_D = GH_ROLE_D };

/* a pair of LAMMPS boundary flags, lower then upper side: p (periodic,
 * on both sides), f, s, m */
static int
box_flags_ok(const char *s)
{
	if (strlen(s) != 2 || !strchr("pfsm", s[0]) || !strchr("pfsm", s[1]))
		return 0;
	return (s[0] == 'p') == (s[1] == 'p');
}

static int
dump_item(gh_text *t, const char *want)
{
	if (!text_line(t))
		return 0;
	if (strncmp(t->line, "ITEM: ", 6) || strncmp(t->line + 6, want, strlen(want)))
		text_fail(t, "expected 'ITEM: %s'", want);
	return 1;
}

static char *
need_line(gh_text *t, const char *what)
{
	if (!text_line(t))
		text_fail(t, "unexpected end of input: missing %s", what);
	return t->line;
}

/* every column of p to nrows = cap rows (the new rows zero) */
static void
text_grow_table(gh_table *p, size_t cap)
{
	int c;

	for (c = 0; c < p->ncols; c++) {
		size_t sz = gh_type_size(p->cols[c].type);
		p->cols[c].data = ereallocarray(p->cols[c].data, cap, sz);
		memset((char *)p->cols[c].data + p->nrows * sz, 0, (cap - p->nrows) * sz);
	}
	p->nrows = cap;
}

/* one frame as text_dump_frame reads it */
typedef struct {
	char *fld[4096];        /* the fields of the current line */
	int nf;                 /* ITEM: ATOMS: the columns */
	int role[4096], have[8], scaled[3], unwrapped;
	double box[6], tilt[3];
	char pairs[3][3];       /* the boundary flags */
	long long step, natoms;
	gh_table *p;
	double *col[4096], *xyz[3], *r;
	int64_t *id;
	int32_t *type;
} dframe;

/* ITEM: BOX BOUNDS's line: the triclinic marker and the boundary flags;
 * 1 for a triclinic box */
static int
dump_box_flags(gh_text *t, dframe *d)
{
	char **fld = d->fld;
	int nf, i, tri;

	nf = text_split(t->line + 16, fld, 8);
	/* LAMMPS' triclinic box (Howto triclinic): "BOX BOUNDS xy xz yz FLAGS",
	 * each line "lo_bound hi_bound tilt", the bounds those of the tilted
	 * cell's bounding box */
	tri = nf >= 1 && !strcmp(fld[0], "xy");
	if (tri) {
		if (nf < 3 || strcmp(fld[1], "xz") || strcmp(fld[2], "yz"))
			text_fail(t, "triclinic box: expected 'BOX BOUNDS xy xz yz'");
		for (i = 0; i < nf - 3; i++)
			fld[i] = fld[i + 3];
		nf -= 3;
	}
	if (nf > 3)
		text_fail(t, "box bounds: more than three boundary flags");
	if (nf == 1 || nf == 2)
		text_fail(t, "BOX BOUNDS: three boundary flags (e.g. pp ff ff) or none, "
		    "got %d", nf);
	for (i = 0; i < 3; i++) {
		if (nf == 3 && !box_flags_ok(fld[i]))
			text_fail(t, "BOX BOUNDS: boundary flags '%.10s': two of p f s m, "
			    "p on both sides or neither", fld[i]);
		memcpy(d->pairs[i], nf == 3 ? fld[i] : "pp", 3);
	}
	return tri;
}

/* ITEM: BOX BOUNDS and its three lines into d->box, d->tilt */
static void
dump_box(gh_text *t, dframe *d)
{
	char **fld = d->fld;
	double *box = d->box, *tilt = d->tilt;
	int i, tri;

	dump_item(t, "BOX BOUNDS");
	tri = dump_box_flags(t, d);
	for (i = 0; i < 3; i++) {
		if (text_split(need_line(t, "box bounds"), fld, 4) != 2 + tri)
			text_fail(t, tri ? "triclinic box bounds: expected 'lo hi tilt'" :
			    "box bounds: expected 'lo hi'");
		box[2 * i] = text_double(t, fld[0], "box lo");
		box[2 * i + 1] = text_double(t, fld[1], "box hi");
		if (tri)
			tilt[i] = text_double(t, fld[2], i == 0 ? "xy" : i == 1 ? "xz" : "yz");
		if (!(box[2 * i + 1] > box[2 * i]))
			text_fail(t, "box bounds: hi must exceed lo");
	}
	if (tri) {              /* the bounding box back to the cell's box */
		double xy = tilt[0], xz = tilt[1], yz = tilt[2];
		box[0] -= fmin(fmin(0, xy), fmin(xz, xy + xz));
		box[1] -= fmax(fmax(0, xy), fmax(xz, xy + xz));
		box[2] -= fmin(0, yz);
		box[3] -= fmax(0, yz);
		for (i = 0; i < 3; i++)
			if (!(box[2 * i + 1] > box[2 * i]))
				text_fail(t, "triclinic box: the tilts %g %g %g leave no "
				    "box inside the bounds", xy, xz, yz);
	}
}

/* the coordinates of an axis: x, else xu, else xs (LAMMPS may write
 * several: the others are carried as columns, and gh-read says so) */
static void
dump_pick_coords(const dframe *d, int pick[3])
{
	int i;

	for (i = 0; i < 3; i++)
		pick[i] = -1;
	for (i = 0; i < d->nf; i++) {
		static const char *names[][3] = {
			{ "x", "xu", "xs" }, { "y", "yu", "ys" }, { "z", "zu", "zs" } };
		int a, q;
		for (a = 0; a < 3; a++)
			for (q = 0; q < 3; q++)
				if (!strcmp(d->fld[i], names[a][q]) && (pick[a] < 0 || q < pick[a]))
					pick[a] = q;
	}
}

/* ITEM: ATOMS: each column's role, the coordinates scaled or unwrapped */
static void
dump_columns(gh_text *t, dframe *d)
{
	char **fld = d->fld;
	int i, pick[3], *role = d->role, *have = d->have;

	dump_item(t, "ATOMS");
	d->nf = text_split(t->line + 12, fld, 4096);
	if (d->nf > 4096)
		text_fail(t, "too many columns");
	dump_pick_coords(d, pick);
	for (i = 0; i < d->nf; i++) {
		static const char *names[][3] = {
			{ "x", "xs", "xu" }, { "y", "ys", "yu" }, { "z", "zs", "zu" } };
		static const int order[3] = { 0, 2, 1 };   /* names[] -> pick's */
		int a, q, skip = 0;
		for (a = 0; a < 3; a++)
			for (q = 0; q < 3; q++)
				if (!strcmp(fld[i], names[a][q]) && order[q] != pick[a])
					skip = 1;
		role[i] = C_OTHER;
		if (skip)
			continue;
		role[i] = gh_particle_role(fld[i]);
		for (a = 0; a < 3; a++) {      /* and the dump's xs (scaled), xu */
			if (!strcmp(fld[i], names[a][2]))
				role[i] = C_X + a;
			if (!strcmp(fld[i], names[a][1])) {
				role[i] = C_X + a;
				d->scaled[a] = 1;
			}
			d->unwrapped |= !strcmp(fld[i], names[a][2]);
		}
		if (role[i] != C_OTHER && have[role[i]]++)
			text_fail(t, "column '%s' given twice", fld[i]);
	}
	if (have[C_R] && have[C_D])
		text_fail(t, "both radius and diameter columns");
	for (i = C_X; i <= C_Z; i++)
		if (!have[i])
			text_fail(t, "ITEM: ATOMS has no %c coordinate column", 'x' + i - C_X);
	if (!have[C_R] && !have[C_D] && !(t->radius > 0)) {
		gh_fail_about(GH_ABOUT_RADIUS, "ITEM: ATOMS has no radius or "
		    "diameter column");
		text_fail(t, "%s", gh_error());
	}
}

/* the particles table with its columns, n rows to begin with */
static void
dump_table(gh_text *t, gh_frame *f, dframe *d, size_t n)
{
	gh_table *p;
	int i;

	p = d->p = text_table_add(t, f, GH_PARTICLES, n);
	d->id = text_col_add(t, p, "id", GH_I64);
	d->type = text_col_add(t, p, "type", GH_I32);
	for (i = 0; i < 3; i++)
		d->xyz[i] = text_col_add(t, p, gh_xyz_col[i], GH_F64);
	d->r = text_col_add(t, p, "r", GH_F64);
	for (i = 0; i < d->nf; i++) {
		d->col[i] = NULL;
		if (d->role[i] == C_OTHER) {
			if (gh_col_get(p, d->fld[i]))
				text_fail(t, "column '%s' clashes with a toolkit column",
				    d->fld[i]);
			d->col[i] = text_col_add(t, p, d->fld[i], GH_F64);
		}
	}
}

/* the table to cap rows, and the column pointers anew */
static void
dump_grow(dframe *d, size_t cap, char *const *names)
{
	gh_table *p = d->p;
	int i;

	text_grow_table(p, cap);
	d->id = gh_col_get(p, "id")->data;
	d->type = gh_col_get(p, "type")->data;
	for (i = 0; i < 3; i++)
		d->xyz[i] = gh_col_get(p, gh_xyz_col[i])->data;
	d->r = gh_col_get(p, "r")->data;
	for (i = 0; i < d->nf; i++)
		if (d->role[i] == C_OTHER)
			d->col[i] = gh_col_get(p, names[i])->data;
}

/* the fields of atom row k into the table */
static void
dump_row(gh_text *t, dframe *d, size_t k, char *const *names)
{
	char **fld = d->fld;
	int i;

	for (i = 0; i < d->nf; i++) {
		switch (d->role[i]) {
		case C_ID: d->id[k] = text_int(t, fld[i], "id"); break;
		case C_TYPE: {
			int64_t v = text_int(t, fld[i], "type");
			if (!gh_particle_type((double)v, &d->type[k]))
				text_fail(t, "type %.17g is not a 32-bit integer",
				    (double)v);
			break;
		}
		case C_R: d->r[k] = text_double(t, fld[i], names[i]); break;
		case C_D: d->r[k] = 0.5 * text_double(t, fld[i], names[i]); break;
		case C_OTHER: d->col[i][k] = text_double(t, fld[i], names[i]); break;
		default:
			d->xyz[d->role[i] - C_X][k] = text_double(t, fld[i], names[i]);
		}
	}
	if (!d->have[C_ID]) d->id[k] = (int64_t)k + 1;
	if (!d->have[C_TYPE]) d->type[k] = 1;
	if (!d->have[C_R] && !d->have[C_D]) d->r[k] = t->radius;
}

/* the n atom rows, then the line after them */
static void
dump_rows(gh_text *t, dframe *d, size_t n)
{
	char *names[4096], *nb, *s;
	size_t len = 0, k;
	int i, nf = d->nf;

	/* copy the names now: fld points into the line buffer */
	for (i = 0; i < nf; i++)
		len += strlen(d->fld[i]) + 1;
	nb = text_hold(t, emalloc(len));
	for (i = 0, len = 0; i < nf; i++) {
		names[i] = strcpy(nb + len, d->fld[i]);
		len += strlen(d->fld[i]) + 1;
	}
	for (k = 0; k < n; k++) {
		s = need_line(t, "atom rows");
		if (k == d->p->nrows)
			dump_grow(d, k < n / 2 ? 2 * k : n, names);
		if (!strncmp(s, "ITEM:", 5))
			text_fail(t, "fewer atom rows than NUMBER OF ATOMS (%lld)",
			    d->natoms);
		int got = text_split(s, d->fld, nf);
		if (got != nf)
			text_fail(t, "expected %d columns, found %s%d", nf,
			    got > nf ? "more than " : "", got > nf ? nf : got);
		dump_row(t, d, k, names);
	}
	text_release(t, nb);
	if (text_line(t)) {
		if (strncmp(t->line, "ITEM: TIMESTEP", 14) && !text_blank(t->line))
			text_fail(t, "more atom rows than NUMBER OF ATOMS (%lld)",
			    d->natoms);
		t->pushed = 1;
	}
}

/* scaled coordinates (xs ys zs) to positions in the box */
static void
dump_unscale(gh_text *t, gh_frame *f, dframe *d, size_t n)
{
	const double *box = d->box, *tilt = d->tilt;
	const int *scaled = d->scaled;
	double **xyz = d->xyz;
	size_t k;
	int i;

	if (tilt[0] != 0 || tilt[1] != 0 || tilt[2] != 0) {
		/* scaled in a tilted cell: x = lo + H s, H's columns the edges */
		if ((scaled[0] || scaled[1] || scaled[2]) &&
		    !(scaled[0] && scaled[1] && scaled[2]))
			text_fail(t, "a tilted box with scaled and unscaled coordinates "
			    "(give xs ys zs, or x y z)");
		if (scaled[0])
			for (k = 0; k < n; k++) {
				double sx = xyz[0][k], sy = xyz[1][k], sz = xyz[2][k];
				xyz[0][k] = box[0] + sx * (box[1] - box[0]) + sy * tilt[0] +
				    sz * tilt[1];
				xyz[1][k] = box[2] + sy * (box[3] - box[2]) + sz * tilt[2];
				xyz[2][k] = box[4] + sz * (box[5] - box[4]);
			}
		gh_meta_setf(f, "tilt", "%.17g %.17g %.17g", tilt[0], tilt[1], tilt[2]);
	} else
		for (i = 0; i < 3; i++)
			if (scaled[i])
				for (k = 0; k < n; k++)
					xyz[i][k] = box[2 * i] + xyz[i][k] *
					    (box[2 * i + 1] - box[2 * i]);
}

int
text_dump_frame(gh_text *t, gh_frame *f)
{
	dframe d = { .tilt = { 0, 0, 0 } };
	size_t n;
	long line0;

	do {
		if (!text_line(t))
			return 0;
	} while (text_blank(t->line));
	t->pushed = 1;
	dump_item(t, "TIMESTEP");
	d.step = text_int(t, text_skipws(need_line(t, "timestep")), "TIMESTEP");
	dump_item(t, "NUMBER OF ATOMS");
	d.natoms = text_int(t, text_skipws(need_line(t, "atom count")),
	    "NUMBER OF ATOMS");
	if (d.natoms < 0)
		text_fail(t, "negative number of atoms");
	if (d.natoms == 0)
		text_fail(t, "a frame with no particles");
	dump_box(t, &d);
	dump_columns(t, &d);
	/* columns grow as the rows arrive: NUMBER OF ATOMS far above the rows
	 * is an error on the line where they end, not a huge allocation */
	n = (size_t)d.natoms;
	dump_table(t, f, &d, n < 65536 ? n : 65536);
	line0 = t->lineno + 1;
	dump_rows(t, &d, n);
	dump_unscale(t, f, &d, n);
	text_check_particles(t, d.p, line0);
	gh_meta_setf(f, "timestep", "%lld", d.step);
	gh_meta_set_domain(f, d.box);
	{
		const char *flags[3] = { d.pairs[0], d.pairs[1], d.pairs[2] };
		gh_meta_set_boundary(f, flags);
	}
	if (d.unwrapped)
		gh_meta_set(f, "coordinates", "unwrapped");
	return 1;
}
