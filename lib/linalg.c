/* Small linear algebra: the eigen-decomposition of a symmetric 3x3
 * matrix (fabric and conductivity tensors), CG's partial-sum reduction. */
#include <math.h>
#include <string.h>

#include "gh.h"

/* eigen-decomposition of a symmetric 3x3 matrix by Jacobi rotations;
 * eigenvalues descending, vectors in columns of v */
void
sym3_eigen(double m[3][3], double w[3], double v[3][3])
{
	double a[3][3];
	int i, j, k, sweep, p, q;

	memcpy(a, m, sizeof a);
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			v[i][j] = i == j;
	for (sweep = 0; sweep < 100; sweep++) {
		double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
		if (off < 1e-300)
			break;
		for (p = 0; p < 2; p++)
			for (q = p + 1; q < 3; q++) {
				double th, t, c, s;
				if (a[p][q] == 0)
					continue;
				th = (a[q][q] - a[p][p]) / (2 * a[p][q]);
				t = (th >= 0 ? 1 : -1) / (fabs(th) + sqrt(th * th + 1));
				c = 1 / sqrt(t * t + 1);
				s = t * c;
				for (k = 0; k < 3; k++) {
					double akp = a[k][p], akq = a[k][q];
					a[k][p] = c * akp - s * akq;
					a[k][q] = s * akp + c * akq;
				}
				for (k = 0; k < 3; k++) {
					double apk = a[p][k], aqk = a[q][k];
					a[p][k] = c * apk - s * aqk;
					a[q][k] = s * apk + c * aqk;
				}
				for (k = 0; k < 3; k++) {
					double vkp = v[k][p], vkq = v[k][q];
					v[k][p] = c * vkp - s * vkq;
					v[k][q] = s * vkp + c * vkq;
				}
			}
	}
	for (i = 0; i < 3; i++)
		w[i] = a[i][i];
	for (i = 0; i < 2; i++)           /* sort descending */
		for (j = i + 1; j < 3; j++)
			if (w[j] > w[i]) {
				double t = w[i];
				w[i] = w[j];
				w[j] = t;
				for (k = 0; k < 3; k++) {
					t = v[k][i];
					v[k][i] = v[k][j];
					v[k][j] = t;
				}
			}
}

/* sum of sum `which' (0..3) over nb blocks' 4 partial sums, in block
 * order: the same on any number of threads (cg.c and element_cg.c) */
double
cg_part_sum(const double *part, size_t nb, int which)
{
	double s = 0;
	size_t blk;

	for (blk = 0; blk < nb; blk++)
		s += part[4 * blk + which];
	return s;
}
