/* The directed network of an axis (gh-physics(7), the directed network
 * thermal resistance): every edge directed down the axis, each node's local
 * resistance, least paths inlet -> outlet by one sweep (mode all) or
 * claimed one outlet per inlet through a forest of least paths (mode
 * paired), the leftover plate particles joined by Dijkstra; the searches
 * themselves are leastpath.c's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gh.h"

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

/* idx sorted by ascending key[idx], ties by idx: keyed pairs, no
 * file-global key (the API runs stages on threads) */
typedef struct {
	double k;
	int32_t v;
} keyed;

static int
cmp_keyed(const void *a, const void *b)
{
	const keyed *x = a, *y = b;

	if (x->k != y->k)
		return x->k < y->k ? -1 : 1;
	return (x->v > y->v) - (x->v < y->v);
}

/* idx sorted by key[at[idx]] (at NULL: key[idx]) */
static void
sort_by_key(int32_t *idx, size_t n, const double *key, const int32_t *at)
{
	keyed *t = emalloc((n ? n : 1) * sizeof *t);
	size_t i;

	for (i = 0; i < n; i++) {
		t[i].k = key[at ? at[idx[i]] : idx[i]];
		t[i].v = idx[i];
	}
	qsort(t, n, sizeof *t, cmp_keyed);
	for (i = 0; i < n; i++)
		idx[i] = t[i].v;
	free(t);
}

/* order: 0 .. n-1 sorted by ascending x, ties by index: an LSD radix
 * sort (stable) of the doubles' bits mapped to an unsigned order, -0 as
 * +0; a pass whose byte is the same for all is skipped.  tmp: 20 n bytes */
static void
sort_positions(int32_t *order, size_t n, const double *x, void *tmp)
{
	uint64_t *ka = tmp, *kb = ka + n, *t;
	int32_t *ib = (int32_t *)(kb + n), *ia = order, *u;
	size_t (*h)[256] = ecalloc(8, sizeof *h), i, pass, s, c;

	for (i = 0; i < n; i++) {
		double d = x[i] + 0.0;
		uint64_t b;
		memcpy(&b, &d, sizeof b);
		ka[i] = b >> 63 ? ~b : b | (uint64_t)1 << 63;
		ia[i] = (int32_t)i;
		for (pass = 0; pass < 8; pass++)
			h[pass][ka[i] >> 8 * pass & 255]++;
	}
	for (pass = 0; pass < 8; pass++) {
		if (n == 0 || h[pass][ka[0] >> 8 * pass & 255] == n)
			continue;
		for (c = 0, s = 0; c < 256; c++) {
			size_t k = h[pass][c];
			h[pass][c] = s;
			s += k;
		}
		for (i = 0; i < n; i++) {
			size_t at = h[pass][ka[i] >> 8 * pass & 255]++;
			kb[at] = ka[i];
			ib[at] = ia[i];
		}
		t = ka; ka = kb; kb = t;
		u = ia; ia = ib; ib = u;
	}
	if (ia != order)
		memcpy(order, ia, n * sizeof *order);
	free(h);
}

/* G's arrays for np particles and up to ne edges, kept from before where
 * they are large enough */
static void
dag_room(gh_dag *G, size_t np, size_t ne)
{
	size_t n = np ? np : 1;

	if (G->cap_n < n) {
		free(G->order); free(G->rank); free(G->op); free(G->ip);
		free(G->rho); free(G->tmp);
		G->order = emalloc(n * sizeof *G->order);
		G->rank = emalloc(n * sizeof *G->rank);
		G->op = emalloc((n + 1) * sizeof *G->op);
		G->ip = emalloc((n + 1) * sizeof *G->ip);
		G->rho = emalloc(n * sizeof *G->rho);
		G->tmp = emalloc(n * (2 * sizeof(uint64_t) + sizeof(int32_t)));
		G->cap_n = n;
	}
	if (G->cap_e < ne + 1) {
		free(G->oj); free(G->ii);
		G->oj = ereallocarray(NULL, ne + 1, sizeof *G->oj);
		G->ii = ereallocarray(NULL, ne + 1, sizeof *G->ii);
		G->cap_e = ne + 1;
	}
}

/* offsets used as cursors while filling: back to the starts */
static void
unshift(size_t *o, size_t n)
{
	for (; n > 0; n--)
		o[n] = o[n - 1];
	o[0] = 0;
}

void
gh_dag_build(gh_dag *G, const gh_net *N, int axis, double L)
{
	size_t np = N->np, ne = N->ne, k, m;
	const int32_t *ei = N->i, *ej = N->j;
	const double *R = N->R, *na = N->n[axis], *x = N->xyz[axis], *d = N->d;
	int32_t *rank;
	double *g;

	dag_room(G, np, ne);
	G->n = np;
	rank = G->rank;
	g = G->rho;
	sort_positions(G->order, np, x, G->tmp);
	for (m = 0; m < np; m++)
		rank[G->order[m]] = (int32_t)m;
	memset(G->op, 0, (np + 1) * sizeof *G->op);
	memset(G->ip, 0, (np + 1) * sizeof *G->ip);
	memset(g, 0, np * sizeof *g);
	for (k = 0; k < ne; k++) {
		int32_t a = ei[k], b = ej[k];
		if (x[a] == x[b] || crosses(x, d, na, a, b, k, L))
			continue;
		if (x[a] < x[b]) { int32_t t = a; a = b; b = t; }
		G->op[rank[a] + 1]++;
		G->ip[rank[b] + 1]++;
		g[rank[b]] += 1 / directed_edge_resistance(R[k], na[k]);
	}
	for (m = 0; m < np; m++) {
		G->op[m + 1] += G->op[m];
		G->ip[m + 1] += G->ip[m];
	}
	for (k = 0; k < ne; k++) {
		int32_t a = ei[k], b = ej[k];
		if (x[a] == x[b] || crosses(x, d, na, a, b, k, L))
			continue;
		if (x[a] < x[b]) { int32_t t = a; a = b; b = t; }
		G->oj[G->op[rank[a]]++] = rank[b];
		G->ii[G->ip[rank[b]]++] = rank[a];
	}
	unshift(G->op, np);
	unshift(G->ip, np);
	for (m = 0; m < np; m++)     /* in place: rho = 1 / sum of in-conductances */
		G->rho[m] = resist_local(g[m]);
}

void
gh_dag_free(gh_dag *G)
{
	free(G->order); free(G->rank); free(G->tmp);
	free(G->op); free(G->ip); free(G->oj); free(G->ii); free(G->rho);
	memset(G, 0, sizeof *G);
}

/* Least path from every node to any outlet: one sweep against the
 * direction of the edges (ascending coordinate: position order).  nxt:
 * next position. */
void
gh_least_to_outlet(const gh_dag *G, const signed char *role, double *dist,
    int32_t *nxt)
{
	size_t m, k;

	for (m = 0; m < G->n; m++) {
		int out = role[G->order[m]] < 0;
		dist[m] = out ? 0 : INFINITY;
		nxt[m] = -1;
		if (out)
			continue;
		for (k = G->op[m]; k < G->op[m + 1]; k++) {
			int32_t w = G->oj[k];
			double c = G->rho[w] + dist[w];
			if (c < dist[m]) {
				dist[m] = c;
				nxt[m] = w;
			}
		}
	}
}

/* CPU seconds between two clock() readings (GH_DEBUG's phase times) */
static double
cpu(clock_t a, clock_t b)
{
	return (double)(b - a) / CLOCKS_PER_SEC;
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

/* follow pred back from position v to the search source, appended
 * source first, as particles */
static void
path_from_pred(gh_path *p, const gh_dag *G, const gh_search *S, int32_t v,
    int reverse)
{
	size_t n = 0, i;
	int32_t u;

	for (u = v; u >= 0; u = S->pred[u])
		n++;
	p->nodes = ereallocarray(NULL, n, sizeof *p->nodes);
	p->n = n;
	for (u = v, i = 0; u >= 0; u = S->pred[u], i++)
		p->nodes[reverse ? i : n - 1 - i] = G->order[u];
}

static int
on_resistor(int32_t v, const void *arg)
{
	return ((const int32_t *)arg)[v] >= 0;
}

/* mode all: every reached inlet's least path, in the order of ins */
static void
all_paths(const gh_dag *G, gh_paths *P, const int32_t *ins, size_t nin,
    const double *dist, const int32_t *nxt)
{
	size_t m;

	for (m = 0; m < nin && isfinite(dist[G->rank[ins[m]]]); m++) {
		gh_path *p = path_new(P, PATH_RESISTOR, -1, dist[G->rank[ins[m]]]);
		int32_t v;
		for (v = G->rank[ins[m]]; v >= 0; v = nxt[v])
			path_add(p, G->order[v]);
	}
}

/* mode paired (1): inlets by ascending least resistance claim outlets
 * (claim: 1 free outlet, 2 taken) */
static void
claim_outlets(gh_forest *F, const int32_t *ins, const gh_directed_result *res,
    const double *dist, signed char *claim, unsigned char *paired,
    gh_paths *P)
{
	size_t maxpairs = res->nin < res->nout ? res->nin : res->nout, m;

	for (m = 0; m < res->nin && P->n < maxpairs &&
	    isfinite(dist[F->rank[ins[m]]]); m++) {
		int32_t u = ins[m], end;
		double d = gh_forest_dist(F, u);
		gh_path *p;
		if (!isfinite(d))
			continue;           /* no unclaimed outlet reachable */
		p = path_new(P, PATH_RESISTOR, -1, d);
		p->nodes = ereallocarray(NULL, F->npath, sizeof *p->nodes);
		memcpy(p->nodes, F->path, F->npath * sizeof *p->nodes);
		p->n = F->npath;
		end = F->path[F->npath - 1];
		claim[end] = 2;
		paired[u] = 1;
		gh_forest_claim(F, end);
	}
	if (gh_debug)
		weprintf("paired: %zu particles searched, %zu sweeps (%.3f s CPU) for "
		    "%zu claims", F->searched, F->sweeps, F->sweep_s, P->n);
}

/* mode paired (2): every boundary particle left over joins the nearest
 * resistor (owner: the resistor of each position, -1 none) */
static void
join_leftovers(const gh_dag *G, gh_search *S, const signed char *role,
    const signed char *claim, const unsigned char *paired, int32_t *owner,
    const double *dist, gh_directed_result *res, gh_paths *P)
{
	size_t np = G->n, nres = P->n, i, k;

	for (k = nres; k-- > 0;)
		for (i = 0; i < P->p[k].n; i++)
			owner[G->rank[P->p[k].nodes[i]]] = (int32_t)k;
	for (i = 0; i < np && nres; i++) {
		int32_t v, at = G->rank[i];
		gh_path *p;
		if (!((role[i] > 0 && !paired[i]) || (role[i] < 0 && claim[i] == 1)))
			continue;
		if (owner[at] >= 0)
			continue;   /* already on a resistor's path */
		v = gh_dijkstra(G, S, at, role[i] > 0, on_resistor, owner);
		if (v < 0) {
			res->nunreached += role[i] < 0 || isfinite(dist[at]);
			continue;
		}
		p = path_new(P, role[i] > 0 ? PATH_INLET : PATH_OUTLET, owner[v], S->cost[v]);
		path_from_pred(p, G, S, v, role[i] < 0);
		P->p[owner[v]].R += S->cost[v];
	}
	if (!nres)
		for (i = 0; i < np; i++)
			res->nunreached += role[i] < 0;
}

/* mode paired: outlets claimed, then the leftovers joined */
static void
paired_paths(gh_directed_ws *ws, const signed char *role, const int32_t *ins,
    gh_directed_result *res, gh_paths *P)
{
	const gh_dag *G = &ws->G;
	size_t np = G->n, i;
	clock_t c0 = clock(), c1, c2;

	gh_forest_init(&ws->F, G, ws->dist, ws->nxt);
	for (i = 0; i < np; i++) {
		ws->claim[i] = role[i] < 0;     /* 1 free outlet, 2 taken */
		ws->paired[i] = 0;
		ws->owner[i] = -1;
	}
	c1 = clock();
	claim_outlets(&ws->F, ins, res, ws->dist, ws->claim, ws->paired, P);
	c2 = clock();
	if (ws->scap < (np ? np : 1)) {
		if (ws->scap)
			gh_search_free(&ws->S);
		gh_search_init(&ws->S, np ? np : 1);
		ws->scap = np ? np : 1;
	}
	join_leftovers(G, &ws->S, role, ws->claim, ws->paired, ws->owner, ws->dist,
	    res, P);
	if (gh_debug)
		weprintf("paired: CPU s: forest %.3f, claims %.3f, joins %.3f",
		    cpu(c0, c1), cpu(c1, c2), cpu(c2, clock()));
}

/* the axis' arrays for np particles, kept from before where large enough */
static void
ws_room(gh_directed_ws *ws, size_t np)
{
	size_t n = np ? np : 1;

	if (ws->cap >= n)
		return;
	free(ws->dist); free(ws->nxt); free(ws->owner); free(ws->claim);
	free(ws->paired);
	ws->dist = emalloc(n * sizeof *ws->dist);
	ws->nxt = emalloc(n * sizeof *ws->nxt);
	ws->owner = emalloc(n * sizeof *ws->owner);
	ws->claim = emalloc(n);
	ws->paired = emalloc(n);
	ws->cap = n;
}

void
gh_directed_ws_free(gh_directed_ws *ws)
{
	gh_dag_free(&ws->G);
	gh_forest_free(&ws->F);
	if (ws->scap)
		gh_search_free(&ws->S);
	free(ws->dist); free(ws->nxt); free(ws->owner); free(ws->claim);
	free(ws->paired);
	memset(ws, 0, sizeof *ws);
}

void
gh_directed_axis(const gh_net *N, int ax, const signed char *role, size_t nin,
    size_t nout, double period, int mode, gh_directed_result *res, gh_paths *P,
    gh_directed_ws *ws)
{
	double t0 = now_seconds(), sum = 0;
	size_t np = N->np, i, m, k, hops = 0;
	int32_t *ins;
	gh_directed_ws own;
	clock_t c0 = clock(), c1, c2;

	if (!ws) {
		memset(&own, 0, sizeof own);
		ws = &own;
	}
	memset(res, 0, sizeof *res);
	res->nin = nin;
	res->nout = nout;
	gh_dag_build(&ws->G, N, ax, period);
	c1 = clock();
	ws_room(ws, np);
	gh_least_to_outlet(&ws->G, role, ws->dist, ws->nxt);
	c2 = clock();
	if (gh_debug)
		weprintf("axis %c: CPU s: DAG %.3f, sweep %.3f", 'x' + ax, cpu(c0, c1),
		    cpu(c1, c2));

	ins = emalloc((res->nin ? res->nin : 1) * sizeof *ins);
	for (i = 0, m = 0; i < np; i++)
		if (role[i] > 0)
			ins[m++] = (int32_t)i;
	for (m = 0; m < res->nin; m++)
		res->nunreached += !isfinite(ws->dist[ws->G.rank[ins[m]]]);
	sort_by_key(ins, res->nin, ws->dist, ws->G.rank);

	if (mode == R_ALL)
		all_paths(&ws->G, P, ins, res->nin, ws->dist, ws->nxt);
	else
		paired_paths(ws, role, ins, res, P);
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
	free(ins);
	if (ws == &own)
		gh_directed_ws_free(&own);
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
