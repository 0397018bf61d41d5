/* The text source of the text readers: a file or stdin, gzip or plain
 * through zlib's gzopen, read a line at a time with zlib's status checked;
 * the blocks of the frame being read, freed if it fails; the one error
 * path ("FILE:LINE: what is wrong", gh_error()); and gh_text_next, which
 * tells the format from the first line and hands the frame to dump.c,
 * xyzr.c or tsvread.c.  gh_text_next returns -1 and hands out no part of
 * a bad frame. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "text.h"

/* a block freed if the frame fails: every one held, however many (the
 * slots grow; a block not held would leak on a bad frame) */
void *
text_hold(gh_text *t, void *p)
{
	int k;

	for (k = 0; k < t->ntmp; k++)
		if (!t->tmp[k])
			break;
	if (k == t->ntmp) {
		t->tmp = ereallocarray(t->tmp, (size_t)t->ntmp + 4, sizeof *t->tmp);
		memset(t->tmp + t->ntmp, 0, 4 * sizeof *t->tmp);
		t->ntmp += 4;
	}
	t->tmp[k] = p;
	return p;
}

void
text_unhold(gh_text *t, void *p)
{
	int k;

	for (k = 0; k < t->ntmp; k++)
		if (p && t->tmp[k] == p)
			t->tmp[k] = NULL;
}

void
text_release(gh_text *t, void *p)
{
	text_unhold(t, p);
	free(p);
}

_Noreturn void
text_fail(gh_text *t, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	gh_vfail_at(t->name, t->lineno, fmt, ap);
	va_end(ap);
	longjmp(t->fail, 1);
}

_Noreturn void
text_failed(gh_text *t)
{
	longjmp(t->fail, 1);
}

gh_table *
text_table_add(gh_text *t, gh_frame *f, const char *name, size_t n)
{
	gh_table *p = gh_table_add(f, name, n);

	if (!p)
		text_fail(t, "%s", gh_error());
	return p;
}

void *
text_col_add(gh_text *t, gh_table *p, const char *name, int type)
{
	void *d = gh_col_add(p, name, type);

	if (!d)
		text_fail(t, "%s", gh_error());
	return d;
}

/* Next line into t->line; 0 at end of input.  Checks zlib's status, so a
 * truncated or corrupt gzip member is an error, not a short file. */
int
text_line(gh_text *t)
{
	size_t n = 0;
	int errnum;

	if (t->pushed) {
		t->pushed = 0;
		return 1;
	}
	if (t->eof)
		return 0;
	for (;;) {
		if (t->cap - n < 2) {
			t->cap = t->cap ? 2 * t->cap : 4096;
			t->line = ereallocarray(t->line, t->cap, 1);
		}
		if (!gzgets(t->gz, t->line + n, (int)(t->cap - n > INT32_MAX ?
		    INT32_MAX : t->cap - n))) {
			const char *e = gzerror(t->gz, &errnum);
			if (errnum != Z_OK && errnum != Z_STREAM_END)
				text_fail(t, "read error: %s", errnum == Z_ERRNO ?
				    strerror(errno) : e);
			if (!n) {
				t->eof = 1;
				return 0;
			}
			break;
		}
		n += strlen(t->line + n);
		if (n && t->line[n - 1] == '\n')
			break;
	}
	/* a gzip member cut short reads as end of file; gzerror says so */
	gzerror(t->gz, &errnum);
	if (errnum != Z_OK && errnum != Z_STREAM_END)
		text_fail(t, "read error: truncated or corrupt compressed data");
	t->lineno++;
	while (n && (t->line[n - 1] == '\n' || t->line[n - 1] == '\r'))
		t->line[--n] = 0;
	if (memchr(t->line, 0, n) || strlen(t->line) != n)
		text_fail(t, "NUL byte in text");
	return 1;
}

gh_text *
gh_text_open(const char *path, int format)
{
	gh_text *t = ecalloc(1, sizeof *t);

	t->name = strcmp(path, "-") ? path : "<stdin>";
	t->gz = strcmp(path, "-") ? gzopen(path, "rb") : gzdopen(0, "rb");
	if (!t->gz) {
		gh_fail("%s: cannot open: %s", path, strerror(errno));
		free(t);
		return NULL;
	}
	gzbuffer(t->gz, 1 << 17);
	t->format = format;
	return t;
}

int
gh_text_close(gh_text *t)
{
	int rc = gzclose(t->gz), st = 0;

	if (rc != Z_OK && rc != Z_BUF_ERROR)
		st = gh_fail("%s: close failed (zlib error %d)", t->name, rc);
	if (rc == Z_BUF_ERROR)
		st = gh_fail("%s: truncated compressed data", t->name);
	free(t->line);
	free(t->tmp);
	free(t);
	return st;
}

int
gh_text_next(gh_text *t, gh_frame *f)
{
	int ok, k;

	gh_frame_init(f);
	if (setjmp(t->fail)) {      /* t is on the heap: defined here */
		for (k = 0; k < t->ntmp; k++) {
			free(t->tmp[k]);
			t->tmp[k] = NULL;
		}
		for (k = 0; t->data && k < t->ndata; k++)
			free(t->data[k]);
		free(t->data);
		t->data = NULL;
		t->ndata = 0;
		gh_frame_free(f);
		return -1;
	}
	if (t->format == FMT_AUTO) {
		while (text_line(t) && text_blank(t->line))
			;
		if (t->eof)
			text_fail(t, "empty input");
		t->pushed = !t->eof;
		if (!strncmp(t->line, "ITEM:", 5))
			t->format = FMT_DUMP;
		else if (!strncmp(t->line, "# frame", 7) || !strncmp(t->line, "# table", 7))
			t->format = FMT_TSV;
		else
			t->format = FMT_XYZR;
	}
	switch (t->format) {
	case FMT_DUMP: ok = text_dump_frame(t, f); break;
	case FMT_TSV: ok = text_tsv_frame(t, f); break;
	default: ok = text_xyzr_frame(t, f); break;
	}
	if (!ok && !t->frames)
		text_fail(t, "no frames in input");
	if (ok) {
		t->frames++;
		if (t->format != FMT_TSV)
			gh_meta_set(f, "source", t->name);
	}
	return ok;
}

void
gh_text_set_radius(gh_text *t, double r)
{
	t->radius = r;
}
