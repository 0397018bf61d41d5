/* The text readers' own header, not the library's (gh.h has gh_text_*):
 * the state of an open text source and the functions the readers share. */
#ifndef GH_TEXT_H
#define GH_TEXT_H

#include <setjmp.h>
#include <zlib.h>

#include "gh.h"

struct gh_text {
	gzFile gz;
	const char *name;
	int format;
	long lineno;
	char *line;             /* current line, NUL-terminated, no newline */
	size_t cap;
	int pushed;             /* current line not consumed yet */
	int typed;              /* tsv: this frame has "# types" lines */
	int eof;
	long frames;
	double radius;          /* default radius for dumps without one */
	long prow0;             /* tsv: line of the first particle row */
	jmp_buf fail;           /* back to gh_text_next */
	void **tmp;             /* blocks of the frame being read (held), */
	int ntmp;               /* ntmp slots of them, NULL the free ones */
	unsigned char **data;   /* tsv: the columns being read */
	int ndata;
};

/* textread.c: lines, held blocks, errors, the frame's tables */
void *text_hold(gh_text *t, void *p);
void text_unhold(gh_text *t, void *p);
void text_release(gh_text *t, void *p);
_Noreturn void text_fail(gh_text *t, const char *fmt, ...);
_Noreturn void text_failed(gh_text *t);   /* gh_error() set already */
gh_table *text_table_add(gh_text *t, gh_frame *f, const char *name, size_t n);
void *text_col_add(gh_text *t, gh_table *p, const char *name, int type);
int text_line(gh_text *t);

/* textfield.c: fields and numbers */
char *text_skipws(char *s);
int text_split(char *s, char **f, int max);
int text_blank(const char *s);
double text_double(gh_text *t, const char *s, const char *col);
int64_t text_int(gh_text *t, const char *s, const char *col);

/* one frame of each format: 1 a frame, 0 the end */
int text_dump_frame(gh_text *t, gh_frame *f);
int text_xyzr_frame(gh_text *t, gh_frame *f);
int text_tsv_frame(gh_text *t, gh_frame *f);

/* particles.c */
void text_check_particles(gh_text *t, gh_table *p, long line0);

#endif
