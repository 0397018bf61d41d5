/* gh-read: DEM dumps, xyzr columns or the tsv view into the granheat stream. */
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "[-f auto|dump|xyzr|tsv] [--radius R] [--first | --last] [--every N]\n"
    "       [--from STEP] [--to STEP] [file ...]";

enum { O_FORMAT = 1, O_RADIUS, O_FIRST, O_LAST, O_EVERY, O_FROM, O_TO };
static const gh_option options[] = {
	{ "-f", O_FORMAT, "FORMAT" },
	{ "--radius", O_RADIUS, "R" },
	{ "--first", O_FIRST, NULL },
	{ "--last", O_LAST, NULL },
	{ "--every", O_EVERY, "N" },
	{ "--from", O_FROM, "STEP" },
	{ "--to", O_TO, "STEP" },
	{ NULL, 0, NULL }
};

static int format = FMT_AUTO, first, last;
static long every = 1, nseen;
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
	usage_error("-f: unknown format '%s'", s);
	return 0;
}

/* 1: write this frame, 0: skip it, -1: stop reading */
static int
selected(gh_frame *f)
{
	const char *ts = gh_meta_get(f, "timestep");
	double step = ts ? atof(ts) : 0;

	if (step < tfrom || step > tto)
		return 0;
	if (nseen++ % every)
		return 0;
	return 1;
}

static int
read_file(const char *path)
{
	gh_text *t = gh_text_open(path, format);
	gh_frame f;
	int rc;

	if (!t)
		eprintf("%s", gh_error());
	gh_text_set_radius(t, radius);
	while ((rc = gh_text_next(t, &f)) > 0) {
		if (!selected(&f)) {
			gh_frame_free(&f);
			continue;
		}
		if (format != FMT_TSV && !gh_meta_get(&f, "history"))
			gh_history_add(&f, "%s", path);
		if (last) {
			gh_frame_free(&held);
			held = f;
			have_held = 1;
			continue;
		}
		if (gh_frame_write(stdout, &f))
			eprintf("%s", gh_error());
		gh_frame_free(&f);
		if (first) {
			if (gh_text_close(t))
				eprintf("%s", gh_error());
			return 1;
		}
	}
	if (rc < 0)
		eprintf("%s", gh_error());
	if (gh_text_close(t))
		eprintf("%s", gh_error());
	return 0;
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
		case O_FIRST: first = 1; break;
		case O_LAST: last = 1; break;
		case O_EVERY: every = opt_long(&a, 1); break;
		case O_FROM: tfrom = opt_double(&a); break;
		case O_TO: tto = opt_double(&a); break;
		default: files[nfiles++] = (char *)a.arg;
		}
	if (first && last)
		usage_error("--first and --last exclude each other");
	if (radius < 0)
		usage_error("--radius must be positive");
	refuse_tty_stdout();
	if (!nfiles)
		files[nfiles++] = "-";
	for (i = 0; i < nfiles; i++)
		if (read_file(files[i]))
			break;
	if (have_held) {
		if (gh_frame_write(stdout, &held))
			eprintf("%s", gh_error());
		gh_frame_free(&held);
	}
	free(files);
	close_stdout();
	return 0;
}
