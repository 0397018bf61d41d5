/* The element model's global matrix (network=element): the sum of the
 * element matrices [C, -C1; -1'C, 1'C1] and the gas bonds, a particle's
 * free centre condensed out where nothing else touches it (its element's
 * Schur complement on its disks), the heat of an element, and the
 * components of the node graph. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "element_int.h"

/* ---- assembly --------------------------------------------------------- */

/* w = C 1 and s = 1'C1 of particle p's element (Z disks) */
static double
elem_rowsums(const elems *E, size_t p, size_t Z, double *w)
{
	const double *C = E->C + E->cs[p];
	double s = 0;
	size_t m, l;

	for (m = 0; m < Z; m++) {
		double v = 0;
		for (l = 0; l < Z; l++)
			v += EL_C(C, m, l);
		w[m] = v;
		s += v;
	}
	return s;
}

/* particle p's element matrix K (nk x nk, returned) on its nodes nd: its
 * Z disks, then its centre; condensed (cond), the centre eliminated:
 * K = C - w w' / s on the disks.  w: Z scratch */
size_t
el_matrix(const elems *E, size_t p, int cond, int32_t *nd, double *K, double *w)
{
	size_t Z = E->ps[p + 1] - E->ps[p], nk = cond ? Z : Z + 1, m, l;
	const double *C = E->C + E->cs[p];
	double s = elem_rowsums(E, p, Z, w);

	for (m = 0; m < Z; m++) {
		nd[m] = E->node[E->ps[p] + m];
		for (l = 0; l < Z; l++)
			K[m * nk + l] = cond ? EL_C(C, m, l) - w[m] * w[l] / s : EL_C(C, m, l);
	}
	if (!cond) {
		nd[Z] = (int32_t)p;
		for (m = 0; m < Z; m++)
			K[m * nk + Z] = K[Z * nk + m] = -w[m];
		K[Z * nk + Z] = s;
	}
	return nk;
}

/* a condensed centre's temperature from its disks': T_0 = (w'T + f) / s,
 * f the centre's own right-hand side (0 but in the gradient solve) */
double
el_centre_temp(const elems *E, size_t p, const double *T, double f)
{
	size_t Z = E->ps[p + 1] - E->ps[p], m, l;
	const double *C = E->C + E->cs[p];
	double s = 0, v = f;

	for (m = 0; m < Z; m++) {
		double wm = 0;
		for (l = 0; l < Z; l++)
			wm += EL_C(C, m, l);
		v += wm * T[E->node[E->ps[p] + m]];
		s += wm;
	}
	return v / s;
}

/* a condensed particle's centre right-hand side f folded onto its disks:
 * b_m += w_m f / s (ri: the unknowns) */
void
el_fold_rhs(const elems *E, size_t p, const int32_t *ri, double f, double *b)
{
	size_t Z = E->ps[p + 1] - E->ps[p], m;
	double *w = emalloc((Z ? Z : 1) * sizeof *w), s = elem_rowsums(E, p, Z, w);

	for (m = 0; m < Z; m++) {
		int32_t a = ri[E->node[E->ps[p] + m]];
		if (a >= 0)
			b[a] += w[m] * f / s;
	}
	free(w);
}

/* the column counts (with duplicates) of the lower triangle: cnt[a + 1] */
static void
asm_count(const elems *E, const int32_t *ri, const unsigned char *cond, size_t *cnt)
{
	size_t p, m, l, j;

	for (p = 0; p < E->np; p++) {
		size_t Z = E->ps[p + 1] - E->ps[p], nk = cond[p] ? Z : Z + 1;
		if (!Z)
			continue;
		for (m = 0; m < nk; m++) {
			int32_t a = ri[m < Z ? E->node[E->ps[p] + m] : (int32_t)p];
			if (a < 0)
				continue;
			for (l = 0; l < nk; l++) {
				int32_t c = ri[l < Z ? E->node[E->ps[p] + l] : (int32_t)p];
				if (c >= a)
					cnt[a + 1]++;
			}
		}
	}
	for (j = 0; j < E->nb; j++) {      /* gas bonds: [g, -g; -g, g] */
		int32_t a = ri[E->ba[j]], c = ri[E->bb[j]];
		if (a >= 0) cnt[a + 1]++;
		if (c >= 0) cnt[c + 1]++;
		if (a >= 0 && c >= 0) cnt[(a < c ? a : c) + 1]++;
	}
}

#define PUT(col, r, x) (A->rowi[fill[col]] = (r), A->val[fill[col]++] = (x))

/* the entries, unsorted, into their columns */
static void
asm_fill(const elems *E, const int32_t *ri, const unsigned char *cond, size_t *fill,
    gh_spd *A)
{
	size_t Zmax = el_max_z(E) + 1, p, m, l, j;
	int32_t *nd = emalloc(Zmax * sizeof *nd);
	double *K = emalloc(Zmax * Zmax * sizeof *K), *w = emalloc(Zmax * sizeof *w);

	for (p = 0; p < E->np; p++) {
		size_t nk;
		if (E->ps[p + 1] == E->ps[p])
			continue;
		nk = el_matrix(E, p, cond[p], nd, K, w);
		for (m = 0; m < nk; m++) {
			int32_t a = ri[nd[m]];
			if (a < 0)
				continue;
			for (l = 0; l < nk; l++) {
				int32_t c = ri[nd[l]];
				if (c >= a)
					PUT(a, c, K[m * nk + l]);
			}
		}
	}
	for (j = 0; j < E->nb; j++) {
		int32_t a = ri[E->ba[j]], c = ri[E->bb[j]];
		double g = E->bg[j];
		if (a >= 0) PUT(a, a, g);
		if (c >= 0) PUT(c, c, g);
		if (a >= 0 && c >= 0)
			PUT(a < c ? a : c, a < c ? c : a, -g);
	}
	free(nd); free(K); free(w);
}

/* b -= A_free,held T_held (Tfix: the held nodes' temperatures, NULL
 * none); returns T_held' A_held,held T_held: the heat into the held
 * nodes is that less b.x (CG's qconst) */
double
el_rhs(const elems *E, const int32_t *ri, const double *Tfix,
    const unsigned char *cond, double *b)
{
	size_t Zmax = el_max_z(E) + 1, p, m, l, j;
	int32_t *nd = emalloc(Zmax * sizeof *nd);
	double *K = emalloc(Zmax * Zmax * sizeof *K), *w = emalloc(Zmax * sizeof *w), qc = 0;

	for (p = 0; Tfix && p < E->np; p++) {
		size_t nk;
		if (E->ps[p + 1] == E->ps[p])
			continue;
		nk = el_matrix(E, p, cond[p], nd, K, w);
		for (m = 0; m < nk; m++) {
			int32_t a = ri[nd[m]];
			if (a < 0 && isfinite(Tfix[nd[m]]))
				for (l = 0; l < nk; l++)    /* T_held' A_held,held T_held */
					if (isfinite(Tfix[nd[l]]))
						qc += Tfix[nd[m]] * K[m * nk + l] * Tfix[nd[l]];
			if (a < 0)
				continue;
			for (l = 0; l < nk; l++)
				if (ri[nd[l]] < 0 && isfinite(Tfix[nd[l]]))
					b[a] -= K[m * nk + l] * Tfix[nd[l]];
		}
	}
	for (j = 0; Tfix && j < E->nb; j++) {
		double g = E->bg[j], ta = Tfix[E->ba[j]], tb = Tfix[E->bb[j]];
		if (ri[E->ba[j]] < 0 && isfinite(ta))
			qc += g * ta * (ta - (isfinite(tb) ? tb : 0));
		if (ri[E->bb[j]] < 0 && isfinite(tb))
			qc += g * tb * (tb - (isfinite(ta) ? ta : 0));
		if (ri[E->ba[j]] >= 0 && ri[E->bb[j]] < 0 && isfinite(tb))
			b[ri[E->ba[j]]] += g * tb;     /* a held end: b -= -g T_held */
		if (ri[E->bb[j]] >= 0 && ri[E->ba[j]] < 0 && isfinite(ta))
			b[ri[E->bb[j]]] += g * ta;
	}
	free(nd); free(K); free(w);
	return qc;
}

/* every column's entries sorted by row (insertion: a column is short),
 * the duplicates summed in their order, the columns packed in place */
static void
asm_pack(gh_spd *A, const size_t *cnt, size_t n)
{
	size_t j, w = 0, s, t, u;

	for (j = 0; j < n; j++) {
		int32_t *ri = A->rowi;
		double *v = A->val;
		for (s = cnt[j] + 1; s < cnt[j + 1]; s++) {
			int32_t r = ri[s];
			double x = v[s];
			for (u = s; u > cnt[j] && ri[u - 1] > r; u--) {
				ri[u] = ri[u - 1];
				v[u] = v[u - 1];
			}
			ri[u] = r;
			v[u] = x;
		}
		A->colp[j] = w;
		for (t = cnt[j]; t < cnt[j + 1]; t++) {
			if (w > A->colp[j] && ri[w - 1] == ri[t]) {
				v[w - 1] += v[t];
				continue;
			}
			ri[w] = ri[t];
			v[w++] = v[t];
		}
	}
	A->colp[n] = w;
}

/* the free block (ri: the unknown's index per node, -1 held, removed or
 * a condensed centre; cond per particle) as a lower CSC matrix, straight
 * into its arrays, and b and the return as el_rhs's */
double
el_assemble(const elems *E, const int32_t *ri, size_t nr, const double *Tfix,
    const unsigned char *cond, gh_spd *A, double *b)
{
	size_t j, *cnt = ecalloc(nr + 1, sizeof *cnt), *fill;
	double qc = el_rhs(E, ri, Tfix, cond, b);

	asm_count(E, ri, cond, cnt);
	for (j = 0; j < nr; j++)
		cnt[j + 1] += cnt[j];
	A->n = nr;
	A->colp = ecalloc(nr + 1, sizeof *A->colp);
	A->rowi = ereallocarray(NULL, cnt[nr] ? cnt[nr] : 1, sizeof *A->rowi);
	A->val = ereallocarray(NULL, cnt[nr] ? cnt[nr] : 1, sizeof *A->val);
	fill = emalloc((nr ? nr : 1) * sizeof *fill);
	memcpy(fill, cnt, nr * sizeof *fill);
	asm_fill(E, ri, cond, fill, A);
	free(fill);
	asm_pack(A, cnt, nr);
	free(cnt);
	if (A->colp[nr]) {
		A->rowi = ereallocarray(A->rowi, A->colp[nr], sizeof *A->rowi);
		A->val = ereallocarray(A->val, A->colp[nr], sizeof *A->val);
	}
	return qc;
}

/* heat into particle p at its entries (Q, Z values), node temperatures T
 * (nn), u (Z) added to T_m - T_0 (the gradient's part), or NULL */
void
elem_heat(const elems *E, size_t p, const double *T, const double *u, double *Q)
{
	size_t Z = E->ps[p + 1] - E->ps[p], m, l;
	const double *C = E->C + E->cs[p];

	for (m = 0; m < Z; m++) {
		double v = 0;
		for (l = 0; l < Z; l++) {
			double w = T[E->node[E->ps[p] + l]] - T[p];
			if (u) w += u[l];
			v += EL_C(C, m, l) * w;
		}
		Q[m] = v;
	}
}

size_t
el_max_z(const elems *E)
{
	size_t p, z = 1;

	for (p = 0; p < E->np; p++)
		if (E->ps[p + 1] - E->ps[p] > z)
			z = E->ps[p + 1] - E->ps[p];
	return z;
}

/* components of the node graph: root (nn) the lowest node of each */
void
el_node_components(const elems *E, size_t *root)
{
	gh_uf uf;
	size_t p, m;

	gh_uf_init(&uf, E->nn ? E->nn : 1);
	for (p = 0; p < E->np; p++)
		for (m = E->ps[p]; m < E->ps[p + 1]; m++)
			gh_uf_union(&uf, p, (size_t)E->node[m]);
	for (m = 0; m < E->nb; m++)
		gh_uf_union(&uf, (size_t)E->ba[m], (size_t)E->bb[m]);
	for (p = 0; p < E->nn; p++)
		root[p] = gh_uf_find(&uf, p);
	gh_uf_free(&uf);
}

