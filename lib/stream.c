/* The granheat binary stream: frames of named metadata and named, typed,
 * column-major tables, each checked by CRC32, written and read, and the
 * loop of every stage over it (gh_filter).  Layout in man/gh-format.5;
 * the frames in memory are frame.c's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <zlib.h>

#include "gh.h"
#include "frame.h"

const char *const gh_xyz_col[3] = { "x", "y", "z" };
const char *const gh_normal_col[3] = { "nx", "ny", "nz" };

static const unsigned char magic[13] = "\x89granheat\r\n\x1a\n";
#define GH_FORMAT_VERSION 1
#define MAX_NAME 255
#define MAX_META_BYTES (16u << 20)
#define MAX_TABLES GH_MAX_TABLES
#define MAX_COLS GH_MAX_COLS
#define CHUNK (16u << 20)

size_t
gh_type_size(int type)
{
	switch (type) {
	case GH_F64: case GH_I64: return 8;
	case GH_F32: case GH_I32: return 4;
	case GH_U8: return 1;
	}
	return 0;
}

static const char *type_names[] = { "", "f64", "f32", "i64", "i32", "u8" };

const char *
gh_type_name(int type)
{
	return type >= GH_F64 && type <= GH_U8 ? type_names[type] : "?";
}

int
gh_type_parse(const char *s)
{
	int t;

	for (t = GH_F64; t <= GH_U8; t++)
		if (!strcmp(s, type_names[t]))
			return t;
	return 0;
}

static int
host_is_le(void)
{
	const uint16_t one = 1;

	return *(const unsigned char *)&one == 1;
}

static void
swap_bytes(void *data, size_t n, size_t size)
{
	unsigned char *p = data, t;
	size_t i, k;

	if (size < 2 || host_is_le())
		return;
	for (i = 0; i < n; i++, p += size)
		for (k = 0; k < size / 2; k++) {
			t = p[k];
			p[k] = p[size - 1 - k];
			p[size - 1 - k] = t;
		}
}

/* ---- a growable byte buffer for headers ------------------------------ */
typedef struct { unsigned char *p; size_t n, cap; } buf;

static void
buf_put(buf *b, const void *src, size_t n)
{
	if (b->n + n > b->cap) {
		b->cap = (b->n + n) * 2 + 64;
		b->p = ereallocarray(b->p, b->cap, 1);
	}
	memcpy(b->p + b->n, src, n);
	b->n += n;
}

static void
buf_uint(buf *b, uint64_t v, int bytes)
{
	unsigned char le[8];
	int i;

	for (i = 0; i < bytes; i++)
		le[i] = (unsigned char)(v >> (8 * i));
	buf_put(b, le, bytes);
}

static int meta_key_ok(const char *key);

/* a write in progress: errors jump back to gh_frame_write */
typedef struct {
	FILE *fp;
	jmp_buf fail;
	buf b, m, t;             /* frame header, metadata, table header */
} wctx;

static void
buf_name(wctx *w, buf *b, const char *s)
{
	size_t n = strlen(s), i;

	if (n > MAX_NAME) {
		gh_fail("name too long for the stream: '%.40s...'", s);
		longjmp(w->fail, 1);
	}
	for (i = 0; i < n; i++)     /* what a reader would refuse */
		if ((unsigned char)s[i] <= ' ')
			break;
	if (!n || i < n) {
		gh_fail("name '%.40s': a name is 1 to 255 bytes, none white space or "
		    "a control character", s);
		longjmp(w->fail, 1);
	}
	buf_uint(b, n, 2);
	buf_put(b, s, n);
}

static void
ewrite(wctx *w, const void *p, size_t n)
{
	if (n && fwrite(p, 1, n, w->fp) != n) {
		gh_fail("write error: %s", strerror(errno));
		longjmp(w->fail, 1);
	}
}

static void
write_crc_block(wctx *w, buf *b)
{
	unsigned char le[4];
	uLong crc = crc32(0L, b->p, (uInt)b->n);
	int i;

	for (i = 0; i < 4; i++)
		le[i] = (unsigned char)(crc >> (8 * i));
	ewrite(w, b->p, b->n);
	ewrite(w, le, 4);
}

static void
write_table(wctx *w, const gh_table *t, buf *bp)
{
	unsigned char le[4];
	uLong crc = crc32(0L, Z_NULL, 0);
	size_t sz, nb;
	int c, i;

	bp->n = 0;
	buf_name(w, bp, t->name);
	buf_uint(bp, t->nrows, 8);
	buf_uint(bp, t->ncols, 4);
	for (c = 0; c < t->ncols; c++) {
		buf_name(w, bp, t->cols[c].name);
		buf_uint(bp, t->cols[c].type, 1);
	}
	write_crc_block(w, bp);
	for (c = 0; c < t->ncols; c++) {
		sz = gh_type_size(t->cols[c].type);
		nb = t->nrows * sz;
		swap_bytes(t->cols[c].data, t->nrows, sz);
		crc = crc32_z(crc, t->cols[c].data, nb);
		if (nb && fwrite(t->cols[c].data, 1, nb, w->fp) != nb) {
			swap_bytes(t->cols[c].data, t->nrows, sz);
			gh_fail("write error: %s", strerror(errno));
			longjmp(w->fail, 1);
		}
		swap_bytes(t->cols[c].data, t->nrows, sz);
	}
	for (i = 0; i < 4; i++)
		le[i] = (unsigned char)(crc >> (8 * i));
	ewrite(w, le, 4);
}

int
gh_frame_write(FILE *fp, const gh_frame *f)
{
	/* the state on the heap: it stays defined across the longjmp */
	wctx *w = ecalloc(1, sizeof *w);
	int i, rc = 0;

	w->fp = fp;
	if (setjmp(w->fail)) {
		rc = -1;
		goto done;
	}
	if (f->nmeta > GH_MAX_META_KEYS) {
		gh_fail("too many metadata keys for the stream (%d, at most %d)",
		    f->nmeta, GH_MAX_META_KEYS);
		longjmp(w->fail, 1);
	}
	for (i = 0; i < f->nmeta; i++) {
		/* what a reader would refuse is not written */
		if (!meta_key_ok(f->keys[i]) || strpbrk(f->vals[i], "\n\r")) {
			gh_fail("metadata '%.40s': a key has no white space or control "
			    "character, a value no line end", f->keys[i]);
			longjmp(w->fail, 1);
		}
		buf_put(&w->m, f->keys[i], strlen(f->keys[i]) + 1);
		buf_put(&w->m, f->vals[i], strlen(f->vals[i]) + 1);
	}
	buf_put(&w->b, magic, sizeof magic);
	buf_uint(&w->b, GH_FORMAT_VERSION, 1);
	buf_uint(&w->b, 0, 2);
	buf_uint(&w->b, f->nmeta, 4);
	buf_uint(&w->b, f->ntables, 4);
	buf_uint(&w->b, w->m.n, 4);
	if (w->m.n)
		buf_put(&w->b, w->m.p, w->m.n);
	write_crc_block(w, &w->b);
	for (i = 0; i < f->ntables; i++)
		write_table(w, &f->tables[i], &w->t);
	if (fflush(fp) == EOF)
		rc = gh_fail("write error: %s", strerror(errno));
done:
	free(w->b.p);
	free(w->m.p);
	free(w->t.p);
	free(w);
	return rc;
}


/* ---- reading ----------------------------------------------------------- */
void
gh_reader_open(gh_reader *r, FILE *fp, const char *name)
{
	r->fp = fp;
	r->name = name;
	r->frameno = 0;
	r->skip = NULL;
}

typedef struct {
	gh_reader *r;
	const char *table;       /* for messages */
	uLong crc;
	jmp_buf fail;            /* back to gh_frame_read */
	void *tmp;               /* a block being read, freed on failure */
} rctx;

static _Noreturn void
rfail(rctx *c, const char *what)
{
	if (c->table)
		gh_fail("%s: frame %ld, table '%s': %s", c->r->name, c->r->frameno,
		    c->table, what);
	else
		gh_fail("%s: frame %ld: %s", c->r->name, c->r->frameno, what);
	longjmp(c->fail, 1);
}

/* what a file that is not a stream looks like (the files people feed a
 * stage by mistake are particle files: the tool says how to read them),
 * as the last error's quantity; the message */
static const char *
not_stream(const unsigned char *b, size_t n)
{
	const char *m = "not a granheat stream (bad signature)", *about =
	    GH_ABOUT_NOT_STREAM;

	if (n >= 2 && b[0] == 0x1f && b[1] == 0x8b)
		m = "not a granheat stream but gzip (a dump?)", about = GH_ABOUT_STREAM;
	else if (n >= 5 && (!memcmp(b, "ITEM:", 5) || !memcmp(b, "# vtk", 5) ||
	    !memcmp(b, "<?xml", 5) || !memcmp(b, "<VTKF", 5)))
		m = "not a granheat stream but a dump or VTK file", about =
		    GH_ABOUT_STREAM;
	gh_fail_about(about, "%s", m);
	return m;
}

static void
rbytes(rctx *c, void *p, size_t n)
{
	if (n && fread(p, 1, n, c->r->fp) != n)
		rfail(c, ferror(c->r->fp) ? "read error" : "truncated");
	c->crc = crc32_z(c->crc, p, n);
}

static uint64_t
ruint(rctx *c, int bytes)
{
	unsigned char le[8];
	uint64_t v = 0;
	int i;

	rbytes(c, le, bytes);
	for (i = 0; i < bytes; i++)
		v |= (uint64_t)le[i] << (8 * i);
	return v;
}

static char *
rname(rctx *c)
{
	size_t n = ruint(c, 2);
	char *s;
	size_t i;

	if (n > MAX_NAME)
		rfail(c, "name too long (at most 255 bytes)");
	s = c->tmp = emalloc(n + 1);
	rbytes(c, s, n);
	s[n] = 0;
	for (i = 0; i < n; i++)
		if ((unsigned char)s[i] <= ' ')
			rfail(c, "bad character in a name");
	if (!n)
		rfail(c, "empty name");
	c->tmp = NULL;
	return s;
}

static void
rcheck(rctx *c, const char *what)
{
	uLong want = c->crc;

	if (ruint(c, 4) != (want & 0xffffffffu))
		rfail(c, what);
	c->crc = crc32(0L, Z_NULL, 0);
}

/* Read n bytes into a buffer grown as the data arrives, so that a count
 * in a corrupt header never allocates more than twice what the input
 * holds, or RESERVE bytes.  The first block is min(n, RESERVE): above glibc's
 * largest mmap threshold (32 MiB), so that a larger column is mapped from
 * the start and grows by mremap, not by copying (a block on the heap was
 * copied at every doubling: a third of a frame's read at 1e6 spheres);
 * address space only, touched as the data arrives. */
#define RESERVE ((size_t)64 << 20)

static void *
rgrow(rctx *c, size_t n)
{
	unsigned char *p = NULL;
	size_t have = 0, cap = 0, want;

	while (have < n) {
		want = n - have < CHUNK ? n - have : CHUNK;
		if (have + want > cap) {
			cap = have + want > 2 * cap ? have + want : 2 * cap;
			if (cap < RESERVE)
				cap = RESERVE;
			if (cap > n)
				cap = n;
			p = c->tmp = ereallocarray(p, cap, 1);
		}
		if (fread(p + have, 1, want, c->r->fp) != want)
			rfail(c, "truncated table data");
		c->crc = crc32_z(c->crc, p + have, want);
		have += want;
	}
	c->tmp = NULL;
	return p ? p : emalloc(1);
}

static int
skipped(const gh_reader *r, const char *name)
{
	const char *const *s;

	for (s = r->skip; s && *s; s++)
		if (!strcmp(*s, name))
			return 1;
	return 0;
}

/* a column not kept (gh_reader.skip): its bytes through a small buffer
 * into the CRC (the frame checked whole, the column's pages never touched) */
static void
rdiscard(rctx *c, size_t n)
{
	size_t want, cap = n < CHUNK / 16 ? n : CHUNK / 16;
	unsigned char *p = c->tmp = emalloc(cap ? cap : 1);

	for (; n; n -= want) {
		want = n < cap ? n : cap;
		if (fread(p, 1, want, c->r->fp) != want)
			rfail(c, "truncated table data");
		c->crc = crc32_z(c->crc, p, want);
	}
	c->tmp = NULL;
	free(p);
}

/* the columns read and not kept leave the table */
static void
drop_skipped(const gh_reader *r, gh_table *t)
{
	int i, k;

	for (i = k = 0; i < t->ncols; i++)
		if (skipped(r, t->cols[i].name) && !t->cols[i].data)
			free(t->cols[i].name);
		else
			t->cols[k++] = t->cols[i];
	t->ncols = k;
}

static void
read_table(rctx *c, gh_table *t)
{
	uint64_t ncols;
	size_t sz;
	int i, k;

	c->table = "?";
	t->name = rname(c);
	c->table = t->name;
	t->nrows = ruint(c, 8);
	ncols = ruint(c, 4);
	if (ncols > MAX_COLS)
		rfail(c, "too many columns (at most 1024)");
	t->cols = ecalloc(ncols, sizeof *t->cols);
	t->ncols = (int)ncols;   /* after cols: a failure frees what is there */
	for (i = 0; i < t->ncols; i++) {
		t->cols[i].name = rname(c);
		t->cols[i].type = (int)ruint(c, 1);
		if (!gh_type_size(t->cols[i].type))
			rfail(c, "column of unknown type");
		for (k = 0; k < i; k++)
			if (!strcmp(t->cols[k].name, t->cols[i].name))
				rfail(c, "duplicate column name");
	}
	rcheck(c, "header CRC mismatch (corrupt stream)");
	for (i = 0; i < t->ncols; i++) {
		sz = gh_type_size(t->cols[i].type);
		if (t->nrows > SIZE_MAX / 8)
			rfail(c, "absurd row count");
		if (skipped(c->r, t->cols[i].name))
			rdiscard(c, t->nrows * sz);
		else if ((t->cols[i].data = rgrow(c, t->nrows * sz)))
			swap_bytes(t->cols[i].data, t->nrows, sz);
	}
	rcheck(c, "data CRC mismatch (corrupt or truncated)");
	drop_skipped(c->r, t);
}

/* a metadata key is a name without white space or control characters
 * (every byte above ' '), a value has no line end (LF, CR): what the text view
 * (gh-cat, gh-read -f tsv) and granheat.py carry unchanged */
static int
meta_key_ok(const char *k)
{
	if (!*k)
		return 0;
	for (; *k; k++)
		if ((unsigned char)*k <= ' ')
			return 0;
	return 1;
}

static void
read_meta(rctx *c, gh_frame *f, size_t nmeta, size_t len)
{
	char *m, *p, *end;
	size_t i;

	if (len > MAX_META_BYTES)
		rfail(c, "metadata too large (at most 16 MiB)");
	if (nmeta > len / 2 + 1)     /* each key and value ends in a NUL */
		rfail(c, "malformed metadata");
	if (nmeta > GH_MAX_META_KEYS)
		rfail(c, "too many metadata keys (at most 4096)");
	m = rgrow(c, len);
	c->tmp = m;
	p = m;
	end = m + len;
	if (nmeta > 16)
		frame_meta_index(f, (int)nmeta);
	for (i = 0; i < nmeta; i++) {
		char *k = p, *v;
		if (!(p = memchr(p, 0, end - p)))
			break;
		v = ++p;
		if (!(p = memchr(p, 0, end - p)))
			break;
		p++;
		if (!meta_key_ok(k) || strpbrk(v, "\n\r"))
			rfail(c, "malformed metadata");
		if (frame_meta_find(f, k) >= 0)
			rfail(c, "malformed metadata (a key given twice)");
		frame_meta_append(f, k, v);
	}
	if (i < nmeta || p != end)
		rfail(c, "malformed metadata");
	c->tmp = NULL;
	free(m);
}

int
gh_frame_read(gh_reader *r, gh_frame *f)
{
	unsigned char sig[sizeof magic];
	rctx *cp = ecalloc(1, sizeof *cp);   /* defined across the longjmp */
	size_t got, nmeta, ntab, mlen;
	int i;

	gh_frame_init(f);
	cp->r = r;
	cp->crc = crc32(0L, Z_NULL, 0);
	if (setjmp(cp->fail)) {
		free(cp->tmp);
		free(cp);
		gh_frame_free(f);
		return -1;
	}
#define c (*cp)
	got = fread(sig, 1, sizeof sig, r->fp);
	if (got == 0 && !ferror(r->fp)) {
		free(cp);
		return 0;
	}
	if (got < sizeof sig || memcmp(sig, magic, sizeof magic))
		rfail(&c, got < sizeof sig && !memcmp(sig, magic, got) ?
		    "truncated" : not_stream(sig, got));
	c.crc = crc32(c.crc, sig, sizeof sig);
	if (ruint(&c, 1) != GH_FORMAT_VERSION)
		rfail(&c, "unsupported stream version");
	if (ruint(&c, 2) != 0)
		rfail(&c, "reserved bits set");
	nmeta = ruint(&c, 4);
	ntab = ruint(&c, 4);
	mlen = ruint(&c, 4);
	if (ntab > MAX_TABLES)
		rfail(&c, "too many tables (at most 64)");
	read_meta(&c, f, nmeta, mlen);
	rcheck(&c, "frame header CRC mismatch (corrupt stream)");
	f->tables = ecalloc(ntab, sizeof *f->tables);
	for (i = 0; i < (int)ntab; i++) {
		f->ntables = i + 1;
		read_table(&c, &f->tables[i]);
		{
			int k;
			for (k = 0; k < i; k++)
				if (!strcmp(f->tables[k].name, f->tables[i].name))
					rfail(&c, "table given twice");
		}
		c.table = NULL;
	}
	r->frameno++;
	free(cp);
	return 1;
#undef c
}

/* The loop of every stage: read each frame from stdin, process it, pass it
 * on to stdout (when the stage passes the stream on), flush the report. */
int
gh_filter(gh_process *process, void *ctx, int pass_on, FILE *report)
{
	return gh_filter_from(stdin, "<stdin>", process, ctx, pass_on, report);
}

int
gh_filter_from(FILE *in, const char *name, gh_process *process, void *ctx,
    int pass_on, FILE *report)
{
	return gh_filter_skip(in, name, NULL, process, ctx, pass_on, report);
}

int
gh_filter_skip(FILE *in, const char *name, const char *const *skip,
    gh_process *process, void *ctx, int pass_on, FILE *report)
{
	gh_reader rd;
	gh_frame f;
	int rc, st = 0;

	gh_reader_open(&rd, in, name);
	rd.skip = pass_on ? NULL : skip;     /* what is passed on is whole */
	while ((rc = gh_frame_read(&rd, &f)) > 0) {
		st = process(&f, rd.frameno - 1, ctx);
		if (!st && pass_on)
			st = gh_frame_write(stdout, &f);
		gh_frame_free(&f);
		if (!st && report && fflush(report) == EOF)
			st = gh_fail("write error on the report: %s", strerror(errno));
		if (st)
			return st;
	}
	return rc;
}
