/* The element model's elements (network=element, gh-physics(7)): the
 * nodes of every particle (its contact disks, plate disks and gas bands),
 * their flux distributions, and each particle's conductance matrix C, the
 * inverse of its Green's matrix Gamma. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "element_int.h"

void
elems_free(elems *E)
{
	free(E->ps); free(E->node); free(E->edge); free(E->dx);
	free(E->cs); free(E->C); free(E->enode); free(E->fixT);
	free(E->ba); free(E->bb); free(E->bedge); free(E->bg); free(E->bl);
	memset(E, 0, sizeof *E);
}

/* Cholesky inverse of the SPD Z x Z matrix G into C; 0, -1 not PD */
int
el_spd_inverse(int Z, double *G, double *C)
{
	int i, j, m;

	for (j = 0; j < Z; j++) {
		double d = G[j * Z + j];
		for (m = 0; m < j; m++)
			d -= G[j * Z + m] * G[j * Z + m];
		if (!(d > 0))
			return -1;
		G[j * Z + j] = sqrt(d);
		for (i = j + 1; i < Z; i++) {
			double v = G[i * Z + j];
			for (m = 0; m < j; m++)
				v -= G[i * Z + m] * G[j * Z + m];
			G[i * Z + j] = v / G[j * Z + j];
		}
	}
	/* columns of L^-T L^-1 */
	for (j = 0; j < Z; j++) {
		double *x = C + j * Z;
		for (i = 0; i < Z; i++) {        /* L y = e_j */
			double v = i == j;
			for (m = 0; m < i; m++)
				v -= G[i * Z + m] * x[m];
			x[i] = v / G[i * Z + i];
		}
		for (i = Z - 1; i >= 0; i--) {   /* L' x = y */
			double v = x[i];
			for (m = i + 1; m < Z; m++)
				v -= G[m * Z + i] * x[m];
			x[i] = v / G[i * Z + i];
		}
	}
	return 0;
}

/* plate disks of the axis case: particle p gets one when the face of its
 * plate cuts it (*depth: the face from the centre, *a the disk) */
int
el_plate_cut(const gh_net *N, const signed char *role, int ax, const double box[6],
    size_t p, double *depth, double *a)
{
	double face, dd;

	if (!role || !role[p])
		return 0;
	face = role[p] > 0 ? box[2 * ax + 1] : box[2 * ax];
	dd = fabs(face - N->xyz[ax][p]);
	if (!(dd < N->r[p]))
		return 0;
	*depth = dd;
	*a = sqrt(N->r[p] * N->r[p] - dd * dd);
	return *a > 1e-6 * N->r[p];
}

/* the entries of every particle (E->ps, counts then offsets), the
 * contacts' nodes (E->enode) and the count of nodes; *ng the gas edges */
static void
build_count(elems *E, const gh_net *N, const double *rc, const signed char *role,
    int ax, const double box[6], double kf, size_t *ng, size_t *npg)
{
	size_t p, k, np = N->np, K = GH_ELEMENT_RINGS;
	int32_t nn = (int32_t)np;

	E->np = np;
	E->ps = ecalloc(np + 1, sizeof *E->ps);
	E->enode = emalloc((N->ne ? N->ne : 1) * sizeof *E->enode);
	*ng = 0;
	for (k = 0; k < N->ne; k++) {
		E->enode[k] = -1;
		if (rc[k] > 0 && N->h[k] < 0) {
			E->enode[k] = nn++;
			E->ps[N->i[k] + 1]++;
			E->ps[N->j[k] + 1]++;
		}
		if (kf > 0) {
			++*ng;
			E->ps[N->i[k] + 1] += K;
			E->ps[N->j[k] + 1] += K;
		}
	}
	nn += (int32_t)(2 * K * *ng);
	*npg = 0;
	if (kf > 0 && role) {   /* the plate's gas: K bands, K + 1 nodes each */
		*npg = el_plate_gas_count(N, role, ax, box, E->ps);
		nn += (int32_t)((K + 1) * *npg);
	}
	for (p = 0; p < np; p++) {
		double dd, a;
		if (el_plate_cut(N, role, ax, box, p, &dd, &a))
			E->ps[p + 1]++, nn++;
	}
	for (p = 0; p < np; p++)
		E->ps[p + 1] += E->ps[p];
	E->nn = (size_t)nn;
}

/* the arrays of E->ps[np] entries, (K + 1) ng + K npg gas bonds and the
 * nodes */
static void
build_alloc(elems *E, size_t ng, size_t npg)
{
	size_t e = E->ps[E->np] ? E->ps[E->np] : 1, k;

	E->node = emalloc(e * sizeof *E->node);
	E->edge = emalloc(e * sizeof *E->edge);
	E->dx = emalloc(3 * e * sizeof *E->dx);
	E->nb = (size_t)(GH_ELEMENT_RINGS + 1) * ng + (size_t)GH_ELEMENT_RINGS * npg;
	E->ba = emalloc((E->nb ? E->nb : 1) * sizeof *E->ba);
	E->bb = emalloc((E->nb ? E->nb : 1) * sizeof *E->bb);
	E->bedge = emalloc((E->nb ? E->nb : 1) * sizeof *E->bedge);
	E->bg = emalloc((E->nb ? E->nb : 1) * sizeof *E->bg);
	E->bl = emalloc(3 * (E->nb ? E->nb : 1) * sizeof *E->bl);
	E->fixT = emalloc((E->nn ? E->nn : 1) * sizeof *E->fixT);
	for (k = 0; k < E->nn; k++)
		E->fixT[k] = NAN;
}

/* edge k's contact disk: one node, an entry in each particle (wi, wj) */
static void
build_contact(elems *E, const gh_net *N, const double *rc, double kf, size_t k,
    size_t wi, size_t wj, flux *fx)
{
	int32_t i = N->i[k], j = N->j[k];
	double d = N->d[k], ri = N->r[i], rj = N->r[j],
	    di = (d * d + ri * ri - rj * rj) / (2 * d);
	int a;

	E->node[wi] = E->node[wj] = E->enode[k];
	E->edge[wi] = E->edge[wj] = (int32_t)k;
	fx[wi].a = kf > 0 ? el_lens_radius(rc[k], ri) : rc[k];
	fx[wj].a = kf > 0 ? el_lens_radius(rc[k], rj) : rc[k];
	fx[wi].t1 = asin(fmin(fx[wi].a / ri, 1));
	fx[wj].t1 = asin(fmin(fx[wj].a / rj, 1));
	for (a = 0; a < 3; a++) {
		fx[wi].n[a] = N->n[a][k];
		fx[wj].n[a] = -N->n[a][k];
		E->dx[3 * wi + a] = di * N->n[a][k];
		E->dx[3 * wj + a] = -(d - di) * N->n[a][k];
	}
}

/* one band r0..r1 of gas edge k on both sides (entries wi, wj; nodes A,
 * B) and the gas line q between them, across the gap of spheres dg apart
 * (el_gas_distance), its lines spreading by sp (el_spread) */
static void
build_band(elems *E, const gh_net *N, double kf, double lam, size_t k, double r0,
    double r1, double dg, double sp, size_t wi, size_t wj, int32_t A, int32_t B,
    size_t q, flux *fx)
{
	int32_t i = N->i[k], j = N->j[k];
	double rr[2] = { N->r[i], N->r[j] }, sg[2] = { 1, -1 };
	size_t w[2] = { wi, wj };
	int side, a;

	for (side = 0; side < 2; side++) {
		flux *f = fx + w[side];
		f->band = 1;
		f->t1 = asin(fmin(r0 / rr[side], 1));
		f->t2 = asin(fmin(r1 / rr[side], 1));
		f->nm = el_nmax(f->t2 - f->t1);
		f->mom = el_band_moments(f->t1, f->t2, f->nm);
		for (a = 0; a < 3; a++) {
			f->n[a] = sg[side] * N->n[a][k];
			E->dx[3 * w[side] + a] = sg[side] * rr[side] * f->mom[1] * N->n[a][k];
		}
		E->node[w[side]] = side ? B : A;
		E->edge[w[side]] = (int32_t)k;
	}
	E->ba[q] = A;
	E->bb[q] = B;
	E->bedge[q] = (int32_t)k;
	E->bg[q] = el_band_gas(r0, r1, dg, rr[0], rr[1], kf, lam, sp);
	for (a = 0; a < 3; a++)   /* x_B - x_A = d n + dx_B - dx_A */
		E->bl[3 * q + a] = E->dx[3 * wj + a] - E->dx[3 * wi + a];
}

/* gas edge k: the face's bond between the centres beyond the bands (rf
 * its gas face's radius), the bands out to rho_out, widths growing as the
 * square; *ng the bonds so far, *next the next node */
static void
build_gas_edge(elems *E, const gh_net *N, const double *kp, const double *rc,
    double kf, double lam, double rf, size_t k, size_t *fill, size_t *ng,
    int32_t *next, flux *fx)
{
	int32_t i = N->i[k], j = N->j[k];
	double d = N->d[k], ri = N->r[i], rj = N->r[j], rho_out = fmin(ri, rj), a0, dg, sp;
	int b, K = GH_ELEMENT_RINGS;

	if (rf < rho_out)
		rho_out = rf;
	if (rf > rho_out) {
		size_t q = (*ng)++;
		E->ba[q] = i;
		E->bb[q] = j;
		E->bedge[q] = (int32_t)k;
		E->bg[q] = kf * M_PI * (rf * rf - rho_out * rho_out) / (d + lam);
		E->bl[3 * q] = E->bl[3 * q + 1] = E->bl[3 * q + 2] = 0;
	}
	a0 = E->enode[k] >= 0 ? fmax(el_lens_radius(rc[k], ri), el_lens_radius(rc[k], rj)) : 0;
	dg = el_gas_distance(d, ri, rj, E->enode[k] >= 0 ? rc[k] : 0);
	sp = rf > rho_out ? el_spread(kp[i], kp[j], kf) : 0;
	for (b = 0; b < K; b++) {
		double f0 = (double)b / K, f1 = (double)(b + 1) / K;
		int32_t A = (*next)++, B = (*next)++;
		build_band(E, N, kf, lam, k, a0 + (rho_out - a0) * f0 * f0,
		    a0 + (rho_out - a0) * f1 * f1, dg, sp, fill[i]++, fill[j]++, A, B,
		    (*ng)++, fx);
	}
}

/* the plate disks of the axis case: a held node where the face cuts (in a
 * gas its lens as the wider disk, as a contact's: el_plate_gas's bands
 * start at its rim) */
static void
build_plates(elems *E, const gh_net *N, const signed char *role, int ax,
    const double box[6], double kf, size_t *fill, int32_t *next, flux *fx)
{
	size_t p, w;
	int a;

	for (p = 0; p < N->np; p++) {
		double dd, r;
		if (!el_plate_cut(N, role, ax, box, p, &dd, &r))
			continue;
		w = fill[p]++;
		E->node[w] = *next;
		E->edge[w] = -1;
		E->fixT[(*next)++] = role[p] > 0;
		fx[w].a = kf > 0 ? el_lens_radius(r, N->r[p]) : r;
		fx[w].t1 = asin(fmin(fx[w].a / N->r[p], 1));
		for (a = 0; a < 3; a++) {
			fx[w].n[a] = a == ax ? (role[p] > 0 ? 1 : -1) : 0;
			E->dx[3 * w + a] = a == ax ? (role[p] > 0 ? dd : -dd) : 0;
		}
	}
}

/* particle p's Green matrix G (Z x Z) of its entries' fluxes fx; 0, -1 */
static int
build_green(const elems *E, size_t p, double kk, double r, double kf,
    const flux *fx, double *G)
{
	size_t Z = E->ps[p + 1] - E->ps[p], m, l;
	int a;

	for (m = 0; m < Z; m++) {
		const flux *f = fx + m;
		G[m * Z + m] = f->band ? el_gamma_series(kk, r, f, f) :
		    element_self(kk, r, f->a) + (kf > 0 ? 0 : GH_ELEMENT_LENS) / (4 * M_PI * kk * r);
		/* the lens is left out in a gas: the bands at the rim span
		 * nearly the disk's flux, and the lens would make Gamma
		 * indefinite (gh-physics(7)) */
		for (l = m + 1; l < Z; l++) {
			const flux *g = fx + l;
			double s2 = 0, s;
			if (f->band || g->band) {
				G[m * Z + l] = G[l * Z + m] = el_gamma_series(kk, r, f, g);
				continue;
			}
			for (a = 0; a < 3; a++)
				s2 += (f->n[a] - g->n[a]) * (f->n[a] - g->n[a]);
			s = r * sqrt(s2);
			if (!(s > 0))
				return gh_fail("particle %zu: two contacts in the same "
				    "direction (edges %d and %d)", p, E->edge[E->ps[p] + m],
				    E->edge[E->ps[p] + l]);
			G[m * Z + l] = G[l * Z + m] = element_mutual(kk, r, s, hypot(f->a, g->a));
		}
	}
	return 0;
}

/* particle p's element is prev's when neither has a plate disk: the same
 * contacts and bands (prev: the same frame's other axis) */
static int
same_element(const elems *E, const elems *prev, size_t p)
{
	size_t Z = E->ps[p + 1] - E->ps[p], m;

	if (!prev || prev->np != E->np || prev->ps[p + 1] - prev->ps[p] != Z)
		return 0;
	for (m = 0; m < Z; m++)
		if (E->edge[E->ps[p] + m] < 0 || prev->edge[prev->ps[p] + m] < 0)
			return 0;
	return 1;
}

/* the element matrices C = Gamma^-1 (prev's where the same), packed
 * lower (EL_C: half the memory of the full matrices); 0, -1 */
static int
build_matrices(elems *E, const gh_net *N, const double *kp, double kf, const flux *fx,
    const elems *prev)
{
	size_t p, np = N->np, gcap = 0, m, l;
	double *G = NULL, *F = NULL;
	int st = 0;

	E->cs = ecalloc(np + 1, sizeof *E->cs);
	for (p = 0; p < np; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p];
		E->cs[p + 1] = E->cs[p] + Z * (Z + 1) / 2;
	}
	E->C = emalloc((E->cs[np] ? E->cs[np] : 1) * sizeof *E->C);
	for (p = 0; p < np && !st; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p];
		double *C = E->C + E->cs[p];
		if (!Z)
			continue;
		if (same_element(E, prev, p)) {
			memcpy(C, prev->C + prev->cs[p], Z * (Z + 1) / 2 * sizeof *C);
			continue;
		}
		if (Z * Z > gcap) {
			gcap = Z * Z;
			G = ereallocarray(G, gcap, sizeof *G);
			F = ereallocarray(F, gcap, sizeof *F);
		}
		st = build_green(E, p, kp[p], N->r[p], kf, fx + E->ps[p], G);
		if (!st && el_spd_inverse((int)Z, G, F))
			st = gh_fail("particle %zu: its contacts' Green matrix is not "
			    "positive definite (%zu nodes, overlapping disks?)", p, Z);
		for (m = 0; !st && m < Z; m++)
			for (l = 0; l <= m; l++)
				*C++ = F[m * Z + l];
	}
	free(G);
	free(F);
	return st;
}

int
elems_build(elems *E, const gh_net *N, const double *kp, const double *rc,
    const signed char *role, int ax, const double box[6], double kf, double lam,
    const elems *prev)
{
	size_t k, e, ng, npg, *fill;
	double *zg = NULL;
	int32_t next;
	flux *fx;
	int st;

	memset(E, 0, sizeof *E);
	build_count(E, N, rc, role, ax, box, kf, &ng, &npg);
	build_alloc(E, ng, npg);
	e = E->ps[N->np];
	fx = ecalloc(e ? e : 1, sizeof *fx);
	fill = emalloc((N->np ? N->np : 1) * sizeof *fill);
	memcpy(fill, E->ps, N->np * sizeof *fill);
	if (kf > 0) {
		zg = emalloc(2 * (N->ne ? N->ne : 1) * sizeof *zg);
		el_face_radii(N, zg);
	}
	next = (int32_t)N->np;
	for (k = 0; k < N->ne; k++)
		if (E->enode[k] >= 0)
			next = E->enode[k] + 1;
	ng = 0;
	for (k = 0; k < N->ne; k++) {
		if (E->enode[k] >= 0)
			build_contact(E, N, rc, kf, k, fill[N->i[k]]++, fill[N->j[k]]++, fx);
		if (kf > 0)
			build_gas_edge(E, N, kp, rc, kf, lam, 0.5 * (zg[2 * k] + zg[2 * k + 1]), k,
			    fill, &ng, &next, fx);
	}
	build_plates(E, N, role, ax, box, kf, fill, &next, fx);
	if (npg)
		el_plate_gas(E, N, role, kp, kf, lam, ax, box, fill, &next, &ng, fx);
	E->nb = ng;
	st = build_matrices(E, N, kp, kf, fx, prev);
	for (k = 0; k < e; k++)
		free(fx[k].mom);
	free(fx);
	free(fill);
	free(zg);
	return st ? -1 : 0;
}
