/* The least-path searches of the directed network (directed.c): a binary
 * heap of (cost, node), the forest of least paths to the unclaimed outlets
 * (A* on the last sweep's potential, mode paired), Dijkstra from a node. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gh.h"

static void search_reset(gh_search *);

/* (cost, node) pairs in a strict order, ties by node: any heap pops the
 * same sequence */
static int
before(double c1, int32_t v1, double c2, int32_t v2)
{
	return c1 < c2 || (c1 == c2 && v1 < v2);
}

/* a 4-ary heap of entries of 16 bytes: a parent's four children in one
 * cache line, half the levels of a binary heap */
static void
heap_push(gh_heap *h, double c, int32_t v)
{
	gh_hent *e;
	size_t i, p;

	if (h->n == h->cap) {
		h->cap = h->cap ? 2 * h->cap : 256;
		h->e = ereallocarray(h->e, h->cap, sizeof *h->e);
	}
	e = h->e;
	for (i = h->n++; i > 0; i = p) {
		p = (i - 1) / 4;
		if (!before(c, v, e[p].c, e[p].v))
			break;
		e[i] = e[p];
	}
	e[i].c = c;
	e[i].v = v;
}

static int32_t
heap_pop(gh_heap *h, double *c)
{
	gh_hent *e = h->e, last;
	int32_t top = e[0].v;
	size_t i = 0, k, b, j, end;

	*c = e[0].c;
	last = e[--h->n];
	while ((k = 4 * i + 1) < h->n) {
		end = k + 4 < h->n ? k + 4 : h->n;
		for (b = k, j = k + 1; j < end; j++)
			if (before(e[j].c, e[j].v, e[b].c, e[b].v))
				b = j;
		if (!before(e[b].c, e[b].v, last.c, last.v))
			break;
		e[i] = e[b];
		i = b;
	}
	e[i] = last;
	return top;
}

/* The least paths to the unclaimed outlets.  A sweep gives every
 * particle its least path to a free outlet (nxt, dist) and the outlet it
 * ends at (root).  A particle whose root is still free keeps its least
 * path; the others' are stale.  A stale inlet's least path is found by A*
 * with the last sweep's dist as the potential (a lower bound now, and
 * consistent: dist_v <= rho_w + dist_w on every edge), stopped at the
 * first particle popped that is not stale; its resistance is summed from
 * the outlet up, as the sweep sums it, so that it is the sweep's to the
 * last bit.  When the searches since the last sweep have settled more
 * than a quarter of the particles, the potential has grown weak: sweep
 * again.  (Recomputing each claimed outlet's subtree at once costs the
 * subtrees, which grow as the outlets are taken: at 1e6 spheres 14 times
 * the particles per claim, 18 times the time of this.) */
void
gh_forest_init(gh_forest *F, const gh_dag *G, const double *dist, const int32_t *nxt)
{
	size_t n = G->n ? G->n : 1, m, k;

	/* the DAG is numbered in sweep order: a particle's out-neighbours
	 * lie a few layers before it, in cache */
	F->searched = F->since = F->sweeps = 0;
	F->sweep_s = 0;
	if (F->cap < n) {
		gh_forest_free(F);
		if (!(F->nd = aligned_alloc(64, n * sizeof *F->nd)))
			eprintf("out of memory (%zu x %zu bytes)", n, sizeof *F->nd);
		F->nxt = emalloc(n * sizeof *F->nxt);
		F->outlet = emalloc(n);
		F->path = emalloc(n * sizeof *F->path);
		F->S.done = emalloc(n);   /* its cost and pred are in nd */
		F->S.touched = emalloc(n * sizeof *F->S.touched);
		F->up = emalloc(n * sizeof *F->up);
		F->rt = emalloc(n * sizeof *F->rt);
		F->cap = n;
	}
	F->n = G->n;
	F->order = G->order;
	F->rank = G->rank;
	F->op = G->op;
	F->oj = G->oj;
	F->npath = 0;
	F->S.nt = F->S.h.n = 0;
	memset(F->outlet, 0, n);
	memset(F->S.done, 0, n);
	memcpy(F->nxt, nxt, G->n * sizeof *F->nxt);
	for (m = 0; m < G->n; m++) {
		gh_fnode *a = &F->nd[m];
		a->deg = (int32_t)(G->op[m + 1] - G->op[m]);
		for (k = 0; k < GH_FNODE_E && (int32_t)k < a->deg; k++)
			a->e[k] = G->oj[G->op[m] + k];
		a->rho = G->rho[m];
		a->dist = dist[m];
		a->cost = INFINITY;
		a->pred = -1;
		F->outlet[m] = nxt[m] < 0 && dist[m] == 0;  /* the roots */
		a->root = F->rt[m] = nxt[m] < 0 ? (int32_t)m : F->rt[nxt[m]];
		F->up[m] = a->rho + a->dist;
	}
}

/* the search's stalls are the loads of neighbours' records: issued
 * together, they overlap */
static void
prefetch(const void *p)
{
#ifdef __GNUC__
	__builtin_prefetch(p);
#else
	(void)p;
#endif
}

/* the i-th out-edge of position m (its record a) */
static int32_t
out_edge(const gh_forest *F, const gh_fnode *a, size_t m, int32_t i)
{
	return i < GH_FNODE_E ? a->e[i] : F->oj[F->op[m] + (size_t)i];
}

/* every stale particle's least path to a free outlet again, in sweep
 * order (ascending coordinate: the out-neighbours first) */
static void
forest_sweep(gh_forest *F)
{
	size_t m;
	int32_t i;

	for (m = 0; m < F->n; m++) {
		const gh_fnode *a = &F->nd[m];
		int32_t nx = -1;
		double best = INFINITY;
		if (F->outlet[a->root] == 1)
			continue;       /* its least path still ends at a free outlet */
		for (i = 0; i < a->deg; i++) {
			int32_t w = out_edge(F, a, m, i);
			double c = F->up[w];
			if (c < best) {
				best = c;
				nx = w;
			}
		}
		F->nd[m].dist = best;
		F->up[m] = F->nd[m].rho + best;
		F->nxt[m] = nx;
		F->nd[m].root = F->rt[m] = nx < 0 ? (int32_t)m : F->rt[nx];
	}
	F->since = 0;
	F->sweeps++;
}

void
gh_forest_claim(gh_forest *F, int32_t o)
{
	F->outlet[F->rank[o]] = 2;
}

static int
stale(const gh_forest *F, int32_t m)
{
	return F->outlet[F->nd[m].root] != 1;
}

/* the search's marks cleared where the last one set them */
static void
forest_reset(gh_forest *F)
{
	gh_search *S = &F->S;
	size_t i;

	for (i = 0; i < S->nt; i++) {
		int32_t v = S->touched[i];
		F->nd[v].cost = INFINITY;
		F->nd[v].pred = -1;
		S->done[v] = 0;
	}
	S->nt = 0;
	S->h.n = 0;
}

/* the search's heap holds f = g + dist (g: rho summed from v down) */
static void
astar_relax(gh_forest *F, int32_t w, double g, int32_t from)
{
	gh_search *S = &F->S;
	gh_fnode *a = &F->nd[w];

	if (g < a->cost && isfinite(a->dist)) {   /* else no free outlet */
		if (a->cost == INFINITY && !S->done[w])
			S->touched[S->nt++] = w;
		a->cost = g;
		a->pred = from;
		heap_push(&S->h, g + a->dist, w);
	}
}

/* the path from position u on by the sweep's nxt, particle numbers */
static void
path_on(gh_forest *F, int32_t u)
{
	for (; u >= 0; u = F->nxt[u])
		F->path[F->npath++] = F->order[u];
}

double
gh_forest_dist(gh_forest *F, int32_t particle)
{
	gh_search *S = &F->S;
	int32_t v = F->rank[particle], u, w, i;
	double f, d;
	size_t k, n;

	F->npath = 0;
	if (stale(F, v) && F->since > F->n / 16) {
		clock_t c = clock();
		forest_sweep(F);
		F->sweep_s += (double)(clock() - c) / CLOCKS_PER_SEC;
	}
	if (!stale(F, v)) {
		if (!isfinite(F->nd[v].dist))
			return INFINITY;
		path_on(F, v);
		return F->nd[v].dist;
	}
	forest_reset(F);
	S->touched[S->nt++] = v;
	F->nd[v].cost = 0;
	heap_push(&S->h, F->nd[v].dist, v);
	for (u = -1; S->h.n;) {
		w = heap_pop(&S->h, &f);
		if (S->done[w])
			continue;
		S->done[w] = 1;
		F->searched++;
		F->since++;
		if (!stale(F, w)) {
			u = w;          /* its own least path to a free outlet */
			break;
		}
		for (i = 0; i < F->nd[w].deg; i++)     /* their loads at once */
			prefetch(&F->nd[out_edge(F, &F->nd[w], (size_t)w, i)]);
		for (i = 0; i < F->nd[w].deg; i++) {
			int32_t x = out_edge(F, &F->nd[w], (size_t)w, i);
			astar_relax(F, x, F->nd[w].cost + F->nd[x].rho, w);
		}
	}
	if (u < 0)
		return INFINITY;
	/* the path: v .. u by the search, u .. outlet by the sweep's; its
	 * resistance summed from the outlet up, as the sweep would */
	for (w = u, n = 0; w != v; w = F->nd[w].pred)
		n++;
	d = F->nd[u].dist;
	for (w = u, k = n; w != v; w = F->nd[w].pred) {
		F->path[k--] = F->order[w];
		d = F->nd[w].rho + d;
	}
	F->path[0] = F->order[v];
	F->npath = n + 1;
	path_on(F, F->nxt[u]);
	return d;
}

void
gh_forest_free(gh_forest *F)
{
	free(F->nd);
	free(F->nxt); free(F->outlet); free(F->path); free(F->up); free(F->rt);
	gh_search_free(&F->S);
	memset(F, 0, sizeof *F);
}

void
gh_search_init(gh_search *S, size_t n)
{
	size_t i;

	S->cost = emalloc(n * sizeof *S->cost);
	S->pred = emalloc(n * sizeof *S->pred);
	S->done = ecalloc(n, 1);
	S->touched = emalloc(n * sizeof *S->touched);
	for (i = 0; i < n; i++) {
		S->cost[i] = INFINITY;
		S->pred[i] = -1;
	}
	S->nt = 0;
	memset(&S->h, 0, sizeof S->h);
}

static void
search_reset(gh_search *S)
{
	size_t i;

	for (i = 0; i < S->nt; i++) {
		int32_t v = S->touched[i];
		S->cost[v] = INFINITY;
		S->pred[v] = -1;
		S->done[v] = 0;
	}
	S->nt = 0;
	S->h.n = 0;
}

void
gh_search_free(gh_search *S)
{
	free(S->cost); free(S->pred); free(S->done); free(S->touched);
	free(S->h.e);
}

/* the heap holds particles: equal costs are settled in particle order */
static void
relax(const gh_dag *G, gh_search *S, int32_t v, double c, int32_t from)
{
	if (c < S->cost[v]) {
		if (S->cost[v] == INFINITY && !S->done[v])
			S->touched[S->nt++] = v;
		S->cost[v] = c;
		S->pred[v] = from;
		heap_push(&S->h, c, G->order[v]);
	}
}

/* Dijkstra from src, forward (cost of entering w: rho_w) or backward
 * (cost of stepping back from w to v: rho_w).  Returns the first settled
 * node other than src with target(node) true, or -1. */
int32_t
gh_dijkstra(const gh_dag *G, gh_search *S, int32_t src, int forward,
    int (*target)(int32_t, const void *), const void *arg)
{
	double c;

	search_reset(S);
	S->touched[S->nt++] = src;
	S->cost[src] = 0;
	heap_push(&S->h, 0, G->order[src]);
	while (S->h.n) {
		int32_t v = G->rank[heap_pop(&S->h, &c)];
		size_t k;
		if (S->done[v] || c > S->cost[v])
			continue;
		S->done[v] = 1;
		if (v != src && target(v, arg))
			return v;
		if (forward)
			for (k = G->op[v]; k < G->op[v + 1]; k++)
				relax(G, S, G->oj[k], c + G->rho[G->oj[k]], v);
		else
			for (k = G->ip[v]; k < G->ip[v + 1]; k++)
				relax(G, S, G->ii[k], c + G->rho[v], v);
	}
	return -1;
}
