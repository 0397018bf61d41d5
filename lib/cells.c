/* Cell list: particles sorted into a uniform grid by counting sort.
 * O(N) time and memory; periodic axes wrap. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static int
cell_index(const gh_cells *g, int a, double v)
{
	long k = (long)floor((v - g->lo[a]) / g->size[a]);

	if (g->periodic[a]) {
		k %= g->n[a];
		if (k < 0)
			k += g->n[a];
	} else if (k < 0) {
		k = 0;
	} else if (k >= g->n[a]) {
		k = g->n[a] - 1;
	}
	return (int)k;
}

size_t
cells_of(const gh_cells *g, double x, double y, double z)
{
	return ((size_t)cell_index(g, 2, z) * g->n[1] + cell_index(g, 1, y)) *
	    g->n[0] + cell_index(g, 0, x);
}

int
cells_build(gh_cells *g, size_t np, const double *x, const double *y,
    const double *z, const double lo[3], const double hi[3],
    const int periodic[3], double cell)
{
	size_t i, nc, *cnt;
	double total = 1;
	int a;

	memset(g, 0, sizeof *g);
	if (!(cell > 0) || !isfinite(cell))
		return gh_fail("cell list: bad cell size %g", cell);
	/* no more cells than about twice the particles: memory stays O(N) */
	for (a = 0; a < 3; a++)
		total *= fmax(1, floor(fmax(hi[a] - lo[a], cell) / cell));
	if (total > 2.0 * np + 64)
		cell *= cbrt(total / (2.0 * np + 64)) * 1.0001;
	for (a = 0; a < 3; a++) {
		double len = hi[a] - lo[a], k;
		g->lo[a] = lo[a];
		g->len[a] = len > 0 ? len : cell;
		g->periodic[a] = periodic[a];
		k = floor(g->len[a] / cell);
		if (k < 1)
			k = 1;
		g->n[a] = (int)k;
		/* periodic: cells tile the box exactly; else at least `cell` */
		g->size[a] = periodic[a] ? g->len[a] / k : (g->len[a] / k > cell ?
		    g->len[a] / k : cell);
	}
	nc = (size_t)g->n[0] * g->n[1] * g->n[2];
	g->start = ecalloc(nc + 1, sizeof *g->start);
	g->idx = ereallocarray(NULL, np, sizeof *g->idx);
	cnt = g->start + 1;
	for (i = 0; i < np; i++)
		cnt[cells_of(g, x[i], y[i], z[i])]++;
	for (i = 0; i < nc; i++)
		g->start[i + 1] += g->start[i];
	{
		size_t *fill = ereallocarray(NULL, nc, sizeof *fill);
		memcpy(fill, g->start, nc * sizeof *fill);
		for (i = 0; i < np; i++)
			g->idx[fill[cells_of(g, x[i], y[i], z[i])]++] = i;
		free(fill);
	}
	return 0;
}

void
cells_free(gh_cells *g)
{
	free(g->start);
	free(g->idx);
	memset(g, 0, sizeof *g);
}
