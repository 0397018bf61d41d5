/* gh-stats: the fabric and the bounds of every frame, as TSV tables. */
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] =
    "[--sample] [--coord] [--orient] [--fabric] [--bounds] [--heat] [--all]\n"
    "       [--bin DEG] [--box xlo,...,zhi] [-s scene] [--set key=value] [-o PREFIX]\n"
    "       [-H] [FILE]";

/* the tables, the stage's (stage.h: gh_stats_names) */
enum { T_SAMPLE = GH_STATS_SAMPLE, T_COORD, T_ORIENT, T_FABRIC, T_BOUNDS, T_HEAT,
	NTAB = GH_NSTATS };
#define tname gh_stats_names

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
	int nwant, header_done[NTAB];
	FILE *tout[NTAB];
	const char *prefix;
	gh_stats_opts o;        /* the tables wanted, their options, len0 */
	gh_scene_args scene;
	long fr, frame;         /* this frame's number here, its index in gh-read's
	                         * input */
	const char *source;     /* and its file */
	const char *ts;
} ctx;

/* the table t's header, its columns between frame, timestep and source */
static void
header(ctx *c, int t, const gh_table *tb)
{
	FILE *fp = c->tout[t];
	int k;

	fprintf(fp, "%sframe\ttimestep\t", !c->prefix && c->nwant > 1 ? "table\t" : "");
	for (k = 0; k < tb->ncols; k++)
		fprintf(fp, "%s\t", tb->cols[k].name);
	fprintf(fp, "source\n");
}

/* the rows of the stage's table t: the table's name (when several share
 * stdout), frame (its number in gh-read's input), timestep, the columns
 * (axis as a letter, kind as a word), source */
static void
print_table(ctx *c, int t, const gh_table *tb)
{
	FILE *fp = c->tout[t];
	size_t r;
	int k;

	if (!c->header_done[t]++ && !opt_noheader)
		header(c, t, tb);
	for (r = 0; r < tb->nrows; r++) {
		if (!c->prefix && c->nwant > 1)
			fprintf(fp, "%s\t", tname[t]);
		fprintf(fp, "%ld\t%s", c->frame, c->ts);
		for (k = 0; k < tb->ncols; k++) {
			const gh_col *col = &tb->cols[k];
			if (col->type == GH_I64)
				fprintf(fp, "\t%" PRId64, ((int64_t *)col->data)[r]);
			else if (col->type == GH_I32 && !strcmp(col->name, "axis"))
				fprintf(fp, "\t%c", 'x' + ((int32_t *)col->data)[r]);
			else if (col->type == GH_I32)
				fprintf(fp, "\t%s", ((int32_t *)col->data)[r] == 1 ? "contact" :
				    "near");
			else
				fprintf(fp, "\t%.17g", ((double *)col->data)[r]);
		}
		fprintf(fp, "\t%s\n", c->source);
	}
}

/* the stage's hook: the scene's override said once, the heat table's
 * flows asked of gh-solve (a refusal is one line, no half frame) */
static int
said(void *arg, int what, gh_frame *f, const gh_scene *s)
{
	ctx *c = arg;
	gh_scene sc;
	gh_table *et;

	(void)s;
	if (what == GH_STATS_SCENE) {
		frame_scene(f, c->fr, &c->scene, &sc);   /* says an override once */
		return 0;
	}
	et = need_table(f, c->fr, GH_EDGES);
	if (!gh_col_get(et, "q_x") && !gh_col_get(et, "q_y") && !gh_col_get(et, "q_z"))
		eprintf("frame %ld: --heat needs gh-solve --temps upstream", c->fr);
	return 0;
}

static int
process(gh_frame *f, long fr, void *arg)
{
	ctx *c = arg;
	gh_frame out;
	int t;

	c->fr = fr;
	c->frame = frame_index(f, fr);
	c->source = frame_source(f);
	c->ts = timestep(f);
	gh_frame_init(&out);
	if (gh_stage_stats(f, &c->o, &out))
		eprintf("frame %ld: %s", fr, tool_error());
	for (t = 0; t < NTAB; t++)
		if (c->o.want[t])
			print_table(c, t, gh_table_get(&out, gh_stats_names[t]));
	gh_frame_free(&out);
	return 0;
}

int
main(int argc, char **argv)
{
	ctx c;
	int o, t, has_bin = 0;
	gh_args a;

	memset(&c, 0, sizeof c);
	c.o.bin = 10;
	c.o.plates = (gh_plates)GH_PLATES_DEFAULT;
	c.o.scene = &c.scene;
	c.o.hook = said;
	c.o.hook_ctx = &c;
	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_ALL:
			for (t = 0; t < NTAB - 1; t++)
				c.o.want[t] = 1;
			break;
		case O_BIN:
			c.o.bin = opt_double(&a);
			/* 9000 bins at most: the table's rows are bounded */
			if (!(c.o.bin >= 0.01 && c.o.bin <= 90))
				usage_error("--bin: degrees in [0.01, 90], not %s", a.arg);
			has_bin = 1;
			break;
		case O_BOX: opt_plates(&a, &c.o.plates); break;
		case O_OUT: c.prefix = a.arg; break;
		case O_SCENE: opt_scene(&a, &c.scene); break;
		case OPT_OPERAND: opt_input(&a); break;
		default:
			if (o >= O_TABLE && o < O_TABLE + NTAB)
				c.o.want[o - O_TABLE] = 1;
			else
				usage_error("unexpected argument '%s'", a.arg);
		}
	for (t = 0; t < NTAB; t++)
		c.nwant += c.o.want[t];
	if (!c.nwant)
		usage_error("choose a table: --sample --coord --orient --fabric --bounds --heat");
	if (has_bin && !c.o.want[T_ORIENT] && !c.o.want[T_HEAT])
		usage_error("--bin is for --orient and --heat");
	for (t = 0; t < NTAB; t++) {
		char path[4096];
		c.tout[t] = stdout;
		if (!c.o.want[t] || !c.prefix)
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
