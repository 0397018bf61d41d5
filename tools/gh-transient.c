/* gh-transient: how a packing heats up, particle temperatures in time. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

/* --solver auto: CG from this many free particles (bench/transient/solver.sh:
 * CG 2 to 7 times faster from 1000 particles, the same field to 1e-8 K) */
#define GH_TRANSIENT_CG_FROM 1000


static const char usage[] =
    "--times LIST [--t0 T|column:NAME] --hold 'AXIS<VALUE[:T]'|'AXIS>VALUE[:T]' ...\n"
    "       [--scheme bdf2|cn|be] [--dt STEP | --tol TOL] [--solver auto|cholmod|cg]\n"
    "       [--cg-tol T] [-s FILE] [--set KEY=VALUE] [-v] [-H] [-o FILE] [--progress]\n"
    "       --times LIST -x|-y|-z [--boundary touch:SKIN|layer:DEPTH] [--box ...]\n"
    "       [--tin T] [--tout T | --gradient G] [--t0 T] [...] [FILE]";

enum { O_TIMES = 1, O_T0, O_HOLD, O_SCHEME, O_DT, O_TOL, O_SOLVER, O_CGTOL,
	O_SCENE, O_AXIS, O_PLATES, O_TIN, O_TOUT, O_GRADIENT, O_VERBOSE, O_OUT,
	O_LAST_OPTION };
static const gh_option options[] = {
	{ "--times", O_TIMES, "LIST" },
	{ "--t0", O_T0, "T|column:NAME" },
	{ "--hold", O_HOLD, "AXIS<VALUE:T" },
	{ "--scheme", O_SCHEME, "bdf2|cn|be" },
	{ "--dt", O_DT, "STEP" },
	{ "--tol", O_TOL, "TOL" },
	{ "--solver", O_SOLVER, "auto|cholmod|cg" },
	{ "--cg-tol", O_CGTOL, "T" },
	{ "-s|--set", O_SCENE, "ARG" },
	{ "-x|-y|-z", O_AXIS, NULL },
	{ "--boundary|--box", O_PLATES, "ARG" },
	{ "--tin", O_TIN, "T" },
	{ "--tout", O_TOUT, "T" },
	{ "--gradient", O_GRADIENT, "G" },
	{ "-v", O_VERBOSE, NULL },
	{ "-o", O_OUT, "FILE" },
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

/* T NaN: held at its initial temperature (--hold without :T) */
typedef struct { int axis; char op; double value, T; const char *text; } hold;

typedef struct {
	double *times;
	size_t nt;
	double t0;
	int have_t0;
	const char *t0col;      /* --t0 column:NAME: the initial field, else NULL */
	hold *holds;
	int nholds, axis, verbose, header_done;
	gh_plates plates;
	double tin, tout, gradient;
	int have_tout;
	gh_scene_args sargs;
	gh_transient_opts op;
	int have_tol;
	FILE *out;
	/* the frame being integrated */
	gh_frame *f;
	long frameno;
	const gh_net *N;
	const double *C, *T0;
	const unsigned char *held;
	double *Tcol;
	gh_transient_stats *st;
	const char *desc;
	double start;
	/* per-frame work arrays, kept here (grown, freed at the end) so that
	 * an error exit leaves nothing unreachable */
	double *wC, *wT, *wT0;
	unsigned char *wheld, *wfixed;
	signed char *wrole;
} ctx;

/* --set KEY=VALUE here: the heat capacities only (solid.rho, solid.cp and
 * their per-type keys); the conductances are the edges' R, made upstream by
 * gh-resist, so any other key would be accepted and do nothing */
static void
check_set(const char *kv)
{
	size_t n = strcspn(kv, "=");

	if ((n == 9 && !strncmp(kv, "solid.rho", 9)) || (n == 8 && !strncmp(kv, "solid.cp", 8)) ||
	    !strncmp(kv, "solid.rho.", 10) || !strncmp(kv, "solid.cp.", 9))
		return;
	usage_error("--set %.*s: gh-transient takes the conductances from the edges' R "
	    "(set it on gh-neighbors and gh-resist); here only solid.rho, solid.cp "
	    "and their per-type keys apply", (int)n, kv);
}

/* output times at most (gh-transient(1)): each is a row per frame, and the
 * list is allocated before the first step */
#define MAX_TIMES 1000000

static void
parse_times(ctx *c, const char *s)
{
	char *buf = estrdup(s), *p, *save = NULL;
	size_t i;

	c->nt = 0;
	for (p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
		char *a = p, *b = strchr(p, ':'), *m = b ? strchr(b + 1, ':') : NULL;
		double lo, hi;
		long n, k;
		if (b && m) {
			*b++ = 0;
			*m++ = 0;
			if (!parse_double(a, &lo) || !parse_double(b, &hi) || !parse_long(m, &n) || n < 1)
				usage_error("--times: '%s:%s:%s' is not FIRST:LAST:N", a, b, m);
			if (n > MAX_TIMES || c->nt + (size_t)n > MAX_TIMES)
				usage_error("--times: %ld times and more: at most %d output "
				    "times", (long)(c->nt + (size_t)n), MAX_TIMES);
			c->times = ereallocarray(c->times, c->nt + n, sizeof *c->times);
			for (k = 0; k < n; k++)
				c->times[c->nt++] = n > 1 ? lo + (hi - lo) * k / (n - 1) : lo;
		} else {
			if (!parse_double(p, &lo))
				usage_error("--times: '%s' is not a number", p);
			if (c->nt + 1 > MAX_TIMES)
				usage_error("--times: %ld times and more: at most %d output "
				    "times", (long)(c->nt + 1), MAX_TIMES);
			c->times = ereallocarray(c->times, c->nt + 1, sizeof *c->times);
			c->times[c->nt++] = lo;
		}
	}
	free(buf);
	if (!c->nt)
		usage_error("--times: no time given");
	for (i = 0; i < c->nt; i++)
		if (c->times[i] < 0 || (i && !(c->times[i] > c->times[i - 1])))
			usage_error("--times: times must be >= 0 and increasing");
}

/* temperatures are absolute (K): above 0, and at most 1e9 K, so that
 * differences, squares and sums of them cannot overflow */
static void
check_kelvin(const char *what, double T)
{
	if (!(T > 0 && T <= 1e9))
		usage_error("%s: temperature %g K is outside (0, 1e9] K", what, T);
}

static void
parse_hold(ctx *c, const char *s)
{
	hold h;
	char *buf, *colon;

	h.text = s;
	h.axis = axis_parse(s[0]);
	h.op = s[0] ? s[1] : 0;
	if (h.axis < 0 || (h.op != '<' && h.op != '>'))
		usage_error("--hold '%s': expected AXIS<VALUE[:T] or AXIS>VALUE[:T]", s);
	buf = estrdup(s + 2);
	h.T = NAN;              /* no :T: held at the initial temperature */
	if ((colon = strchr(s, ':')))
		buf[colon - s - 2] = 0;
	if (!parse_double(buf, &h.value) || (colon && !parse_double(colon + 1, &h.T)))
		usage_error("--hold '%s': expected AXIS<VALUE[:T] or AXIS>VALUE[:T]", s);
	free(buf);
	c->holds = ereallocarray(c->holds, c->nholds + 1, sizeof *c->holds);
	c->holds[c->nholds++] = h;
}

/* --t0 column:NAME: every particle's initial temperature from the column
 * (any numeric type), checked as --t0 is; *mean its mean (what the span of
 * the adaptive tolerance is measured from) */
static void
t0_column(const ctx *c, gh_table *pt, long frameno, double *T, double *mean)
{
	gh_col *col = gh_col_get(pt, c->t0col);
	double s = 0;
	size_t i;

	if (!col) {
		char names[512] = "";
		int k;
		for (k = 0; k < pt->ncols; k++)
			if ((size_t)snprintf(names + strlen(names), sizeof names - strlen(names),
			    "%s%s", k ? " " : "", pt->cols[k].name) >= sizeof names - strlen(names))
				break;
		eprintf("frame %ld: --t0 column:%s: the particles have no column '%s' "
		    "(columns: %s)", frameno, c->t0col, c->t0col, names);
	}
	for (i = 0; i < pt->nrows; i++) {
		T[i] = gh_col_value(col, i);
		if (!(T[i] > 0 && T[i] <= 1e9))
			eprintf("frame %ld: particle %zu: --t0 column:%s: temperature %g K is "
			    "outside (0, 1e9] K (a temperature in K? LIGGGHTS' f_Temp is)",
			    frameno, i, c->t0col, T[i]);
		s += T[i];
	}
	if (pt->nrows)
		*mean = s / pt->nrows;
}

/* the output frame of time k: the input frame, T and the metadata */
static int
emit(size_t k, double t, const double *T, void *arg)
{
	ctx *c = arg;
	const gh_net *N = c->N;
	double sc = 0, sT = 0, scf = 0, sTf = 0, heat = 0, q = 0;
	size_t i;

	memcpy(c->Tcol, T, N->np * sizeof *T);
	for (i = 0; i < N->np; i++) {
		sc += c->C[i];
		sT += c->C[i] * T[i];
		heat += c->C[i] * (T[i] - c->T0[i]);
		if (!c->held[i]) {
			scf += c->C[i];
			sTf += c->C[i] * T[i];
		}
	}
	for (i = 0; i < N->ne; i++) {
		int32_t a = N->i[i], b = N->j[i];
		if (c->held[a] && !c->held[b])
			q += N->g[i] * (T[a] - T[b]);
		else if (c->held[b] && !c->held[a])
			q += N->g[i] * (T[b] - T[a]);
	}
	gh_meta_setf(c->f, "time", "%.17g", t);
	gh_meta_setf(c->f, "transient", "%s steps=%ld factorisations=%ld", c->desc,
	    c->st->steps, c->st->factorisations);
	if (gh_frame_write(stdout, c->f))
		eprintf("%s", tool_error());
	if (!c->header_done++ && !opt_noheader)
		fprintf(c->out, "frame\ttimestep\ttime\tmean_T\tmean_T_free\theat\tq_held\t"
		    "steps\trejected\tfactorisations\tseconds\tsource\n");
	fprintf(c->out, "%ld\t%s\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%ld\t%ld\t%ld\t%.6f\t%s\n",
	    frame_index(c->f, c->frameno), timestep(c->f), t, sc > 0 ? sT / sc : 0,
	    scf > 0 ? sTf / scf : 0,
	    heat, q, c->st->steps, c->st->rejected, c->st->factorisations,
	    now_seconds() - c->start, frame_source(c->f));
	progress("frame %ld: t = %g s (%zu of %zu output times), %ld steps, mean T "
	    "%.6g K", c->frameno, t, k + 1, c->nt, c->st->steps, sc > 0 ? sT / sc : 0);
	return 0;
}

static int
process(gh_frame *f, long frameno, void *arg)
{
	ctx *c = arg;
	gh_net N;
	gh_scene sc;
	gh_physics ph;
	gh_table *pt;
	gh_transient_opts op = c->op;
	gh_transient_stats st;
	size_t i, k, np;
	double *C, *T, *T0, span = 0, box[6];
	unsigned char *held, *fixed;
	int32_t *type;
	uint8_t *hc;
	char desc[128];
	int h;

	view(f, frameno, NET_R, &N);
	np = N.np;
	frame_physics(f, frameno, &c->sargs, &sc, &ph);
	pt = need_table(f, frameno, GH_PARTICLES);
	if (!(type = particle_types(pt)))      /* any integer column, as gh-resist */
		eprintf("frame %ld: %s", frameno, tool_error());
	check_types(&ph, type, np, gh_col_get(pt, "type") != NULL, frameno, "rc");
	C = c->wC = ereallocarray(c->wC, np ? np : 1, sizeof *C);
	for (i = 0; i < np; i++) {
		int ty = type[i];
		C[i] = particle_capacity(&ph, ty, N.r[i]);
		if (!(C[i] > 0) || !isfinite(C[i]))
			eprintf("frame %ld: particle %zu (type %d): heat capacity %g: solid.rho "
			    "and solid.cp must be positive", frameno, i, ty, C[i]);
	}
	free(type);
	T = c->wT = ereallocarray(c->wT, np ? np : 1, sizeof *T);
	T0 = c->wT0 = ereallocarray(c->wT0, np ? np : 1, sizeof *T0);
	held = c->wheld = ereallocarray(c->wheld, np ? np : 1, 1);
	fixed = c->wfixed = ereallocarray(c->wfixed, np ? np : 1, 1);
	memset(held, 0, np ? np : 1);
	memset(fixed, 0, np ? np : 1);
	if (c->nholds || c->axis < 0) {   /* holds, or (--t0 column:) none */
		double t0 = c->have_t0 ? c->t0 : 293;
		for (i = 0; i < np; i++)
			T[i] = t0;
		if (c->t0col)
			t0_column(c, pt, frameno, T, &t0);
		for (h = 0; h < c->nholds; h++) {
			const hold *H = &c->holds[h];
			size_t n = 0;
			for (i = 0; i < np; i++) {
				double x = N.xyz[H->axis][i];
				if (H->op == '<' ? x - N.r[i] < H->value : x + N.r[i] > H->value) {
					held[i] = 1;
					if (!isnan(H->T))
						T[i] = H->T;
					span = fmax(span, fabs(T[i] - t0));
					n++;
				}
			}
			if (!n)
				eprintf("frame %ld: --hold %s selects no particle", frameno, H->text);
		}
	} else {
		signed char *role;
		size_t nin, nout;
		double L, tout, t0;
		if (gh_box_check(&c->plates, 0, np, N.xyz))
			eprintf("frame %ld: %s", frameno, tool_error());
		sample_box(&c->plates, np, N.xyz, N.r, box);
		L = box[2 * c->axis + 1] - box[2 * c->axis];
		tout = c->have_tout ? c->tout : c->tin - c->gradient * L;
		if (!(tout > 0))
			eprintf("frame %ld: axis %c: T_out = %g K is not above 0 K "
			    "(T_in %g K - %g K/m x L %g m): give --tout or a smaller --gradient",
			    frameno, 'x' + c->axis, tout, c->tin, c->gradient, L);
		role = c->wrole = ereallocarray(c->wrole, np ? np : 1, 1);
		plates_roles(&c->plates, c->axis, np, N.xyz, N.r, box, role, &nin, &nout);
		if (!nin || !nout)
			eprintf("frame %ld: axis %c: no inlet or no outlet particle (%zu, %zu)",
			    frameno, 'x' + c->axis, nin, nout);
		for (i = 0; i < np; i++)
			T[i] = c->have_t0 ? c->t0 : tout;
		t0 = c->have_t0 ? c->t0 : tout;
		if (c->t0col)
			t0_column(c, pt, frameno, T, &t0);
		for (i = 0; i < np; i++) {
			held[i] = role[i] != 0;
			if (held[i])
				T[i] = role[i] > 0 ? c->tin : tout;
		}
		span = fmax(fabs(c->tin - t0), fabs(tout - t0));
	}
	if (c->t0col)           /* the field's own spread counts too */
		for (i = 0; i < np; i++)
			span = fmax(span, fabs(T[i] - T[0]));
	/* a particle with no edge is not integrated: it keeps its temperature */
	for (i = 0; i < np; i++)
		fixed[i] = 1;
	for (k = 0; k < N.ne; k++)
		fixed[N.i[k]] = fixed[N.j[k]] = 0;
	for (i = 0; i < np; i++)
		fixed[i] |= held[i];
	memcpy(T0, T, (np ? np : 1) * sizeof *T);
	if (!(span > 0))
		span = 1;
	op.span = span;
	if (op.dt <= 0 && !c->have_tol)
		op.tol = 1e-3 * span;
	/* auto: CG from GH_TRANSIENT_CG_FROM free particles (man page) */
	if (op.solve.method == SOLVE_AUTO) {
		size_t nf = 0;
		for (i = 0; i < np; i++)
			nf += !fixed[i];
		op.solve.method = nf < GH_TRANSIENT_CG_FROM ? SOLVE_CHOLMOD : SOLVE_CG;
	}
	if (op.dt > 0)
		snprintf(desc, sizeof desc, "scheme=%s dt=%.17g solver=%s",
		    op.scheme == TR_BE ? "be" : op.scheme == TR_CN ? "cn" : "bdf2", op.dt,
		    spd_method_name(op.solve.method));
	else
		snprintf(desc, sizeof desc, "scheme=bdf2 tol=%.17g solver=%s", op.tol,
		    spd_method_name(op.solve.method));
	c->Tcol = add_col(pt, "T", GH_F64);
	hc = add_col(pt, "held", GH_U8);
	for (i = 0; i < np; i++)
		hc[i] = held[i];
	gh_history_add(f, "%s", desc);
	c->f = f;
	c->frameno = frameno;
	c->N = &N;
	c->C = C;
	c->T0 = T0;
	c->held = held;
	c->st = &st;
	c->desc = desc;
	c->start = now_seconds();
	if (gh_transient(&N, C, fixed, T, c->times, c->nt, &op, emit, c, &st))
		eprintf("frame %ld: %s", frameno, tool_error());
	if (c->verbose)
		weprintf("frame %ld: %ld steps (%ld rejected), %ld factorisations, %ld CG "
		    "iterations, h0 %.6g s, largest step %.6g s, last %.6g s, %.3f s", frameno,
		    st.steps, st.rejected, st.factorisations, st.iterations, st.h0, st.hmax,
		    st.hlast, st.seconds);
	gh_net_free(&N);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	const char *ofile = NULL;
	int o, axes[3] = { 0, 0, 0 }, have_dt = 0, have_scheme = 0;
	char given[O_LAST_OPTION] = { 0 };   /* options given, for the conflicts */
	gh_args a;

	memset(&c, 0, sizeof c);
	c.axis = -1;
	c.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.tin = 293;
	c.gradient = 400;
	c.op.scheme = TR_BDF2;
	c.op.solve.method = SOLVE_AUTO;
	c.op.solve.tol = 1e-10;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END) {
		if (o > 0 && o < O_LAST_OPTION)
			given[o] = 1;
		switch (o) {
		case O_TIMES: parse_times(&c, a.arg); break;
		case O_T0:
			if (!strncmp(a.arg, "column:", 7)) {
				if (!a.arg[7])
					usage_error("--t0 column:NAME: a column name after 'column:'");
				c.t0col = a.arg + 7;
				c.have_t0 = 0;          /* the last --t0 given */
				break;
			}
			c.t0 = opt_double(&a);
			c.have_t0 = 1;
			c.t0col = NULL;
			break;
		case O_HOLD: parse_hold(&c, a.arg); break;
		case O_SCHEME:
			if (!strcmp(a.arg, "bdf2")) c.op.scheme = TR_BDF2;
			else if (!strcmp(a.arg, "cn")) c.op.scheme = TR_CN;
			else if (!strcmp(a.arg, "be")) c.op.scheme = TR_BE;
			else usage_error("--scheme: bdf2, cn or be");
			have_scheme = c.op.scheme != TR_BDF2;
			break;
		case O_DT:
			if (!((c.op.dt = opt_double(&a)) > 0))
				usage_error("--dt must be positive");
			have_dt = 1;
			break;
		case O_TOL:
			if (!((c.op.tol = opt_double(&a)) > 0))
				usage_error("--tol must be positive");
			c.have_tol = 1;
			break;
		case O_SOLVER:
			if (!strcmp(a.arg, "auto")) c.op.solve.method = SOLVE_AUTO;
			else if (!strcmp(a.arg, "cholmod")) c.op.solve.method = SOLVE_CHOLMOD;
			else if (!strcmp(a.arg, "cg")) c.op.solve.method = SOLVE_CG;
			else usage_error("--solver: auto, cholmod or cg");
			break;
		case O_CGTOL:
			if (!((c.op.solve.tol = opt_double(&a)) > 0))
				usage_error("--cg-tol must be positive");
			break;
		case O_SCENE:
			if (strcmp(a.name, "-s"))
				check_set(a.arg);
			opt_scene(&a, &c.sargs);
			break;
		case O_AXIS:
			opt_axes(&a, axes);
			if (axes[0] + axes[1] + axes[2] != 1)
				usage_error("one axis: -x, -y or -z");
			c.axis = axes[0] ? 0 : axes[1] ? 1 : 2;
			break;
		case O_PLATES: opt_plates(&a, &c.plates); break;
		case O_TIN: c.tin = opt_double(&a); break;
		case O_TOUT: c.tout = opt_double(&a); c.have_tout = 1; break;
		case O_GRADIENT: c.gradient = opt_double(&a); break;
		case O_VERBOSE: c.verbose = 1; break;
		case O_OUT: ofile = a.arg; break;
		case OPT_OPERAND: opt_input(&a); break;
		default: usage_error("unexpected argument '%s'", a.arg);
		}
	}
	if (!c.nt)
		usage_error("--times LIST is required");
	if (!c.nholds && c.axis < 0 && !c.t0col)
		usage_error("hold some particles: --hold, or the plates of -x, -y or -z "
		    "(or start from a field, --t0 column:NAME)");
	if (c.nholds && c.axis >= 0)
		usage_error("--hold and the plates (-x, -y, -z) exclude each other");
	/* an option accepted and ignored is an error */
	if (c.nholds && (given[O_TIN] || given[O_TOUT] || given[O_GRADIENT] ||
	    given[O_PLATES]))
		usage_error("--hold sets the held particles' temperatures: --tin, --tout, "
		    "--gradient, --boundary and --box are for the plates (-x, -y, -z)");
	if (given[O_TOUT] && given[O_GRADIENT])
		usage_error("--tout and --gradient exclude each other");
	if (given[O_CGTOL] && c.op.solve.method == SOLVE_CHOLMOD)
		usage_error("--cg-tol is CG's: --solver cholmod is direct");
	if (have_dt && c.have_tol)
		usage_error("--dt and --tol exclude each other");
	if (c.have_tol && have_scheme)
		usage_error("--tol: the adaptive step is --scheme bdf2 only");
	if (have_scheme && !have_dt)
		usage_error("--scheme %s needs --dt", c.op.scheme == TR_CN ? "cn" : "be");
	if (c.axis >= 0 && (c.have_tout ? !(c.tout < c.tin) : !(c.gradient > 0)))
		usage_error("need T_out < T_in (a positive gradient)");
	if (c.have_t0)
		check_kelvin("--t0", c.t0);
	check_kelvin("--tin", c.tin);
	if (c.have_tout)
		check_kelvin("--tout", c.tout);
	for (o = 0; o < c.nholds; o++)
		if (!isnan(c.holds[o].T))
			check_kelvin(c.holds[o].text, c.holds[o].T);
	refuse_tty_stdout();
	c.out = report_open(ofile, 1);
	filter(process, &c, 0, c.out);
	report_close(c.out, ofile);
	close_stdout();
	scene_args_free(&c.sargs);
	free(c.wC); free(c.wT); free(c.wT0); free(c.wheld); free(c.wfixed); free(c.wrole);
	free(c.times);
	free(c.holds);
	return 0;
}
