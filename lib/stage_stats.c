/* stage_stats.c: the statistics stage (gh-stats and the API): the tables
 * sample, coord, orient, fabric, bounds and heat of a frame, and the
 * porosity of the sample box, from the frame's own contacts when it has
 * them, else from a contact search (both give one answer). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stage.h"

/* the porosity of N without the particles drop[] (nested, or the later of
 * coincident ones) and their lenses; the lenses of the pairs E when given,
 * else of N's own edges */
static double
porosity_without(const gh_net *N, const gh_pairs *D, const gh_pairs *E,
    const double box[6])
{
	unsigned char *drop = ecalloc(N->np, 1);
	int32_t *map = ereallocarray(NULL, N->np, sizeof *map);
	size_t i, m = 0, e = 0, ne = E ? E->n : N->h ? N->ne : 0;
	gh_net K = *N;
	double n;
	int a;

	for (i = 0; i < D->ndrop; i++)
		drop[D->drop[i]] = 1;
	for (a = 0; a < 3; a++)
		K.xyz[a] = ereallocarray(NULL, N->np, sizeof(double));
	K.r = ereallocarray(NULL, N->np, sizeof(double));
	for (i = 0; i < N->np; i++) {
		map[i] = drop[i] ? -1 : (int32_t)m;
		if (drop[i])
			continue;
		for (a = 0; a < 3; a++)
			K.xyz[a][m] = N->xyz[a][i];
		K.r[m++] = N->r[i];
	}
	K.np = m;
	K.i = ereallocarray(NULL, ne ? ne : 1, sizeof *K.i);
	K.j = ereallocarray(NULL, ne ? ne : 1, sizeof *K.j);
	K.d = ereallocarray(NULL, ne ? ne : 1, sizeof *K.d);
	K.h = ereallocarray(NULL, ne ? ne : 1, sizeof *K.h);
	for (i = 0; i < ne; i++) {
		int32_t pi = E ? E->e[i].i : N->i[i], pj = E ? E->e[i].j : N->j[i];
		if (map[pi] < 0 || map[pj] < 0)
			continue;
		K.i[e] = map[pi];
		K.j[e] = map[pj];
		K.d[e] = E ? E->e[i].d : N->d[i];
		K.h[e++] = E ? E->e[i].h : N->h[i];
	}
	K.ne = e;
	if (!E && !N->h)
		K.h = (free(K.h), NULL);
	n = sample_porosity(&K, box);
	for (a = 0; a < 3; a++)
		free(K.xyz[a]);
	free(K.r);
	free(K.i);
	free(K.j);
	free(K.d);
	free(K.h);
	free(drop);
	free(map);
	return n;
}

/* The porosity of the box: the union of the spheres, so a sphere inside
 * another (or the later of two coincident ones) is left out, with its
 * lenses; the lenses are pairwise, so where three or more spheres overlap
 * at a point the result can leave [0, 1]: refused then.  The lenses are
 * the frame's contacts (N's edges, viewed with NET_GEOM) when it has them,
 * else those of a contact search: with or without gh-neighbors upstream,
 * one answer.  The search runs either way: it finds the spheres to leave
 * out, and it refuses coordinates it cannot resolve. */
int
gh_porosity(const gh_frame *f, const gh_net *N, const double box[6], double *n)
{
	int per[3], a, mask = gh_frame_periodic(f);
	double lo[3], hi[3];
	gh_pairs E;

	for (a = 0; a < 3; a++)
		per[a] = mask >> a & 1;
	if (gh_search_box(f, per, N->np, N->xyz, lo, hi) ||
	    gh_neighbors(N->np, N->xyz, N->r, lo, hi, per, 0, &E)) {
		char msg[1024];
		snprintf(msg, sizeof msg, "%s", gh_error());
		return gh_fail("porosity: %s", msg);
	}
	if (N->h && !E.ndrop)
		*n = sample_porosity(N, box);
	else
		*n = porosity_without(N, &E, N->h ? NULL : &E, box);
	gh_pairs_free(&E);
	if (!(*n >= 0 && *n <= 1))
		return gh_fail("porosity %g is outside [0, 1]: three or more spheres "
		    "overlap at a point (the lenses are taken pairwise)", *n);
	return 0;
}

/* ---- the tables of gh-stats -------------------------------------------- */
const char *const gh_stats_names[GH_NSTATS] = { "sample", "coord", "orient",
	"fabric", "bounds", "heat" };

/* the columns of each table, gh-stats' TSV's between frame, timestep and
 * source: a name with '#' first is a count (i64), with '@' a code (i32:
 * axis 0..2, kind 1 contact 2 near), else a double */
static const char *const cols_sample[] = { "#n_particles", "xlo", "xhi", "ylo",
	"yhi", "zlo", "zhi", "lx", "ly", "lz", "e_xx", "e_yy", "e_zz", "e_vol",
	"porosity", NULL };
static const char *const cols_coord[] = { "#n_particles", "#n_contacts",
	"#n_near", "z_contact", "z_near", "z_mech", "#n_rattlers", NULL };
static const char *const cols_orient[] = { "@axis", "theta_lo", "theta_hi",
	"@kind", "#count", "fraction", "mean_R", NULL };
static const char *const cols_fabric[] = { "#n_contacts", "F_xx", "F_xy", "F_xz",
	"F_yy", "F_yz", "F_zz", "lambda_1", "lambda_2", "lambda_3", "v1_x", "v1_y",
	"v1_z", "v3_x", "v3_y", "v3_z", "anisotropy", NULL };
static const char *const cols_bounds[] = { "porosity", "k_s", "k_f", "series",
	"parallel", "geometric", "hs_upper", "hs_lower", "self_consistent", NULL };
static const char *const cols_heat[] = { "@axis", "theta_lo", "theta_hi", "@kind",
	"heat_share", NULL };
static const char *const *const stats_cols[GH_NSTATS] = { cols_sample, cols_coord,
	cols_orient, cols_fabric, cols_bounds, cols_heat };

/* the table t of nrows rows into out, its columns zeroed */
static gh_table *
stats_table(gh_frame *out, int t, size_t nrows)
{
	const char *const *c;
	gh_table *tb = gh_table_add(out, gh_stats_names[t], nrows);

	for (c = stats_cols[t]; tb && *c; c++)
		if (!gh_col_add(tb, **c == '#' || **c == '@' ? *c + 1 : *c,
		    **c == '#' ? GH_I64 : **c == '@' ? GH_I32 : GH_F64))
			return NULL;
	return tb;
}

/* row r of t := v[], a value a column (counts and codes are exact in a
 * double: below 2^53) */
static void
stats_row(gh_table *t, size_t r, const double *v)
{
	int c;

	for (c = 0; c < t->ncols; c++) {
		gh_col *col = &t->cols[c];
		if (col->type == GH_I64)
			((int64_t *)col->data)[r] = (int64_t)v[c];
		else if (col->type == GH_I32)
			((int32_t *)col->data)[r] = (int32_t)v[c];
		else
			((double *)col->data)[r] = v[c];
	}
}

static int
nbins(double bin)
{
	return (int)ceil(90 / bin - 1e-9);
}

static int
bin_of(double bin, double cosv)
{
	double th = acos(fmin(1, fabs(cosv))) * 180 / M_PI;
	int b = (int)(th / bin);

	return b >= nbins(bin) ? nbins(bin) - 1 : b;
}

/* the box's extents, the strains from the first frame's (o->len0, set by
 * the first frame that has the table) and the porosity n */
static int
t_sample(gh_frame *out, gh_stats_opts *o, const gh_net *N, const double box[6],
    double n)
{
	double L[3], v[15], vol = 1, vol0 = 1;
	gh_table *t;
	int a;

	for (a = 0; a < 3; a++)
		L[a] = box[2 * a + 1] - box[2 * a];
	if (!o->have_len0++)
		memcpy(o->len0, L, sizeof L);
	v[0] = (double)N->np;
	for (a = 0; a < 6; a++)
		v[1 + a] = box[a];
	for (a = 0; a < 3; a++) {
		v[7 + a] = L[a];
		v[10 + a] = (o->len0[a] - L[a]) / o->len0[a];
		vol *= L[a];
		vol0 *= o->len0[a];
	}
	v[13] = (vol0 - vol) / vol0;
	v[14] = n;
	if (!(t = stats_table(out, GH_STATS_SAMPLE, 1)))
		return -1;
	stats_row(t, 0, v);
	return 0;
}

/* contacts (kind 1) and near-contacts per particle, the rattlers */
static int
t_coord(gh_frame *out, const gh_net *N)
{
	size_t np = N->np, i, nc = 0, nn = 0, n0 = 0, n1 = 0;
	size_t *cnt = ecalloc(np ? np : 1, sizeof *cnt);
	gh_table *t;
	double v[7];

	for (i = 0; i < N->ne; i++) {
		if (N->kind[i] == 1) {
			nc++;
			cnt[N->i[i]]++;
			cnt[N->j[i]]++;
		} else {
			nn++;
		}
	}
	for (i = 0; i < np; i++) {
		n0 += cnt[i] == 0;
		n1 += cnt[i] == 1;
	}
	free(cnt);
	v[0] = (double)np;
	v[1] = (double)nc;
	v[2] = (double)nn;
	v[3] = np ? 2.0 * nc / np : 0;
	v[4] = np ? 2.0 * nn / np : 0;
	v[5] = z_mech(np, nc, n0, n1);
	v[6] = (double)(n0 + n1);
	if (!(t = stats_table(out, GH_STATS_COORD, 1)))
		return -1;
	stats_row(t, 0, v);
	return 0;
}

/* the edges by the angle of their normal to each axis, in bins of o->bin
 * degrees, contacts and near-contacts apart; the bin's mean R (NaN without
 * R or edges) */
static int
t_orient(gh_frame *out, const gh_stats_opts *o, gh_frame *f, const gh_net *N)
{
	gh_col *rc = gh_col_get(gh_table_get(f, GH_EDGES), "R");
	double *R = rc && rc->type == GH_F64 ? rc->data : NULL;
	int nb = nbins(o->bin), a, k, b;
	gh_table *t = stats_table(out, GH_STATS_ORIENT, (size_t)6 * nb);
	size_t i, row = 0;

	if (!t)
		return -1;
	for (a = 0; a < 3; a++)
		for (k = 1; k <= 2; k++) {
			size_t *cnt = ecalloc(nb, sizeof *cnt), tot = 0;
			double *sr = ecalloc(nb, sizeof *sr);
			for (i = 0; i < N->ne; i++) {
				if (N->kind[i] != k)
					continue;
				b = bin_of(o->bin, N->n[a][i]);
				cnt[b]++;
				tot++;
				if (R)
					sr[b] += R[i];
			}
			for (b = 0; b < nb; b++) {
				double v[7] = { a, b * o->bin, fmin(90, (b + 1) * o->bin), k,
				    (double)cnt[b], tot ? (double)cnt[b] / tot : 0,
				    R && cnt[b] ? sr[b] / cnt[b] : NAN };
				stats_row(t, row++, v);
			}
			free(cnt);
			free(sr);
		}
	return 0;
}

/* the contacts' fabric tensor, its eigenvalues, two of its eigenvectors and
 * its anisotropy */
static int
t_fabric(gh_frame *out, const gh_net *N)
{
	double F[3][3] = { { 0 } }, w[3], ev[3][3], an;
	size_t i, nc = 0;
	gh_table *t;
	int a, b;

	for (i = 0; i < N->ne; i++) {
		if (N->kind[i] != 1)
			continue;
		nc++;
		for (a = 0; a < 3; a++)
			for (b = 0; b < 3; b++)
				F[a][b] += N->n[a][i] * N->n[b][i];
	}
	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++)
			F[a][b] = nc ? F[a][b] / nc : 0;
	an = nc ? fabric_anisotropy(F) : 0;
	sym3_eigen(F, w, ev);
	{
		double v[17] = { (double)nc, F[0][0], F[0][1], F[0][2], F[1][1], F[1][2],
		    F[2][2], w[0], w[1], w[2], ev[0][0], ev[1][0], ev[2][0], ev[0][2],
		    ev[1][2], ev[2][2], an };
		if (!(t = stats_table(out, GH_STATS_FABRIC, 1)))
			return -1;
		stats_row(t, 0, v);
	}
	return 0;
}

/* the k_s, k_f of the frame's scene with the options' (o->scene): a gas,
 * k_f > 0; several materials, the volume-weighted solid (gh-stats(1)) */
static int
bounds_k(gh_frame *f, gh_stats_opts *o, const gh_net *N, double *ks, double *kf)
{
	gh_scene s;
	gh_physics p;
	char changed[1024];
	int32_t *type;

	if (scene_for_frame(f, o->scene, &s, changed, sizeof changed) < 0 ||
	    scene_resolve(&s, 1e-3, &p))
		return -1;
	if (!(p.kf > 0))
		return gh_fail("bounds need a gas (k_f > 0)");
	if (o->hook && o->hook(o->hook_ctx, GH_STATS_SCENE, f, &s))
		return -1;
	if (!(type = particle_types(gh_table_get(f, GH_PARTICLES))))
		return -1;
	*ks = scene_mean_ks(&p, N->np, type, N->r);
	free(type);
	*kf = p.kf;
	return 0;
}

static int
t_bounds(gh_frame *out, double n, double ks, double kf)
{
	double v[9] = { n, ks, kf, bound_series(n, ks, kf), bound_parallel(n, ks, kf),
	    bound_geometric(n, ks, kf), bound_hs(1 - n, ks, kf), bound_hs(n, kf, ks),
	    bound_self_consistent(n, ks, kf) };
	gh_table *t = stats_table(out, GH_STATS_BOUNDS, 1);

	if (!t)
		return -1;
	stats_row(t, 0, v);
	return 0;
}

static const char *const qname[3] = { "q_x", "q_y", "q_z" };

/* the edges' heat flows of the axes that have them (f64), checked */
static int
heat_flows(gh_frame *f, double *q[3], int *naxes)
{
	gh_table *et = gh_table_need(f, GH_EDGES);
	int a;

	*naxes = 0;
	if (!et)
		return -1;
	for (a = 0; a < 3; a++) {
		q[a] = NULL;
		if (!gh_col_get(et, qname[a]))
			continue;
		if (!(q[a] = gh_f64(et, qname[a])))
			return -1;
		++*naxes;
	}
	if (!*naxes)
		return gh_fail("the heat table needs the edges' heat flows (q_x, q_y or "
		    "q_z): the temperatures solved upstream");
	return 0;
}

/* Which edges carry the heat: each edge's share of sum |q d n_a|, the
 * edges' contributions to the mean heat flux along the axis, by the
 * normal's angle to it, contacts and near-contacts apart. */
static int
t_heat(gh_frame *out, const gh_stats_opts *o, double *const q[3], int naxes,
    const gh_net *N)
{
	int nb = nbins(o->bin), a, k, b;
	gh_table *t = stats_table(out, GH_STATS_HEAT, (size_t)naxes * 2 * nb);
	size_t i, row = 0;

	if (!t)
		return -1;
	for (a = 0; a < 3; a++) {
		double *n = N->n[a], tot = 0, *w;
		if (!q[a])
			continue;
		w = ecalloc(3 * nb, sizeof *w);
		for (i = 0; i < N->ne; i++) {
			double cq = fabs(q[a][i] * N->d[i] * n[i]);
			w[(N->kind[i] == 1 ? 0 : 1) * nb + bin_of(o->bin, n[i])] += cq;
			tot += cq;
		}
		for (k = 0; k < 2; k++)
			for (b = 0; b < nb; b++) {
				double v[5] = { a, b * o->bin, fmin(90, (b + 1) * o->bin), k + 1,
				    tot > 0 ? w[k * nb + b] / tot : 0 };
				stats_row(t, row++, v);
			}
		free(w);
	}
	return 0;
}

/* the sample box, each side a finite positive length */
static int
stats_box(const gh_stats_opts *o, const gh_net *N, double box[6])
{
	double v = 1;
	int k;

	sample_box(&o->plates, N->np, N->xyz, N->r, box);
	for (k = 0; k < 3; k++) {
		double L = box[2 * k + 1] - box[2 * k];
		if (!(L > 0) || !isfinite(L))
			return gh_fail("the sample box along %c, [%g, %g], is not a finite "
			    "positive length", 'x' + k, box[2 * k], box[2 * k + 1]);
		v *= L;
	}
	if (!(v > 0) || !isfinite(v))
		return gh_fail("the sample box's volume %g under- or overflows", v);
	return 0;
}

/* the tables of o->want into out; everything checked before any table is
 * made (a refusal leaves no half frame) */
int
gh_stage_stats(gh_frame *f, gh_stats_opts *o, gh_frame *out)
{
	const int *want = o->want;
	int edges = gh_table_get(f, GH_EDGES) != NULL, naxes = 0;
	double box[6], n = 0, ks = 0, kf = 0, *q[3] = { NULL, NULL, NULL };
	gh_net N;

	/* the edges only where a table needs them (and then checked) */
	if (gh_net_view(f, edges ? NET_GEOM : 0, &N) || stats_box(o, &N, box))
		return -1;
	if ((want[GH_STATS_SAMPLE] || want[GH_STATS_BOUNDS]) && gh_porosity(f, &N, box, &n))
		return -1;
	if ((want[GH_STATS_COORD] || want[GH_STATS_ORIENT] || want[GH_STATS_FABRIC] ||
	    want[GH_STATS_HEAT]) && gh_net_view(f, NET_GEOM | NET_NORMAL | NET_KIND, &N))
		return -1;
	if (want[GH_STATS_BOUNDS] && bounds_k(f, o, &N, &ks, &kf))
		return -1;
	if (want[GH_STATS_HEAT] && ((o->hook && o->hook(o->hook_ctx, GH_STATS_Q, f,
	    NULL)) || heat_flows(f, q, &naxes)))
		return -1;
	if ((want[GH_STATS_SAMPLE] && t_sample(out, o, &N, box, n)) ||
	    (want[GH_STATS_COORD] && t_coord(out, &N)) ||
	    (want[GH_STATS_ORIENT] && t_orient(out, o, f, &N)) ||
	    (want[GH_STATS_FABRIC] && t_fabric(out, &N)) ||
	    (want[GH_STATS_BOUNDS] && t_bounds(out, n, ks, kf)) ||
	    (want[GH_STATS_HEAT] && t_heat(out, o, q, naxes, &N)))
		return -1;
	return 0;
}
