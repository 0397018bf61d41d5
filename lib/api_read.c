/* api_read.c: the API's reader, gh-read's formats and selection (every,
 * from, to, first, last) over a list of files (granheat_open, _next). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

/* ---- reading: gh-read's file_format and frame_out ------------------------ */
struct granheat_reader {
	char **paths;
	int npaths, cur;
	gh_text *t;
	int format, periodic, first, last, done;
	double radius, tfrom, tto;
	long every, nread, nselected, nout;
};

static const char *const read_keys[] = { "format", "radius", "periodic", "every",
	"from", "to", "first", "last", NULL };

granheat_reader *
granheat_open(const char *const *paths, const char *const *opts)
{
	granheat_reader *r;
	const char *s;
	double v;
	int n;

	api_begin("gh-read");
	if (api_opts_check("read", opts, read_keys))
		return NULL;
	for (n = 0; paths && paths[n]; n++)
		;
	if (!n) {
		gh_fail("no file to read");
		return NULL;
	}
	r = ecalloc(1, sizeof *r);
	r->format = FMT_AUTO;
	r->every = 1;
	r->tfrom = -1e300;
	r->tto = 1e300;
	if ((s = api_opt(opts, "format"))) {
		if (!strcmp(s, "auto")) r->format = FMT_AUTO;
		else if (!strcmp(s, "dump")) r->format = FMT_DUMP;
		else if (!strcmp(s, "xyzr")) r->format = FMT_XYZR;
		else if (!strcmp(s, "tsv")) r->format = FMT_TSV;
		else if (!strcmp(s, "vtk")) r->format = GH_FMT_VTK;
		else if (!strcmp(s, "csv")) r->format = GH_FMT_CSV;
		else {
			gh_fail("format: auto, dump, vtk, csv, xyzr or tsv, not '%s'", s);
			goto bad;
		}
	}
	if (api_opt_num(opts, "radius", &r->radius) < 0)
		goto bad;
	if (!(r->radius >= 0)) {
		gh_fail("radius must be positive");
		goto bad;
	}
	if ((r->periodic = api_opt_periodic(opts)) < -1)
		goto bad;
	if ((n = api_opt_num(opts, "every", &v)) < 0)
		goto bad;
	if (n) {
		if (!(v >= 1 && v == floor(v) && v < 1e18)) {
			gh_fail("every: not an integer >= 1: '%s'", api_opt(opts, "every"));
			goto bad;
		}
		r->every = (long)v;
	}
	if (api_opt_num(opts, "from", &r->tfrom) < 0 || api_opt_num(opts, "to", &r->tto) < 0)
		goto bad;
	r->first = api_opt_flag(opts, "first");
	r->last = api_opt_flag(opts, "last");
	if (r->first && r->last) {
		gh_fail("first and last exclude each other");
		goto bad;
	}
	for (n = 0; paths[n]; n++)
		;
	r->paths = ecalloc(n, sizeof *r->paths);
	for (r->npaths = 0; r->npaths < n; r->npaths++)
		r->paths[r->npaths] = estrdup(paths[r->npaths]);
	return r;
bad:
	free(r);
	return NULL;
}

void
granheat_close(granheat_reader *r)
{
	int i;

	if (!r)
		return;
	if (r->t)
		gh_text_close(r->t);
	for (i = 0; i < r->npaths; i++)
		free(r->paths[i]);
	free(r->paths);
	free(r);
}

/* periodic= on a text frame (gh-read's set_periodic) */
static int
set_periodic(const granheat_reader *r, gh_frame *f, const char *path)
{
	if (gh_set_periodic(f, r->periodic))
		return gh_fail("%s: periodic needs the domain, which this frame does not "
		    "give (frame %ld)", strcmp(path, "-") ? path : "<stdin>", r->nread);
	return 0;
}

/* the next frame of the files, before selection: 1, 0 the end, -1 */
static int
next_raw(granheat_reader *r, gh_frame *f, const char **path)
{
	int rc;

	for (;;) {
		if (!r->t) {
			int fmt;
			if (r->cur >= r->npaths)
				return 0;
			*path = r->paths[r->cur];
			if ((fmt = gh_file_format(r->format, *path)) == GH_FMT_VTK ||
			    fmt == GH_FMT_CSV) {
				int flags;
				r->cur++;
				if ((rc = gh_read_particles(*path, fmt, r->radius, r->periodic, f,
				    &flags)))
					return rc;
				continue;
			}
			if (!(r->t = gh_text_open(r->paths[r->cur], fmt)))
				return -1;
			gh_text_set_radius(r->t, r->radius);
		}
		*path = r->paths[r->cur];
		if ((rc = gh_text_next(r->t, f)) > 0)
			return set_periodic(r, f, *path) ? (gh_frame_free(f), -1) : 1;
		if (rc < 0)
			return -1;
		rc = gh_text_close(r->t);
		r->t = NULL;
		r->cur++;
		if (rc)
			return -1;
	}
}

int
granheat_next(granheat_reader *r, granheat_frame **out)
{
	granheat_frame *held = NULL;
	const char *path;
	gh_frame f;
	int rc;

	*out = NULL;
	api_begin("gh-read");
	if (r->done)
		return 0;
	while ((rc = next_raw(r, &f, &path)) > 0) {
		const char *ts = gh_meta_get(&f, "timestep");
		double step = ts ? atof(ts) : 0;
		long index = r->nread++;
		if (step < r->tfrom || step > r->tto || index % r->every) {
			gh_frame_free(&f);
			continue;
		}
		r->nselected++;
		if (index != (r->last ? 0 : r->nout))
			gh_meta_setf(&f, "index", "%ld", index);
		r->nout++;
		if ((r->format != FMT_TSV || !r->t) && !gh_meta_get(&f, "history"))
			gh_history_add(&f, "%s", path);
		if (!held)
			held = ecalloc(1, sizeof *held);
		else
			gh_frame_free(&held->f);
		held->f = f;
		if (!r->last) {
			r->done = r->first;
			*out = held;
			return 1;
		}
	}
	r->done = 1;
	if (rc < 0) {
		granheat_frame_free(held);
		return -1;
	}
	if (!r->nselected)
		return gh_fail("no frame selected (%ld frame%s read; from/to/every "
		    "select none)", r->nread, r->nread == 1 ? "" : "s");
	*out = held;
	return held != NULL;
}
