/* gh-read: DEM dumps, xyzr columns or the tsv view into the granheat stream. */
#include <stdlib.h>
#include <string.h>

#include "gh.h"

static const char usage[] =
    "[-f auto|dump|xyzr|tsv] [--radius R] [--first | --last] [--every N]\n"
    "       [--from STEP] [--to STEP] [file ...]";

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

	gh_text_set_radius(t, radius);
	while (gh_text_next(t, &f)) {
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
		gh_frame_write(stdout, &f);
		gh_frame_free(&f);
		if (first) {
			gh_text_close(t);
			return 1;
		}
	}
	gh_text_close(t);
	return 0;
}

int
main(int argc, char **argv)
{
	int i, nfiles = 0;
	char **files = ecalloc(argc, sizeof *files);

	std_options(argc, argv, usage);
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "-f")) format = parse_format(i + 1 < argc ? argv[++i] : "");
		else if (!strcmp(a, "--radius")) radius = opt_double(a, argv[++i]);
		else if (!strcmp(a, "--first")) first = 1;
		else if (!strcmp(a, "--last")) last = 1;
		else if (!strcmp(a, "--every")) every = opt_long(a, argv[++i], 1);
		else if (!strcmp(a, "--from")) tfrom = opt_double(a, argv[++i]);
		else if (!strcmp(a, "--to")) tto = opt_double(a, argv[++i]);
		else if (!strcmp(a, "--")) { while (++i < argc) files[nfiles++] = argv[i]; }
		else if (a[0] == '-' && a[1]) usage_error("unknown option '%s'", a);
		else files[nfiles++] = argv[i];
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
		gh_frame_write(stdout, &held);
		gh_frame_free(&held);
	}
	free(files);
	close_stdout();
	return 0;
}
