/* gh-stats: the fabric and the bounds of every frame, as TSV tables. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "[--sample] [--coord] [--orient] [--fabric] [--bounds] [--heat] [--all]\n"
    "       [--bin DEG] [--box xlo,...,zhi] [-s scene] [--set key=value] [-o PREFIX]\n"
    "       [-H] [FILE]";

enum { T_SAMPLE, T_COORD, T_ORIENT, T_FABRIC, T_BOUNDS, T_HEAT, NTAB };
static const char *tname[NTAB] = { "sample", "coord", "orient", "fabric", "bounds", "heat" };

enum { O_TABLE = 1, O_ALL = O_TABLE + NTAB, O_BIN, O_BOX, O_OUT, O_SCENE };
static const gh_option options[] = {
	{ "--sample", O_TABLE + T_SAMPLE, NULL },
	{ "--coord", O_TABLE + T_COORD, NULL },
	{ "--orient", O_TABLE + T_ORIENT, NULL },
	{ "--fabric", O_TABLE + T_FABRIC, NULL },
	{ "--bounds", O_TABLE + T_BOUNDS, NULL },
	{ "--heat", O_TABLE + T_HEAT, NULL },
	{ "--all", O_ALL, NULL },
	{ "--bin", O_BIN, "DEG" },
	{ "--box", O_BOX, "xlo,...,zhi" },
	{ "-o", O_OUT, "PREFIX" },
	{ "-s|--set", O_SCENE, "SCENE" },
	{ NULL, 0, NULL }
};

typedef struct {
	int want[NTAB], nwant, header_done[NTAB];
	FILE *tout[NTAB];
	const char *prefix;
	double bin;
	gh_plates plates;
	gh_scene_args scene;
	double len0[3];          /* box extents of the first frame */
	int have_len0;
	long frame;              /* this frame's index in gh-read's input */
	const char *source;      /* and its file */
} ctx;

/* the line's leading fields: table name (when several share stdout), frame
 * (its number in gh-read's input), timestep; the row ends with endrow() */
static FILE *
row(ctx *c, int t, long frame, const char *ts, const char *header)
{
	FILE *fp = c->tout[t];
	int lead = !c->prefix && c->nwant > 1;

	if (!c->header_done[t]++ && !opt_noheader)
		fprintf(fp, "%sframe\ttimestep\t%s\tsource\n", lead ? "table\t" : "",
		    header);
	if (lead)
		fprintf(fp, "%s\t", tname[t]);
	fprintf(fp, "%ld\t%s\t", c->frame >= 0 ? c->frame : frame, ts);
	return fp;
}

/* the last field, what identifies the row beside frame and timestep */
static void
endrow(const ctx *c, FILE *fp)
{
	fprintf(fp, "\t%s\n", c->source);
}

static void
t_sample(ctx *c, gh_net *N, long fr, const char *ts, const double box[6], double n)
{
	double L[3], e[3], v = 1, v0 = 1;
	FILE *fp;
	int a;

	for (a = 0; a < 3; a++)
		L[a] = box[2 * a + 1] - box[2 * a];
	if (!c->have_len0++)
		memcpy(c->len0, L, sizeof L);
	for (a = 0; a < 3; a++) {
		e[a] = (c->len0[a] - L[a]) / c->len0[a];
		v *= L[a];
		v0 *= c->len0[a];
	}
	fp = row(c, T_SAMPLE, fr, ts, "n_particles\txlo\txhi\tylo\tyhi\tzlo\tzhi\t"
	    "lx\tly\tlz\te_xx\te_yy\te_zz\te_vol\tporosity");
	fprintf(fp, "%zu", N->np);
	for (a = 0; a < 6; a++)
		fprintf(fp, "\t%.17g", box[a]);
	for (a = 0; a < 3; a++)
		fprintf(fp, "\t%.17g", L[a]);
	fprintf(fp, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", e[0], e[1], e[2],
	    (v0 - v) / v0, n);
	endrow(c, fp);
}

static void
t_coord(ctx *c, gh_net *N, long fr, const char *ts)
{
	size_t np = N->np, i, nc = 0, nn = 0, n0 = 0, n1 = 0;
	size_t *cnt = ecalloc(np ? np : 1, sizeof *cnt);
	FILE *fp;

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
	fp = row(c, T_COORD, fr, ts, "n_particles\tn_contacts\tn_near\tz_contact\t"
	    "z_near\tz_mech\tn_rattlers");
	fprintf(fp, "%zu\t%zu\t%zu\t%.17g\t%.17g\t%.17g\t%zu",
	    np, nc, nn, np ? 2.0 * nc / np : 0, np ? 2.0 * nn / np : 0,
	    z_mech(np, nc, n0, n1), n0 + n1);
	endrow(c, fp);
}

static int
nbins(const ctx *c)
{
	return (int)ceil(90 / c->bin - 1e-9);
}

static int
bin_of(const ctx *c, double cosv)
{
	double th = acos(fmin(1, fabs(cosv))) * 180 / M_PI;
	int b = (int)(th / c->bin);

	return b >= nbins(c) ? nbins(c) - 1 : b;
}

static void
t_orient(ctx *c, gh_frame *f, gh_net *N, long fr, const char *ts)
{
	gh_col *rc = gh_col_get(need_table(f, fr, GH_EDGES), "R");
	double *R = rc && rc->type == GH_F64 ? rc->data : NULL;
	int nb = nbins(c), a, k, b;
	size_t i;

	for (a = 0; a < 3; a++) {
		double *n = N->n[a];
		for (k = 1; k <= 2; k++) {
			size_t *cnt = ecalloc(nb, sizeof *cnt), tot = 0;
			double *sr = ecalloc(nb, sizeof *sr);
			for (i = 0; i < N->ne; i++) {
				if (N->kind[i] != k)
					continue;
				b = bin_of(c, n[i]);
				cnt[b]++;
				tot++;
				if (R)
					sr[b] += R[i];
			}
			for (b = 0; b < nb; b++) {
				FILE *fp = row(c, T_ORIENT, fr, ts, "axis\ttheta_lo\ttheta_hi\t"
				    "kind\tcount\tfraction\tmean_R");
				fprintf(fp, "%c\t%.17g\t%.17g\t%s\t%zu\t%.17g\t", 'x' + a, b * c->bin,
				    fmin(90, (b + 1) * c->bin), k == 1 ? "contact" : "near", cnt[b],
				    tot ? (double)cnt[b] / tot : 0);
				if (R && cnt[b])
					fprintf(fp, "%.17g", sr[b] / cnt[b]);
				else
					fprintf(fp, "nan");
				endrow(c, fp);
			}
			free(cnt);
			free(sr);
		}
	}
}

static void
t_fabric(ctx *c, gh_net *N, long fr, const char *ts)
{
	double F[3][3] = { { 0 } }, w[3], v[3][3], an;
	size_t i, nc = 0;
	int a, b;
	FILE *fp;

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
	sym3_eigen(F, w, v);
	fp = row(c, T_FABRIC, fr, ts, "n_contacts\tF_xx\tF_xy\tF_xz\tF_yy\tF_yz\tF_zz\t"
	    "lambda_1\tlambda_2\tlambda_3\tv1_x\tv1_y\tv1_z\tv3_x\tv3_y\tv3_z\tanisotropy");
	fprintf(fp, "%zu\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t"
	    "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", nc, F[0][0], F[0][1],
	    F[0][2], F[1][1], F[1][2], F[2][2], w[0], w[1], w[2], v[0][0], v[1][0],
	    v[2][0], v[0][2], v[1][2], v[2][2], an);
	endrow(c, fp);
}

/* the k_s, k_f of the frame's scene with -s/--set; refused before any
 * table of the frame is printed (a refusal is one line, no half frame) */
static void
bounds_k(ctx *c, gh_frame *f, long fr, const gh_net *N, double *ks, double *kf)
{
	gh_scene s;
	gh_physics p;
	char changed[1024];
	int32_t *type;

	if (scene_for_frame(f, &c->scene, &s, changed, sizeof changed) < 0 ||
	    scene_resolve(&s, 1e-3, &p))
		eprintf("frame %ld: %s", fr, tool_error());
	if (!(p.kf > 0))
		eprintf("frame %ld: bounds need a gas (k_f > 0)", fr);
	frame_scene(f, fr, &c->scene, &s);    /* says an override once */
	/* several materials: the volume-weighted solid (gh-stats(1)) */
	if (!(type = particle_types(gh_table_get(f, GH_PARTICLES))))
		eprintf("frame %ld: %s", fr, tool_error());
	*ks = scene_mean_ks(&p, N->np, type, N->r);
	free(type);
	*kf = p.kf;
}

static void
t_bounds(ctx *c, long fr, const char *ts, double n, double ks, double kf)
{
	FILE *fp;

	fp = row(c, T_BOUNDS, fr, ts, "porosity\tk_s\tk_f\tseries\tparallel\t"
	    "geometric\ths_upper\ths_lower\tself_consistent");
	fprintf(fp, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", n, ks, kf,
	    bound_series(n, ks, kf), bound_parallel(n, ks, kf),
	    bound_geometric(n, ks, kf), bound_hs(1 - n, ks, kf), bound_hs(n, kf, ks),
	    bound_self_consistent(n, ks, kf));
	endrow(c, fp);
}

/* Which edges carry the heat: each edge's share of sum |q d n_a|, the
 * edges' contributions to the mean heat flux along the axis. */
static void
t_heat(ctx *c, gh_frame *f, gh_net *N, long fr, const char *ts)
{
	gh_table *et = need_table(f, fr, GH_EDGES);
	static const char *qn[3] = { "q_x", "q_y", "q_z" };
	int nb = nbins(c), a, k, b, any = 0;
	size_t i;

	for (a = 0; a < 3; a++) {
		double *n = N->n[a], *q, tot = 0, *w;
		if (!gh_col_get(et, qn[a]))
			continue;
		any = 1;
		q = need_col(gh_f64(et, qn[a]), fr);
		w = ecalloc(3 * nb, sizeof *w);
		for (i = 0; i < N->ne; i++) {
			double cq = fabs(q[i] * N->d[i] * n[i]);
			w[(N->kind[i] == 1 ? 0 : 1) * nb + bin_of(c, n[i])] += cq;
			tot += cq;
		}
		for (k = 0; k < 2; k++)
			for (b = 0; b < nb; b++)
				{
					FILE *fp = row(c, T_HEAT, fr, ts, "axis\ttheta_lo\t"
					    "theta_hi\tkind\theat_share");
					fprintf(fp, "%c\t%.17g\t%.17g\t%s\t%.17g", 'x' + a,
					    b * c->bin, fmin(90, (b + 1) * c->bin), k ? "near" :
					    "contact", tot > 0 ? w[k * nb + b] / tot : 0);
					endrow(c, fp);
				}
		free(w);
	}
	if (!any)
		eprintf("frame %ld: --heat needs gh-solve --temps upstream", fr);
}

static int
process(gh_frame *f, long fr, void *arg)
{
	ctx *c = arg;
	const char *ts = timestep(f);
	int edges = gh_table_get(f, GH_EDGES) != NULL, *want = c->want;
	double box[6], n = 0, ks = 0, kf = 0;
	gh_net N;

	c->frame = frame_index(f, fr);
	c->source = frame_source(f);
	/* the edges only where a table needs them (and then checked) */
	view(f, fr, edges ? NET_GEOM : 0, &N);
	sample_box(&c->plates, N.np, N.xyz, N.r, box);
	{
		double v = 1;
		int k;
		for (k = 0; k < 3; k++) {
			double L = box[2 * k + 1] - box[2 * k];
			if (!(L > 0) || !isfinite(L))
				eprintf("frame %ld: the sample box along %c, [%g, %g], is not "
				    "a finite positive length", fr, 'x' + k, box[2 * k],
				    box[2 * k + 1]);
			v *= L;
		}
		if (!(v > 0) || !isfinite(v))
			eprintf("frame %ld: the sample box's volume %g under- or "
			    "overflows", fr, v);
	}
	if ((want[T_SAMPLE] || want[T_BOUNDS]) && gh_porosity(f, &N, box, &n))
		eprintf("frame %ld: %s", fr, tool_error());
	if (want[T_COORD] || want[T_ORIENT] || want[T_FABRIC] || want[T_HEAT])
		view(f, fr, NET_GEOM | NET_NORMAL | NET_KIND, &N);
	if (want[T_BOUNDS])
		bounds_k(c, f, fr, &N, &ks, &kf);
	if (want[T_HEAT]) {
		gh_table *et = need_table(f, fr, GH_EDGES);
		if (!gh_col_get(et, "q_x") && !gh_col_get(et, "q_y") && !gh_col_get(et, "q_z"))
			eprintf("frame %ld: --heat needs gh-solve --temps upstream", fr);
	}
	if (want[T_SAMPLE]) t_sample(c, &N, fr, ts, box, n);
	if (want[T_COORD]) t_coord(c, &N, fr, ts);
	if (want[T_ORIENT]) t_orient(c, f, &N, fr, ts);
	if (want[T_FABRIC]) t_fabric(c, &N, fr, ts);
	if (want[T_BOUNDS]) t_bounds(c, fr, ts, n, ks, kf);
	if (want[T_HEAT]) t_heat(c, f, &N, fr, ts);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	int o, t, has_bin = 0;
	gh_args a;

	memset(&c, 0, sizeof c);
	c.bin = 10;
	c.plates = (gh_plates)GH_PLATES_DEFAULT;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_ALL:
			for (t = 0; t < NTAB - 1; t++)
				c.want[t] = 1;
			break;
		case O_BIN:
			c.bin = opt_double(&a);
			/* 9000 bins at most: the table's rows are bounded */
			if (!(c.bin >= 0.01 && c.bin <= 90))
				usage_error("--bin: degrees in [0.01, 90], not %s", a.arg);
			has_bin = 1;
			break;
		case O_BOX: opt_plates(&a, &c.plates); break;
		case O_OUT: c.prefix = a.arg; break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_OPERAND: opt_input(&a); break;
		default:
			if (o >= O_TABLE && o < O_TABLE + NTAB)
				c.want[o - O_TABLE] = 1;
			else
				usage_error("unexpected argument '%s'", a.arg);
		}
	for (t = 0; t < NTAB; t++)
		c.nwant += c.want[t];
	if (!c.nwant)
		usage_error("choose a table: --sample --coord --orient --fabric --bounds --heat");
	if (has_bin && !c.want[T_ORIENT] && !c.want[T_HEAT])
		usage_error("--bin is for --orient and --heat");
	for (t = 0; t < NTAB; t++) {
		char path[4096];
		c.tout[t] = stdout;
		if (!c.want[t] || !c.prefix)
			continue;
		snprintf(path, sizeof path, "%s.%s.tsv", c.prefix, tname[t]);
		if (!(c.tout[t] = fopen(path, "w")))
			eprintf("%s: cannot open:", path);
	}
	filter(process, &c, 0, NULL);
	for (t = 0; t < NTAB; t++)
		if (c.tout[t] != stdout && (fflush(c.tout[t]) == EOF || fclose(c.tout[t]) == EOF))
			eprintf("write error on %s tsv:", tname[t]);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
