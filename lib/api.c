/* api.c: the C API of libgranheat.so (granheat.h, man/granheat.3): the
 * version, this thread's error and warnings, the interrupt.
 *
 * The API's files, one job each: api_opts.c (the options), api_frame.c
 * (frames in memory), api_read.c (gh-read), api_net.c (gh-neighbors,
 * gh-resist), api_solve.c (gh-solve), api_directed.c (gh-directed).  A
 * stage copies its input frame (solve and directed only when they add to
 * it) and runs on it the lib/ calls that the tool's process() makes, in
 * the same order with the same arguments (lib/stage_*.c): the numbers
 * are the tool's, bit for bit (tests/t_api.py checks every stage against
 * its tool).  What the tool prints as a warning is here a warning of the
 * call; what it exits on is a -1 with the message.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_int.h"

const char *
granheat_version(void)
{
	return GH_VERSION;
}

int
granheat_abi(void)
{
	return GRANHEAT_ABI;
}

const char *
granheat_error(void)
{
	return gh_error();
}

void
granheat_interrupt(void)
{
	gh_interrupted = 1;
}

void
granheat_clear_interrupt(void)
{
	gh_interrupted = 0;
}

/* ---- warnings: what a tool prints as one, kept for granheat_warnings() ---- */
static _Thread_local char warnbuf[8192];
static _Thread_local size_t warnlen;

static void
collect(void *ctx, const char *msg)
{
	size_t n = strlen(msg);

	(void)ctx;
	if (warnlen + n + 2 > sizeof warnbuf)
		return;         /* the first ones kept */
	memcpy(warnbuf + warnlen, msg, n);
	warnlen += n;
	warnbuf[warnlen++] = '\n';
	warnbuf[warnlen] = 0;
}

/* a call begins: its name in messages, no warnings yet */
void
api_begin(const char *prog)
{
	argv0 = prog;
	warnlen = 0;
	warnbuf[0] = 0;
	gh_warn_to(collect, NULL);
}

const char *
granheat_warnings(void)
{
	return warnbuf;
}
