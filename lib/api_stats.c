/* api_stats.c: the API's gh-stats: the tables sample, coord, orient,
 * fabric, bounds and heat of a frame (lib/stage_stats.c), each a table of
 * the result frame (granheat_stats). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

static const char *const stats_keys[] = { "tables", "bin", "box", "ref", NULL };

/* tables=sample,coord,... or all (all but heat, as --all) into want[] */
static int
stats_tables(const char *s, int want[GH_NSTATS])
{
	const char *p = s;
	int t, n = 0;

	if (!s)
		return gh_fail("give the tables (tables=sample,coord,orient,fabric,bounds,"
		    "heat or all)");
	while (*p) {
		size_t len = strcspn(p, ",");
		if (len == 3 && !strncmp(p, "all", 3))
			for (t = 0; t < GH_NSTATS - 1; t++)
				want[t] = 1;
		else {
			for (t = 0; t < GH_NSTATS; t++)
				if (strlen(gh_stats_names[t]) == len &&
				    !strncmp(gh_stats_names[t], p, len))
					break;
			if (t == GH_NSTATS)
				return gh_fail("tables: sample, coord, orient, fabric, bounds, "
				    "heat or all, not '%.*s'", (int)len, p);
			want[t] = 1;
		}
		n++;
		p += len + (p[len] == ',');
	}
	return n ? 0 : gh_fail("tables: none given");
}

/* ref=lx,ly,lz: the extents the strains are measured from */
static int
stats_ref(const char *s, gh_stats_opts *o)
{
	char *end;
	int a;

	for (a = 0; a < 3; a++) {
		o->len0[a] = strtod(s, &end);
		if (end == s || (a < 2 && *end != ',') || (a == 2 && *end) ||
		    !(o->len0[a] > 0) || !isfinite(o->len0[a]))
			return gh_fail("ref: the extents lx,ly,lz of the reference box, "
			    "positive numbers");
		s = end + 1;
	}
	o->have_len0 = 1;
	return 0;
}

static int
stats_options(const char *const *opts, gh_stats_opts *o)
{
	const char *s;
	int n;

	memset(o, 0, sizeof *o);
	o->bin = 10;
	o->plates = (gh_plates)GH_PLATES_DEFAULT;
	if (api_opts_check("stats", opts, stats_keys) ||
	    stats_tables(api_opt(opts, "tables"), o->want))
		return -1;
	if ((n = api_opt_num(opts, "bin", &o->bin)) < 0)
		return -1;
	if (!(o->bin >= 0.01 && o->bin <= 90))
		return gh_fail("bin: degrees in [0.01, 90], not '%s'", api_opt(opts, "bin"));
	if (n && !o->want[GH_STATS_ORIENT] && !o->want[GH_STATS_HEAT])
		return gh_fail("bin is for the tables orient and heat");
	if (api_opt_plates(opts, &o->plates))
		return -1;
	if ((s = api_opt(opts, "ref")) && stats_ref(s, o))
		return -1;
	return 0;
}

int
granheat_stats(const granheat_frame *in, const char *const *opts,
    const char *const *scene, granheat_frame **out)
{
	gh_stats_opts o;
	gh_scene_args sa;
	granheat_frame *g;
	int rc;

	*out = NULL;
	api_begin("gh-stats");
	if (stats_options(opts, &o) || api_scene_args(scene, &sa))
		return -1;
	o.scene = &sa;
	g = granheat_frame_new();
	/* the stage only reads the frame (its views), the tables go to g */
	rc = api_finish(g, gh_stage_stats((gh_frame *)&in->f, &o, &g->f), out);
	scene_args_free(&sa);
	return rc;
}
