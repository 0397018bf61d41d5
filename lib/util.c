/* Messages, the last error, checked allocation, number parsing.  The
 * command line (options, usage, reports) is the tools' (tools/tool.c). */
#define _DEFAULT_SOURCE       /* madvise */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <stdatomic.h>
#include <stdint.h>
#include <unistd.h>
#include <sys/mman.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "gh.h"

_Thread_local const char *argv0 = "granheat";  /* per thread: the API names its stage */
int gh_debug;

void
setprogname(const char *s)
{
	const char *p = strrchr(s, '/');

	argv0 = p ? p + 1 : s;
}

static void
vmsg(const char *fmt, va_list ap)
{
	fflush(stdout);
	fprintf(stderr, "%s: ", argv0);
	vfprintf(stderr, fmt, ap);
	if (fmt[0] && fmt[strlen(fmt) - 1] == ':')
		fprintf(stderr, " %s", strerror(errno));
	fputc('\n', stderr);
}

_Noreturn void
eprintf(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vmsg(fmt, ap);
	va_end(ap);
	exit(1);
}

void
weprintf(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vmsg(fmt, ap);
	va_end(ap);
}

/* per thread: the API (lib/api.c) may be called from several threads */
static _Thread_local char errbuf[1024];
static _Thread_local const char *errabout;  /* the quantity it is about */
static _Thread_local size_t errat;          /* where that message begins */

/* set by granheat_interrupt() (a signal handler or another thread): the
 * long loops (CG, the transient's steps) stop with an error */
volatile sig_atomic_t gh_interrupted;

/* The last error of a lib/ function that returned a failure status. */
static void
vfail(const char *about, const char *fmt, va_list ap)
{
	char m[sizeof errbuf];
	size_t n, k;

	vsnprintf(m, sizeof m, fmt, ap);
	/* a message that ends with the last one wraps it ("FILE: %s"): it is
	 * about what that one was about */
	n = strlen(m);
	k = strlen(errbuf);
	if (about) {
		errabout = about;
		errat = 0;
	} else if (errabout && k && n >= k && !strcmp(m + n - k, errbuf))
		errat += n - k;
	else
		errabout = NULL;
	memcpy(errbuf, m, n + 1);
}

int
gh_fail(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vfail(NULL, fmt, ap);
	va_end(ap);
	return -1;
}

int
gh_fail_about(const char *about, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vfail(about, fmt, ap);
	va_end(ap);
	return -1;
}

int
gh_vfail_at(const char *file, long line, const char *fmt, va_list ap)
{
	char m[512];

	vsnprintf(m, sizeof m, fmt, ap);
	if (line >= 0)
		return gh_fail("%s:%ld: %s", file, line, m);
	return gh_fail("%s: %s", file, m);
}

const char *
gh_error_about(size_t *at)
{
	if (at)
		*at = errabout ? errat : 0;
	return errabout;
}

const char *
gh_error(void)
{
	return errbuf[0] ? errbuf : "unknown error";
}

/* The heap's growth hinted as huge pages, as a large block is: the part
 * of the heap above the last hint, after an allocation moved its end */
static _Atomic uintptr_t heap_hinted;

static void
heap_hint(void)
{
#ifdef MADV_HUGEPAGE
	uintptr_t h = atomic_load(&heap_hinted), e;

	if (!h || (e = (uintptr_t)sbrk(0) & ~(uintptr_t)4095) <= h)
		return;
	if (atomic_compare_exchange_strong(&heap_hinted, &h, e))
		madvise((void *)h, e - h, MADV_HUGEPAGE);
#endif
}

/* Large blocks (whole columns of a frame) in transparent huge pages where
 * the kernel offers them: a first touch then faults once per 2 MiB, not
 * once per 4 KiB, which on virtual machines is most of the cost of moving
 * a frame (measured: gh-resist of a 1e6-sphere frame, 5.2 s -> 1.6 s). */
void *
bigpages(void *p, size_t n)
{
#ifdef MADV_HUGEPAGE
	/* the pages the block touches, outward: a block malloc mapped then
	 * gets its whole mapping, not all but its first page (that split the
	 * mapping in two, and mremap refuses a range over two mappings: every
	 * realloc of a large block was a copy, 600 MB of gh-neighbors' pairs
	 * at 1e6 spheres); a block on the heap shares the hint with its
	 * neighbours, which is only a hint */
	uintptr_t a = (uintptr_t)p & ~(uintptr_t)4095,
	    e = ((uintptr_t)p + n + 4095) & ~(uintptr_t)4095;

	if (p && n >= ((size_t)4 << 20) && e > a)
		madvise((void *)a, e - a, MADV_HUGEPAGE);
	heap_hint();
#else
	(void)n;
#endif
	return p;
}

/* Once, at a tool's start (opt_init): the blocks below 32 MiB from one
 * heap that grows 64 MiB at a time, in huge pages (heap_hint), and keeps
 * what is freed for the next block instead of giving it back and taking
 * fresh pages again.  A stage's columns of a 2e4-sphere frame (a few
 * hundred KB each) were each a fresh mapping, faulted in 4 KiB at a time:
 * 3000-5000 faults a stage, a fifth to a half of its time on this VM
 * (bench/results/speed.md).  Larger blocks stay mappings of their own,
 * which realloc grows without copying (bigpages). */
void
gh_heap_setup(void)
{
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
	void *p;
	uintptr_t a, e;

	mallopt(M_MMAP_THRESHOLD, 32 << 20);
	mallopt(M_TRIM_THRESHOLD, 256 << 20);
	mallopt(M_TOP_PAD, 64 << 20);
	if (!(p = malloc(1)))
		return;
	a = (uintptr_t)p & ~(uintptr_t)4095;
	e = (uintptr_t)sbrk(0) & ~(uintptr_t)4095;
	if (e > a && e - a < ((uintptr_t)1 << 30)) {   /* p on the heap */
		madvise((void *)a, e - a, MADV_HUGEPAGE);
		atomic_store(&heap_hinted, e);
	}
	free(p);
#endif
}

void *
emalloc(size_t n)
{
	void *p = malloc(n ? n : 1);

	if (!p)
		eprintf("out of memory (%zu bytes)", n);
	return bigpages(p, n);
}

void *
ecalloc(size_t n, size_t size)
{
	void *p = calloc(n ? n : 1, size ? size : 1);

	if (!p)
		eprintf("out of memory (%zu x %zu bytes)", n, size);
	return bigpages(p, n * size);
}

void *
ereallocarray(void *p, size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		eprintf("allocation overflow (%zu x %zu bytes)", n, size);
	p = realloc(p, n * size > 0 ? n * size : 1);
	if (!p)
		eprintf("out of memory (%zu x %zu bytes)", n, size);
	return bigpages(p, n * size);
}

char *
estrdup(const char *s)
{
	size_t n = strlen(s) + 1;

	return memcpy(emalloc(n), s, n);
}

int
parse_double(const char *s, double *out)
{
	char *end;

	/* decimal only: strtod also takes hex floats (0x1p-1), which no DEM
	 * code writes and the VTK readers refuse (#23) */
	if (strpbrk(s, "xX"))
		return 0;
	errno = 0;
	*out = strtod(s, &end);
	if (end == s || *end || (errno == ERANGE && fabs(*out) > 1) || !isfinite(*out))
		return 0;
	return 1;
}

int
parse_long(const char *s, long *out)
{
	char *end;

	errno = 0;
	*out = strtol(s, &end, 10);
	return end != s && !*end && !errno;
}

double
now_seconds(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
