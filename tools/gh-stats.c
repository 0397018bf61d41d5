/* gh-stats: the fabric and the bounds of every frame, as TSV tables. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "scene_opts.h"

static const char usage[] =
    "[--sample] [--coord] [--orient] [--fabric] [--bounds] [--heat] [--all]\n"
    "       [--bin DEG] [--box xlo,...,zhi] [-s scene] [--set key=value] [-o PREFIX]";

enum { T_SAMPLE, T_COORD, T_ORIENT, T_FABRIC, T_BOUNDS, T_HEAT, NTAB };
static const char *tname[NTAB] = { "sample", "coord", "orient", "fabric", "bounds", "heat" };
static int want[NTAB], nwant, header_done[NTAB];
static FILE *tout[NTAB];
static const char *prefix;
static double bin = 10;
static gh_plates plates = { BND_TOUCH, 0.5, 0, { 0 } };
static gh_scene scene;
static double len0[3];       /* box extents of the first frame */
static int have_len0;

/* the line's leading fields: table name (when several share stdout), frame */
static FILE *
row(int t, long frame, const char *ts, const char *header)
{
	FILE *fp = tout[t];
	int lead = !prefix && nwant > 1;

	if (!header_done[t]++)
		fprintf(fp, "%sframe\ttimestep\t%s\n", lead ? "table\t" : "", header);
	if (lead)
		fprintf(fp, "%s\t", tname[t]);
	fprintf(fp, "%ld\t%s\t", frame, ts ? ts : "0");
	return fp;
}

/* volume of the cap of a sphere (radius r) beyond a plane at distance c
 * from its centre (c may be negative) */
static double
cap(double r, double c)
{
	double hgt;

	if (c >= r)
		return 0;
	if (c <= -r)
		return 4.0 / 3 * M_PI * r * r * r;
	hgt = r - c;
	return M_PI * hgt * hgt * (3 * r - hgt) / 3;
}

/* lens of two overlapping spheres */
static double
lens(double r1, double r2, double d)
{
	double t = r1 + r2 - d;

	if (t <= 0)
		return 0;
	return M_PI * t * t * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 +
	    6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
}

/* Porosity of the box: sphere volumes less the caps beyond each face
 * (exact for a sphere crossing one face; a sphere crossing two faces has
 * their common corner removed twice), less the lens of every contact. */
static double
porosity(gh_table *pt, gh_table *et, const double box[6])
{
	double *xyz[3], *r = gh_f64(pt, "r"), solid = 0, vbox = 1;
	size_t i;
	int a;

	xyz[0] = gh_f64(pt, "x"); xyz[1] = gh_f64(pt, "y"); xyz[2] = gh_f64(pt, "z");
	for (a = 0; a < 3; a++)
		vbox *= box[2 * a + 1] - box[2 * a];
	for (i = 0; i < pt->nrows; i++) {
		double v = 4.0 / 3 * M_PI * r[i] * r[i] * r[i];
		for (a = 0; a < 3; a++) {
			v -= cap(r[i], box[2 * a + 1] - xyz[a][i]);
			v -= cap(r[i], xyz[a][i] - box[2 * a]);
		}
		solid += v > 0 ? v : 0;
	}
	if (et) {
		int32_t *ei = gh_i32(et, "i"), *ej = gh_i32(et, "j");
		double *d = gh_f64(et, "d"), *h = gh_f64(et, "h");
		for (i = 0; i < et->nrows; i++)
			if (h[i] < 0)
				solid -= lens(r[ei[i]], r[ej[i]], d[i]);
	}
	return 1 - solid / vbox;
}

static void
t_sample(gh_frame *f, long fr, const char *ts, const double box[6], double n)
{
	gh_table *pt = gh_table_need(f, "particles");
	double L[3], e[3], v = 1, v0 = 1;
	FILE *fp;
	int a;

	for (a = 0; a < 3; a++)
		L[a] = box[2 * a + 1] - box[2 * a];
	if (!have_len0++)
		memcpy(len0, L, sizeof L);
	for (a = 0; a < 3; a++) {
		e[a] = (len0[a] - L[a]) / len0[a];
		v *= L[a];
		v0 *= len0[a];
	}
	fp = row(T_SAMPLE, fr, ts, "n_particles\txlo\txhi\tylo\tyhi\tzlo\tzhi\t"
	    "lx\tly\tlz\te_xx\te_yy\te_zz\te_vol\tporosity");
	fprintf(fp, "%zu", pt->nrows);
	for (a = 0; a < 6; a++)
		fprintf(fp, "\t%.17g", box[a]);
	for (a = 0; a < 3; a++)
		fprintf(fp, "\t%.17g", L[a]);
	fprintf(fp, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", e[0], e[1], e[2],
	    (v0 - v) / v0, n);
}

static void
t_coord(gh_frame *f, long fr, const char *ts)
{
	gh_table *pt = gh_table_need(f, "particles"), *et = gh_table_need(f, "edges");
	size_t np = pt->nrows, i, nc = 0, nn = 0, n0 = 0, n1 = 0;
	int32_t *ei = gh_i32(et, "i"), *ej = gh_i32(et, "j");
	uint8_t *kind = gh_u8(et, "kind");
	size_t *cnt = ecalloc(np ? np : 1, sizeof *cnt);
	double zm;

	for (i = 0; i < et->nrows; i++) {
		if (kind[i] == 1) {
			nc++;
			cnt[ei[i]]++;
			cnt[ej[i]]++;
		} else {
			nn++;
		}
	}
	for (i = 0; i < np; i++) {
		n0 += cnt[i] == 0;
		n1 += cnt[i] == 1;
	}
	free(cnt);
	/* Thornton (2000): Z_m = (2C - N1) / (N - N0 - N1) */
	zm = np > n0 + n1 ? (2.0 * nc - n1) / (double)(np - n0 - n1) : 0;
	fprintf(row(T_COORD, fr, ts, "n_particles\tn_contacts\tn_near\tz_contact\t"
	    "z_near\tz_mech\tn_rattlers"), "%zu\t%zu\t%zu\t%.17g\t%.17g\t%.17g\t%zu\n",
	    np, nc, nn, np ? 2.0 * nc / np : 0, np ? 2.0 * nn / np : 0, zm, n0 + n1);
}

static int
nbins(void)
{
	return (int)ceil(90 / bin - 1e-9);
}

static int
bin_of(double cosv)
{
	double th = acos(fmin(1, fabs(cosv))) * 180 / M_PI;
	int b = (int)(th / bin);

	return b >= nbins() ? nbins() - 1 : b;
}

static void
t_orient(gh_frame *f, long fr, const char *ts)
{
	gh_table *et = gh_table_need(f, "edges");
	uint8_t *kind = gh_u8(et, "kind");
	gh_col *rc = gh_col_get(et, "R");
	double *R = rc && rc->type == GH_F64 ? rc->data : NULL;
	static const char *nn[3] = { "nx", "ny", "nz" };
	int nb = nbins(), a, k, b;
	size_t i;

	for (a = 0; a < 3; a++) {
		double *n = gh_f64(et, nn[a]);
		for (k = 1; k <= 2; k++) {
			size_t *cnt = ecalloc(nb, sizeof *cnt), tot = 0;
			double *sr = ecalloc(nb, sizeof *sr);
			for (i = 0; i < et->nrows; i++) {
				if (kind[i] != k)
					continue;
				b = bin_of(n[i]);
				cnt[b]++;
				tot++;
				if (R)
					sr[b] += R[i];
			}
			for (b = 0; b < nb; b++) {
				FILE *fp = row(T_ORIENT, fr, ts, "axis\ttheta_lo\ttheta_hi\tkind\t"
				    "count\tfraction\tmean_R");
				fprintf(fp, "%c\t%.17g\t%.17g\t%s\t%zu\t%.17g\t", 'x' + a, b * bin,
				    fmin(90, (b + 1) * bin), k == 1 ? "contact" : "near", cnt[b],
				    tot ? (double)cnt[b] / tot : 0);
				if (R && cnt[b])
					fprintf(fp, "%.17g\n", sr[b] / cnt[b]);
				else
					fprintf(fp, "nan\n");
			}
			free(cnt);
			free(sr);
		}
	}
}

static void
t_fabric(gh_frame *f, long fr, const char *ts)
{
	gh_table *et = gh_table_need(f, "edges");
	uint8_t *kind = gh_u8(et, "kind");
	double *n[3], F[3][3] = { { 0 } }, w[3], v[3][3], dd = 0, an;
	size_t i, nc = 0;
	int a, b;
	FILE *fp;

	n[0] = gh_f64(et, "nx"); n[1] = gh_f64(et, "ny"); n[2] = gh_f64(et, "nz");
	for (i = 0; i < et->nrows; i++) {
		if (kind[i] != 1)
			continue;
		nc++;
		for (a = 0; a < 3; a++)
			for (b = 0; b < 3; b++)
				F[a][b] += n[a][i] * n[b][i];
	}
	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++) {
			double dev;
			F[a][b] = nc ? F[a][b] / nc : 0;
			dev = 7.5 * (F[a][b] - (a == b) / 3.0);
			dd += dev * dev;
		}
	/* scalar anisotropy: a = sqrt(3/2 a_ij a_ij), a_ij = 15/2 dev(F)
	 * (Ouadfel and Rothenburg 2001); 0 for an isotropic fabric */
	an = nc ? sqrt(1.5 * dd) : 0;
	sym3_eigen(F, w, v);
	fp = row(T_FABRIC, fr, ts, "n_contacts\tF_xx\tF_xy\tF_xz\tF_yy\tF_yz\tF_zz\t"
	    "lambda_1\tlambda_2\tlambda_3\tv1_x\tv1_y\tv1_z\tv3_x\tv3_y\tv3_z\tanisotropy");
	fprintf(fp, "%zu\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t"
	    "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", nc, F[0][0], F[0][1],
	    F[0][2], F[1][1], F[1][2], F[2][2], w[0], w[1], w[2], v[0][0], v[1][0],
	    v[2][0], v[0][2], v[1][2], v[2][2], an);
}

static void
scene_k(gh_frame *f, double *ks, double *kf)
{
	const char *s = gh_meta_get(f, "scene"), *p;
	gh_physics phys;

	scene_resolve(&scene, 1e-3, &phys);
	*ks = phys.ks;
	*kf = phys.kf;
	if (s && (p = strstr(s, "solid.k=")))
		*ks = atof(p + 8);
	if (s && (p = strstr(s, "gas.k=")))
		*kf = atof(p + 6);
}

static void
t_bounds(gh_frame *f, long fr, const char *ts, double n)
{
	double ks, kf;

	scene_k(f, &ks, &kf);
	if (!(kf > 0))
		eprintf("frame %ld: bounds need a gas (k_f > 0)", fr);
	fprintf(row(T_BOUNDS, fr, ts, "porosity\tk_s\tk_f\tseries\tparallel\tgeometric\t"
	    "hs_upper\ths_lower\tself_consistent"),
	    "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", n, ks, kf,
	    bound_series(n, ks, kf), bound_parallel(n, ks, kf),
	    bound_geometric(n, ks, kf), bound_hs(1 - n, ks, kf), bound_hs(n, kf, ks),
	    bound_self_consistent(n, ks, kf));
}

/* Which edges carry the heat: each edge's share of sum |q d n_a|, the
 * edges' contributions to the mean heat flux along the axis. */
static void
t_heat(gh_frame *f, long fr, const char *ts)
{
	gh_table *et = gh_table_need(f, "edges");
	uint8_t *kind = gh_u8(et, "kind");
	double *d = gh_f64(et, "d");
	static const char *nn[3] = { "nx", "ny", "nz" }, *qn[3] = { "q_x", "q_y", "q_z" };
	int nb = nbins(), a, k, b, any = 0;
	size_t i;

	for (a = 0; a < 3; a++) {
		gh_col *qc = gh_col_get(et, qn[a]);
		double *n = gh_f64(et, nn[a]), *q, tot = 0, *w;
		if (!qc)
			continue;
		any = 1;
		q = gh_f64(et, qn[a]);
		w = ecalloc(3 * nb, sizeof *w);
		for (i = 0; i < et->nrows; i++) {
			double c = fabs(q[i] * d[i] * n[i]);
			w[(kind[i] == 1 ? 0 : 1) * nb + bin_of(n[i])] += c;
			tot += c;
		}
		for (k = 0; k < 2; k++)
			for (b = 0; b < nb; b++)
				fprintf(row(T_HEAT, fr, ts, "axis\ttheta_lo\ttheta_hi\tkind\theat_share"),
				    "%c\t%.17g\t%.17g\t%s\t%.17g\n", 'x' + a, b * bin,
				    fmin(90, (b + 1) * bin), k ? "near" : "contact",
				    tot > 0 ? w[k * nb + b] / tot : 0);
		free(w);
	}
	if (!any)
		eprintf("frame %ld: --heat needs gh-solve --temps upstream", fr);
}

static void
process(gh_frame *f, long fr)
{
	gh_table *pt = gh_table_need(f, "particles"), *et = gh_table_get(f, "edges");
	const char *ts = gh_meta_get(f, "timestep");
	double box[6], *xyz[3], n = 0;

	xyz[0] = gh_f64(pt, "x"); xyz[1] = gh_f64(pt, "y"); xyz[2] = gh_f64(pt, "z");
	if (!pt->nrows)
		eprintf("frame %ld: no particles", fr);
	sample_box(&plates, pt->nrows, xyz, gh_f64(pt, "r"), box);
	if (want[T_SAMPLE] || want[T_BOUNDS])
		n = porosity(pt, et, box);
	if (want[T_SAMPLE]) t_sample(f, fr, ts, box, n);
	if (want[T_COORD]) t_coord(f, fr, ts);
	if (want[T_ORIENT]) t_orient(f, fr, ts);
	if (want[T_FABRIC]) t_fabric(f, fr, ts);
	if (want[T_BOUNDS]) t_bounds(f, fr, ts, n);
	if (want[T_HEAT]) t_heat(f, fr, ts);
}

int
main(int argc, char **argv)
{
	int i, t;

	std_options(argc, argv, usage);
	scene_default(&scene);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		int hit = 0;
		for (t = 0; t < NTAB; t++)
			if (!strncmp(a, "--", 2) && !strcmp(a + 2, tname[t]))
				want[t] = hit = 1;
		if (hit)
			continue;
		if (!strcmp(a, "--all")) for (t = 0; t < NTAB - 1; t++) want[t] = 1;
		else if (!strcmp(a, "--bin")) {
			bin = opt_double(a, v);
			i++;
			if (!(bin > 0 && bin <= 90))
				usage_error("--bin: degrees in (0, 90]");
		} else if (!strcmp(a, "--box")) { plates_option(&plates, a, v); i++; }
		else if (!strcmp(a, "-o") && v) { prefix = v; i++; }
		else if (scene_option(&scene, argc, argv, &i)) continue;
		else usage_error("unknown option '%s'", a);
	}
	for (t = 0; t < NTAB; t++)
		nwant += want[t];
	if (!nwant)
		usage_error("choose a table: --sample --coord --orient --fabric --bounds --heat");
	for (t = 0; t < NTAB; t++) {
		char path[4096];
		tout[t] = stdout;
		if (!want[t] || !prefix)
			continue;
		snprintf(path, sizeof path, "%s.%s.tsv", prefix, tname[t]);
		if (!(tout[t] = fopen(path, "w")))
			eprintf("%s: cannot open:", path);
	}
	gh_filter(process, 0, NULL);
	for (t = 0; t < NTAB; t++)
		if (tout[t] != stdout && (fflush(tout[t]) == EOF || fclose(tout[t]) == EOF))
			eprintf("write error on %s tsv:", tname[t]);
	close_stdout();
	return 0;
}
