/* The directed network of an axis (gh-physics(7), the directed network
 * thermal resistance): every edge directed down the axis, each node's local
 * resistance, least paths inlet -> outlet by one sweep (mode all) or
 * claimed one outlet per inlet through a forest of least paths (mode
 * paired), the leftover plate particles joined by Dijkstra. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static int
before(double c1, int32_t v1, double c2, int32_t v2)
{
	return c1 < c2 || (c1 == c2 && v1 < v2);
}

static void
heap_push(gh_heap *h, double c, int32_t v)
{
	size_t i;

	if (h->n == h->cap) {
		h->cap = h->cap ? 2 * h->cap : 256;
		h->c = ereallocarray(h->c, h->cap, sizeof *h->c);
		h->v = ereallocarray(h->v, h->cap, sizeof *h->v);
	}
	for (i = h->n++; i > 0 && before(c, v, h->c[(i - 1) / 2], h->v[(i - 1) / 2]);
	    i = (i - 1) / 2) {
		h->c[i] = h->c[(i - 1) / 2];
		h->v[i] = h->v[(i - 1) / 2];
	}
	h->c[i] = c;
	h->v[i] = v;
}

static int32_t
heap_pop(gh_heap *h, double *c)
{
	int32_t top = h->v[0], lv;
	double lc;
	size_t i = 0, k;

	*c = h->c[0];
	lc = h->c[--h->n];
	lv = h->v[h->n];
	while ((k = 2 * i + 1) < h->n) {
		if (k + 1 < h->n && before(h->c[k + 1], h->v[k + 1], h->c[k], h->v[k]))
			k++;
		if (!before(h->c[k], h->v[k], lc, lv))
			break;
		h->c[i] = h->c[k];
		h->v[i] = h->v[k];
		i = k;
	}
	h->c[i] = lc;
	h->v[i] = lv;
	return top;
}

/* Direct every edge from the particle nearer the inlet (high) face to the
 * one farther from it; equal coordinates: dropped.  R_d = R cos(theta).
 * A periodic axis is unwrapped: cut at the cell face, the edges that cross
 * it (branch d n_a unlike the raw coordinate difference) dropped. */
static int
crosses(const double *x, const double *d, const double *na, int32_t a, int32_t b,
    size_t k, double L)
{
	return L > 0 && fabs(x[b] - x[a] - d[k] * na[k]) > 0.5 * L;
}

void
gh_dag_build(gh_dag *G, const gh_net *N, int axis, double L)
{
	size_t np = N->np, ne = N->ne, k, *fo, *fi;
	const int32_t *ei = N->i, *ej = N->j;
	const double *R = N->R, *na = N->n[axis], *x = N->xyz[axis], *d = N->d;
	double *g = ecalloc(np ? np : 1, sizeof *g);

	G->n = np;
	G->op = ecalloc(np + 1, sizeof *G->op);
	G->ip = ecalloc(np + 1, sizeof *G->ip);
	for (k = 0; k < ne; k++) {
		int32_t a = ei[k], b = ej[k];
		if (x[a] == x[b] || crosses(x, d, na, a, b, k, L))
			continue;
		if (x[a] < x[b]) { int32_t t = a; a = b; b = t; }
		G->op[a + 1]++;
		G->ip[b + 1]++;
		g[b] += 1 / directed_edge_resistance(R[k], na[k]);
	}
	for (k = 0; k < np; k++) {
		G->op[k + 1] += G->op[k];
		G->ip[k + 1] += G->ip[k];
	}
	G->oj = ereallocarray(NULL, G->op[np] + 1, sizeof *G->oj);
	G->ii = ereallocarray(NULL, G->ip[np] + 1, sizeof *G->ii);
	fo = emalloc((np + 1) * sizeof *fo);
	fi = emalloc((np + 1) * sizeof *fi);
	memcpy(fo, G->op, np * sizeof *fo);
	memcpy(fi, G->ip, np * sizeof *fi);
	for (k = 0; k < ne; k++) {
		int32_t a = ei[k], b = ej[k];
		if (x[a] == x[b] || crosses(x, d, na, a, b, k, L))
			continue;
		if (x[a] < x[b]) { int32_t t = a; a = b; b = t; }
		G->oj[fo[a]++] = b;
		G->ii[fi[b]++] = a;
	}
	G->rho = g;            /* in place: rho = 1 / sum of in-conductances */
	for (k = 0; k < np; k++)
		G->rho[k] = resist_local(g[k]);
	free(fo);
	free(fi);
}

void
gh_dag_free(gh_dag *G)
{
	free(G->op); free(G->ip); free(G->oj); free(G->ii); free(G->rho);
}

static const double *sort_key;

static int
cmp_key_asc(const void *a, const void *b)
{
	double x = sort_key[*(const int32_t *)a], y = sort_key[*(const int32_t *)b];

	if (x != y)
		return x < y ? -1 : 1;
	return (*(const int32_t *)a > *(const int32_t *)b) -
	    (*(const int32_t *)a < *(const int32_t *)b);
}

/* Least path from every node to any outlet: one sweep against the
 * direction of the edges (ascending coordinate).  nxt: next node. */
int32_t *
gh_least_to_outlet(const gh_dag *G, const double *x, const signed char *role,
    double *dist, int32_t *nxt)
{
	int32_t *order = emalloc((G->n ? G->n : 1) * sizeof *order);
	size_t m, k;

	for (m = 0; m < G->n; m++)
		order[m] = (int32_t)m;
	sort_key = x;
	qsort(order, G->n, sizeof *order, cmp_key_asc);
	for (m = 0; m < G->n; m++) {
		int32_t v = order[m];
		dist[v] = role[v] < 0 ? 0 : INFINITY;
		nxt[v] = -1;
		if (role[v] < 0)
			continue;
		for (k = G->op[v]; k < G->op[v + 1]; k++) {
			int32_t w = G->oj[k];
			double c = G->rho[w] + dist[w];
			if (c < dist[v]) {
				dist[v] = c;
				nxt[v] = w;
			}
		}
	}
	return order;           /* the sweep order, for the caller */
}

/* The least paths to the unclaimed outlets, kept as a forest rooted at the
 * free outlets (nxt: the next particle, dist: the resistance still to
 * come).  Claiming an outlet recomputes only its subtree, in sweep order:
 * the particles whose least path ended there. */
static void
forest_link(gh_forest *F, int32_t v)
{
	int32_t p = F->nxt[v];

	if (p >= 0) {
		F->sib[v] = F->head[p];
		F->head[p] = v;
	}
}

void
gh_forest_init(gh_forest *F, const gh_dag *G, const double *dist, const int32_t *nxt,
    const int32_t *order)
{
	size_t n = G->n ? G->n : 1, i;

	F->G = G;
	F->visited = 0;
	F->dist = emalloc(n * sizeof *F->dist);
	F->nxt = emalloc(n * sizeof *F->nxt);
	F->head = emalloc(n * sizeof *F->head);
	F->sib = emalloc(n * sizeof *F->sib);
	F->rank = emalloc(n * sizeof *F->rank);
	F->stack = emalloc(n * sizeof *F->stack);
	F->sub = emalloc(n * sizeof *F->sub);
	memcpy(F->dist, dist, G->n * sizeof *dist);
	memcpy(F->nxt, nxt, G->n * sizeof *nxt);
	for (i = 0; i < G->n; i++) {
		F->head[i] = -1;
		F->rank[order[i]] = (int32_t)i;
	}
	for (i = 0; i < G->n; i++)
		forest_link(F, (int32_t)i);
}

/* the subtree in sweep order: LSD radix sort on the rank, 3 x 11 bits */
static void
sort_by_rank(gh_forest *F, size_t n)
{
	int32_t *a = F->sub, *b = F->stack, *t;
	size_t cnt[2048], i, pass;

	for (pass = 0; pass < 3; pass++) {
		int sh = 11 * (int)pass;
		memset(cnt, 0, sizeof cnt);
		for (i = 0; i < n; i++)
			cnt[(F->rank[a[i]] >> sh) & 2047]++;
		for (i = 1; i < 2048; i++)
			cnt[i] += cnt[i - 1];
		for (i = n; i-- > 0;)
			b[--cnt[(F->rank[a[i]] >> sh) & 2047]] = a[i];
		t = a; a = b; b = t;
	}
	if (a != F->sub)
		memcpy(F->sub, a, n * sizeof *a);
}

void
gh_forest_claim(gh_forest *F, int32_t o)
{
	const gh_dag *G = F->G;
	size_t n = 0, top = 0, m, k;
	int32_t v, c;

	F->stack[top++] = o;
	while (top) {
		v = F->stack[--top];
		F->sub[n++] = v;
		for (c = F->head[v]; c >= 0; c = F->sib[c])
			F->stack[top++] = c;
		F->head[v] = -1;
	}
	sort_by_rank(F, n);
	F->visited += n;
	for (m = 0; m < n; m++) {
		double best = INFINITY;
		int32_t nx = -1;
		v = F->sub[m];
		for (k = G->op[v]; k < G->op[v + 1]; k++) {
			int32_t w = G->oj[k];
			double cost = G->rho[w] + F->dist[w];
			if (cost < best) {
				best = cost;
				nx = w;
			}
		}
		F->dist[v] = best;
		F->nxt[v] = nx;
		forest_link(F, v);
	}
}

void
gh_forest_free(gh_forest *F)
{
	free(F->dist); free(F->nxt); free(F->head); free(F->sib);
	free(F->rank); free(F->stack); free(F->sub);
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
	free(S->h.c); free(S->h.v);
}

static void
relax(gh_search *S, int32_t v, double c, int32_t from)
{
	if (c < S->cost[v]) {
		if (S->cost[v] == INFINITY && !S->done[v])
			S->touched[S->nt++] = v;
		S->cost[v] = c;
		S->pred[v] = from;
		heap_push(&S->h, c, v);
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
	heap_push(&S->h, 0, src);
	while (S->h.n) {
		int32_t v = heap_pop(&S->h, &c);
		size_t k;
		if (S->done[v] || c > S->cost[v])
			continue;
		S->done[v] = 1;
		if (v != src && target(v, arg))
			return v;
		if (forward)
			for (k = G->op[v]; k < G->op[v + 1]; k++)
				relax(S, G->oj[k], c + G->rho[G->oj[k]], v);
		else
			for (k = G->ip[v]; k < G->ip[v + 1]; k++)
				relax(S, G->ii[k], c + G->rho[v], v);
	}
	return -1;
}

static gh_path *
path_new(gh_paths *P, int kind, int joins, double R)
{
	gh_path *p;

	if (P->n == P->cap) {
		P->cap = P->cap ? 2 * P->cap : 64;
		P->p = ereallocarray(P->p, P->cap, sizeof *P->p);
	}
	p = &P->p[P->n++];
	memset(p, 0, sizeof *p);
	p->kind = kind;
	p->joins = joins;
	p->R = R;
	return p;
}

static void
path_add(gh_path *p, int32_t v)
{
	if ((p->n & (p->n - 1)) == 0 || p->n == 0)
		p->nodes = ereallocarray(p->nodes, p->n ? 2 * p->n : 1, sizeof *p->nodes);
	p->nodes[p->n++] = v;
}

/* follow pred back from v to the search source, appended source first */
static void
path_from_pred(gh_path *p, const gh_search *S, int32_t v, int reverse)
{
	size_t n = 0, i;
	int32_t u;

	for (u = v; u >= 0; u = S->pred[u])
		n++;
	p->nodes = ereallocarray(NULL, n, sizeof *p->nodes);
	p->n = n;
	for (u = v, i = 0; u >= 0; u = S->pred[u], i++)
		p->nodes[reverse ? i : n - 1 - i] = u;
}

static int
on_resistor(int32_t v, const void *arg)
{
	return ((const int32_t *)arg)[v] >= 0;
}

void
gh_directed_axis(const gh_net *N, int ax, const signed char *role, size_t nin,
    size_t nout, double period, int mode, gh_directed_result *res, gh_paths *P)
{
	double t0 = now_seconds(), *dist, sum = 0;
	size_t np = N->np, i, m, k, hops = 0;
	int32_t *nxt, *ins, *order;
	gh_dag G;

	memset(res, 0, sizeof *res);
	res->nin = nin;
	res->nout = nout;
	gh_dag_build(&G, N, ax, period);
	dist = emalloc((np ? np : 1) * sizeof *dist);
	nxt = emalloc((np ? np : 1) * sizeof *nxt);
	order = gh_least_to_outlet(&G, N->xyz[ax], role, dist, nxt);

	ins = emalloc((res->nin ? res->nin : 1) * sizeof *ins);
	for (i = 0, m = 0; i < np; i++)
		if (role[i] > 0)
			ins[m++] = (int32_t)i;
	for (m = 0; m < res->nin; m++)
		res->nunreached += !isfinite(dist[ins[m]]);
	sort_key = dist;
	qsort(ins, res->nin, sizeof *ins, cmp_key_asc);

	if (mode == R_ALL) {
		for (m = 0; m < res->nin && isfinite(dist[ins[m]]); m++) {
			gh_path *p = path_new(P, PATH_RESISTOR, -1, dist[ins[m]]);
			int32_t v;
			for (v = ins[m]; v >= 0; v = nxt[v])
				path_add(p, v);
		}
	} else {
		/* (1) inlets by ascending least resistance claim outlets */
		signed char *claim = ecalloc(np ? np : 1, 1);  /* 1 free outlet, 2 taken */
		unsigned char *paired = ecalloc(np ? np : 1, 1);
		int32_t *owner = emalloc((np ? np : 1) * sizeof *owner);
		size_t maxpairs = res->nin < res->nout ? res->nin : res->nout, nres;
		gh_search S;
		gh_forest F;

		gh_search_init(&S, np ? np : 1);
		gh_forest_init(&F, &G, dist, nxt, order);
		for (i = 0; i < np; i++) {
			claim[i] = role[i] < 0;
			owner[i] = -1;
		}
		for (m = 0; m < res->nin && P->n < maxpairs && isfinite(dist[ins[m]]); m++) {
			int32_t u = ins[m], v, end = u;
			gh_path *p;
			if (!isfinite(F.dist[u]))
				continue;           /* no unclaimed outlet reachable */
			p = path_new(P, PATH_RESISTOR, -1, F.dist[u]);
			for (v = u; v >= 0; v = F.nxt[v])
				path_add(p, end = v);
			claim[end] = 2;
			paired[u] = 1;
			gh_forest_claim(&F, end);
		}
		if (gh_debug)
			weprintf("paired: %zu particles recomputed for %zu claims", F.visited, P->n);
		gh_forest_free(&F);
		nres = P->n;
		for (k = nres; k-- > 0;)
			for (i = 0; i < P->p[k].n; i++)
				owner[P->p[k].nodes[i]] = (int32_t)k;
		/* (2) every boundary particle left over joins the nearest resistor */
		for (i = 0; i < np && nres; i++) {
			int32_t v;
			gh_path *p;
			if (!((role[i] > 0 && !paired[i]) || (role[i] < 0 && claim[i] == 1)))
				continue;
			if (owner[i] >= 0)
				continue;   /* already on a resistor's path */
			v = gh_dijkstra(&G, &S, (int32_t)i, role[i] > 0, on_resistor, owner);
			if (v < 0) {
				res->nunreached += role[i] < 0 || isfinite(dist[i]);
				continue;
			}
			p = path_new(P, role[i] > 0 ? PATH_INLET : PATH_OUTLET, owner[v], S.cost[v]);
			path_from_pred(p, &S, v, role[i] < 0);
			P->p[owner[v]].R += S.cost[v];
		}
		if (!nres)
			for (i = 0; i < np; i++)
				res->nunreached += role[i] < 0;
		gh_search_free(&S);
		free(claim);
		free(paired);
		free(owner);
	}
	for (k = 0; k < P->n; k++) {
		hops += P->p[k].n - 1;
		if (P->p[k].kind == PATH_RESISTOR) {
			sum += 1 / P->p[k].R;
			res->nres++;
		}
	}
	res->R = res->nres ? resist_parallel(sum) : INFINITY;
	res->mean_hops = res->nres ? (double)hops / res->nres : 0;
	res->seconds = now_seconds() - t0;
	free(ins); free(dist); free(nxt); free(order);
	gh_dag_free(&G);
}


void
gh_paths_free(gh_paths *P)
{
	size_t k;

	for (k = 0; k < P->n; k++)
		free(P->p[k].nodes);
	free(P->p);
	memset(P, 0, sizeof *P);
}
