/* Unit tests of lib/: the physics (continuity, limits, scaling, values
 * computed by hand), the bounds, the stream.  Prints "ok NAME" or
 * "FAIL NAME: why" per check. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static int failures;

static void
check(const char *name, int cond, const char *fmt, double a, double b)
{
	if (cond) {
		printf("ok %s\n", name);
		return;
	}
	printf("FAIL %s: ", name);
	printf(fmt, a, b);
	putchar('\n');
	failures++;
}

static void
close_rel(const char *name, double got, double want, double rel)
{
	check(name, fabs(got - want) <= rel * fabs(want), "got %.17g want %.17g", got, want);
}

static double
R_edge(const gh_physics *p, double ri, double rj, double h)
{
	double d = ri + rj + h, rij = pair_rij(ri, rj),
	    rc = contact_radius(p, d, h, ri, rj);

	return resist_particle(p, ri, rij) + resist_middle(p, h, rc, rij) +
	    resist_particle(p, rj, rij);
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
	close_rel("particle resistance by hand", resist_particle(&p, r, r),
	    1e-3 / (M_PI * 3 * 0.25e-6), 1e-15);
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
	    "%g %g", resist_middle(&v, 1e-6, 0, r), 0);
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
	    "jump %g %g", jump(&p, ri, rj, 0, 1e-20), 0);
	/* kappa = 1 at h = rij / alpha^2 */
	h = rij / (alpha * alpha);
	check("R continuous at kappa = 1", jump(&p, ri, rj, h, h * 1e-12) < 1e-9,
	    "jump %g %g", jump(&p, ri, rj, h, h * 1e-12), 0);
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
			check(name, jump(&q, ri, rj, hh, fabs(hh) * 1e-12) < 1e-9, "jump %g %g",
			    jump(&q, ri, rj, hh, fabs(hh) * 1e-12), 0);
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
		check("scaling lengths by s scales R by 1/s", okall, "rel %g %g", worst, 0);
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
	check("paper scene: contact and gas only", p.effects == EFF_GAS, "%g %g", p.effects, 0);
	close_rel("paper scene: k_f = 0.025 at 293 K", p.kf, 0.025, 1e-15);
	scene_set(&s, "gas", "helium", err, sizeof err);
	scene_set(&s, "gas.pressure", "100", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("helium at 100 Pa: rarefaction", p.effects & EFF_RAREFACTION, "%g %g", p.effects, 0);
	scene_default(&s);
	scene_set(&s, "temperature", "1200", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("1200 K: radiation", p.effects & EFF_RADIATION, "%g %g", p.effects, 0);
	scene_default(&s);
	scene_set(&s, "effects", "-gas,+radiation", err, sizeof err);
	scene_resolve(&s, 3e-4, &p);
	check("forced effects", p.effects == EFF_RADIATION && p.kf == 0, "%g %g", p.effects, p.kf);
	check("unknown key refused", !scene_set(&s, "solid.kk", "3", err, sizeof err), "%g %g", 0, 0);
	check("negative conductivity refused", !scene_set(&s, "solid.k", "-3", err, sizeof err),
	    "%g %g", 0, 0);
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
	check("HS lower <= self-consistent <= HS upper", lo <= sc && sc <= hi, "%g %g", lo, hi);
	check("series <= all <= parallel", bound_series(n, ks, kf) <= lo &&
	    hi <= bound_parallel(n, ks, kf) && bound_geometric(n, ks, kf) <= hi,
	    "%g %g", bound_series(n, ks, kf), bound_parallel(n, ks, kf));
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
	check("stream round trip of two frames", same, "%g %g", 0, 0);
	{
		unsigned char keep[1000];
		t = gh_table_get(&f, "particles");   /* tables moved when 'empty' was added */
		for (k = 0; k < 1000; k++)
			keep[k] = k % 3 == 0;
		gh_table_keep_rows(t, keep);
		x = gh_f64(t, "x");
		check("keep_rows compacts every column", t->nrows == 334 && x[1] == 1.0 / 4 &&
		    gh_i32(t, "n")[333] == -999, "%g %g", (double)t->nrows, x[1]);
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
		    err < 1e-10, "err %g %g", err, 0);
	}
	free(A.colp); free(A.rowi); free(A.val); free(b); free(x);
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
	return 0;
}
