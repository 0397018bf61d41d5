/* The network of a frame: typed views of the particles and edges tables,
 * checked once; the neighbour search that makes the edges; union-find and
 * connected components; the assembly of the Laplacian for the Dirichlet
 * problem (plates) and for a unit gradient (periodic cells, walls). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

/* ---- views ------------------------------------------------------------- */
static int
need_f64(gh_table *t, const char *name, double **out)
{
	return (*out = gh_f64(t, name)) ? 0 : -1;
}

/* Every stage that reads the edges checks their normals, when the table
 * has them, whether or not it uses them: all stages refuse alike. */
static int
check_normals(gh_table *et)
{
	gh_col *c[3];
	double n2;
	size_t k;
	int a;

	for (a = 0; a < 3; a++)
		if (!(c[a] = gh_col_get(et, gh_normal_col[a])) || c[a]->type != GH_F64)
			return 0;
	for (k = 0; k < et->nrows; k++) {
		for (a = 0, n2 = 0; a < 3; a++)
			n2 += ((double *)c[a]->data)[k] * ((double *)c[a]->data)[k];
		if (!(fabs(n2 - 1) <= 1e-6))
			return gh_fail("edge %zu: normal (%g, %g, %g) is not a unit vector",
			    k, ((double *)c[0]->data)[k], ((double *)c[1]->data)[k],
			    ((double *)c[2]->data)[k]);
	}
	return 0;
}

int
gh_net_view(gh_frame *f, int need, gh_net *N)
{
	gh_table *pt, *et = NULL;
	size_t k;
	int a;

	memset(N, 0, sizeof *N);
	if (!(pt = gh_table_need(f, GH_PARTICLES)))
		return -1;
	for (a = 0; a < 3; a++)
		if (need_f64(pt, gh_xyz_col[a], &N->xyz[a]))
			return -1;
	if (need_f64(pt, "r", &N->r))
		return -1;
	N->np = pt->nrows;
	if (need & (NET_EDGES | NET_GEOM | NET_NORMAL | NET_R | NET_KIND)) {
		if (!(et = gh_table_need(f, GH_EDGES)))
			return -1;
		N->ne = et->nrows;
		if (!(N->i = gh_i32(et, "i")) || !(N->j = gh_i32(et, "j")))
			return -1;
	}
	if (need & NET_GEOM && (need_f64(et, "d", &N->d) || need_f64(et, "h", &N->h)))
		return -1;
	if (need & NET_NORMAL)
		for (a = 0; a < 3; a++)
			if (need_f64(et, gh_normal_col[a], &N->n[a]))
				return -1;
	if (need & NET_KIND && !(N->kind = gh_u8(et, "kind")))
		return -1;
	if (need & NET_R && need_f64(et, "R", &N->R))
		return -1;
	if (!N->np)
		return gh_fail("no particles");
	if (N->np > INT32_MAX)
		return gh_fail("too many particles for 32-bit edge indices");
	for (k = 0; k < N->np; k++) {   /* every tool's particles check */
		if (!(N->r[k] > 0) || !isfinite(N->r[k]))
			return gh_fail("particle %zu: radius must be positive and finite, "
			    "got %g", k, N->r[k]);
		for (a = 0; a < 3; a++)
			if (!isfinite(N->xyz[a][k]))
				return gh_fail("particle %zu: %c = %g is not finite", k,
				    'x' + a, N->xyz[a][k]);
	}
	for (k = 0; k < N->ne; k++) {
		if (N->i[k] < 0 || N->j[k] < 0 || (size_t)N->i[k] >= N->np ||
		    (size_t)N->j[k] >= N->np || N->i[k] == N->j[k])
			return gh_fail("edge %zu: particle index out of range", k);
		if (N->i[k] > N->j[k])   /* the normal points from i to j */
			return gh_fail("edge %zu: i = %d > j = %d (gh-format(5): i < j)",
			    k, (int)N->i[k], (int)N->j[k]);
	}
	if (et && check_normals(et) < 0)
		return -1;
	for (k = 0; k < N->ne; k++) {   /* every edge reader's edges check */
		if (need & NET_GEOM && (!(N->d[k] > 0) || !isfinite(N->d[k]) ||
		    !isfinite(N->h[k])))
			return gh_fail("edge %zu: d = %g, h = %g: need d > 0 and both "
			    "finite", k, N->d[k], N->h[k]);
		if (need & NET_NORMAL)
			for (a = 0; a < 3; a++)
				if (!(fabs(N->n[a][k]) <= 1.0000001))
					return gh_fail("edge %zu: %s = %g is not a unit "
					    "vector's component", k, gh_normal_col[a], N->n[a][k]);
		if (need & NET_KIND && N->kind[k] != 1 && N->kind[k] != 2)
			return gh_fail("edge %zu: kind %u (1 contact, 2 near)", k,
			    (unsigned)N->kind[k]);
	}
	if (need & NET_R) {
		for (k = 0; k < N->ne; k++)
			if (!(N->R[k] > 0) || !isfinite(N->R[k]))
				return gh_fail("edge %zu: resistance must be positive and "
				    "finite, got %g", k, N->R[k]);
		N->g = emalloc((N->ne ? N->ne : 1) * sizeof *N->g);
		for (k = 0; k < N->ne; k++)
			N->g[k] = 1 / N->R[k];
	}
	return 0;
}

void
gh_net_free(gh_net *N)
{
	free(N->g);
	memset(N, 0, sizeof *N);
}

/* ---- neighbour search ---------------------------------------------------- */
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
static int
test_pair(gh_pairs *E, size_t i, size_t j, double *const p[3], const double *r,
    const double L[3], const int per[3], double c)
{
	double dx[3], d2 = 0, d, h, rij;
	gh_pair e;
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
		return 0;
	if (E->n + E->skipped >= E->limit)
		return gh_fail("particle %zu: more than %zu contacts and near-contacts "
		    "for %zu particles (at most %d a particle on average; a DEM "
		    "packing has about 6): overlapping or coincident spheres?", i,
		    E->limit, E->limit / GH_MAX_EDGES_PER_PARTICLE,
		    GH_MAX_EDGES_PER_PARTICLE);
	if (!(d > fabs(r[i] - r[j])) || d == 0) {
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
	return 0;
}

/* order by (i, j): counting sort on i, insertion sort on j within i */
static void
sort_pairs(gh_pairs *E, size_t np)
{
	size_t *start = ecalloc(np + 1, sizeof *start), k, m;
	gh_pair *out = ereallocarray(NULL, E->n ? E->n : 1, sizeof *out);

	for (k = 0; k < E->n; k++)
		start[E->e[k].i + 1]++;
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
	free(start);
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
	double rmax = 0, L[3], rcl[NCLASS] = { 0 };
	size_t i, ncl[NCLASS] = { 0 }, *member = NULL, off[NCLASS + 1];
	unsigned char *cls = NULL;
	int a, K, nused = 0, rc = -1, u0;
	nbcache *cache = NULL;

	memset(E, 0, sizeof *E);
	E->limit = np > SIZE_MAX / GH_MAX_EDGES_PER_PARTICLE ? SIZE_MAX :
	    np * GH_MAX_EDGES_PER_PARTICLE;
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
		rmax = fmax(rmax, r[i]);
	}
	for (a = 0; a < 3; a++) {   /* minimum image needs the range below L/2 */
		L[a] = hi[a] - lo[a];
		if (per[a] && !(2 * (2 + c_cut) * rmax < L[a]))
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
	if (!np)
		return 0;
	cls = emalloc(np);
	for (i = 0; i < np; i++) {
		K = cls[i] = (unsigned char)radius_class(rmax, r[i]);
		ncl[K]++;
		rcl[K] = fmax(rcl[K], r[i]);
	}
	member = ereallocarray(NULL, np, sizeof *member);
	for (K = 0, off[0] = 0; K < NCLASS; K++)
		off[K + 1] = off[K] + ncl[K];
	{
		size_t fill[NCLASS];
		memcpy(fill, off, sizeof fill);
		for (i = 0; i < np; i++)
			member[fill[cls[i]]++] = i;
	}
	for (K = 0; K < NCLASS; K++) {
		if (!ncl[K])
			continue;
		/* 1 % above the largest pair distance of the class: a rounding
		 * of the cell key can never lose a neighbour */
		if (cells_build(&g[nused], ncl[K], member + off[K], p, lo, L, per,
		    (2 + c_cut) * rcl[K] * 1.01)) {
			while (nused--)
				cells_free(&g[nused]);
			goto done;
		}
		nused++;
	}
	/* particle by particle in the order of their own grid's cells, so that
	 * consecutive ones mostly share their neighbour cells: those are
	 * looked up once per cell, not once per particle */
	cache = ecalloc(nused, sizeof *cache);
	for (u0 = 0; u0 < nused; u0++) {
		size_t m0, nm = g[u0].start[g[u0].ncell];
		for (m0 = 0; m0 < nm; m0++) {
			size_t i = g[u0].idx[m0];
			int u;
			for (u = 0; u <= u0; u++) {
				const gh_cells *G = &g[u];
				nbcache *C = &cache[u];
				int64_t k0[3], k[3], lo3[3], hi3[3];
				int c;
				if (cells_key(G, p[0][i], p[1][i], p[2][i], k0))
					goto fail;
				if (!C->valid || memcmp(C->k, k0, sizeof k0)) {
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
					memcpy(C->k, k0, sizeof k0);
					C->valid = 1;
				}
				for (c = 0; c < C->nc; c++) {
					const size_t *idx = C->idx[c];
					size_t m, n = C->n[c];
					for (m = 0; m < n; m++) {
						size_t j = idx[m];
						if ((r[i] < r[j] || (r[i] == r[j] && i > j)) &&
						    test_pair(E, j, i, p, r, L, per, c_cut))
							goto fail;
					}
				}
			}
		}
	}
	rc = 0;
fail:
	free(cache);
	while (nused--)
		cells_free(&g[nused]);
done:
	free(member);
	free(cls);
	if (rc)
		gh_pairs_free(E);
	else
		sort_pairs(E, np);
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

/* ---- union-find and components ------------------------------------------- */
void
gh_uf_init(gh_uf *u, size_t n)
{
	size_t i;

	u->n = n;
	u->parent = emalloc((n ? n : 1) * sizeof *u->parent);
	for (i = 0; i < n; i++)
		u->parent[i] = i;
}

size_t
gh_uf_find(gh_uf *u, size_t i)
{
	size_t *parent = u->parent;

	while (parent[i] != i)
		i = parent[i] = parent[parent[i]];   /* path halving */
	return i;
}

void
gh_uf_union(gh_uf *u, size_t a, size_t b)
{
	size_t p = gh_uf_find(u, a), q = gh_uf_find(u, b);

	if (p != q)
		u->parent[p < q ? q : p] = p < q ? p : q;   /* root: lowest index */
}

void
gh_uf_free(gh_uf *u)
{
	free(u->parent);
	memset(u, 0, sizeof *u);
}

void
gh_components(size_t np, size_t ne, const int32_t *ei, const int32_t *ej,
    size_t *root)
{
	gh_uf u;
	size_t i, k;

	gh_uf_init(&u, np);
	for (k = 0; k < ne; k++)
		gh_uf_union(&u, (size_t)ei[k], (size_t)ej[k]);
	for (i = 0; i < np; i++)
		root[i] = gh_uf_find(&u, i);
	gh_uf_free(&u);
}

int
gh_dirichlet_connect(const gh_net *N, const signed char *role, unsigned char *keep)
{
	size_t *root = emalloc((N->np ? N->np : 1) * sizeof *root), i;
	unsigned char *flag = ecalloc(N->np ? N->np : 1, 1);
	int perc = 0;

	gh_components(N->np, N->ne, N->i, N->j, root);
	for (i = 0; i < N->np; i++)
		flag[root[i]] |= role[i] > 0 ? 1 : role[i] < 0 ? 2 : 0;
	for (i = 0; i < N->np; i++) {
		unsigned char fl = flag[root[i]];
		keep[i] = fl != 0;
		perc |= fl == 3;
	}
	free(root);
	free(flag);
	return perc;
}

size_t
gh_free_index(size_t np, const signed char *role, const unsigned char *keep,
    int32_t *fi, size_t *nremoved)
{
	size_t i, nf = 0;

	for (i = 0; i < np; i++) {
		fi[i] = -1;
		if (!keep[i] && !role[i]) {
			if (nremoved)
				(*nremoved)++;
		} else if (!role[i]) {
			fi[i] = (int32_t)nf++;
		}
	}
	return nf;
}

/* ---- assembly ------------------------------------------------------------ */
void
gh_spd_free(gh_spd *A)
{
	free(A->colp);
	free(A->rowi);
	free(A->val);
	memset(A, 0, sizeof *A);
}

static int
cmp_row(const void *a, const void *b)
{
	const int32_t *x = a, *y = b;

	return (*x > *y) - (*x < *y);
}

void
gh_assemble_dirichlet(const gh_net *N, const signed char *role,
    const unsigned char *keep, const double *T, const int32_t *fi, size_t nf,
    gh_spd *A, double *b)
{
	size_t k, j, w, *cnt = ecalloc(nf + 1, sizeof *cnt), *fill;
	double *diag = ecalloc(nf ? nf : 1, sizeof *diag);
	struct { int32_t row; double v; } *tmp;

	for (k = 0; k < N->ne; k++) {
		int32_t a = N->i[k], c = N->j[k];
		if (!keep[a] || !keep[c])
			continue;
		if (fi[a] >= 0) { diag[fi[a]] += N->g[k]; if (role[c]) b[fi[a]] += N->g[k] * T[c]; }
		if (fi[c] >= 0) { diag[fi[c]] += N->g[k]; if (role[a]) b[fi[c]] += N->g[k] * T[a]; }
		if (fi[a] >= 0 && fi[c] >= 0)
			cnt[(fi[a] < fi[c] ? fi[a] : fi[c]) + 1]++;
	}
	for (j = 0; j < nf; j++)
		cnt[j + 1] += cnt[j] + 1;
	A->n = nf;
	A->colp = cnt;
	A->rowi = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *A->rowi);
	A->val = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *A->val);
	fill = ereallocarray(NULL, nf ? nf : 1, sizeof *fill);
	for (j = 0; j < nf; j++) {
		fill[j] = cnt[j] + 1;
		A->rowi[cnt[j]] = (int32_t)j;
		A->val[cnt[j]] = diag[j];
	}
	for (k = 0; k < N->ne; k++) {
		int32_t a = fi[N->i[k]], c = fi[N->j[k]], lo, hi;
		if (a < 0 || c < 0 || !keep[N->i[k]])
			continue;
		lo = a < c ? a : c;
		hi = a < c ? c : a;
		A->rowi[fill[lo]] = hi;
		A->val[fill[lo]++] = -N->g[k];
	}
	/* rows sorted within each column, duplicate edges summed */
	tmp = ereallocarray(NULL, cnt[nf] ? cnt[nf] : 1, sizeof *tmp);
	for (j = 0, w = 0; j < nf; j++) {
		size_t s = cnt[j], e = cnt[j + 1], m, w0 = w;
		for (m = s + 1; m < e; m++) {
			tmp[m].row = A->rowi[m];
			tmp[m].v = A->val[m];
		}
		qsort(tmp + s + 1, e - s - 1, sizeof *tmp, cmp_row);
		A->rowi[w] = A->rowi[s];
		A->val[w++] = A->val[s];
		for (m = s + 1; m < e; m++) {
			if (w > w0 + 1 && tmp[m].row == A->rowi[w - 1]) {
				A->val[w - 1] += tmp[m].v;
				continue;
			}
			A->rowi[w] = tmp[m].row;
			A->val[w++] = tmp[m].v;
		}
		cnt[j] = w0;
	}
	cnt[nf] = w;
	free(tmp);
	free(fill);
	free(diag);
}

void
gh_assemble_gradient(const gh_net *N, int pmask, int g, const double c[3],
    const signed char *role, const unsigned char *keep, const int32_t *fi,
    double *bg)
{
	size_t k;

	for (k = 0; k < N->ne; k++) {
		int32_t p = N->i[k], q = N->j[k];
		double lg = N->d[k] * N->n[g][k];
		if (!keep[p] || !keep[q])
			continue;
		if (pmask) {              /* b_i = -sum_j g G.l_ij */
			if (fi[p] >= 0) bg[fi[p]] -= N->g[k] * lg;
			if (fi[q] >= 0) bg[fi[q]] += N->g[k] * lg;
		} else {                  /* Dirichlet T = -(x - c)_g folded in */
			double Tp = -(N->xyz[g][p] - c[g]), Tq = -(N->xyz[g][q] - c[g]);
			if (fi[p] >= 0 && role[q]) bg[fi[p]] += N->g[k] * Tq;
			if (fi[q] >= 0 && role[p]) bg[fi[q]] += N->g[k] * Tp;
		}
	}
}

/* Under a macroscopic gradient the Laplacian is singular by a constant per
 * connected component: one particle of each (its root) is fixed at phi = 0 */
void
gh_pin_components(const gh_net *N, signed char *role)
{
	size_t i, *root = emalloc((N->np ? N->np : 1) * sizeof *root);

	gh_components(N->np, N->ne, N->i, N->j, root);
	for (i = 0; i < N->np; i++)
		role[i] = root[i] == i;
	free(root);
}

/* ---- periodic spanning ------------------------------------------------------ */
/* The periodic axes (of pmask) along which some connected component wraps
 * onto its own image: a cycle of edges whose branch vectors l = d n add up
 * to a non-zero multiple of the period L[a].  Each particle gets the image
 * (an integer per axis) it is reached in from its component's root; an edge
 * that reaches a particle already placed in another image closes such a
 * cycle.  Along an axis no component wraps, nothing carries heat across
 * the cell: k = 0 exactly (needs NET_GEOM and NET_NORMAL). */
int
gh_periodic_spans(const gh_net *N, int pmask, const double L[3])
{
	size_t *start = ecalloc(N->np + 1, sizeof *start), *adj, *fill, *queue, i, k;
	int64_t (*img)[3] = emalloc((N->np ? N->np : 1) * sizeof *img);
	unsigned char *seen = ecalloc(N->np ? N->np : 1, 1);
	int spans = 0, a;

	for (k = 0; k < N->ne; k++) {
		start[N->i[k] + 1]++;
		start[N->j[k] + 1]++;
	}
	for (i = 0; i < N->np; i++)
		start[i + 1] += start[i];
	adj = emalloc((N->ne ? 2 * N->ne : 1) * sizeof *adj);
	fill = emalloc((N->np ? N->np : 1) * sizeof *fill);
	memcpy(fill, start, N->np * sizeof *fill);
	for (k = 0; k < N->ne; k++) {
		adj[fill[N->i[k]]++] = k;
		adj[fill[N->j[k]]++] = k;
	}
	queue = fill;            /* reused: each particle queued once */
	for (i = 0; i < N->np && spans != pmask; i++) {
		size_t head = 0, tail = 0;
		if (seen[i])
			continue;
		seen[i] = 1;
		memset(img[i], 0, sizeof img[i]);
		queue[tail++] = i;
		while (head < tail) {
			size_t p = queue[head++], m;
			for (m = start[p]; m < start[p + 1]; m++) {
				size_t e = adj[m], q = (size_t)N->i[e] == p ? (size_t)N->j[e] :
				    (size_t)N->i[e];
				double sgn = (size_t)N->i[e] == p ? 1 : -1;
				int64_t want[3];
				for (a = 0; a < 3; a++) {
					/* x_q = x_p + l (+ images of L): the image of q
					 * through this edge */
					double s = 0;
					if (pmask >> a & 1)
						s = nearbyint((N->xyz[a][q] - N->xyz[a][p] -
						    sgn * N->d[e] * N->n[a][e]) / L[a]);
					want[a] = img[p][a] - (int64_t)s;
				}
				if (!seen[q]) {
					seen[q] = 1;
					memcpy(img[q], want, sizeof want);
					queue[tail++] = q;
					continue;
				}
				for (a = 0; a < 3; a++)
					if (pmask >> a & 1 && img[q][a] != want[a])
						spans |= 1 << a;
			}
		}
	}
	free(start);
	free(adj);
	free(fill);
	free(img);
	free(seen);
	return spans;
}
