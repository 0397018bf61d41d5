/* The neighbour search: the pairs of particles in contact or within the
 * cutoff, from a hashed grid of cells a radius class (gh_neighbors), and
 * the box it searches in (gh_search_box). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static void
push(gh_pairs *E, const gh_pair *e)
{
	if (E->n == E->cap) {
		E->cap = E->cap ? 2 * E->cap : 4096;
		E->e = ereallocarray(E->e, E->cap, sizeof *E->e);
	}
	E->e[E->n++] = *e;
}

/* Test the pair (i, j) from the larger particle i; emit with i < j.
 * -1 (gh_error()) past the bound of a packing, more pairs than
 * GH_MAX_EDGES_PER_PARTICLE a particle on average (E->limit): the work of
 * the search and its output stay linear in the input however deep the
 * overlaps (the geometric contact radius holds for any two intersecting
 * spheres, so an overlap itself is not refused). */
/* a particle's position and radius side by side: the candidate loop reads
 * one record a candidate, not four arrays */
typedef struct { double x[3], r; } xyzr;

static int
test_pair(gh_pairs *E, size_t *count, size_t i, size_t j, const xyzr *q,
    const double L[3], const int per[3], double c)
{
	double dx[3], d2 = 0, d, h, rij, r[2] = { q[i].r, q[j].r };
	gh_pair e;
	int a;

	for (a = 0; a < 3; a++) {
		dx[a] = q[j].x[a] - q[i].x[a];
		if (per[a])
			dx[a] -= L[a] * nearbyint(dx[a] / L[a]);
		d2 += dx[a] * dx[a];
	}
	d = sqrt(d2);
	h = d - r[0] - r[1];
	rij = pair_rij(r[0], r[1]);
	if (!(h < 0 || h < c * rij))
		return 0;
	if (E->n + E->skipped >= E->limit)
		return gh_fail("particle %zu: more than %zu contacts and near-contacts "
		    "for %zu particles (at most %d a particle on average; a DEM "
		    "packing has about 6): overlapping or coincident spheres?", i,
		    E->limit, E->limit / GH_MAX_EDGES_PER_PARTICLE,
		    GH_MAX_EDGES_PER_PARTICLE);
	if (!(d > fabs(r[0] - r[1])) || d == 0) {
		E->skipped++;     /* coincident or nested spheres: no edge */
		if (E->ndrop == E->dcap) {
			E->dcap = E->dcap ? 2 * E->dcap : 64;
			E->drop = ereallocarray(E->drop, E->dcap, sizeof *E->drop);
		}
		E->drop[E->ndrop++] = (int32_t)j;
		return 0;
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
	count[e.i + 1]++;
	return 0;
}

/* order by (i, j): counting sort on i (start[i + 1] the pairs of i, as
 * test_pair counted them: a pass over the pairs less), insertion sort on j
 * within i */
static void
sort_pairs(gh_pairs *E, size_t np, size_t *start)
{
	gh_pair *out = ereallocarray(NULL, E->n ? E->n : 1, sizeof *out);
	size_t k, m;

	for (k = 0; k < np; k++)
		start[k + 1] += start[k];
	for (k = 0; k < E->n; k++)
		out[start[E->e[k].i]++] = E->e[k];
	for (k = 0, m = 0; k < np; k++) {
		size_t end = start[k], a, b;
		for (a = m + 1; a < end; a++) {
			gh_pair t = out[a];
			for (b = a; b > m && out[b - 1].j > t.j; b--)
				out[b] = out[b - 1];
			out[b] = t;
		}
		m = end;
	}
	free(E->e);
	E->e = out;
}

/* the non-empty neighbour cells of the last key looked up in a grid */
typedef struct {
	int64_t k[3];
	int valid, nc;
	const size_t *idx[27];
	size_t n[27];
} nbcache;

/* size classes of the radii: class K holds rmax 2^-(K+1) < r <= rmax 2^-K */
enum { NCLASS = 64 };

static int
radius_class(double rmax, double r)
{
	double q = rmax / r;     /* >= 1; inf when r is denormal-small */
	int e;

	if (!(q < 0x1p62))
		return NCLASS - 1;
	frexp(q, &e);            /* q = m 2^e, m in [0.5, 1), e >= 1 */
	return e - 1 < NCLASS - 1 ? e - 1 : NCLASS - 1;
}

/* the input the search can take: a cutoff in range, finite positions and
 * radii > 0, a periodic box over twice the largest range, coordinates
 * whose ulp is far below the radius; L the box's lengths, *rmax the
 * largest radius; 0, -1 (gh_error()) */
static int
search_input(size_t np, double *const p[3], const double *r, const double lo[3],
    const double hi[3], const int per[3], double c_cut, double L[3],
    double *rmax)
{
	size_t i;
	int a;

	if (!(c_cut >= 0 && c_cut <= GH_MAX_CUTOFF))
		return gh_fail("near-contact cutoff %g: must be in [0, %g] "
		    "(gh-scene(5) cutoff)", c_cut, (double)GH_MAX_CUTOFF);
	for (i = 0; i < np; i++) {
		if (!(r[i] > 0) || !isfinite(r[i]))
			return gh_fail("particle %zu: radius %g: must be positive and "
			    "finite", i, r[i]);
		/* the cells are (2 + c) r wide, ranges twice that: finite */
		if (!isfinite(8 * (2 + c_cut) * r[i]))
			return gh_fail("particle %zu: radius %g too large for double "
			    "precision", i, r[i]);
		for (a = 0; a < 3; a++)
			if (!isfinite(p[a][i]))
				return gh_fail("particle %zu: %c = %g is not finite", i,
				    'x' + a, p[a][i]);
		*rmax = fmax(*rmax, r[i]);
	}
	for (a = 0; a < 3; a++) {   /* minimum image needs the range below L/2 */
		L[a] = hi[a] - lo[a];
		if (per[a] && !(2 * (2 + c_cut) * *rmax < L[a]))
			return gh_fail("periodic box too small along %c", 'x' + a);
	}
	/* the contacts are decided on differences of coordinates: their unit
	 * in the last place must be far below the particle's size */
	for (i = 0; i < np; i++)
		for (a = 0; a < 3; a++)
			if (fabs(p[a][i]) * 0x1p-52 > 1e-3 * r[i])
				return gh_fail("particle %zu: %c = %g too large for its radius "
				    "%g: double precision cannot resolve its contacts", i,
				    'x' + a, p[a][i], r[i]);
	return 0;
}

/* one hashed grid a radius class in use, into g; their count, -1 */
static int
class_grids(size_t np, double *const p[3], const double *r, const double lo[3],
    const double L[3], const int per[3], double c_cut, double rmax,
    gh_cells g[NCLASS])
{
	double rcl[NCLASS] = { 0 };
	size_t i, ncl[NCLASS] = { 0 }, *member, off[NCLASS + 1], fill[NCLASS];
	unsigned char *cls;
	int K, nused = 0;

	cls = emalloc(np);
	for (i = 0; i < np; i++) {
		K = cls[i] = (unsigned char)radius_class(rmax, r[i]);
		ncl[K]++;
		rcl[K] = fmax(rcl[K], r[i]);
	}
	member = ereallocarray(NULL, np, sizeof *member);
	for (K = 0, off[0] = 0; K < NCLASS; K++)
		off[K + 1] = off[K] + ncl[K];
	memcpy(fill, off, sizeof fill);
	for (i = 0; i < np; i++)
		member[fill[cls[i]]++] = i;
	for (K = 0; K < NCLASS; K++) {
		if (!ncl[K])
			continue;
		/* 1 % above the largest pair distance of the class: a rounding
		 * of the cell key can never lose a neighbour */
		if (cells_build(&g[nused], ncl[K], member + off[K], p, lo, L, per,
		    (2 + c_cut) * rcl[K] * 1.01)) {
			while (nused--)
				cells_free(&g[nused]);
			nused = -1;
			break;
		}
		nused++;
	}
	free(member);
	free(cls);
	return nused;
}

/* the non-empty cells around cell k0 of grid G, into C */
static void
neighbour_cells(const gh_cells *G, nbcache *C, const int64_t k0[3])
{
	int64_t k[3], lo3[3], hi3[3];
	int a;

	for (a = 0; a < 3; a++) {   /* distinct cells only */
		lo3[a] = G->periodic[a] && G->n[a] < 3 ? 0 : -1;
		hi3[a] = G->periodic[a] && G->n[a] < 2 ? 0 : 1;
	}
	C->nc = 0;
	for (k[2] = k0[2] + lo3[2]; k[2] <= k0[2] + hi3[2]; k[2]++)
	for (k[1] = k0[1] + lo3[1]; k[1] <= k0[1] + hi3[1]; k[1]++)
	for (k[0] = k0[0] + lo3[0]; k[0] <= k0[0] + hi3[0]; k[0]++) {
		int64_t kw[3];
		size_t n;
		for (a = 0; a < 3; a++)
			kw[a] = G->periodic[a] ? (k[a] % G->n[a] + G->n[a]) %
			    G->n[a] : k[a];
		if ((n = cells_find(G, kw, &C->idx[C->nc])))
			C->n[C->nc++] = n;
	}
	memcpy(C->k, k0, 3 * sizeof *k0);
	C->valid = 1;
}

/* particle by particle in the order of their own grid's cells, so that
 * consecutive ones mostly share their neighbour cells: those are looked up
 * once per cell, not once per particle; 0, -1 */
static int
scan_grids(gh_pairs *E, size_t *count, const gh_cells *g, int nused,
    const xyzr *q, const double L[3], const int per[3], double c_cut)
{
	nbcache *cache = ecalloc(nused, sizeof *cache);
	int u0, rc = -1;

	for (u0 = 0; u0 < nused; u0++) {
		size_t m0, nm = g[u0].start[g[u0].ncell];
		for (m0 = 0; m0 < nm; m0++) {
			size_t i = g[u0].idx[m0];
			int u;
			for (u = 0; u <= u0; u++) {
				const gh_cells *G = &g[u];
				nbcache *C = &cache[u];
				int64_t k0[3];
				int c;
				if (cells_key(G, q[i].x[0], q[i].x[1], q[i].x[2], k0))
					goto fail;
				if (!C->valid || memcmp(C->k, k0, sizeof k0))
					neighbour_cells(G, C, k0);
				for (c = 0; c < C->nc; c++) {
					const size_t *idx = C->idx[c];
					size_t m, n = C->n[c];
					for (m = 0; m < n; m++) {
						size_t j = idx[m];
						if ((q[i].r < q[j].r || (q[i].r == q[j].r &&
						    i > j)) && test_pair(E, count, j, i, q, L, per,
						    c_cut))
							goto fail;
					}
				}
			}
		}
	}
	rc = 0;
fail:
	free(cache);
	return rc;
}

/* Every pair is tested once, from its larger particle (the lower row when
 * the radii are equal), as test_pair wants.  The particles of each radius
 * class are in one hashed grid of cells (2 + c) times the class's largest
 * radius: a particle q looks for its larger partners p in the 27 cells
 * around it in the grid of every class of radius >= its own: O(N) cells and
 * lookups per class whatever the extent, O(N log2(r_max / r_min)) in all. */
int
gh_neighbors(size_t np, double *const p[3], const double *r, const double lo[3],
    const double hi[3], const int per[3], double c_cut, gh_pairs *E)
{
	gh_cells g[NCLASS];
	double rmax = 0, L[3];
	size_t *count, i;
	xyzr *q;
	int nused, rc, a;

	memset(E, 0, sizeof *E);
	E->limit = np > SIZE_MAX / GH_MAX_EDGES_PER_PARTICLE ? SIZE_MAX :
	    np * GH_MAX_EDGES_PER_PARTICLE;
	if (search_input(np, p, r, lo, hi, per, c_cut, L, &rmax))
		return -1;
	if (!np)
		return 0;
	count = ecalloc(np + 1, sizeof *count);
	q = ereallocarray(NULL, np, sizeof *q);
	for (i = 0; i < np; i++) {
		for (a = 0; a < 3; a++)
			q[i].x[a] = p[a][i];
		q[i].r = r[i];
	}
	if ((nused = class_grids(np, p, r, lo, L, per, c_cut, rmax, g)) < 0)
		rc = -1;
	else {
		rc = scan_grids(E, count, g, nused, q, L, per, c_cut);
		while (nused--)
			cells_free(&g[nused]);
	}
	if (rc)
		gh_pairs_free(E);
	else
		sort_pairs(E, np, count);
	free(count);
	free(q);
	return rc;
}

int
gh_search_box(const gh_frame *f, const int per[3], size_t np, double *const p[3],
    double lo[3], double hi[3])
{
	double d[6];
	size_t i;
	int a, dom = gh_meta_domain(f, d);

	if (dom < 0)
		return -1;
	for (a = 0; a < 3; a++) {
		if (per[a]) {
			if (!dom)
				return gh_fail("periodic axis %c needs the frame's 'domain'",
				    'x' + a);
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
	return 0;
}

void
gh_pairs_free(gh_pairs *E)
{
	free(E->e);
	free(E->drop);
	memset(E, 0, sizeof *E);
}
