/* gh-neighbors: contacts and near-contacts of every frame, by cell list. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "scene_opts.h"

static const char usage[] =
    "[--cutoff C] [--contacts-only] [--periodic AXES|none] [-s scene] "
    "[--set key=value] ...";

typedef struct {
	int32_t i, j;
	double d, h, n[3];
} edge;

static gh_scene scene;
static int contacts_only, periodic_opt = -1;   /* -1: from the dump */
static int have_cutoff;
static double cutoff;

typedef struct {
	edge *e;
	size_t n, cap;
	size_t skipped;
} edges;

static void
push(edges *E, const edge *e)
{
	if (E->n == E->cap) {
		E->cap = E->cap ? 2 * E->cap : 4096;
		E->e = ereallocarray(E->e, E->cap, sizeof *E->e);
	}
	E->e[E->n++] = *e;
}

/* cell range of [v - range, v + range] on axis a; all cells when it wraps */
static void
cell_range(const gh_cells *g, int a, double v, double range, long *k0, long *k1)
{
	*k0 = (long)floor((v - range - g->lo[a]) / g->size[a]);
	*k1 = (long)floor((v + range - g->lo[a]) / g->size[a]);
	if (g->periodic[a]) {
		if (*k1 - *k0 + 1 >= g->n[a]) {
			*k0 = 0;
			*k1 = g->n[a] - 1;
		}
	} else {
		if (*k0 < 0) *k0 = 0;
		if (*k1 > g->n[a] - 1) *k1 = g->n[a] - 1;
	}
}

static long
wrap(long k, int n)
{
	k %= n;
	return k < 0 ? k + n : k;
}

/* Test the pair (i, j) from the larger particle i; emit with i < j. */
static void
test_pair(edges *E, size_t i, size_t j, double *const p[3], const double *r,
    const double L[3], const int per[3], double c)
{
	double dx[3], d2 = 0, d, h, rij;
	edge e;
	int a;

	for (a = 0; a < 3; a++) {
		dx[a] = p[a][j] - p[a][i];
		if (per[a])
			dx[a] -= L[a] * nearbyint(dx[a] / L[a]);
		d2 += dx[a] * dx[a];
	}
	d = sqrt(d2);
	h = d - r[i] - r[j];
	rij = pair_rij(r[i], r[j]);
	if (!(h < 0 || h < c * rij))
		return;
	if (!(d > fabs(r[i] - r[j])) || d == 0) {
		E->skipped++;     /* coincident or nested spheres: no edge */
		return;
	}
	if (i < j) {
		e.i = (int32_t)i; e.j = (int32_t)j;
	} else {
		e.i = (int32_t)j; e.j = (int32_t)i;
		for (a = 0; a < 3; a++)
			dx[a] = -dx[a];
	}
	e.d = d;
	e.h = h;
	for (a = 0; a < 3; a++)
		e.n[a] = dx[a] / d;
	push(E, &e);
}

static void
search(edges *E, size_t np, double *const p[3], const double *r,
    const double lo[3], const double hi[3], const int per[3], double c)
{
	gh_cells g;
	double rmean = 0, L[3];
	size_t i, k;
	int a;

	for (i = 0; i < np; i++)
		rmean += r[i] / np;
	for (a = 0; a < 3; a++)
		L[a] = hi[a] - lo[a];
	cells_build(&g, np, p[0], p[1], p[2], lo, hi, per, rmean * (2 + c));
	for (i = 0; i < np; i++) {
		double range = r[i] * (2 + c) * (1 + 1e-12);
		long k0[3], k1[3], cx, cy, cz;
		for (a = 0; a < 3; a++)
			cell_range(&g, a, p[a][i], range, &k0[a], &k1[a]);
		for (cz = k0[2]; cz <= k1[2]; cz++)
		for (cy = k0[1]; cy <= k1[1]; cy++)
		for (cx = k0[0]; cx <= k1[0]; cx++) {
			size_t cell = ((size_t)wrap(cz, g.n[2]) * g.n[1] +
			    wrap(cy, g.n[1])) * g.n[0] + wrap(cx, g.n[0]);
			for (k = g.start[cell]; k < g.start[cell + 1]; k++) {
				size_t j = g.idx[k];
				if (r[j] < r[i] || (r[j] == r[i] && j > i))
					test_pair(E, i, j, p, r, L, per, c);
			}
		}
	}
	cells_free(&g);
}

/* order by (i, j): counting sort on i, insertion sort on j within i */
static void
sort_edges(edges *E, size_t np)
{
	size_t *start = ecalloc(np + 1, sizeof *start), k, m;
	edge *out = ereallocarray(NULL, E->n ? E->n : 1, sizeof *out);

	for (k = 0; k < E->n; k++)
		start[E->e[k].i + 1]++;
	for (k = 0; k < np; k++)
		start[k + 1] += start[k];
	for (k = 0; k < E->n; k++)
		out[start[E->e[k].i]++] = E->e[k];
	for (k = 0, m = 0; k < np; k++) {
		size_t end = start[k], a, b;
		for (a = m + 1; a < end; a++) {
			edge t = out[a];
			for (b = a; b > m && out[b - 1].j > t.j; b--)
				out[b] = out[b - 1];
			out[b] = t;
		}
		m = end;
	}
	free(start);
	free(E->e);
	E->e = out;
}

static void
periodic_axes(gh_frame *f, int per[3])
{
	const char *b = gh_meta_get(f, "boundary");
	int a;

	for (a = 0; a < 3; a++)
		per[a] = periodic_opt >= 0 ? (periodic_opt >> a) & 1 :
		    b && strlen(b) >= 8 && b[3 * a] == 'p';
}

static void
frame_box(gh_frame *f, const int per[3], size_t np, double *const p[3],
    double lo[3], double hi[3])
{
	double d[6];
	size_t i;
	int a, dom = frame_domain(f, d);

	for (a = 0; a < 3; a++) {
		if (per[a]) {
			if (!dom)
				eprintf("periodic axis %c needs the frame's 'domain'", 'x' + a);
			lo[a] = d[2 * a];
			hi[a] = d[2 * a + 1];
			continue;
		}
		lo[a] = INFINITY;
		hi[a] = -INFINITY;
		for (i = 0; i < np; i++) {
			lo[a] = fmin(lo[a], p[a][i]);
			hi[a] = fmax(hi[a], p[a][i]);
		}
	}
}

static void
process(gh_frame *f, long frameno)
{
	gh_table *pt = gh_table_need(f, "particles"), *et;
	size_t np = pt->nrows, k, ncontact = 0;
	double *p[3], *r, lo[3], hi[3], rmean = 0, rmax = 0, c;
	int per[3], a;
	gh_physics phys;
	edges E = { 0 };
	int32_t *ci, *cj;
	double *cd, *ch, *crc, *cn[3];
	uint8_t *kind;

	p[0] = gh_f64(pt, "x"); p[1] = gh_f64(pt, "y"); p[2] = gh_f64(pt, "z");
	r = gh_f64(pt, "r");
	if (np > INT32_MAX)
		eprintf("frame %ld: too many particles for 32-bit edge indices", frameno);
	if (!np)
		eprintf("frame %ld: no particles", frameno);
	for (k = 0; k < np; k++) {
		if (!(r[k] > 0))
			eprintf("frame %ld: particle %zu: radius must be positive", frameno, k);
		rmean += r[k] / np;
	}
	scene_resolve(&scene, rmean, &phys);
	c = contacts_only || !scene_wants_near(&phys) ? 0 : scene.cutoff;
	periodic_axes(f, per);
	frame_box(f, per, np, p, lo, hi);
	for (k = 0; k < np; k++)
		rmax = fmax(rmax, r[k]);
	for (a = 0; a < 3; a++)   /* minimum image needs the range below L/2 */
		if (per[a] && 2 * (2 + c) * rmax >= hi[a] - lo[a])
			eprintf("frame %ld: periodic box too small along %c", frameno, 'x' + a);
	if (np)
		search(&E, np, p, r, lo, hi, per, c);
	sort_edges(&E, np);

	et = gh_table_add(f, "edges", E.n);
	ci = gh_col_add(et, "i", GH_I32);
	cj = gh_col_add(et, "j", GH_I32);
	cd = gh_col_add(et, "d", GH_F64);
	ch = gh_col_add(et, "h", GH_F64);
	crc = gh_col_add(et, "rc", GH_F64);
	cn[0] = gh_col_add(et, "nx", GH_F64);
	cn[1] = gh_col_add(et, "ny", GH_F64);
	cn[2] = gh_col_add(et, "nz", GH_F64);
	kind = gh_col_add(et, "kind", GH_U8);
	for (k = 0; k < E.n; k++) {
		const edge *e = &E.e[k];
		ci[k] = e->i; cj[k] = e->j;
		cd[k] = e->d; ch[k] = e->h;
		crc[k] = contact_radius_geom(e->d, r[e->i], r[e->j]);
		for (a = 0; a < 3; a++)
			cn[a][k] = e->n[a];
		kind[k] = e->h < 0 ? 1 : 2;
		ncontact += e->h < 0;
	}
	if (E.skipped)
		weprintf("frame %ld: skipped %zu pairs of coincident or nested spheres",
		    frameno, E.skipped);
	gh_meta_setf(f, "neighbors", "cutoff=%.17g periodic=%d%d%d contacts=%zu "
	    "near=%zu skipped=%zu", c, per[0], per[1], per[2], ncontact,
	    E.n - ncontact, E.skipped);
	gh_history_add(f, "cutoff=%g%s", c, contacts_only ? " contacts-only" : "");
	free(E.e);
}

int
main(int argc, char **argv)
{
	int i;

	std_options(argc, argv, usage);
	scene_default(&scene);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--cutoff")) {
			if ((cutoff = opt_double(a, argv[++i])) < 0)
				usage_error("--cutoff must be >= 0");
			have_cutoff = 1;
		}
		else if (!strcmp(a, "--contacts-only")) contacts_only = 1;
		else if (scene_option(&scene, argc, argv, &i)) continue;
		else if (!strcmp(a, "--periodic") && i + 1 < argc) {
			const char *s = argv[++i];
			periodic_opt = 0;
			if (strcmp(s, "none"))
				for (; *s; s++) {
					if (axis_parse(*s) < 0)
						usage_error("--periodic: axes from xyz, or none");
					periodic_opt |= 1 << axis_parse(*s);
				}
		} else usage_error("unknown option '%s'", a);
	}
	if (have_cutoff)          /* --cutoff wins over any scene's cutoff */
		scene.cutoff = cutoff;
	refuse_tty_stdout();
	gh_filter(process, 1, NULL);
	close_stdout();
	return 0;
}
