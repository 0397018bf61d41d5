/* The element model's gas path (network=element, gh-physics(7)): each
 * edge's gas face, the straight gas lines of a band with their spreading,
 * and the lens of a fused contact as the wider disk it equals. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "element_int.h"

/* 16-point Gauss-Legendre on [-1, 1]: the nodes +-gl_x[i], weights gl_w[i],
 * shared by the band integrals of sphere-sphere and sphere-plate gas */
static const double gl_x[8] = { 0.0950125098376374, 0.2816035507792589,
    0.4580167776572274, 0.6178762444026438, 0.7554044083550030,
    0.8656312023878318, 0.9445750230732326, 0.9894009349916499 },
    gl_w[8] = { 0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
    0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
    0.0622535239386479, 0.0271524594117541 };

double
gap_at(double rho, double d, double ri, double rj)
{
	return d - sqrt(fmax(ri * ri - rho * rho, 0)) - sqrt(fmax(rj * rj - rho * rho, 0));
}

/* the straight-line gas conductance of the band rho0..rho1, its lines
 * spreading as k_f (1 + sp t / r) / (t + lam), sp = el_spread(...) */
double
el_band_gas(double rho0, double rho1, double d, double ri, double rj, double kf,
    double lam, double sp)
{
	double c = 0.5 * (rho0 + rho1), h = 0.5 * (rho1 - rho0), g = 0;
	int i, s;

	for (i = 0; i < 8; i++)
		for (s = -1; s <= 1; s += 2) {
			double rho = c + s * h * gl_x[i];
			double t = gap_at(rho, d, ri, rj);
			g += gl_w[i] * h * 2 * M_PI * rho * kf / (t + lam) *
			    (1 + sp * t / fmin(ri, rj));
		}
	return g;
}

/* the spreading of an edge's gas lines into the open gas beside them
 * (gh-physics(7)): GH_ELEMENT_SPREAD times the sphere's polarizability
 * beta = (k_s - k_f) / (k_s + 2 k_f), the strength of the dipole by which a
 * sphere bends a uniform field, the mean of the two spheres': the lines
 * bend around a sphere only as far as it bends the field, none at k_s = k_f
 * (the field uniform, the straight lines exact) */
double
el_spread(double ki, double kj, double kf)
{
	return GH_ELEMENT_SPREAD * 0.5 * ((ki - kf) / (ki + 2 * kf) + (kj - kf) / (kj + 2 * kf));
}

/* the centre distance of the spheres as the gas sees them, across the
 * contact disk a (0 none): the DEM's d, unless the disk lies inside the
 * spheres' intersection circle c (a contact radius scaled down from the
 * DEM's, young.real: the real spheres overlap less than the simulated
 * ones), where the surfaces that bound the gas are those of spheres that
 * meet on the disk's rim, sqrt(ri^2 - a^2) + sqrt(rj^2 - a^2) > d: with
 * the DEM's d the gap would be negative between a and c */
double
el_gas_distance(double d, double ri, double rj, double a)
{
	double di = (d * d + ri * ri - rj * rj) / (2 * d), c2 = ri * ri - di * di;

	if (!(a > 0) || !(d < ri + rj) || !(a * a < c2))
		return d;
	return sqrt(ri * ri - a * a) + sqrt(rj * rj - a * a);
}

/* in a gas the lens (GH_ELEMENT_LENS) as the disk it equals to first
 * order, 1 / (4 k a') = 1 / (4 k a) - 1 / (8 pi k r): one flux family with
 * the bands, so that Gamma stays positive definite */
double
el_lens_radius(double a, double r)
{
	double b = a / (1 - a / (2 * M_PI * r));

	return b < 0.95 * r ? b : 0.95 * r;
}

static double
cone_tan(size_t z)
{
	double c = 1 - 2 / (z < 3 ? 3.0 : (double)z);

	return sqrt(1 - c * c) / c;
}

/* the radius of each edge's gas face, per side (rf, 2 per edge, 2k the
 * side of i): the particle's Z gas edges share its surroundings, a cone of
 * solid angle 4 pi / Z each (Z >= 3), cos theta = 1 - 2 / Z, and the face
 * in the radical plane, at h from the centre, has the radius h tan theta */
void
el_face_radii(const gh_net *N, double *rf)
{
	size_t np = N->np, ne = N->ne, *z = ecalloc(np ? np : 1, sizeof *z), k;

	for (k = 0; k < ne; k++)
		z[N->i[k]]++, z[N->j[k]]++;
	for (k = 0; k < ne; k++) {
		double d = N->d[k], ri = N->r[N->i[k]], rj = N->r[N->j[k]],
		    di = (d * d + ri * ri - rj * rj) / (2 * d);
		rf[2 * k] = di * cone_tan(z[N->i[k]]);
		rf[2 * k + 1] = (d - di) * cone_tan(z[N->j[k]]);
	}
	free(z);
}


/* ---- the plate's gas (the axis case) ----------------------------------- */

/* particle p's distance *delta from face side (0 the low, 1 the high) of
 * axis ax: 1 when the plate's gas reaches it, its gap delta - r below the
 * pair cutoff's c r_ij at c = 0.5, r_ij = 2 r R / (r + R) -> 2 r as the
 * plate's radius R -> infinity: a gap below r; and its centre more than
 * r / 10 inside (nearer, the face cuts it close to its equator: its
 * surface meets the plate nearly at right angles, no gap faces it); not a
 * plate particle whose centre is held (role, the face not cutting it: it
 * touches the plate, where the lines' integral would diverge, and its
 * whole element is at the plate's temperature already) */
int
el_plate_near(const gh_net *N, const signed char *role, int ax, const double box[6],
    size_t p, int side, double *delta)
{
	double x = N->xyz[ax][p], r = N->r[p], dd, a;

	*delta = side ? box[2 * ax + 1] - x : x - box[2 * ax];
	if (role && role[p] && !el_plate_cut(N, role, ax, box, p, &dd, &a))
		return 0;     /* held at the plate's temperature: its gas is the plate's */
	return *delta > 0.1 * r && *delta < 2 * r;
}

/* the gas between a plate and the band rho0..rho1 of a sphere of radius r
 * whose centre lies delta from it: the sphere-sphere band's integral
 * (el_band_gas) with the plate the second surface, the limit of an
 * infinite radius, the gap t = delta - sqrt(r^2 - rho^2) along straight
 * lines normal to the plate, spreading by sp; nq neighbours near the same
 * plate (4 each: their centres' offsets along the plate's two axes, their
 * delta and radius) take the lines that meet them first (a smaller gap):
 * the plate's area is counted once.  16 Gauss points in rho, 32 angles */
double
el_plate_band_gas(double rho0, double rho1, double delta, double r, double kf,
    double lam, double sp, const double *nq, size_t nnq)
{
	double c = 0.5 * (rho0 + rho1), h = 0.5 * (rho1 - rho0), g = 0;
	int i, s, na = nnq ? 32 : 1, m;
	size_t q;

	for (i = 0; i < 8; i++)
		for (s = -1; s <= 1; s += 2) {
			double rho = c + s * h * gl_x[i], t = delta - sqrt(fmax(r * r - rho * rho, 0)),
			    own = 0;
			for (m = 0; m < na; m++) {
				double ph = 2 * M_PI * (m + 0.5) / na, u = rho * cos(ph),
				    v = rho * sin(ph);
				for (q = 0; q < nnq; q++) {
					const double *o = nq + 4 * q;
					double e2 = (u - o[0]) * (u - o[0]) + (v - o[1]) * (v - o[1]);
					if (e2 < o[3] * o[3] && o[2] - sqrt(o[3] * o[3] - e2) < t)
						break;
				}
				own += q == nnq;
			}
			g += gl_w[i] * h * 2 * M_PI * rho * kf / (t + lam) * (1 + sp * t / r) *
			    own / na;
		}
	return g;
}

/* the plate gas's bands: K entries per particle near a face (ps[p + 1]
 * += K each, NULL not to count them); the count of (particle, face) */
size_t
el_plate_gas_count(const gh_net *N, const signed char *role, int ax, const double box[6],
    size_t *ps)
{
	size_t p, n = 0;
	double dl;
	int side;

	for (p = 0; p < N->np; p++)
		for (side = 0; side < 2; side++)
			if (el_plate_near(N, role, ax, box, p, side, &dl)) {
				n++;
				if (ps)
					ps[p + 1] += GH_ELEMENT_RINGS;
			}
	return n;
}

/* particle p's neighbours near the same face (el_plate_band_gas's nq):
 * through its edges (adj: CSR of the edges at each particle), the
 * offsets from the edge vectors (periodic images as the edge has them) */
static size_t
plate_neighbours(const gh_net *N, const size_t *as, const size_t *adj, int ax,
    int side, size_t p, double delta, double *nq)
{
	int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
	size_t m, n = 0;

	for (m = as[p]; m < as[p + 1]; m++) {
		size_t k = adj[m];
		int32_t q = N->i[k] == (int32_t)p ? N->j[k] : N->i[k];
		double sg = N->i[k] == (int32_t)p ? N->d[k] : -N->d[k],
		    dq = delta - (side ? 1 : -1) * sg * N->n[ax][k], rq = N->r[q];
		if (!(dq > 0.1 * rq && dq < 2 * rq))
			continue;
		nq[4 * n] = sg * N->n[a1][k];
		nq[4 * n + 1] = sg * N->n[a2][k];
		nq[4 * n + 2] = dq;
		nq[4 * n + 3] = rq;
		n++;
	}
	return n;
}

/* the edges at each particle: as (np + 1) offsets into the edge list */
static size_t *
edge_lists(const gh_net *N, size_t **as)
{
	size_t np = N->np, k, *adj = emalloc(2 * (N->ne ? N->ne : 1) * sizeof *adj), *f;

	*as = ecalloc(np + 1, sizeof **as);
	for (k = 0; k < N->ne; k++)
		(*as)[N->i[k] + 1]++, (*as)[N->j[k] + 1]++;
	for (k = 0; k < np; k++)
		(*as)[k + 1] += (*as)[k];
	f = emalloc((np ? np : 1) * sizeof *f);
	memcpy(f, *as, np * sizeof *f);
	for (k = 0; k < N->ne; k++)
		adj[f[N->i[k]]++] = k, adj[f[N->j[k]]++] = k;
	free(f);
	return adj;
}

/* one band t1..t2 of particle p (entry w, node A) facing the plate along
 * sg e_ax, joined by the gas conductance g to the plate's node P (bond q) */
static void
plate_band(elems *E, const gh_net *N, int ax, double sg, size_t p, double rho0,
    double rho1, size_t w, int32_t A, int32_t P, size_t q, double g, flux *f)
{
	double r = N->r[p];
	int a;

	f->band = 1;
	f->t1 = asin(fmin(rho0 / r, 1));
	f->t2 = asin(fmin(rho1 / r, 1));
	f->nm = el_nmax(f->t2 - f->t1);
	f->mom = el_band_moments(f->t1, f->t2, f->nm);
	for (a = 0; a < 3; a++) {
		f->n[a] = a == ax ? sg : 0;
		E->dx[3 * w + a] = a == ax ? sg * r * f->mom[1] : 0;
	}
	E->node[w] = A;
	E->edge[w] = -2;
	E->ba[q] = A;
	E->bb[q] = P;
	E->bedge[q] = -1;
	E->bg[q] = g;
	E->bl[3 * q] = E->bl[3 * q + 1] = E->bl[3 * q + 2] = 0;
}

/* the plate gas of the axis case (box: the plates of axis ax, the high
 * face the inlet at 1): every particle near a face (el_plate_near) gets
 * GH_ELEMENT_RINGS bands facing it from its cut disk's rim (the lens's
 * wider disk, el_lens_radius, as a contact's bands; or the axis)
 * to its equator, widths growing as the square, each joined to a held node
 * of the plate's temperature by el_plate_band_gas, spreading as an edge's
 * to a sphere of infinite radius and conductivity (el_spread's mean with
 * beta = 1).  fill: each particle's next entry; *next the next node, *nb
 * the bonds so far */
void
el_plate_gas(elems *E, const gh_net *N, const signed char *role, const double *kp,
    double kf, double lam, int ax, const double box[6], size_t *fill, int32_t *next,
    size_t *nb, flux *fx)
{
	size_t p, *as, *adj = edge_lists(N, &as), zmax = 1;
	double *nq, dl;
	int side, b, K = GH_ELEMENT_RINGS;

	for (p = 0; p < N->np; p++)
		if (as[p + 1] - as[p] > zmax)
			zmax = as[p + 1] - as[p];
	nq = emalloc(4 * zmax * sizeof *nq);
	for (p = 0; p < N->np; p++)
		for (side = 0; side < 2; side++) {
			double r = N->r[p], a0, sp, sg = side ? 1 : -1;
			size_t nn;
			int32_t P;
			if (!el_plate_near(N, role, ax, box, p, side, &dl))
				continue;
			nn = plate_neighbours(N, as, adj, ax, side, p, dl, nq);
			a0 = dl < r ? el_lens_radius(sqrt(r * r - dl * dl), r) : 0;
			sp = GH_ELEMENT_SPREAD * 0.5 * ((kp[p] - kf) / (kp[p] + 2 * kf) + 1);
			P = (*next)++;
			E->fixT[P] = side;
			for (b = 0; b < K; b++) {
				double f0 = (double)b / K, f1 = (double)(b + 1) / K,
				    r0 = a0 + (r - a0) * f0 * f0, r1 = a0 + (r - a0) * f1 * f1;
				size_t w = fill[p]++;
				plate_band(E, N, ax, sg, p, r0, r1, w, (*next)++, P, (*nb)++,
				    el_plate_band_gas(r0, r1, dl, r, kf, lam, sp, nq, nn), fx + w);
			}
		}
	free(nq);
	free(as);
	free(adj);
}
