/* gh-neighbors: contacts and near-contacts of every frame, by cell list. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "[--cutoff C] [--contacts-only] [--periodic AXES|none] [-s scene] "
    "[--set key=value] ... [--progress] [FILE]";

enum { O_CUTOFF = 1, O_CONTACTS, O_PERIODIC, O_SCENE };
static const gh_option options[] = {
	{ "--cutoff", O_CUTOFF, "C" },
	{ "--contacts-only", O_CONTACTS, NULL },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "-s|--set", O_SCENE, "SCENE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

typedef struct {
	gh_scene_args scene;    /* --cutoff is the last of them */
	int contacts_only;
	int periodic;           /* -1: from the dump */
} ctx;

/* ---- tilted periodic cells (LAMMPS' triclinic boxes) ----------------------
 * The cell's edge vectors are the columns of H: a = (lx, 0, 0), b = (xy, ly,
 * 0), c = (xz, yz, lz); x = lo + H s.  Every particle is wrapped into the
 * cell (s in [0, 1) along the periodic axes), its images within reach of
 * the cell (s + shift in [-w, 1 + w)) are added as ghosts, the whole set is
 * searched as walled, and each pair is kept once: from its lower index's
 * real particle, whose partner (real or image) gives d, h and the normal. */

static void
frac(double H[3][3], const double lo[3], const double x[3], double s[3])
{
	s[2] = (x[2] - lo[2]) / H[2][2];
	s[1] = (x[1] - lo[1] - H[1][2] * s[2]) / H[1][1];
	s[0] = (x[0] - lo[0] - H[0][1] * s[1] - H[0][2] * s[2]) / H[0][0];
}

static int
cmp_pair(const void *a, const void *b)
{
	const gh_pair *p = a, *q = b;

	return p->i != q->i ? (p->i > q->i) - (p->i < q->i) : (p->j > q->j) - (p->j < q->j);
}

static void
tilted_search(gh_frame *f, long frameno, const gh_net *N, const int per[3],
    double cut, gh_pairs *E)
{
	double dm[6], t[3], H[3][3] = { { 0 } }, lo[3], xlo[3], xhi[3], rmax = 0, w[3];
	double *xs[3], *rs, V, reach;
	size_t *orig, n = 0, cap, i, k;
	gh_pairs X;
	int a, sh[3], zero[3] = { 0, 0, 0 };

	if (gh_meta_domain(f, dm) <= 0)
		eprintf("frame %ld: a tilted periodic cell needs the frame's domain", frameno);
	frame_tilt(f, frameno, t);
	for (a = 0; a < 3; a++) {
		lo[a] = dm[2 * a];
		H[a][a] = dm[2 * a + 1] - dm[2 * a];
		if (!(H[a][a] > 0))
			eprintf("frame %ld: the domain along %c has length %g", frameno,
			    'x' + a, H[a][a]);
	}
	H[0][1] = t[0]; H[0][2] = t[1]; H[1][2] = t[2];
	V = H[0][0] * H[1][1] * H[2][2];
	for (i = 0; i < N->np; i++)
		rmax = fmax(rmax, N->r[i]);
	reach = (2 + cut) * rmax;
	/* the distance between the faces normal to s_a: V / |other two x| */
	for (a = 0; a < 3; a++) {
		int b = (a + 1) % 3, c = (a + 2) % 3;
		double u[3] = { H[0][b], H[1][b], H[2][b] }, v[3] = { H[0][c], H[1][c], H[2][c] };
		double x0 = u[1] * v[2] - u[2] * v[1], x1 = u[2] * v[0] - u[0] * v[2],
		    x2 = u[0] * v[1] - u[1] * v[0];
		w[a] = reach / (V / sqrt(x0 * x0 + x1 * x1 + x2 * x2));
		if (per[a] && !(w[a] < 0.5))
			eprintf("frame %ld: the tilted cell is %.3g m across along %c, less "
			    "than twice the search range %.3g m", frameno,
			    V / sqrt(x0 * x0 + x1 * x1 + x2 * x2), 'x' + a, reach);
	}
	cap = 2 * N->np + 16;
	for (a = 0; a < 3; a++)
		xs[a] = emalloc(cap * sizeof *xs[a]);
	rs = emalloc(cap * sizeof *rs);
	orig = emalloc(cap * sizeof *orig);
	/* the real particles first, wrapped into the cell, then the images */
	for (k = 0; k < 2; k++)
		for (i = 0; i < N->np; i++) {
			double x[3] = { N->xyz[0][i], N->xyz[1][i], N->xyz[2][i] }, s[3];
			frac(H, lo, x, s);
			for (a = 0; a < 3; a++)
				if (per[a])
					s[a] -= floor(s[a]);
			for (sh[0] = -per[0]; sh[0] <= per[0]; sh[0]++)
			for (sh[1] = -per[1]; sh[1] <= per[1]; sh[1]++)
			for (sh[2] = -per[2]; sh[2] <= per[2]; sh[2]++) {
				double q[3];
				int in = 1, ghost = sh[0] || sh[1] || sh[2];
				if (ghost != (int)k)
					continue;
				for (a = 0; a < 3; a++) {
					q[a] = s[a] + sh[a];
					in &= !per[a] || (q[a] >= -w[a] && q[a] < 1 + w[a]);
				}
				if (!in)
					continue;
				if (n == cap) {
					cap *= 2;
					for (a = 0; a < 3; a++)
						xs[a] = ereallocarray(xs[a], cap, sizeof *xs[a]);
					rs = ereallocarray(rs, cap, sizeof *rs);
					orig = ereallocarray(orig, cap, sizeof *orig);
				}
				for (a = 0; a < 3; a++)
					xs[a][n] = lo[a] + H[a][0] * q[0] + H[a][1] * q[1] +
					    H[a][2] * q[2];
				rs[n] = N->r[i];
				orig[n++] = i;
			}
		}
	for (a = 0; a < 3; a++) {
		xlo[a] = INFINITY;
		xhi[a] = -INFINITY;
		for (i = 0; i < n; i++) {
			xlo[a] = fmin(xlo[a], xs[a][i]);
			xhi[a] = fmax(xhi[a], xs[a][i]);
		}
	}
	if (gh_neighbors(n, xs, rs, xlo, xhi, zero, cut, &X))
		eprintf("frame %ld: %s", frameno, gh_error());
	if (X.skipped)
		eprintf("frame %ld: coincident or nested spheres in a tilted cell: not "
		    "supported", frameno);
	memset(E, 0, sizeof *E);
	E->e = emalloc((X.n ? X.n : 1) * sizeof *E->e);
	for (k = 0; k < X.n; k++) {
		gh_pair p = X.e[k];
		size_t oa = orig[p.i], ob = orig[p.j];
		int flip = ob < oa;
		if (oa == ob)
			eprintf("frame %ld: particle %zu touches its own image: the tilted "
			    "cell is too small", frameno, oa);
		/* kept from the real particle of the lower original index */
		if ((size_t)(flip ? p.j : p.i) >= N->np)
			continue;
		if (flip) {
			p.n[0] = -p.n[0]; p.n[1] = -p.n[1]; p.n[2] = -p.n[2];
		}
		p.i = (int32_t)(flip ? ob : oa);
		p.j = (int32_t)(flip ? oa : ob);
		E->e[E->n++] = p;
	}
	qsort(E->e, E->n, sizeof *E->e, cmp_pair);
	for (k = 1; k < E->n; k++)
		if (E->e[k].i == E->e[k - 1].i && E->e[k].j == E->e[k - 1].j)
			eprintf("frame %ld: particles %d and %d touch twice (two images): the "
			    "tilted cell is too small", frameno, E->e[k].i, E->e[k].j);
	gh_pairs_free(&X);
	for (a = 0; a < 3; a++)
		free(xs[a]);
	free(rs);
	free(orig);
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_table *et;
	gh_net N;
	size_t k;
	double lo[3], hi[3], cut, tilt[3];
	int per[3], a, pmask;
	gh_scene s;
	gh_physics phys;
	gh_pairs E;
	gh_nbinfo nb = { 0 };
	int32_t *ci, *cj;
	double *cd, *ch, *crc, *cn[3];
	uint8_t *kind;
	int had;

	view(f, frameno, 0, &N);
	had = gh_meta_get(f, "scene") != NULL;
	frame_physics(f, frameno, &c->scene, &s, &phys);
	cut = c->contacts_only || !scene_wants_near(&phys) ? 0 : s.cutoff;
	if (gh_meta_boundary(f, &pmask) < 0)
		eprintf("frame %ld: %s", frameno, gh_error());
	if (c->periodic >= 0)
		pmask = c->periodic;
	for (a = 0; a < 3; a++)
		per[a] = pmask >> a & 1;
	if (pmask && frame_tilt(f, frameno, tilt))
		tilted_search(f, frameno, &N, per, cut, &E);
	else if (gh_search_box(f, per, N.np, N.xyz, lo, hi) ||
	    gh_neighbors(N.np, N.xyz, N.r, lo, hi, per, cut, &E))
		eprintf("frame %ld: %s", frameno, gh_error());

	et = add_table(f, GH_EDGES, E.n);
	ci = add_col(et, "i", GH_I32);
	cj = add_col(et, "j", GH_I32);
	cd = add_col(et, "d", GH_F64);
	ch = add_col(et, "h", GH_F64);
	crc = add_col(et, "rc", GH_F64);
	for (a = 0; a < 3; a++)
		cn[a] = add_col(et, gh_normal_col[a], GH_F64);
	kind = add_col(et, "kind", GH_U8);
	/* the particle columns: gh_table_add may have moved the tables */
	view(f, frameno, 0, &N);
	for (k = 0; k < E.n; k++) {
		const gh_pair *e = &E.e[k];
		ci[k] = e->i; cj[k] = e->j;
		cd[k] = e->d; ch[k] = e->h;
		crc[k] = contact_radius_geom(e->d, N.r[e->i], N.r[e->j]);
		for (a = 0; a < 3; a++)
			cn[a][k] = e->n[a];
		kind[k] = e->h < 0 ? 1 : 2;
		nb.contacts += e->h < 0;
	}
	if (E.skipped)
		weprintf("frame %ld: skipped %zu pairs of coincident or nested spheres",
		    frameno, E.skipped);
	nb.cutoff = cut;
	nb.periodic = per[0] | per[1] << 1 | per[2] << 2;
	nb.near = E.n - nb.contacts;
	nb.skipped = E.skipped;
	gh_meta_set_neighbors(f, &nb);
	/* the scene searched for travels on when it was given (or came) */
	if (had || c->scene.n)
		gh_meta_set_scene(f, &s, &phys);
	gh_history_add(f, "cutoff=%g%s", cut, c->contacts_only ? " contacts-only" : "");
	progress("frame %ld: %zu particles, %zu contacts, %zu near-contacts",
	    frameno, N.np, nb.contacts, nb.near);
	gh_pairs_free(&E);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c = { { 0 }, 0, -1 };
	const char *cutoff = NULL;
	gh_args a;
	int o;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_CUTOFF:
			if (!(opt_double(&a) >= 0 && opt_double(&a) <= GH_MAX_CUTOFF))
				usage_error("--cutoff must be in [0, %d] (r_ij)", GH_MAX_CUTOFF);
			cutoff = a.arg;
			break;
		case O_CONTACTS: c.contacts_only = 1; break;
		case O_PERIODIC:
			if ((c.periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz, or none");
			break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	if (cutoff) {             /* --cutoff wins over any scene's cutoff */
		char kv[128];
		snprintf(kv, sizeof kv, "cutoff=%s", cutoff);
		if (scene_args_set(&c.scene, kv))
			usage_error("%s", gh_error());
	}
	refuse_tty_stdout();
	filter(process, &c, 1, NULL);
	scene_args_free(&c.scene);
	close_stdout();
	return 0;
}
