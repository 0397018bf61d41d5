/* The sample (gh-physics(7), the sample and bounds): its geometry
 * (porosity with the contacts' lenses, coordination, fabric) and the
 * theoretical bounds of its conductivity. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "gh.h"

/* ---- bounds (gh-physics(7), bounds) ------------------------------------ */
double
bound_series(double n, double ks, double kf)
{
	return 1 / ((1 - n) / ks + n / kf);
}

double
bound_parallel(double n, double ks, double kf)
{
	return (1 - n) * ks + n * kf;
}

double
bound_geometric(double n, double ks, double kf)
{
	return pow(ks, 1 - n) * pow(kf, n);
}

/* Hashin-Shtrikman with phase 1 (fraction f1, conductivity k1) as matrix */
double
bound_hs(double f1, double k1, double k2)
{
	double f2 = 1 - f1;

	return k1 * (1 + 3 * f2 * (k2 - k1) / (3 * k1 + f1 * (k2 - k1)));
}

/* k = (1/3) ((1-n)/(2k+ks) + n/(2k+kf))^-1, by bisection on [kmin, kmax] */
double
bound_self_consistent(double n, double ks, double kf)
{
	double lo = fmin(ks, kf), hi = fmax(ks, kf), mid = lo;
	int i;

	for (i = 0; i < 200 && hi - lo > 0; i++) {
		mid = 0.5 * (lo + hi);
		if (mid == lo || mid == hi)
			break;
		if (mid - 1 / (3 * ((1 - n) / (2 * mid + ks) + n / (2 * mid + kf))) > 0)
			hi = mid;
		else
			lo = mid;
	}
	return mid;
}

/* ---- the sample (gh-physics(7), the sample) ---------------------------- */
/* volume of the cap of a sphere (radius r) beyond a plane at distance c
 * from its centre (c may be negative) */
double
sphere_cap_volume(double r, double c)
{
	double hgt;

	if (c >= r)
		return 0;
	if (c <= -r)
		return 4.0 / 3 * M_PI * r * r * r;
	hgt = r - c;
	return M_PI * hgt * hgt * (3 * r - hgt) / 3;
}

/* lens of two overlapping spheres at centre distance d */
double
lens_volume(double r1, double r2, double d)
{
	double t = r1 + r2 - d;

	if (t <= 0)
		return 0;
	return M_PI * t * t * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 +
	    6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
}

/* mechanical coordination, Thornton (2000): Z_m = (2C - N1) / (N - N0 - N1),
 * N0 and N1 the particles with no and with one contact */
double
z_mech(size_t np, size_t nc, size_t n0, size_t n1)
{
	return np > n0 + n1 ? (2.0 * nc - n1) / (double)(np - n0 - n1) : 0;
}

/* scalar anisotropy of a fabric tensor F (trace 1): a = sqrt(3/2 a_ij a_ij),
 * a_ij = 15/2 dev(F) (Ouadfel and Rothenburg 2001); 0 when isotropic */
double
fabric_anisotropy(double F[3][3])
{
	double dd = 0, dev;
	int a, b;

	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++) {
			dev = 7.5 * (F[a][b] - (a == b) / 3.0);
			dd += dev * dev;
		}
	return sqrt(1.5 * dd);
}

/* Porosity of the box: sphere volumes less the caps beyond each face
 * (exact for a sphere crossing one face; a sphere crossing two faces has
 * their common corner removed twice), less the lens of every contact
 * (when the view has edges with their geometry). */
double
sample_porosity(const gh_net *N, const double box[6])
{
	double solid = 0, vbox = 1;
	size_t i;
	int a;

	for (a = 0; a < 3; a++)
		vbox *= box[2 * a + 1] - box[2 * a];
	for (i = 0; i < N->np; i++) {
		double v = 4.0 / 3 * M_PI * N->r[i] * N->r[i] * N->r[i];
		for (a = 0; a < 3; a++) {
			v -= sphere_cap_volume(N->r[i], box[2 * a + 1] - N->xyz[a][i]);
			v -= sphere_cap_volume(N->r[i], N->xyz[a][i] - box[2 * a]);
		}
		solid += v > 0 ? v : 0;
	}
	if (N->h)
		for (i = 0; i < N->ne; i++)
			if (N->h[i] < 0)
				solid -= lens_volume(N->r[N->i[i]], N->r[N->j[i]], N->d[i]);
	return 1 - solid / vbox;
}
