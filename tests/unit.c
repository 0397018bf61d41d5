/* Unit tests of lib/ (and the tools' option parser): the physics
 * (continuity, limits, scaling, values computed by hand), the bounds, the
 * stream and its metadata, and each algorithm of the network layer against
 * cases with known answers.  Prints "ok NAME" or "FAIL NAME: expected ...,
 * got ..." per check; exits 1 if any failed. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"
#include "element_int.h"

static int checks, failures;

/* fmt says what was expected and what came */
static void
check(const char *name, int cond, const char *fmt, ...)
{
	va_list ap;

	checks++;
	if (cond) {
		printf("ok %s\n", name);
		return;
	}
	printf("FAIL %s: ", name);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	failures++;
}

static void
close_rel(const char *name, double got, double want, double rel)
{
	check(name, fabs(got - want) <= rel * fabs(want), "expected %.17g (rel %.1g), got %.17g",
	    want, rel, got);
}

static double
R_edge(const gh_physics *p, double ri, double rj, double h)
{
	double d = ri + rj + h, rij = pair_rij(ri, rj),
	    rc = contact_radius(p, d, h, ri, rj);

	return resist_particle(p, p->ks, ri, rij) + resist_middle(p, h, rc, rij) +
	    resist_particle(p, p->ks, rj, rij);
}

static gh_physics
paper(void)
{
	gh_scene s;
	gh_physics p;

	scene_default(&s);
	scene_resolve(&s, 1e-3, &p);
	return p;
}

static void
test_hand_values(void)
{
	gh_physics p = paper(), v;
	gh_scene s;
	double r = 1e-3, R;

	/* R_p = r / (pi k_s (chi r)^2) = 1e-3 / (pi 3 0.25e-6) */
	close_rel("particle resistance by hand", resist_particle(&p, p.ks, r, r),
	    1e-3 / (M_PI * 3 * 0.25e-6), 1e-15);
	/* the edge's R_p is this function's, with the particle model's chi:
	 * particle.chi 0.25 -> 1e-3 / (pi 3 0.0625e-6) */
	{
		gh_physics q = paper();
		gh_edge_r e;
		q.particle_chi = 0.25;
		check("edge_resistance: a contact has resistances",
		    edge_resistance(&q, 3, 3, r, r, 2 * r - 1e-6, -1e-6, &e) == 1,
		    "expected 1");
		close_rel("edge_resistance's R_p by hand (particle.chi 0.25)", e.Rpi,
		    1e-3 / (M_PI * 3 * 0.0625e-6), 1e-15);
		close_rel("edge_resistance's R_p is resist_particle's", e.Rpj,
		    resist_particle(&q, 3, r, r), 0);
	}
	/* near-contact, kappa = 120^2 * 1e-4 = 1.44 >= 1:
	 * R_m = 1 / (pi 0.025 1e-3 ln(1 + 0.25 / 1e-4)) = 1626.0346... */
	close_rel("near-contact R_m by hand (kappa >= 1)", resist_middle(&p, 1e-7, 0, r),
	    1 / (M_PI * 0.025e-3 * log(2501.0)), 1e-14);
	/* near-contact h = 1e-8: kappa = 0.144; (1 - k) ln(14400) + k ln(3601) */
	close_rel("near-contact R_m by hand (kappa < 1)", resist_middle(&p, 1e-8, 0, r),
	    1 / (M_PI * 0.025e-3 * (0.856 * log(14400.0) + 0.144 * log(3601.0))), 1e-13);
	/* contact with r_c = 5e-5: beta = 6 in the blend:
	 * lc = 0.22 + 5/99 (200/pi - 0.22), dl = -0.05 + 5/99 (0.05 - 2 ln 100) */
	R = 1 / (M_PI * 0.025e-3 * (0.22 + 5.0 / 99 * (200 / M_PI - 0.22) - 0.05 +
	    5.0 / 99 * (0.05 - 2 * log(100.0)) + log(14400.0)));
	close_rel("contact R_m by hand (beta = 6)", resist_middle(&p, -1e-6, 5e-5, r), R, 1e-14);
	/* vacuum: 1 / (2 k_s r_c) */
	scene_default(&s);
	s.kf = 0;
	strcpy(s.gas, "vacuum");
	scene_resolve(&s, 1e-3, &v);
	close_rel("vacuum contact R_m = 1/(2 k_s r_c)", resist_middle(&v, -1e-6, 5e-5, r),
	    1 / (2 * 3 * 5e-5), 1e-15);
	check("vacuum near-contact carries nothing", isinf(resist_middle(&v, 1e-6, 0, r)),
	    "expected R_m = inf, got %g", resist_middle(&v, 1e-6, 0, r));
	/* geometric contact radius: spheres 1 and 1 at d = 1.6: rc = 0.6 */
	close_rel("geometric contact radius 3-4-5", contact_radius_geom(1.6, 1, 1), 0.6, 1e-15);
	/* unequal: r 5 and 3 at d = 4 (a = 4 from the first centre... rc = 3) */
	close_rel("geometric contact radius unequal", contact_radius_geom(4, 5, 3), 3, 1e-15);
}

/* relative jump of R across a boundary of the formula */
static double
jump(const gh_physics *p, double ri, double rj, double h0, double dh)
{
	double a = R_edge(p, ri, rj, h0 - dh), b = R_edge(p, ri, rj, h0 + dh);

	return fabs(a - b) / fabs(a);
}

static void
test_continuity(void)
{
	gh_physics p = paper();
	double ri = 3e-4, rj = 3.4e-4, rij = pair_rij(ri, rj), alpha = 120, h;

	check("R continuous at touching (h = 0)", jump(&p, ri, rj, 0, 1e-20) < 1e-9,
	    "expected a jump < 1e-9, got %g", jump(&p, ri, rj, 0, 1e-20));
	/* kappa = 1 at h = rij / alpha^2 */
	h = rij / (alpha * alpha);
	check("R continuous at kappa = 1", jump(&p, ri, rj, h, h * 1e-12) < 1e-9,
	    "expected a jump < 1e-9, got %g", jump(&p, ri, rj, h, h * 1e-12));
	/* beta = 1 and beta = 100: the overlap where rc = rij beta / alpha;
	 * Hertz radius rc = sqrt(-h r*) makes the overlap explicit */
	{
		gh_physics q = p;
		double rstar = ri * rj / (ri + rj), b;
		q.rc_model = RC_HERTZ;
		for (b = 1; b <= 100; b *= 100) {
			double rc = rij * b / alpha, hh = -rc * rc / rstar;
			char name[64];
			snprintf(name, sizeof name, "R continuous at beta = %g", b);
			check(name, jump(&q, ri, rj, hh, fabs(hh) * 1e-12) < 1e-9,
			    "expected a jump < 1e-9, got %g", jump(&q, ri, rj, hh, fabs(hh) * 1e-12));
		}
	}
}

static void
test_limits(void)
{
	gh_scene s;
	gh_physics g, v;
	double r = 3e-4, h = -2e-6, rc = contact_radius_geom(2 * r + h, r, r), s2;

	/* k_f -> 0 gives the vacuum constriction */
	scene_default(&s);
	s.kf = 1e-12;
	scene_resolve(&s, r, &g);
	scene_default(&s);
	strcpy(s.gas, "vacuum");
	scene_resolve(&s, r, &v);
	close_rel("k_f -> 0 gives the vacuum formula", resist_middle(&g, h, rc, r),
	    resist_middle(&v, h, rc, r), 1e-6);
	/* scaling every length by s scales every resistance by 1/s */
	g = paper();
	s2 = 7.5;
	{
		double hs[] = { -2e-6, 0, 1e-9, 3e-5 };
		int k, okall = 1;
		double worst = 0;
		for (k = 0; k < 4; k++) {
			double a = R_edge(&g, r, 1.1 * r, hs[k]);
			double b = R_edge(&g, s2 * r, s2 * 1.1 * r, s2 * hs[k]);
			double e = fabs(a / s2 - b) / b;
			worst = fmax(worst, e);
			okall &= e < 1e-12;
		}
		check("scaling lengths by s scales R by 1/s", okall, "expected rel < 1e-12, got %g", worst);
	}
}

static void
test_effects(void)
{
	gh_scene s;
	gh_physics p;
	char err[256];

	scene_default(&s);
	scene_resolve(&s, 3e-4, &p);
	check("paper scene: contact and gas only", p.effects == EFF_GAS, "expected effects %d, got %d",
	    EFF_GAS, p.effects);
	close_rel("paper scene: k_f = 0.025 at 293 K", p.kf, 0.025, 1e-15);
	scene_set(&s, "gas", "helium", err, sizeof err);
	scene_set(&s, "gas.pressure", "100", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("helium at 100 Pa: rarefaction", p.effects & EFF_RAREFACTION,
	    "expected the rarefaction bit, got effects %d", p.effects);
	scene_default(&s);
	scene_set(&s, "temperature", "1200", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("1200 K: radiation", p.effects & EFF_RADIATION, "expected the radiation bit, got effects %d",
	    p.effects);
	scene_default(&s);
	scene_set(&s, "effects", "-gas,+radiation", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("forced effects", p.effects == EFF_RADIATION && p.kf == 0,
	    "expected effects %d and k_f 0, got %d and %g", EFF_RADIATION, p.effects, p.kf);
	check("unknown key refused", !scene_set(&s, "solid.kk", "3", err, sizeof err),
	    "expected a refusal, got it accepted");
	check("negative conductivity refused", !scene_set(&s, "solid.k", "-3", err, sizeof err),
	    "expected a refusal, got it accepted");
	/* the Smoluchowski reduction at 1 atm air in a 1 um gap: the gap
	 * conductance drops by about 1 + 2 M l / delta with l = 68 nm */
	scene_default(&s);
	scene_resolve(&s, 3e-4, &p);
	close_rel("mean free path of air at 293 K, 1 atm", p.mfp, 6.7e-8, 0.03);
}

static void
test_bounds(void)
{
	double n = 0.4, ks = 3, kf = 0.025, lo, hi, sc;

	/* by hand: 1 / (0.6/3 + 0.4/0.025) = 1 / 16.2 */
	close_rel("series bound by hand", bound_series(n, ks, kf), 1 / 16.2, 1e-15);
	close_rel("parallel bound by hand", bound_parallel(n, ks, kf), 1.81, 1e-15);
	close_rel("geometric mean by hand", bound_geometric(n, ks, kf),
	    exp(0.6 * log(3) + 0.4 * log(0.025)), 1e-14);
	/* HS upper: 3 (1 + 3 0.4 (-2.975) / (9 + 0.6 (-2.975))) */
	hi = bound_hs(1 - n, ks, kf);
	close_rel("HS upper by hand", hi, 3 * (1 + 3 * 0.4 * -2.975 / (9 - 0.6 * 2.975)), 1e-15);
	lo = bound_hs(n, kf, ks);
	close_rel("HS lower by hand", lo, 0.025 * (1 + 3 * 0.6 * 2.975 / (0.075 + 0.4 * 2.975)), 1e-15);
	sc = bound_self_consistent(n, ks, kf);
	close_rel("self-consistent solves its equation", sc,
	    1 / (3 * (0.6 / (2 * sc + 3) + 0.4 / (2 * sc + 0.025))), 1e-13);
	check("HS lower <= self-consistent <= HS upper", lo <= sc && sc <= hi,
	    "expected %g <= %g <= %g", lo, sc, hi);
	check("series <= all <= parallel", bound_series(n, ks, kf) <= lo &&
	    hi <= bound_parallel(n, ks, kf) && bound_geometric(n, ks, kf) <= hi,
	    "expected series %g <= HS lower %g, HS upper %g <= parallel %g", bound_series(n, ks, kf),
	    lo, hi, bound_parallel(n, ks, kf));
	close_rel("self-consistent at n = 0 is k_s", bound_self_consistent(0, ks, kf), ks, 1e-12);
}

static void
test_stream(void)
{
	gh_frame f, g;
	gh_table *t;
	double *x;
	int32_t *i32;
	FILE *fp = tmpfile();
	gh_reader r;
	size_t k;
	int same = 1;

	gh_frame_init(&f);
	gh_meta_set(&f, "timestep", "42");
	gh_meta_set(&f, "note", "a value with = and spaces");
	t = gh_table_add(&f, "particles", 1000);
	x = gh_col_add(t, "x", GH_F64);
	i32 = gh_col_add(t, "n", GH_I32);
	for (k = 0; k < 1000; k++) {
		x[k] = 1.0 / (k + 1);
		i32[k] = -(int32_t)k;
	}
	gh_table_add(&f, "empty", 0);
	gh_frame_write(fp, &f);
	gh_frame_write(fp, &f);
	rewind(fp);
	gh_reader_open(&r, fp, "tmp");
	for (k = 0; k < 2; k++) {
		same &= gh_frame_read(&r, &g) == 1;
		same &= !strcmp(gh_meta_get(&g, "note"), "a value with = and spaces");
		same &= g.ntables == 2 && gh_table_get(&g, "empty")->nrows == 0;
		same &= !memcmp(gh_f64(gh_table_get(&g, "particles"), "x"), x, 8000);
		same &= gh_i32(gh_table_get(&g, "particles"), "n")[999] == -999;
		gh_frame_free(&g);
	}
	same &= gh_frame_read(&r, &g) == 0;
	check("stream round trip of two frames", same, "expected the frames back as written, got a difference");
	{
		unsigned char keep[1000];
		t = gh_table_get(&f, "particles");   /* tables moved when 'empty' was added */
		for (k = 0; k < 1000; k++)
			keep[k] = k % 3 == 0;
		gh_table_keep_rows(t, keep);
		x = gh_f64(t, "x");
		check("keep_rows compacts every column", t->nrows == 334 && x[1] == 1.0 / 4 &&
		    gh_i32(t, "n")[333] == -999, "expected 334 rows, x[1] = 0.25, got %zu rows, x[1] = %g",
		    t->nrows, x[1]);
	}
	gh_frame_free(&f);
	fclose(fp);
}

static void
test_solver(void)
{
	/* 1D chain Laplacian, n = 50, Dirichlet 1 and 0 at the ends folded in:
	 * solution is linear */
	size_t n = 50, j, k = 0;
	gh_spd A;
	double *b = calloc(n, sizeof *b), *x = calloc(n, sizeof *x), err = 0;
	gh_solve_opts o = { .method = SOLVE_CHOLMOD, .tol = 1e-12 };
	int m;

	A.n = n;
	A.colp = malloc((n + 1) * sizeof *A.colp);
	A.rowi = malloc(2 * n * sizeof *A.rowi);
	A.val = malloc(2 * n * sizeof *A.val);
	for (j = 0; j < n; j++) {
		A.colp[j] = k;
		A.rowi[k] = (int32_t)j;
		A.val[k++] = 2;
		if (j + 1 < n) {
			A.rowi[k] = (int32_t)j + 1;
			A.val[k++] = -1;
		}
	}
	A.colp[n] = k;
	b[0] = 1;
	for (m = 0; m < 2; m++) {
		o.method = m ? SOLVE_CG : SOLVE_CHOLMOD;
		spd_solve(&A, b, x, 1, &o);
		for (err = 0, j = 0; j < n; j++)
			err = fmax(err, fabs(x[j] - (double)(n - j) / (n + 1)));
		check(m ? "CG solves a chain exactly" : "CHOLMOD solves a chain exactly",
		    err < 1e-10, "expected an error < 1e-10, got %g", err);
	}
	free(A.colp); free(A.rowi); free(A.val); free(b); free(x);
}

/* a 60 x 12 x 12 lattice of unit conductances between plates at x = -1
 * (theta 1) and x = 60 (theta 0), its sides insulated: theta =
 * (60 - i) / 61 in the layer x = i.  CG with the coarse correction (8640
 * rows, from 4096; after 20 Jacobi iterations) and Jacobi alone both
 * solve it to the tolerance; the coarse correction in fewer iterations
 * (120 against 153) */
static void
test_cg_coarse(void)
{
	size_t m = 60, w = 12, n = m * w * w, j, k = 0, it[2];
	gh_spd A;
	double *b = calloc(n, sizeof *b), *x = calloc(n, sizeof *x), err[2];
	int p;

	A.n = n;
	A.colp = malloc((n + 1) * sizeof *A.colp);
	A.rowi = malloc(4 * n * sizeof *A.rowi);
	A.val = malloc(4 * n * sizeof *A.val);
	for (j = 0; j < n; j++) {       /* j = i + m (y + w z) */
		size_t i = j % m, y = j / m % w, z = j / (m * w);
		A.colp[j] = k;
		A.rowi[k] = (int32_t)j;
		A.val[k++] = 2 + (y > 0) + (y + 1 < w) + (z > 0) + (z + 1 < w);
		if (i + 1 < m) { A.rowi[k] = (int32_t)(j + 1); A.val[k++] = -1; }
		if (y + 1 < w) { A.rowi[k] = (int32_t)(j + m); A.val[k++] = -1; }
		if (z + 1 < w) { A.rowi[k] = (int32_t)(j + m * w); A.val[k++] = -1; }
		b[j] = i == 0;
	}
	A.colp[n] = k;
	for (p = 0; p < 2; p++) {
		gh_solve_opts o = { .method = SOLVE_CG, .tol = 1e-10, .precond = p };
		spd_solve(&A, b, x, 1, &o);
		for (err[p] = 0, j = 0; j < n; j++)
			err[p] = fmax(err[p], fabs(x[j] - (double)(m - j % m) / (m + 1)));
		it[p] = (size_t)o.iterations;
	}
	check("CG on a lattice: coarse correction and Jacobi within 1e-8 of the linear profile",
	    err[0] < 1e-8 && err[1] < 1e-8, "expected errors < 1e-8, got %g, %g", err[0], err[1]);
	check("CG on a lattice: the coarse correction takes fewer iterations than Jacobi",
	    it[0] < it[1], "expected fewer than %zu, got %zu", it[1], it[0]);
	free(A.colp); free(A.rowi); free(A.val); free(b); free(x);
}

/* ---- the network layer ---------------------------------------------- */
static void
test_union_find(void)
{
	gh_uf u;
	size_t root[7], want[7] = { 0, 1, 1, 0, 4, 0, 6 };
	int32_t ei[] = { 3, 5, 2, 3 }, ej[] = { 5, 0, 1, 0 };
	int k, same = 1;

	gh_uf_init(&u, 7);
	gh_uf_union(&u, 3, 5);
	gh_uf_union(&u, 5, 0);
	gh_uf_union(&u, 2, 1);
	check("union-find: roots are the lowest index", gh_uf_find(&u, 3) == 0 &&
	    gh_uf_find(&u, 5) == 0 && gh_uf_find(&u, 2) == 1 && gh_uf_find(&u, 4) == 4,
	    "expected roots 0 0 1 4, got %zu %zu %zu %zu", gh_uf_find(&u, 3),
	    gh_uf_find(&u, 5), gh_uf_find(&u, 2), gh_uf_find(&u, 4));
	gh_uf_free(&u);
	gh_components(7, 4, ei, ej, root);
	for (k = 0; k < 7; k++)
		same &= root[k] == want[k];
	check("components of 7 particles, 4 edges", same,
	    "expected roots 0 1 1 0 4 0 6, got %zu %zu %zu %zu %zu %zu %zu", root[0],
	    root[1], root[2], root[3], root[4], root[5], root[6]);
}

/* a network from points, pairs and conductances; d and n from the points
 * (branch i -> j as given in dx when not NULL: a periodic image) */
typedef struct {
	gh_net N;
	double x[3][16], r[16], d[32], h[32], n[3][32], g[32], R[32];
	int32_t i[32], j[32];
} hand;

static void
hand_net(hand *H, int np, const double (*p)[3], int ne, const int (*e)[2],
    const double *g, const double (*dx)[3])
{
	int k, a;

	memset(H, 0, sizeof *H);
	for (k = 0; k < np; k++) {
		for (a = 0; a < 3; a++)
			H->x[a][k] = p[k][a];
		H->r[k] = 0.5;
	}
	for (k = 0; k < ne; k++) {
		double v[3], d = 0;
		H->i[k] = e[k][0];
		H->j[k] = e[k][1];
		for (a = 0; a < 3; a++) {
			v[a] = dx ? dx[k][a] : p[e[k][1]][a] - p[e[k][0]][a];
			d += v[a] * v[a];
		}
		H->d[k] = sqrt(d);
		for (a = 0; a < 3; a++)
			H->n[a][k] = v[a] / H->d[k];
		H->g[k] = g[k];
		H->R[k] = 1 / g[k];
		H->h[k] = H->d[k] - 1;
	}
	H->N.np = np;
	H->N.ne = ne;
	for (a = 0; a < 3; a++) {
		H->N.xyz[a] = H->x[a];
		H->N.n[a] = H->n[a];
	}
	H->N.r = H->r;
	H->N.i = H->i;
	H->N.j = H->j;
	H->N.d = H->d;
	H->N.h = H->h;
	H->N.g = H->g;
	H->N.R = H->R;
}

static void
test_dirichlet(void)
{
	/* chain 0 - 1 - 2, ends fixed at 1 and 0, g = 1 and 3: the free block
	 * is [g01 + g12] = [4], b = g01 * 1 = 1; x = 1/4 */
	static const double p[3][3] = { { 0, 0, 2 }, { 0, 0, 1 }, { 0, 0, 0 } };
	static const int e[2][2] = { { 0, 1 }, { 1, 2 } };
	static const double g[2] = { 1, 3 };
	signed char role[3] = { 1, 0, -1 };
	unsigned char keep[3];
	double T[3] = { 1, 0, 0 }, b[1] = { 0 }, x[1];
	int32_t fi[3];
	size_t nf, nrem = 0;
	gh_solve_opts o = { .method = SOLVE_CHOLMOD };
	hand H;
	gh_spd A;
	int perc, st;

	hand_net(&H, 3, p, 2, e, g, NULL);
	perc = gh_dirichlet_connect(&H.N, role, keep);
	nf = gh_free_index(3, role, keep, fi, &nrem);
	check("3-node chain: percolates, one unknown", perc && nf == 1 && fi[1] == 0 &&
	    fi[0] < 0 && fi[2] < 0 && !nrem, "expected perc 1, 1 unknown, got %d, %zu", perc, nf);
	gh_assemble_dirichlet(&H.N, role, keep, T, fi, nf, &A, b);
	check("3-node chain: A = [g01 + g12], b = g01 T0", A.n == 1 && A.colp[1] == 1 &&
	    A.val[0] == 4 && b[0] == 1, "expected A [4], b [1], got n %zu, A %g, b %g", A.n,
	    A.val[0], b[0]);
	st = spd_solve(&A, b, x, 1, &o);
	close_rel("3-node chain: T1 = g01 / (g01 + g12)", x[0], 0.25, 1e-15);
	check("direct solve reports converged", st == GH_CONVERGED, "expected %d, got %d",
	    GH_CONVERGED, st);
	gh_spd_free(&A);
	/* an isolated particle is removed, not solved for */
	{
		static const double q[4][3] = { { 0, 0, 2 }, { 0, 0, 1 }, { 0, 0, 0 }, { 5, 5, 1 } };
		signed char r4[4] = { 1, 0, -1, 0 };
		unsigned char k4[4];
		int32_t f4[4];
		hand_net(&H, 4, q, 2, e, g, NULL);
		gh_dirichlet_connect(&H.N, r4, k4);
		nrem = 0;
		nf = gh_free_index(4, r4, k4, f4, &nrem);
		check("an unconnected particle is removed", nf == 1 && nrem == 1 && !k4[3],
		    "expected 1 unknown and 1 removed, got %zu and %zu", nf, nrem);
	}
}

static void
test_periodic(void)
{
	/* a ring of 4 particles across a periodic cell 4 long (area 1): the
	 * conductances in series, 1 2 1 2, carry K_xx = L / (A sum 1/g) = 4/3;
	 * the edge 0 - 3 crosses the face (branch -1) */
	static const double p[4][3] = { { 0.5, 0, 0 }, { 1.5, 0, 0 }, { 2.5, 0, 0 }, { 3.5, 0, 0 } };
	static const int e[4][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 0, 3 } };
	static const double g[4] = { 1, 2, 1, 2 };
	static const double dx[4][3] = { { 1, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { -1, 0, 0 } };
	double box[6] = { 0, 4, -0.5, 0.5, -0.5, 0.5 }, c[3] = { 2, 0, 0 }, b[3] = { 0 };
	gh_plates pl = GH_PLATES_DEFAULT;
	gh_solve_opts o = { .method = SOLVE_CHOLMOD };
	gh_tensor_result tr;
	signed char role[4] = { 1, 0, 0, 0 };
	unsigned char keep[4] = { 1, 1, 1, 1 };
	int32_t fi[4] = { -1, 0, 1, 2 };
	hand H;

	hand_net(&H, 4, p, 4, e, g, dx);
	gh_assemble_gradient(&H.N, 7, 0, c, role, keep, fi, b);
	/* b_i = -sum_j g_ij l_ij: particle 1: +1 (from 0) - 2 (to 2) */
	check("periodic right-hand side by hand", b[0] == -1 && b[1] == 1 && b[2] == -1 + 2 * 0 + 0,
	    "expected -1 1 -1, got %g %g %g", b[0], b[1], b[2]);
	check("periodic tensor of a ring", !gh_conduct_tensor(&H.N, 7, &pl, box, 4, &o, &tr) &&
	    fabs(tr.K[0][0] - 4.0 / 3) < 1e-14 && fabs(tr.K[1][1]) < 1e-300 &&
	    !strcmp(tr.method, "periodic"), "expected K_xx 4/3, K_yy 0, got %.17g, %g",
	    tr.K[0][0], tr.K[1][1]);
	check("a mixed periodic mask is refused with a message",
	    gh_conduct_tensor(&H.N, 3, &pl, box, 4, &o, &tr) < 0 &&
	    strstr(gh_error(), "periodic axes xy"), "expected -1, 'periodic axes xy', got '%s'",
	    gh_error());
}

static int
is_node(int32_t v, const void *arg)
{
	return v == *(const int32_t *)arg;
}

static void
test_directed(void)
{
	/* the diamond A(0,0,2) -> B(1,0,1), C(-1,0,1) -> D(0,0,0), R = 1:
	 * R_d = cos 45 = 1/sqrt2, rho_B = rho_C = 1/sqrt2, rho_D = 1/(2 sqrt2) */
	static const double p[4][3] = { { 0, 0, 2 }, { 1, 0, 1 }, { -1, 0, 1 }, { 0, 0, 0 } };
	static const int e[4][2] = { { 0, 1 }, { 0, 2 }, { 1, 3 }, { 2, 3 } };
	static const double g[4] = { 1, 1, 1, 1 };
	signed char role[4] = { 1, 0, 0, -1 };
	double dist[4], s2 = sqrt(2.0);
	int32_t nxt[4], D;
	gh_dag G = { 0 };
	gh_search S;
	gh_directed_result res;
	gh_paths P = { 0 };
	hand H;

	hand_net(&H, 4, p, 4, e, g, NULL);
	gh_dag_build(&G, &H.N, 2, 0);
	/* positions in sweep order (ascending z, ties by particle): D 0, B 1,
	 * C 2, A 3 */
	check("DAG: positions in ascending z, ties by particle",
	    G.order[0] == 3 && G.order[1] == 1 && G.order[2] == 2 && G.order[3] == 0 &&
	    G.rank[0] == 3 && G.rank[3] == 0, "expected order 3 1 2 0, got %d %d %d %d",
	    G.order[0], G.order[1], G.order[2], G.order[3]);
	check("DAG: A has two out-edges, D two in-edges", G.op[4] - G.op[3] == 2 &&
	    G.ip[1] - G.ip[0] == 2, "expected 2 and 2, got %zu and %zu", G.op[4] - G.op[3],
	    G.ip[1] - G.ip[0]);
	close_rel("DAG: rho_D = 1 / (2 sqrt2) (Eq. 4)", G.rho[0], 1 / (2 * s2), 1e-15);
	gh_least_to_outlet(&G, role, dist, nxt);
	close_rel("least path A -> D = rho_B + rho_D", dist[3], 1 / s2 + 1 / (2 * s2), 1e-15);
	check("least path from A steps to B (ties by index)", nxt[3] == 1 && nxt[1] == 0,
	    "expected next 1 then 0, got %d then %d", nxt[3], nxt[1]);
	gh_search_init(&S, 4);
	D = 0;
	check("Dijkstra A -> D forward", gh_dijkstra(&G, &S, 3, 1, is_node, &D) == 0 &&
	    fabs(S.cost[0] - (1 / s2 + 1 / (2 * s2))) < 1e-15 && S.pred[0] == 1,
	    "expected position 0 at %.17g by B, got %.17g", 1 / s2 + 1 / (2 * s2), S.cost[0]);
	D = 3;
	check("Dijkstra D -> A backward", gh_dijkstra(&G, &S, 0, 0, is_node, &D) == 3 &&
	    fabs(S.cost[3] - (1 / s2 + 1 / (2 * s2))) < 1e-15 && S.pred[3] == 1,
	    "expected position 3 at %.17g by B, got %.17g", 1 / s2 + 1 / (2 * s2), S.cost[3]);
	gh_search_free(&S);
	gh_directed_axis(&H.N, 2, role, 1, 1, 0, R_PAIRED, &res, &P, NULL);
	close_rel("diamond: R (paired)", res.R, 1.5 / s2, 1e-15);
	gh_paths_free(&P);
	gh_dag_free(&G);

	/* the sweep order: ascending z, equal z by particle, -0 equal to +0
	 * (a sort of the doubles' bits alone puts -0 first), negatives first;
	 * the DAG reused for a second net of more particles */
	{
		static const double q[6][3] = { { 0, 0, 0.5 }, { 0, 0, 0.0 }, { 0, 0, -2 },
		    { 0, 0, -0.0 }, { 0, 0, -2 }, { 0, 0, 1e300 } };
		static const int f[1][2] = { { 0, 2 } };
		static const double gf[1] = { 1 };
		hand_net(&H, 5, q, 1, f, gf, NULL);
		gh_dag_build(&G, &H.N, 2, 0);
		check("DAG: sweep order 2 4 1 3 0 (ties by particle, -0 = +0)",
		    G.order[0] == 2 && G.order[1] == 4 && G.order[2] == 1 &&
		    G.order[3] == 3 && G.order[4] == 0, "got %d %d %d %d %d", G.order[0],
		    G.order[1], G.order[2], G.order[3], G.order[4]);
		hand_net(&H, 6, q, 1, f, gf, NULL);
		gh_dag_build(&G, &H.N, 2, 0);
		check("DAG rebuilt in place for 6 particles: 1e300 last, one edge 0 -> 2",
		    G.n == 6 && G.order[5] == 5 && G.order[4] == 0 && G.op[6] == 1 &&
		    G.oj[G.op[4]] == 0 && G.rank[2] == 0, "got n %zu, order[5] %d, edges %zu",
		    G.n, G.order[5], G.op[6]);
		gh_dag_free(&G);
	}

	/* the paired forest: inlets A1, A2 -> M -> O; once A1 claims O no
	 * outlet is left for A2: its distance turns infinite */
	{
		static const double q[4][3] = { { 0, 0, 2 }, { 0.001, 0, 2 }, { 0, 0, 1 }, { 0, 0, 0 } };
		static const int f[3][2] = { { 0, 2 }, { 1, 2 }, { 2, 3 } };
		static const double gf[3] = { 1, 1, 1 };
		signed char rl[4] = { 1, 1, 0, -1 };
		gh_forest F = { 0 };
		hand_net(&H, 4, q, 3, f, gf, NULL);
		gh_dag_build(&G, &H.N, 2, 0);
		gh_least_to_outlet(&G, rl, dist, nxt);
		gh_forest_init(&F, &G, dist, nxt);
		check("forest: A2 reaches the outlet before the claim",
		    isfinite(F.nd[G.rank[1]].dist), "expected finite, got %g",
		    F.nd[G.rank[1]].dist);
		gh_forest_claim(&F, 3);
		check("forest: claiming O leaves A2 and M without an outlet",
		    isinf(gh_forest_dist(&F, 1)) && isinf(gh_forest_dist(&F, 2)),
		    "expected inf, inf, got %g, %g", gh_forest_dist(&F, 1), gh_forest_dist(&F, 2));
		gh_forest_free(&F);
		gh_dag_free(&G);
	}
}

static void
test_neighbors(void)
{
	/* 40 spheres in a 4 x 4 x 4 box, radii 0.3 to 0.5, against every pair;
	 * then the same box periodic, against the minimum image */
	double x[3][40], r[40], *p[3] = { x[0], x[1], x[2] }, lo[3] = { 0, 0, 0 },
	    hi[3] = { 4, 4, 4 }, c = 0.5;
	unsigned long seed = 12345;
	int per[3] = { 0, 0, 0 }, pass, k, m, a;

	for (k = 0; k < 40; k++) {
		for (a = 0; a < 4; a++) {
			seed = seed * 6364136223846793005UL + 1442695040888963407UL;
			if (a < 3) x[a][k] = 4.0 * (seed >> 11) / 9007199254740992.0;
			else r[k] = 0.3 + 0.2 * (seed >> 11) / 9007199254740992.0;
		}
	}
	for (pass = 0; pass < 2; pass++) {
		gh_pairs E;
		size_t want = 0, found = 0, q = 0;
		int sorted = 1, rc;
		per[0] = per[1] = per[2] = pass;
		rc = gh_neighbors(40, p, r, lo, hi, per, c, &E);
		for (k = 0; k < 40; k++)
			for (m = k + 1; m < 40; m++) {
				double d2 = 0, dv, h;
				for (a = 0; a < 3; a++) {
					dv = x[a][m] - x[a][k];
					if (pass)
						dv -= 4 * nearbyint(dv / 4);
					d2 += dv * dv;
				}
				h = sqrt(d2) - r[k] - r[m];
				if (h < c * pair_rij(r[k], r[m])) {
					want++;
					for (; q < E.n && (E.e[q].i < k || (E.e[q].i == k && E.e[q].j < m)); q++)
						;
					found += q < E.n && E.e[q].i == k && E.e[q].j == m &&
					    fabs(E.e[q].h - h) < 1e-12;
				}
			}
		for (q = 1; q < E.n; q++)
			sorted &= E.e[q - 1].i < E.e[q].i ||
			    (E.e[q - 1].i == E.e[q].i && E.e[q - 1].j < E.e[q].j);
		check(pass ? "neighbour search = brute force (periodic)" :
		    "neighbour search = brute force (open box)", !rc && want > 20 &&
		    E.n == want && found == want && sorted,
		    "expected %zu pairs, got %zu (%zu matching, sorted %d)", want, E.n, found, sorted);
		gh_pairs_free(&E);
	}
}

/* ---- metadata and options ------------------------------------------------ */
static void
test_meta(void)
{
	gh_frame f;
	gh_nbinfo a = { 0.75, 5, 10, 3, 1 }, b;
	gh_scene s, t;
	gh_physics p;
	double d[6] = { -1, 1, -2, 2, 0.125, 3 }, e[6];
	const char *fl[3] = { "pp", "ff", "pp" };
	char err[256];
	int m;

	gh_frame_init(&f);
	gh_meta_set_neighbors(&f, &a);
	check("neighbors metadata round trip", gh_meta_neighbors(&f, &b) == 1 &&
	    b.cutoff == 0.75 && b.periodic == 5 && b.contacts == 10 && b.near == 3 &&
	    b.skipped == 1, "expected 0.75 5 10 3 1, got %g %d %zu %zu %zu", b.cutoff,
	    b.periodic, b.contacts, b.near, b.skipped);
	gh_meta_set_domain(&f, d);
	check("domain metadata round trip", gh_meta_domain(&f, e) == 1 && !memcmp(d, e, sizeof d),
	    "expected the six bounds back, got %g %g ...", e[0], e[1]);
	gh_meta_set_boundary(&f, fl);
	check("boundary metadata: periodic mask", gh_meta_boundary(&f, &m) == 1 && m == 5,
	    "expected 5, got %d", m);
	check("periodicity: gh-neighbors' record wins", gh_frame_periodic(&f) == 5,
	    "expected 5, got %d", gh_frame_periodic(&f));
	/* the scene: non-default keys survive, the gas table stays the table */
	scene_default(&s);
	scene_set(&s, "gas", "helium", err, sizeof err);
	scene_set(&s, "temperature", "500", err, sizeof err);
	scene_set(&s, "effects", "+radiation", err, sizeof err);
	scene_set(&s, "effects.tol", "0.05", err, sizeof err);
	scene_set(&s, "young.sim", "1e7", err, sizeof err);
	scene_resolve(&s, 1e-3, &p);
	gh_meta_set_scene(&f, &s, &p);
	check("scene metadata round trip", gh_meta_scene(&f, &t) == 1 &&
	    !strcmp(t.gas, "helium") && t.temperature == 500 && t.kf < 0 &&
	    t.force_on == EFF_RADIATION && t.tol == 0.05 && t.young_sim == 1e7 &&
	    t.young_real == 0, "expected helium 500 K, k_f from the table, +radiation, "
	    "got %s %g K, k_f %g, on %d, tol %g", t.gas, t.temperature, t.kf, t.force_on, t.tol);
	gh_frame_free(&f);
}

static void
test_options(void)
{
	enum { O_OUT = 1, O_AX, O_TOL };
	static const gh_option table[] = {
		{ "-o", O_OUT, "FILE" }, { "-x|-y|-z", O_AX, NULL }, { "--tol", O_TOL, "T" },
		{ NULL, 0, NULL } };
	char *argv[] = { "prog", "-o", "-h", "-xz", "--tol=1e-8", "--", "-y", "file", NULL };
	int ids[8], n = 0, o;
	const char *args[8];
	char letter[8];
	gh_args a;

	opt_init(&a, 8, argv, table, "");
	while ((o = opt_next(&a)) != OPT_END && n < 8) {
		args[n] = a.arg ? a.arg : a.name;
		letter[n] = a.name[1];
		ids[n++] = o;
	}
	check("options: -o takes -h as its argument", n >= 1 && ids[0] == O_OUT &&
	    !strcmp(args[0], "-h"), "expected -o with '-h', got id %d '%s'", ids[0], args[0]);
	check("options: -xz is -x then -z", n >= 3 && ids[1] == O_AX && letter[1] == 'x' &&
	    ids[2] == O_AX && letter[2] == 'z', "expected -x -z, got -%c -%c",
	    n > 1 ? letter[1] : '?', n > 2 ? letter[2] : '?');
	check("options: --tol=1e-8", n >= 4 && ids[3] == O_TOL && !strcmp(args[3], "1e-8"),
	    "expected 1e-8, got '%s'", n > 3 ? args[3] : "");
	check("options: after --, operands", n == 6 && ids[4] == OPT_OPERAND &&
	    !strcmp(args[4], "-y") && !strcmp(args[5], "file"), "expected -y file, got %d items", n);
}

static void
test_cg_maxit(void)
{
	size_t n = 50, j, k = 0;
	gh_spd A;
	double b[50] = { 1 }, x[50];
	gh_solve_opts o = { .method = SOLVE_CG, .tol = 1e-12, .maxit = 3 };
	int st;

	A.n = n;
	A.colp = malloc((n + 1) * sizeof *A.colp);
	A.rowi = malloc(2 * n * sizeof *A.rowi);
	A.val = malloc(2 * n * sizeof *A.val);
	for (j = 0; j < n; j++) {
		A.colp[j] = k;
		A.rowi[k] = (int32_t)j;
		A.val[k++] = 2;
		if (j + 1 < n) {
			A.rowi[k] = (int32_t)j + 1;
			A.val[k++] = -1;
		}
	}
	A.colp[n] = k;
	st = spd_solve(&A, b, x, 1, &o);
	check("CG stopped at maxit says so", st == GH_NOT_CONVERGED && o.iterations == 3 &&
	    o.residual > 1e-12, "expected status %d after 3 iterations, got %d after %ld",
	    GH_NOT_CONVERGED, st, o.iterations);
	o.method = SOLVE_AUTO;
	spd_choose(&o, 19999, 0);
	check("auto: CHOLMOD below 20000 particles", o.method == SOLVE_CHOLMOD,
	    "expected %d, got %d", SOLVE_CHOLMOD, o.method);
	o.method = SOLVE_AUTO;
	spd_choose(&o, 20000, 0);
	check("auto: CG at 1e-8 from 20000 particles", o.method == SOLVE_CG && o.tol == 1e-8,
	    "expected %d at 1e-8, got %d at %g", SOLVE_CG, o.method, o.tol);
	free(A.colp); free(A.rowi); free(A.val);
}

/* the plate's gas of a sphere r delta from a plate, summed over the
 * model's 12 bands from the axis to the equator (widths as the square) */
static double
plate_gas_bands(double delta, double r, double kf, double lam, double sp,
    const double *nq, size_t nnq)
{
	double g = 0;
	int b, K = GH_ELEMENT_RINGS;

	for (b = 0; b < K; b++)
		g += el_plate_band_gas(r * b * b / (K * K), r * (b + 1) * (b + 1) / (K * K),
		    delta, r, kf, lam, sp, nq, nnq);
	return g;
}

/* el_plate_band_gas (lib/element_gas.c): straight lines from a plate to a
 * sphere, t = delta - sqrt(r^2 - rho^2), rho dr = -u du (u = sqrt(r^2 -
 * rho^2)): int_0^r 2 pi rho k_f / (t + lam) drho = 2 pi k_f (D ln(D / (D -
 * r)) - r), D = delta + lam; the spreading (lam 0) adds int 2 pi rho k_f
 * sp / r = pi k_f sp r; a neighbour nearer the plate over the whole shadow takes
 * every line, an equal one at the same delta half of them (the bisector) */
static void
test_plate_gas(void)
{
	double r = 2, kf = 0.025, D, one[4] = { 0, 0, 0, 2 }, eq[4] = { 1e-9, 0, 2.4, 2 }, g;

	D = 1.2 * r;
	close_rel("element: plate gas of a sphere 0.2 r off the plate, 12 bands",
	    plate_gas_bands(D, r, kf, 0, 0, NULL, 0),
	    2 * M_PI * kf * (D * log(D / (D - r)) - r), 1e-4);
	D = 1.05 * r + 0.01 * r;
	close_rel("element: plate gas at 0.05 r with lam 0.01 r",
	    plate_gas_bands(1.05 * r, r, kf, 0.01 * r, 0, NULL, 0),
	    2 * M_PI * kf * (D * log(D / (D - r)) - r), 1e-4);
	D = 1.01 * r;
	close_rel("element: plate gas at 0.01 r with the spreading 0.3",
	    plate_gas_bands(D, r, kf, 0, 0.3, NULL, 0),
	    2 * M_PI * kf * (D * log(D / (D - r)) - r) + M_PI * kf * 0.3 * r, 1e-4);
	one[2] = 2.3;   /* the same sphere, nearer the plate: every line is its */
	g = plate_gas_bands(2.4, r, kf, 0, 0, one, 1);
	check("element: plate gas shadowed by a nearer sphere: 0", g == 0, "got %.17g", g);
	close_rel("element: plate gas shared with an equal sphere beside it: half",
	    plate_gas_bands(2.4, r, kf, 0, 0, eq, 1),
	    0.5 * plate_gas_bands(2.4, r, kf, 0, 0, NULL, 0), 1e-12);
}

/* the particle element (lib/element.c): the Green's-function terms against
 * hand values and the Legendre series summed term by term */
static void
test_element(void)
{
	double k = 3, r = 2, a, t, sum = 0, R, ex;
	long n, N = 400000;

	/* a hemisphere disk (t = pi/2): S = 1 - ln 2, sin^2(pi/4) = 1/2 */
	close_rel("element: hemisphere self term (1 - ln 2)/(2 pi k r)",
	    element_self(k, r, r), (1 - log(2.0)) / (2 * M_PI * k * r), 1e-12);
	/* small disks: 1/(4 k a) + (ln(r / 2a) - 1/2)/(4 pi k r), both branches */
	a = 1e-5 * r;
	close_rel("element: small disk self term", element_self(k, r, a),
	    1 / (4 * k * a) + (log(r / (2 * a)) - 0.5) / (4 * M_PI * k * r), 1e-9);
	close_rel("element: self term continuous at t = 1e-3",
	    element_self(k, r, r * sin(1e-3 * (1 - 1e-12))), element_self(k, r, r * sin(1e-3 * (1 + 1e-12))), 1e-6);
	/* the series, summed: sum sin^2((n+1/2)t) / (n(2n+1)), tail 1/(4N) */
	a = 0.3 * r;
	t = asin(0.3);
	for (n = N; n >= 1; n--)
		sum += sin((n + 0.5) * t) * sin((n + 0.5) * t) / (n * (2.0 * n + 1));
	sum += 1 / (4.0 * N);
	close_rel("element: self term = its Legendre series (a/r 0.3)", element_self(k, r, a),
	    sum / (4 * M_PI * k * r * sin(t / 2) * sin(t / 2)), 1e-6);
	/* antipodal points: (1 - 2 + ln(4 r^2 / (2r 4r))) / (4 pi k r) */
	close_rel("element: antipodal point kernel (-1 - ln 2)/(4 pi k r)",
	    element_mutual(k, r, 2 * r, 0), (-1 - log(2.0)) / (4 * M_PI * k * r), 1e-12);
	close_rel("element: the widened kernel asin(A/s)/A", element_mutual(k, r, 2 * r, r),
	    (2 * r * asin(0.5) / r - 2 - log(2.0)) / (4 * M_PI * k * r), 1e-12);
	/* two antipodal disks: R = 2 (self + lens) - 2 mutual, by hand
	 * 1/(2 k a) + ln(r / a)/(2 pi k r) + O(a/r) */
	a = 1e-4 * r;
	R = 2 * (element_self(k, r, a) + GH_ELEMENT_LENS / (4 * M_PI * k * r)) -
	    2 * element_mutual(k, r, 2 * r, sqrt(2.0) * a);
	ex = (R - 1 / (2 * k * a)) * 2 * M_PI * k * r;
	check("element: two antipodal contacts, R - 1/(2ka) = ln(r/a)/(2 pi k r)",
	    fabs(ex - log(r / a)) < 1e-3, "expected %.6g, got %.6g", log(r / a), ex);
	test_plate_gas();
}

int
main(void)
{
	setprogname("unit");
	test_hand_values();
	test_continuity();
	test_limits();
	test_effects();
	test_bounds();
	test_stream();
	test_solver();
	test_cg_coarse();
	test_union_find();
	test_dirichlet();
	test_periodic();
	test_directed();
	test_neighbors();
	test_meta();
	test_options();
	test_cg_maxit();
	test_element();
	printf("# unit: %d checks, %d failed\n", checks, failures);
	return failures != 0;
}
