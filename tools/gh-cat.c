/* gh-cat: the granheat stream as text (tsv), which gh-read -f tsv reads back. */
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

static const char usage[] = "[-m | -t TABLE [-H]] [file ...]";

enum { O_TABLE = 1, O_META };
static const gh_option options[] = {
	{ "-t", O_TABLE, "TABLE" },
	{ "-m", O_META, NULL },
	{ NULL, 0, NULL }
};

static const char *only;     /* -t: one table, header once, frame column */
static int meta_only;         /* -m */
static int header_done;

/* A NaN other than the default one keeps its payload: nan(0x...), which
 * strtod and strtof read back bit for bit (C11 7.22.1.3); the default quiet
 * NaN prints as nan, its sign as -nan */
static int
print_nan(uint64_t bits, int nbits)
{
	int mant = nbits == 64 ? 52 : 23;
	uint64_t payload = bits & (((uint64_t)1 << mant) - 1), quiet = (uint64_t)1 << (mant - 1);
	int neg = bits >> (nbits - 1) & 1;

	if (payload == quiet)
		return printf("%snan", neg ? "-" : "");
	return printf("%snan(0x%" PRIx64 ")", neg ? "-" : "", payload);
}

static void
print_value(const gh_col *c, size_t i)
{
	uint64_t b64;
	uint32_t b32;

	switch (c->type) {
	case GH_F64:
		if (isnan(((double *)c->data)[i])) {
			memcpy(&b64, (double *)c->data + i, 8);
			print_nan(b64, 64);
		} else
			printf("%.17g", ((double *)c->data)[i]);
		break;
	case GH_F32:
		if (isnan(((float *)c->data)[i])) {
			memcpy(&b32, (float *)c->data + i, 4);
			print_nan(b32, 32);
		} else
			printf("%.9g", (double)((float *)c->data)[i]);
		break;
	case GH_I64: printf("%" PRId64, ((int64_t *)c->data)[i]); break;
	case GH_I32: printf("%" PRId32, ((int32_t *)c->data)[i]); break;
	case GH_U8: printf("%u", (unsigned)((uint8_t *)c->data)[i]); break;
	}
}

static void
print_rows(const gh_table *t, long frame)
{
	size_t i;
	int c;

	if (!t->ncols)          /* rows without values: nothing to print (the */
		return;             /* row count of a table can be 2^64 - 1) */
	for (i = 0; i < t->nrows; i++) {
		if (frame >= 0)
			printf("%ld\t", frame);
		for (c = 0; c < t->ncols; c++) {
			if (c)
				putchar('\t');
			print_value(&t->cols[c], i);
		}
		putchar('\n');
	}
}

static void
print_header(const gh_table *t, const char *lead)
{
	int c;

	fputs(lead, stdout);
	for (c = 0; c < t->ncols; c++)
		printf("%s%s", c ? "\t" : "", t->cols[c].name);
	putchar('\n');
}

static void
print_frame(gh_frame *f, long n)
{
	gh_table *t;
	int i, c;

	if (only) {
		if (!(t = gh_table_get(f, only)))
			eprintf("frame %ld has no table '%s'", n, only);
		if (!header_done++ && !opt_noheader)
			print_header(t, "frame\t");
		print_rows(t, n);
		return;
	}
	printf("# frame %ld\n", n);
	for (i = 0; i < f->nmeta; i++)
		printf("# %s = %s\n", f->keys[i], f->vals[i]);
	if (meta_only)
		return;
	for (i = 0; i < f->ntables; i++) {
		t = &f->tables[i];
		printf("# table %s\n# types", t->name);
		for (c = 0; c < t->ncols; c++)
			printf(" %s", gh_type_name(t->cols[c].type));
		putchar('\n');
		if (!t->ncols)      /* no rows to print: their count */
			printf("# rows %zu\n", t->nrows);
		print_header(t, "");
		print_rows(t, -1);
	}
}

int
main(int argc, char **argv)
{
	int i, nfiles = 0, o, rc;
	char **files = ecalloc(argc, sizeof *files);
	long n = 0;
	gh_args a;

	opt_init(&a, argc, argv, options, usage);
	while ((o = opt_next(&a)) != OPT_END)
		switch (o) {
		case O_TABLE: only = a.arg; break;
		case O_META: meta_only = 1; break;
		default: files[nfiles++] = (char *)a.arg;
		}
	if (meta_only && only)
		usage_error("-m and -t exclude each other");
	if (opt_noheader && !only)
		usage_error("-H is for -t (the text view keeps its header lines)");
	if (!nfiles)
		files[nfiles++] = "-";
	for (i = 0; i < nfiles; i++) {
		FILE *fp = strcmp(files[i], "-") ? fopen(files[i], "rb") : stdin;
		gh_reader r;
		gh_frame f;
		if (!fp)
			eprintf("%s: cannot open:", files[i]);
		gh_reader_open(&r, fp, fp == stdin ? "<stdin>" : files[i]);
		while ((rc = gh_frame_read(&r, &f)) > 0) {
			print_frame(&f, n++);
			gh_frame_free(&f);
		}
		if (rc < 0)
			eprintf("%s", tool_error());
		if (fp != stdin)
			fclose(fp);
	}
	free(files);
	close_stdout();
	return 0;
}
