/* The directed stage (gh-directed, granheat_directed): the directed network
 * thermal resistance R of a frame along axes (gh-physics(7)), a periodic
 * cell's coordinates wrapped into it first, the resistors as tables. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "stage.h"

/* the resistors of every axis as the tables paths and path_nodes */
static int
write_paths(gh_frame *f, const gh_paths P[3])
{
	gh_table *t, *tn;
	int32_t *pa, *pp, *pk, *pj, *pi, *po, *na, *nb, *nc, *nd;
	size_t n = 0, m = 0, row = 0, node = 0, k, i;
	double *pr;
	int ax;

	for (ax = 0; ax < 3; ax++)
		for (k = 0, n += P[ax].n; k < P[ax].n; k++)
			m += P[ax].p[k].n;
	if (!(t = gh_table_add(f, "paths", n)) ||
	    !(pa = gh_col_add(t, "axis", GH_I32)) || !(pp = gh_col_add(t, "path", GH_I32)) ||
	    !(pk = gh_col_add(t, "kind", GH_I32)) || !(pj = gh_col_add(t, "joins", GH_I32)) ||
	    !(pi = gh_col_add(t, "hops", GH_I32)) || !(pr = gh_col_add(t, "R", GH_F64)) ||
	    !(po = gh_col_add(t, "inlet", GH_I32)))
		return -1;
	if (!(tn = gh_table_add(f, "path_nodes", m)) ||
	    !(na = gh_col_add(tn, "axis", GH_I32)) || !(nb = gh_col_add(tn, "path", GH_I32)) ||
	    !(nc = gh_col_add(tn, "pos", GH_I32)) || !(nd = gh_col_add(tn, "particle", GH_I32)))
		return -1;
	for (ax = 0; ax < 3; ax++)
		for (k = 0; k < P[ax].n; k++, row++) {
			const gh_path *p = &P[ax].p[k];
			pa[row] = ax; pp[row] = (int32_t)k; pk[row] = p->kind;
			pj[row] = p->joins; pi[row] = (int32_t)p->n - 1; pr[row] = p->R;
			po[row] = p->nodes[0];
			for (i = 0; i < p->n; i++, node++) {
				na[node] = ax; nb[node] = (int32_t)k;
				nc[node] = (int32_t)i; nd[node] = p->nodes[i];
			}
		}
	return 0;
}

/* unwrapped coordinates (dumps with xu yu zu) wrapped into the cell along
 * the periodic axes: the plates and the direction of every edge are those
 * of the wrapped sample.  Returns the arrays to free (NULL where the view's
 * own coordinates serve). */
static double *
wrap_axis(const gh_net *N, int ax, const double dm[6])
{
	double lo = dm[2 * ax], L = dm[2 * ax + 1] - dm[2 * ax], *w = NULL;
	const double *x = N->xyz[ax];
	size_t i;

	for (i = 0; i < N->np; i++)
		if (x[i] < lo || x[i] >= lo + L)
			break;
	if (i == N->np)
		return NULL;        /* inside the cell already: unchanged, bit for bit */
	w = emalloc(N->np * sizeof *w);
	for (i = 0; i < N->np; i++) {
		w[i] = x[i] - L * floor((x[i] - lo) / L);
		if (w[i] >= lo + L)     /* rounding at the high face */
			w[i] -= L;
		if (w[i] < lo)
			w[i] = lo;
	}
	return w;
}

int
gh_directed_check(int ax, const gh_directed_result *res)
{
	if (!res->nres)
		gh_warn("axis %c: no directed path from inlet to outlet: R = inf",
		    'x' + ax);
	if (isnan(res->R) || (isinf(res->R) && res->nres) || !isfinite(res->mean_hops))
		return gh_fail("axis %c: R = %g, mean_hops = %g: not a number", 'x' + ax,
		    res->R, res->mean_hops);
	return 0;
}

/* an axis' computation, on its own thread or the stage's */
typedef struct {
	const gh_net *N;
	int ax, mode;
	double period;
	signed char *role;
	size_t nin, nout;
	gh_directed_result res;
	gh_paths *P;
	gh_directed_ws ws;      /* kept for its next axis */
	const char *name;       /* the messages' program name */
} axis_job;

static void *
axis_run(void *arg)
{
	axis_job *j = arg;

	argv0 = j->name;
	gh_directed_axis(j->N, j->ax, j->role, j->nin, j->nout, j->period, j->mode,
	    &j->res, j->P, &j->ws);
	return NULL;
}

/* the axes at once: every core, at most one an axis (o->threads: that) */
static int
axis_threads(const gh_directed_opts *o, int naxes)
{
	long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
	int t = o->threads > 0 ? o->threads : ncpu > 0 ? (int)ncpu : 1;

	return t < naxes ? t : naxes > 0 ? naxes : 1;
}

/* the next batch of axes from sel[i]: their plates, up to nt of them, the
 * first that is refused ending it (its message in msg, *refused set) */
static int
axis_batch(const gh_directed_opts *o, const gh_net *N, int pmask, const double dm[6],
    const double box[6], const int *sel, int ns, int i, int nt, axis_job *J,
    gh_paths P[3], char *msg, size_t len, int *refused)
{
	int nb;

	*refused = 0;
	for (nb = 0; nb < nt && i + nb < ns; nb++) {
		axis_job *j = &J[nb];
		int ax = sel[i + nb];
		j->N = N;
		j->ax = ax;
		j->mode = o->mode;
		j->P = &P[ax];
		j->name = argv0;
		j->period = pmask >> ax & 1 ? dm[2 * ax + 1] - dm[2 * ax] : 0;
		plates_roles(&o->plates, ax, N->np, N->xyz, N->r, box, j->role, &j->nin,
		    &j->nout);
		if (gh_plates_check(&o->plates, ax, N, box, j->role, j->nin, j->nout)) {
			snprintf(msg, len, "%s", gh_error());
			*refused = 1;
			break;
		}
	}
	return nb;
}

/* the axes, on the wrapped view: a batch of them at once on threads (each
 * axis is computed alone, so R is the same on any number of them), then
 * their results to the hook in axis order, then a refused axis' error */
static int
directed_axes(const gh_directed_opts *o, const gh_net *N, int pmask,
    const double dm[6], gh_paths P[3])
{
	gh_directed_event ev;
	axis_job J[3];
	pthread_t tid[3];
	int started[3], sel[3], ns = 0, nt, nb, i, k, ax, refused, rc = -1;
	double box[6];
	char msg[1024];

	for (ax = 0; ax < 3; ax++)
		if (o->axes[ax])
			sel[ns++] = ax;
	nt = axis_threads(o, ns);
	memset(J, 0, sizeof J);
	for (k = 0; k < nt; k++)
		J[k].role = emalloc(N->np ? N->np : 1);
	sample_box(&o->plates, N->np, N->xyz, N->r, box);
	ev.N = N;
	ev.box = box;
	for (i = 0; i < ns; i += nb) {
		nb = axis_batch(o, N, pmask, dm, box, sel, ns, i, nt, J, P, msg,
		    sizeof msg, &refused);
		for (k = 1; k < nb; k++)
			started[k] = !pthread_create(&tid[k], NULL, axis_run, &J[k]);
		for (k = 0; k < nb; k++)
			if (k == 0 || !started[k])
				axis_run(&J[k]);
		for (k = 1; k < nb; k++)
			if (started[k])
				pthread_join(tid[k], NULL);
		for (k = 0; k < nb; k++) {
			ev.ax = J[k].ax;
			ev.nin = J[k].nin;
			ev.nout = J[k].nout;
			ev.res = &J[k].res;
			if (o->hook && o->hook(o->hook_ctx, &ev))
				goto done;
		}
		if (refused) {
			gh_fail("axis %c: %s", 'x' + sel[i + nb], msg);
			goto done;
		}
	}
	rc = 0;
done:
	for (k = 0; k < nt; k++) {
		gh_directed_ws_free(&J[k].ws);
		free(J[k].role);
	}
	return rc;
}

int
gh_stage_directed(gh_frame *f, const gh_directed_opts *o)
{
	gh_net N;
	double dm[6], *wrapped[3] = { NULL, NULL, NULL }, *own[3];
	gh_paths P[3] = { { 0 } };
	int ax, pmask = gh_frame_periodic(f), rc = -1;

	if (pmask && gh_refuse_tilt(f, GH_ABOUT_DIRECTED,
	    "the directed resistance on a periodic cell"))
		return -1;
	if (gh_net_view(f, NET_R | NET_GEOM | NET_NORMAL, &N))
		return -1;
	if (gh_sample_cell(f, pmask, &o->plates, &N, dm))   /* the domain checked */
		goto done;
	for (ax = 0; ax < 3; ax++) {
		own[ax] = N.xyz[ax];
		if (pmask >> ax & 1 && (wrapped[ax] = wrap_axis(&N, ax, dm)))
			N.xyz[ax] = wrapped[ax];
	}
	rc = directed_axes(o, &N, pmask, dm, P);
	for (ax = 0; ax < 3; ax++)
		N.xyz[ax] = own[ax];
	if (!rc && o->paths) {
		gh_table_remove(f, "paths");
		gh_table_remove(f, "path_nodes");
		if (!(rc = write_paths(f, P)))
			gh_history_add(f, "mode=%s paths", o->mode == R_ALL ? "all" : "paired");
	}
done:
	for (ax = 0; ax < 3; ax++) {
		free(wrapped[ax]);
		gh_paths_free(&P[ax]);
	}
	gh_net_free(&N);
	return rc;
}
