/* gh-read: DEM dumps, VTK and CSV particle files, xyzr columns or the tsv
 * view into the granheat stream. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"
#include "vtk.h"

static const char usage[] =
    "[-f auto|dump|vtk|csv|xyzr|tsv] [--radius R] [--periodic AXES]\n"
    "       [--first | --last] [--every N] [--from STEP] [--to STEP]\n"
    "       [--shard K/N] [--keep COLS | --drop COLS] [--progress] [file ...]";

enum { O_FORMAT = 1, O_RADIUS, O_FIRST, O_LAST, O_EVERY, O_FROM, O_TO,
    O_PERIODIC, O_SHARD };
static const gh_option options[] = {
	{ "-f", O_FORMAT, "FORMAT" },
	{ "--radius", O_RADIUS, "R" },
	{ "--periodic", O_PERIODIC, "AXES" },
	{ "--first", O_FIRST, NULL },
	{ "--last", O_LAST, NULL },
	{ "--every", O_EVERY, "N" },
	{ "--from", O_FROM, "STEP" },
	{ "--to", O_TO, "STEP" },
	{ "--shard", O_SHARD, "K/N" },
	OPT_COLUMNS_ENTRIES,
	OPT_PROGRESS_ENTRY,
	{ NULL, 0, NULL }
};

static int format = FMT_AUTO, first, last, periodic = -1;
static long every = 1, shard_k, shard_n = 1;
static long nread;           /* frames read, across files: the index */
static long ninrange;        /* frames that passed --from/--to */
static long nselected;       /* frames that passed --every/--from/--to */
static long nout;            /* frames written (or held by --last) */
static double radius, tfrom = -1e300, tto = 1e300;
static gh_frame held;        /* --last: the newest selected frame */
static int have_held;

static int
parse_format(const char *s)
{
	if (!strcmp(s, "auto")) return FMT_AUTO;
	if (!strcmp(s, "dump")) return FMT_DUMP;
	if (!strcmp(s, "xyzr")) return FMT_XYZR;
	if (!strcmp(s, "tsv")) return FMT_TSV;
	if (!strcmp(s, "vtk")) return GH_FMT_VTK;
	if (!strcmp(s, "csv")) return GH_FMT_CSV;
	usage_error("-f: unknown format '%s'", s);
	return 0;
}

static void
parse_shard(const char *s)
{
	char *end;

	shard_k = strtol(s, &end, 10);
	if (end == s || *end != '/' || shard_k < 0)
		usage_error("--shard: K/N with 0 <= K < N, not '%s'", s);
	s = end + 1;
	shard_n = strtol(s, &end, 10);
	if (end == s || *end || shard_n < 1 || shard_k >= shard_n)
		usage_error("--shard: K/N with 0 <= K < N, not '%s'", s);
}

/* --periodic AXES on a text frame: those axes periodic, the others walled */
static void
set_periodic(gh_frame *f, const char *path)
{
	if (gh_set_periodic(f, periodic))
		eprintf("%s: --periodic needs the domain, which this frame does not "
		    "give (frame %ld)", strcmp(path, "-") ? path : "<stdin>", nread);
}

/* a frame read: selected, sharded, written (or held); 1: stop reading */
static int
frame_out(gh_frame *f, const char *path, int history)
{
	const char *ts = gh_meta_get(f, "timestep");
	double step = ts ? atof(ts) : 0;
	long index = nread++;

	progress("%ld frame%s read, %ld written (%s)", nread, nread == 1 ? "" : "s",
	    nout, path);

	/* --every counts the frames --from/--to kept (gh-read(1)), --shard
	 * the frames --every kept */
	if (step < tfrom || step > tto || ninrange++ % every ||
	    nselected++ % shard_n != shard_k) {
		gh_frame_free(f);
		return 0;
	}
	/* the frame's number in the input, when the output's count would not
	 * say it: rows from shards then join into the serial run's */
	if (index != (last ? 0 : nout))
		gh_meta_setf(f, "index", "%ld", index);
	nout++;
	if (history && !gh_meta_get(f, "history"))
		gh_history_add(f, "%s", path);
	select_columns(f, index);
	if (last) {
		gh_frame_free(&held);
		held = *f;
		have_held = 1;
		return 0;
	}
	if (gh_frame_write(stdout, f))
		eprintf("%s", tool_error());
	gh_frame_free(f);
	return first;
}

/* the significant digits a value was written with: the fewest that give
 * it back through %.*g (17 for a value written exactly) */
static int
digits_of(double v)
{
	char b[40];
	int p;

	for (p = 1; p < 17; p++) {
		snprintf(b, sizeof b, "%.*g", p, v);
		if (strtod(b, NULL) == v)
			return p;
	}
	return 17;
}

/* Text dumps written with too few digits to resolve the contacts (as VTK's
 * single precision, gh-read(1) PRECISION), once a run, on the first frame
 * of at least 64 particles: the coordinates (up to 4096 sampled) need at
 * most P digits, 5 <= P <= 8, half of them all P (a DEM's coordinates, not a hand-
 * written lattice's), and half a step of the P-th digit at the largest
 * |coordinate| exceeds 1e-6 of the smallest radius. */
static void
check_digits(gh_frame *f, const char *path)
{
	static int checked;
	gh_table *t = gh_table_get(f, GH_PARTICLES);
	double *x[3], *r, rmin = INFINITY, xmax = 0, half;
	size_t n, i, every, nv = 0, nsat = 0;
	int a, P = 0, *dig;

	if (checked || !t || t->nrows < 64)
		return;
	checked = 1;
	n = t->nrows;
	for (a = 0; a < 3; a++)
		if (!(x[a] = gh_f64(t, gh_xyz_col[a])))
			return;
	if (!(r = gh_f64(t, "r")))
		return;
	every = n / 1366 + 1;
	dig = emalloc(3 * (n / every + 1) * sizeof *dig);
	for (i = 0; i < n; i += every)
		for (a = 0; a < 3; a++) {
			double v = x[a][i];
			if (v == 0)
				continue;
			dig[nv] = digits_of(v);
			P = dig[nv] > P ? dig[nv] : P;
			nv++;
			xmax = fmax(xmax, fabs(v));
		}
	for (i = 0; i < n; i++)
		rmin = fmin(rmin, r[i]);
	for (i = 0; i < nv; i++)
		nsat += dig[i] == P;
	free(dig);
	if (!nv || P < 5 || P > 8 || 2 * nsat < nv || !(rmin > 0))
		return;
	half = 0.5 * pow(10, floor(log10(xmax)) - P + 1);
	if (half > 1e-6 * rmin)
		weprintf("%s: warning: coordinates written with %d significant digits "
		    "(steps of %.2g m at |x| %.3g m, %.2g of the smallest radius): contacts "
		    "and k_eff may differ from the DEM's; write the dump with more digits "
		    "(dump_modify ID format, %%.10g or more) (gh-read(1), PRECISION)",
		    strcmp(path, "-") ? path : "<stdin>", P, 2 * half, xmax, half / rmin);
}

/* a dump with x beside xu (or xs): dump.c took x (else xu) and carried the
 * others as columns; said once a run */
static void
check_coords(gh_frame *f, const char *path)
{
	static int said;
	static const char *other[] = { "xu", "xs", "yu", "ys", "zu", "zs" };
	gh_table *t = gh_table_get(f, GH_PARTICLES);
	const char *c = gh_meta_get(f, "coordinates");
	int k;

	if (said || !t)
		return;
	for (k = 0; k < 6; k++)
		if (gh_col_get(t, other[k])) {
			/* x is taken before xu, xu before xs */
			char used[3] = { other[k][0], 0, 0 };
			if (other[k][1] == 's' && c && !strcmp(c, "unwrapped"))
				used[1] = 'u';
			weprintf("%s: note: the dump has both %s and %s: using %s, %s carried "
			    "as a column", strcmp(path, "-") ? path : "<stdin>", used,
			    other[k], used, other[k]);
			said = 1;
			return;
		}
}

static int
read_text(const char *path, int fmt)
{
	gh_text *t = gh_text_open(path, fmt);
	gh_frame f;
	int rc;

	if (!t)
		eprintf("%s", tool_error());
	gh_text_set_radius(t, radius);
	while ((rc = gh_text_next(t, &f)) > 0) {
		set_periodic(&f, path);
		check_digits(&f, path);
		check_coords(&f, path);
		if (frame_out(&f, path, format != FMT_TSV)) {
			if (gh_text_close(t))
				eprintf("%s", tool_error());
			return 1;
		}
	}
	if (rc < 0)
		eprintf("%s", tool_error());
	if (gh_text_close(t))
		eprintf("%s", tool_error());
	return 0;
}

/* A VTK file read without --periodic whose spheres cross both faces of the
 * domain along an axis, each by more than a tenth of their radius: the sign
 * of a periodic run (walls are at or outside the faces, a sphere's overlap
 * with them small), which VTK files do not flag; once a run */
static void
check_crossing(gh_frame *f, const char *path)
{
	static int warned;
	gh_table *t = gh_table_get(f, GH_PARTICLES);
	double dm[6], *x[3], *r, cross[3] = { 0, 0, 0 };
	char axes[4] = "";
	size_t i;
	int a, lo, hi, n = 0;

	if (warned || periodic >= 0 || !t || gh_meta_domain(f, dm) <= 0 ||
	    !(r = gh_f64(t, "r")))
		return;
	for (a = 0; a < 3; a++)
		if (!(x[a] = gh_f64(t, gh_xyz_col[a])))
			return;
	for (a = 0; a < 3; a++) {
		for (i = 0, lo = hi = 0; i < t->nrows; i++) {
			double below = dm[2 * a] - (x[a][i] - r[i]);
			double above = x[a][i] + r[i] - dm[2 * a + 1];
			lo |= below > 0.1 * r[i];
			hi |= above > 0.1 * r[i];
			cross[a] = fmax(cross[a], fmax(below, above) / r[i]);
		}
		if (lo && hi)
			axes[n++] = (char)('x' + a);
	}
	if (!n)
		return;
	weprintf("%s: warning: spheres cross both faces of the domain along %s (by up "
	    "to %.2g radii): a periodic run? read it with --periodic %s; without, "
	    "the cell is walled and k_eff low (gh-read(1), --periodic)",
	    strcmp(path, "-") ? path : "<stdin>", axes, fmax(cross[0], fmax(cross[1],
	    cross[2])), axes);
	warned = 1;
}

/* one VTK or CSV file: one frame (none for a bounding box) */
static int
read_particles(const char *path, int fmt)
{
	int flags, rc;
	gh_frame f;

	if ((rc = gh_read_particles(path, fmt, radius, periodic, &f, &flags)) < 0)
		eprintf("%s", tool_error());
	if (!rc)
		return 0;
	if (fmt == GH_FMT_VTK)
		check_crossing(&f, path);
	if (flags & GH_PREAD_SINGLE)
		weprintf("%s: warning: points in single precision (about 7 digits): "
		    "contacts and k_eff may differ from the DEM's (gh-read(1), "
		    "PRECISION)", path);
	return frame_out(&f, path, 1);
}

int
main(int argc, char **argv)
{
	int i, nfiles = 0, o;
	char **files = ecalloc(argc, sizeof *files);
	gh_args a;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_FORMAT: format = parse_format(a.arg); break;
		case O_RADIUS: radius = opt_double(&a); break;
		case O_PERIODIC:
			if ((periodic = axes_parse(a.arg)) < 0)
				usage_error("--periodic: axes from xyz (e.g. xy), or none, "
				    "not '%s'", a.arg);
			break;
		case O_FIRST: first = 1; break;
		case O_LAST: last = 1; break;
		case O_EVERY: every = opt_long(&a, 1); break;
		case O_FROM: tfrom = opt_double(&a); break;
		case O_TO: tto = opt_double(&a); break;
		case O_SHARD: parse_shard(a.arg); break;
		case OPT_KEEP: case OPT_DROP: opt_columns(&a); break;
		default: files[nfiles++] = (char *)a.arg;
		}
	if (first && last)
		usage_error("--first and --last exclude each other");
	if (!(radius >= 0))
		usage_error("--radius must be positive");
	refuse_tty_stdout();
	if (!nfiles)
		files[nfiles++] = "-";
	for (i = 0; i < nfiles; i++) {
		int fmt = gh_file_format(format, files[i]);
		if (fmt == GH_FMT_VTK || fmt == GH_FMT_CSV ? read_particles(files[i], fmt) :
		    read_text(files[i], fmt))
			break;
	}
	if (have_held) {
		if (gh_frame_write(stdout, &held))
			eprintf("%s", tool_error());
		gh_frame_free(&held);
	}
	if (!nselected)
		eprintf("no frame selected (%ld frame%s read; --from/--to/--every "
		    "select none)", nread, nread == 1 ? "" : "s");
	if (!nout)
		weprintf("--shard %ld/%ld: no frame (%ld frame%s selected)", shard_k,
		    shard_n, nselected, nselected == 1 ? "" : "s");
	progress_done("%ld frame%s read, %ld written", nread, nread == 1 ? "" : "s",
	    nout + have_held);
	free(files);
	close_stdout();
	return 0;
}
