/* Hashed cell grid for the neighbour search: only the occupied cells are
 * stored (open addressing on the integer cell key), so time and memory are
 * O(N) whatever the extent of the sample and however far its outliers lie.
 * Walled axes: key floor(x / size); periodic axes: the box [lo, lo + L)
 * tiled by n cells of size L / n >= the asked size, the key wrapped mod n. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static size_t
hash3(const int64_t k[3])
{
	uint64_t h = (uint64_t)k[0] * 0x9e3779b97f4a7c15u;

	h ^= (uint64_t)k[1] * 0xc2b2ae3d27d4eb4fu + (h << 6) + (h >> 2);
	h ^= (uint64_t)k[2] * 0x165667b19e3779f9u + (h << 6) + (h >> 2);
	h ^= h >> 29;
	h *= 0xbf58476d1ce4e5b9u;
	return (size_t)(h ^ (h >> 32));
}

/* the slot of key k: the one holding it, or the empty one where it goes;
 * SIZE_MAX for a key outside a dense grid */
static size_t
slot_of(const gh_cells *g, const int64_t k[3])
{
	size_t s;

	if (g->dense) {
		int64_t d[3];
		int a;
		for (a = 0; a < 3; a++)
			if ((d[a] = k[a] - g->kmin[a]) < 0 || d[a] >= g->ext[a])
				return SIZE_MAX;
		return (size_t)((d[2] * g->ext[1] + d[1]) * g->ext[0] + d[0]);
	}
	s = hash3(k) & (g->nslot - 1);
	while (g->slot[s] && memcmp(g->key[g->slot[s] - 1], k, sizeof *g->key))
		s = (s + 1) & (g->nslot - 1);
	return s;
}

int
cells_key(const gh_cells *g, double x, double y, double z, int64_t k[3])
{
	const double v[3] = { x, y, z };
	int a;

	for (a = 0; a < 3; a++) {
		double t = g->periodic[a] ? (v[a] - g->lo[a]) / g->size[a] : v[a] / g->size[a];
		if (!(fabs(t) < 0x1p62))
			return gh_fail("cell list: coordinate %g out of range for cells "
			    "of %g", v[a], g->size[a]);
		k[a] = (int64_t)floor(t);
		if (g->periodic[a]) {
			k[a] %= g->n[a];
			if (k[a] < 0)
				k[a] += g->n[a];
		}
	}
	return 0;
}

int
cells_build(gh_cells *g, size_t n, const size_t *member, double *const p[3],
    const double lo[3], const double len[3], const int periodic[3], double cell)
{
	size_t i, s, c, *pcell;
	int64_t (*keys)[3], kmax[3] = { 0, 0, 0 };
	int a;

	memset(g, 0, sizeof *g);
	if (!(cell > 0) || !isfinite(cell))
		return gh_fail("cell list: bad cell size %g", cell);
	if (n > UINT32_MAX - 1)
		return gh_fail("cell list: too many particles");
	for (a = 0; a < 3; a++) {
		g->periodic[a] = periodic[a];
		g->lo[a] = lo[a];
		g->size[a] = cell;
		g->n[a] = 1;
		if (periodic[a]) {
			double k = floor(len[a] / cell);
			if (!(len[a] > 0) || !isfinite(len[a]))
				return gh_fail("cell list: bad period %g", len[a]);
			if (k < 1)
				k = 1;
			if (k > 0x1p62)
				return gh_fail("cell list: period %g too long for cells of %g",
				    len[a], cell);
			g->n[a] = (int64_t)k;
			g->size[a] = len[a] / k;
		}
	}
	/* the keys first: a compact sample gets a dense grid over its keys'
	 * box (a lookup is an index), any other a hash of the occupied cells */
	keys = ereallocarray(NULL, n ? n : 1, sizeof *keys);
	for (i = 0; i < n; i++) {
		size_t q = member ? member[i] : i;
		if (cells_key(g, p[0][q], p[1][q], p[2][q], keys[i])) {
			free(keys);
			cells_free(g);
			return -1;
		}
		for (a = 0; a < 3; a++) {
			if (!i || keys[i][a] < g->kmin[a]) g->kmin[a] = keys[i][a];
			if (!i || keys[i][a] > kmax[a]) kmax[a] = keys[i][a];
		}
	}
	{
		double total = 1;
		for (a = 0; a < 3; a++)
			total *= (double)(g->ext[a] = n ? kmax[a] - g->kmin[a] + 1 : 1);
		g->dense = total <= 4.0 * n + 64;
		if (g->dense)
			g->nslot = (size_t)total;
		else
			for (g->nslot = 16; g->nslot < 2 * n; g->nslot *= 2)
				;
	}
	g->slot = ecalloc(g->nslot, sizeof *g->slot);
	g->key = ereallocarray(NULL, n ? n : 1, sizeof *g->key);
	g->start = ecalloc(n + 2, sizeof *g->start);
	g->idx = ereallocarray(NULL, n ? n : 1, sizeof *g->idx);
	pcell = ereallocarray(NULL, n ? n : 1, sizeof *pcell);
	for (i = 0; i < n; i++) {
		s = slot_of(g, keys[i]);
		if (!g->slot[s]) {
			memcpy(g->key[g->ncell], keys[i], sizeof *g->key);
			g->slot[s] = (uint32_t)++g->ncell;
		}
		pcell[i] = g->slot[s] - 1;
		g->start[pcell[i] + 2]++;
	}
	free(keys);
	for (c = 0; c < g->ncell; c++)        /* counting sort by cell */
		g->start[c + 2] += g->start[c + 1];
	for (i = 0; i < n; i++)
		g->idx[g->start[pcell[i] + 1]++] = member ? member[i] : i;
	free(pcell);
	return 0;
}

size_t
cells_find(const gh_cells *g, const int64_t k[3], const size_t **idx)
{
	size_t s = slot_of(g, k), c;

	if (s == SIZE_MAX || !g->slot[s])
		return 0;
	c = g->slot[s] - 1;
	*idx = g->idx + g->start[c];
	return g->start[c + 1] - g->start[c];
}

void
cells_free(gh_cells *g)
{
	free(g->slot);
	free(g->key);
	free(g->start);
	free(g->idx);
	memset(g, 0, sizeof *g);
}
