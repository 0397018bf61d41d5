/* The VTK readers' own header, not the library's (that is vtk.h): the
 * parser state every part of the VTK reader works on, and the functions
 * one part calls in another. */
#ifndef GH_VTKPARSE_H
#define GH_VTKPARSE_H

#include <setjmp.h>
#include <stddef.h>

#include "vtk.h"

#define MAX_ARRAYS GH_PCOLS_MAX
#define ZLIB_MAX_RATIO 1040     /* deflate cannot beat about 1032:1 */
/* a whole file inflates to at most this many bytes per byte of it (and
 * 1 MiB): a packing's coordinates, random doubles, barely compress, so a
 * real file stays far below it (gh-read(1), LIMITS) */
#define ZLIB_FILE_RATIO 64

/* ---- parser state (errors, memory: vtkparse.c) ------------------------ */
typedef union mblk { union mblk *next; max_align_t align; } mblk;

typedef struct {
	char *name;             /* the array's name */
	int ncomp;
	size_t ntup;
	int isint;
	double *d;
	int64_t *i;
} arr;

typedef struct {
	const char *file;       /* for messages */
	const unsigned char *b; /* the whole file */
	size_t n, pos;
	jmp_buf jb;
	int failed;             /* jumped back with a message (gh_error()) */
	mblk *mem;
	/* results */
	int isbox;              /* a bounding-box file */
	double box[6];
	int have_box;
	size_t np;
	int have_points;
	double *xyz;            /* np * 3 */
	int single;
	arr a[MAX_ARRAYS];
	int na;
	int have_step;
	long long step;
	uint64_t inflated;      /* zlib bytes out so far (the file's bound) */
} P;

enum { T_INT, T_UINT, T_FLOAT };
typedef struct { const char *legacy, *xml; int size, kind; } vtype;

typedef struct {
	char name[64];
	int end, selfclose;
	int nattr;
	char *an[40], *av[40];
} xtag;

/* a byte source: raw bytes or base64 text (concatenated encodings, i.e.
 * padding inside the text, allowed: VTK may encode header and data apart) */
typedef struct {
	P *p;
	const unsigned char *s, *e;
	int b64;
	unsigned char pend[3];
	int npend, ipend;
	const char *name;
} src;

typedef struct {
	int big;                /* byte_order BigEndian */
	int hdr64;              /* header_type UInt64 */
	int zlib;               /* compressor vtkZLibDataCompressor */
} xfile;

/* vtkparse.c: errors, memory, value types, arrays */
_Noreturn void vtk_fail(P *p, const char *fmt, ...);
void *vtk_alloc(P *p, size_t n);
void *vtk_alloc_n(P *p, size_t n, size_t size);
char *vtk_strdup(P *p, const char *s, size_t n);
void vtk_free_all(P *p);
const vtype *vtk_type_legacy(P *p, const char *s);
const vtype *vtk_type_xml(P *p, const char *s, const char *name);
void vtk_convert(P *p, const vtype *t, const unsigned char *src, int big,
    size_t count, double *d, int64_t *iv, const char *name);
void vtk_token(P *p, const vtype *t, const char *s, size_t k, double *d,
    int64_t *iv, const char *name);
arr *vtk_new_array(P *p, const char *name, int ncomp, size_t ntup,
    const vtype *t);
int vtk_is_ws(int c);
long long vtk_step_value(P *p, const arr *a, const char *name);
int vtk_all_digits(const char *s);   /* decimal digits only, not empty */
/* p->box on axis ax: the least and the greatest of a's values */
void vtk_box_axis(P *p, int ax, const arr *a);

/* vtklegacy.c */
void vtk_parse_legacy(P *p);

/* xmllex.c: tags, attributes, binary blocks */
const char *xml_attr(const xtag *t, const char *name);
const unsigned char *xml_find(P *p, size_t from, const char *what);
int xml_next(P *p, xtag *t);
size_t xml_src_left(const src *s);
uint64_t xml_src_word(src *s, const xfile *x);
unsigned char *xml_block(src *s, const xfile *x, size_t want);

/* vtkxml.c */
void vtk_parse_xml(P *p);

#endif
