/* The VTK readers' parser state: errors (a message and a jump back to the
 * entry point), the temporary memory on one list, the value types of
 * legacy and XML VTK, their conversion from bytes or decimal text, and the
 * arrays read.  Shared by vtklegacy.c, xmllex.c, vtkxml.c and vtk.c. */
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vtkparse.h"

_Noreturn void
vtk_fail(P *p, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	gh_vfail_at(p->file, -1, fmt, ap);
	va_end(ap);
	p->failed = 1;
	longjmp(p->jb, 1);
}

void *
vtk_alloc(P *p, size_t n)
{
	mblk *b;

	if (n > SIZE_MAX - sizeof *b || !(b = malloc(sizeof *b + n)))
		vtk_fail(p, "out of memory");
	b->next = p->mem;
	p->mem = b;
	return b + 1;
}

void *
vtk_alloc_n(P *p, size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		vtk_fail(p, "count %zu too large", n);
	return vtk_alloc(p, n && size ? n * size : 1);
}

char *
vtk_strdup(P *p, const char *s, size_t n)
{
	char *d = vtk_alloc(p, n + 1);

	memcpy(d, s, n);
	d[n] = 0;
	return d;
}

void
vtk_free_all(P *p)
{
	mblk *b, *nx;

	for (b = p->mem; b; b = nx) {
		nx = b->next;
		free(b);
	}
	p->mem = NULL;
}

static const vtype vtypes[] = {
	{ "char", "Int8", 1, T_INT }, { "unsigned_char", "UInt8", 1, T_UINT },
	{ "short", "Int16", 2, T_INT }, { "unsigned_short", "UInt16", 2, T_UINT },
	{ "int", "Int32", 4, T_INT }, { "unsigned_int", "UInt32", 4, T_UINT },
	{ "long", NULL, 8, T_INT }, { "unsigned_long", NULL, 8, T_UINT },
	{ "vtktypeint64", "Int64", 8, T_INT }, { "vtktypeuint64", "UInt64", 8, T_UINT },
	{ "vtkIdType", NULL, 8, T_INT },
	{ "float", "Float32", 4, T_FLOAT }, { "double", "Float64", 8, T_FLOAT },
};

const vtype *
vtk_type_legacy(P *p, const char *s)
{
	size_t k;

	for (k = 0; k < sizeof vtypes / sizeof *vtypes; k++)
		if (!strcmp(s, vtypes[k].legacy))
			return &vtypes[k];
	vtk_fail(p, "unknown data type '%.40s'", s);
}

const vtype *
vtk_type_xml(P *p, const char *s, const char *name)
{
	size_t k;

	for (k = 0; k < sizeof vtypes / sizeof *vtypes; k++)
		if (vtypes[k].xml && !strcmp(s, vtypes[k].xml))
			return &vtypes[k];
	vtk_fail(p, "array '%.60s': unknown type '%.40s'", name, s);
}

/* one value of type t from bytes, big- or little-endian, into d or i */
void
vtk_convert(P *p, const vtype *t, const unsigned char *src, int big, size_t count,
    double *d, int64_t *iv, const char *name)
{
	size_t k;
	int b;

	for (k = 0; k < count; k++, src += t->size) {
		uint64_t u = 0;
		for (b = 0; b < t->size; b++)
			u |= (uint64_t)src[big ? b : t->size - 1 - b] <<
			    (8 * (t->size - 1 - b));
		if (t->kind == T_FLOAT) {
			double v;
			if (t->size == 4) {
				uint32_t u32 = (uint32_t)u;
				float f;
				memcpy(&f, &u32, 4);
				v = f;
			} else
				memcpy(&v, &u, 8);
			if (!isfinite(v))
				vtk_fail(p, "array '%.60s': value %zu is not a finite number",
				    name, k);
			d[k] = v;
		} else if (t->kind == T_UINT) {
			if (u > INT64_MAX)
				vtk_fail(p, "array '%.60s': value %zu out of range", name, k);
			iv[k] = (int64_t)u;
		} else {
			int shift = 64 - 8 * t->size;
			/* sign-extend without implementation-defined shifts */
			if (shift && (u >> (8 * t->size - 1)) & 1)
				u |= ~(uint64_t)0 << (8 * t->size);
			memcpy(&iv[k], &u, 8);
		}
	}
}

/* a decimal token as the value of type t */
void
vtk_token(P *p, const vtype *t, const char *s, size_t k, double *d,
    int64_t *iv, const char *name)
{
	char *end;

	errno = 0;
	if (t->kind == T_FLOAT) {
		double v = strtod(s, &end);
		/* decimal only: strtod also reads hex floats, which no VTK
		 * writer emits */
		if (end == s || *end || !isfinite(v) || strpbrk(s, "xX"))
			vtk_fail(p, "array '%.60s': value %zu is not a finite number: "
			    "'%.30s'", name, k, s);
		if (t->size == 4 && fabs(v) > FLT_MAX)
			vtk_fail(p, "array '%.60s': value %zu = %.30s out of range for a "
			    "float (Float32)", name, k, s);
		d[k] = v;
	} else {
		long long v = strtoll(s, &end, 10);
		if (end == s || *end || errno || strpbrk(s, "xX"))
			vtk_fail(p, "array '%.60s': value %zu is not an integer: '%.30s'",
			    name, k, s);
		if (t->kind == T_UINT && v < 0)
			vtk_fail(p, "array '%.60s': value %zu is negative", name, k);
		if (t->size < 8 && (t->kind == T_UINT ? v >> (8 * t->size) != 0 :
		    v < -(1LL << (8 * t->size - 1)) || v >= 1LL << (8 * t->size - 1)))
			vtk_fail(p, "array '%.60s': value %zu = %lld out of range for its "
			    "%d-byte type", name, k, v, t->size);
		iv[k] = v;
	}
}

arr *
vtk_new_array(P *p, const char *name, int ncomp, size_t ntup, const vtype *t)
{
	arr *a;

	if (p->na >= MAX_ARRAYS)
		vtk_fail(p, "more than %d arrays", MAX_ARRAYS);
	a = &p->a[p->na++];
	a->name = vtk_strdup(p, name, strlen(name));
	a->ncomp = ncomp;
	a->ntup = ntup;
	a->isint = t->kind != T_FLOAT;
	if (ncomp < 1 || (ntup && (size_t)ncomp > SIZE_MAX / 16 / ntup))
		vtk_fail(p, "array '%.60s': bad size %d x %zu", name, ncomp, ntup);
	if (a->isint)
		a->i = vtk_alloc_n(p, ntup * ncomp, sizeof *a->i);
	else
		a->d = vtk_alloc_n(p, ntup * ncomp, sizeof *a->d);
	return a;
}

int
vtk_is_ws(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* a CYCLE or TimeStep value: an integer the timestep can hold (a cast
 * of 1e300 to long long is undefined; -5.7 is not a step) */
long long
vtk_step_value(P *p, const arr *a, const char *name)
{
	double v;

	if (a->isint)
		return a->i[0];
	v = a->d[0];
	if (!(v == floor(v) && fabs(v) < 9.2e18))
		vtk_fail(p, "%s %.17g: not an integer timestep", name, v);
	return (long long)v;
}

/* a count or index as VTK writes it: decimal digits only (strtoull takes
 * a sign, leading space and 0x, which no writer emits) */
int
vtk_all_digits(const char *s)
{
	if (!*s)
		return 0;
	for (; *s; s++)
		if (*s < '0' || *s > '9')
			return 0;
	return 1;
}

void
vtk_box_axis(P *p, int ax, const arr *a)
{
	size_t q;

	p->box[2 * ax] = p->box[2 * ax + 1] = a->isint ? (double)a->i[0] :
	    a->d[0];
	for (q = 0; q < a->ntup; q++) {
		double w = a->isint ? (double)a->i[q] : a->d[q];
		if (w < p->box[2 * ax]) p->box[2 * ax] = w;
		if (w > p->box[2 * ax + 1]) p->box[2 * ax + 1] = w;
	}
}
