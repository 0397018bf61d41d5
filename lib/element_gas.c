/* The element model's gas path (network=element, gh-physics(7)): each
 * edge's gas face, the straight gas lines of a band with their spreading,
 * and the lens of a fused contact as the wider disk it equals. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "element_int.h"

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
	static const double x[8] = { 0.0950125098376374, 0.2816035507792589,
	    0.4580167776572274, 0.6178762444026438, 0.7554044083550030,
	    0.8656312023878318, 0.9445750230732326, 0.9894009349916499 },
	    w[8] = { 0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
	    0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
	    0.0622535239386479, 0.0271524594117541 };
	double c = 0.5 * (rho0 + rho1), h = 0.5 * (rho1 - rho0), g = 0;
	int i, s;

	for (i = 0; i < 8; i++)
		for (s = -1; s <= 1; s += 2) {
			double rho = c + s * h * x[i];
			double t = gap_at(rho, d, ri, rj);
			g += w[i] * h * 2 * M_PI * rho * kf / (t + lam) *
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

