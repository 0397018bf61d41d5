/* LIGGGHTS/LAMMPS VTK particle files into a granheat frame: the entry
 * points (gh_vtk_sniff, gh_vtk_read, gh_vtk_parse), the whole file read
 * (plain or gzip), and the companion NAME_boundingBox_STEP.vtk or .vtr
 * that gives the domain.  A small, strict parser for what `dump
 * custom/vtk` writes, not a VTK library: vtklegacy.c (legacy), vtkxml.c
 * and xmllex.c (XML), vtkparse.c (state, types, arrays).
 *
 * Errors: every failure jumps back to the entry point with a message
 * "FILE: what is wrong" in gh_error(); the temporary memory is on one list freed there,
 * and the frame is built only once all of the file has been checked
 * (particles.c). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vtkparse.h"

int
gh_vtk_sniff(const unsigned char *h, size_t n)
{
	size_t q = 0;

	if (n >= 22 && !memcmp(h, "# vtk DataFile Version", 22))
		return 1;
	if (n >= 3 && !memcmp(h, "\xef\xbb\xbf", 3))
		q = 3;
	while (q < n && vtk_is_ws(h[q]))
		q++;
	if (n - q >= 5 && (!memcmp(h + q, "<?xml", 5) || !memcmp(h + q, "<VTKF", 5))) {
		size_t k;
		for (k = q; k + 8 <= n && k < 2048; k++)
			if (!memcmp(h + k, "<VTKFile", 8))
				return 2;
	}
	return 0;
}

/* parse a whole file into p; 0 ok, -1 error (gh_error()) */
static int
parse_any(P *p, const char *file, const unsigned char *b, size_t n)
{
	int kind = gh_vtk_sniff(b, n);

	memset(p, 0, sizeof *p);
	p->file = file;
	p->b = b;
	p->n = n;
	if (setjmp(p->jb))
		return -1;
	if (kind == 1)
		vtk_parse_legacy(p);
	else if (kind == 2) {
		if (p->n >= 3 && !memcmp(p->b, "\xef\xbb\xbf", 3))
			p->pos = 3;
		vtk_parse_xml(p);
	} else
		vtk_fail(p, "not a VTK file (neither '# vtk DataFile Version' nor "
		    "<VTKFile>)");
	return 0;
}

static int
finish(P *p, const char *name, const gh_pread_opts *o, const double *domain,
    gh_frame *f, int *flags)
{
	gh_pcol cols[MAX_ARRAYS];
	char step[32];
	int k, rc;

	for (k = 0; k < p->na; k++) {
		cols[k].name = p->a[k].name;
		cols[k].ncomp = p->a[k].ncomp;
		cols[k].isint = p->a[k].isint;
		cols[k].d = p->a[k].d;
		cols[k].i = p->a[k].i;
	}
	if (p->have_step)
		snprintf(step, sizeof step, "%lld", p->step);
	else
		gh_step_from_name(name, step, sizeof step);
	if (o && o->have_domain)
		domain = o->domain;
	if (o && o->periodic && !domain) {
		return gh_fail("%s: a periodic axis needs the domain, and no "
		    "bounding box (NAME_boundingBox_STEP.vtk or .vtr) is beside the "
		    "file", name);
	}
	rc = gh_particles_make(f, name, p->np, p->xyz, cols, p->na, step, domain,
	    o, NULL);
	if (rc == 0 && flags && p->single)
		*flags |= GH_PREAD_SINGLE;
	return rc;
}

/* the companion: NAME_boundingBox_STEP.vtk / .vtr, or STEM_boundingBox.ext */
static int
companion_box(const char *path, double box[6])
{
	const char *base = strrchr(path, '/'), *dot, *d;
	size_t L = strlen(path) + 64, k;
	char *cand = malloc(L), stem[4096];
	static const char *exts[] = { ".vtk", ".vtr" };
	int e, form;

	if (!cand)
		return 0;
	base = base ? base + 1 : path;
	dot = strrchr(base, '.');
	if (!dot || (size_t)(dot - path) >= sizeof stem) {
		free(cand);
		return 0;
	}
	memcpy(stem, path, (size_t)(dot - path));
	stem[dot - path] = 0;
	/* the digits before the extension */
	for (d = dot; d > base && isdigit((unsigned char)d[-1]); d--)
		;
	for (form = 0; form < 2; form++)
		for (e = 0; e < 2; e++) {
			/* legacy files have a .vtk box, XML ones a .vtr; try both */
			int ext = !strcmp(dot, ".vtk") ? e : 1 - e;
			P p;
			unsigned char *b;
			size_t n;
			FILE *fp;
			if (form == 0) {
				if (d == dot)
					continue;
				snprintf(cand, L, "%.*sboundingBox_%.*s%s", (int)(d - path),
				    path, (int)(dot - d), d, exts[ext]);
			} else
				snprintf(cand, L, "%s_boundingBox%s", stem, exts[ext]);
			if (!(fp = fopen(cand, "rb")))
				continue;
			fclose(fp);
			if (!(b = gh_slurp(cand, &n))) {
				free(cand);
				return -1;
			}
			if (parse_any(&p, cand, b, n) || !p.isbox) {
				char inner[600];
				if (!p.isbox && !p.failed)
					snprintf(inner, sizeof inner, "%s: not a bounding box", cand);
				else
					snprintf(inner, sizeof inner, "%s", gh_error());
				gh_fail("%s: bounding box %s", path, inner);
				vtk_free_all(&p);
				free(b);
				free(cand);
				return -1;
			}
			for (k = 0; k < 6; k++)
				box[k] = p.box[k];
			vtk_free_all(&p);
			free(b);
			free(cand);
			for (k = 0; k < 3; k++)
				if (!(box[2 * k + 1] > box[2 * k])) {
					return gh_fail("%s: bounding box: %c hi must "
					    "exceed lo", path, 'x' + (int)k);
				}
			return 1;
		}
	free(cand);
	return 0;
}

/* a file's bytes into f; companion: the file whose bounding box to look
 * for, or NULL.  1 a frame, 0 a bounding box, -1 */
static int
read_bytes(const char *name, const unsigned char *b, size_t n,
    const char *companion, const gh_pread_opts *o, gh_frame *f, int *flags)
{
	P p;
	double box[6];
	int rc, hb = 0;

	gh_frame_init(f);
	if (flags)
		*flags = 0;
	if (parse_any(&p, name, b, n)) {
		vtk_free_all(&p);
		return -1;
	}
	if (p.isbox) {
		vtk_free_all(&p);
		return 0;
	}
	if (companion && !(o && o->have_domain) &&
	    (hb = companion_box(companion, box)) < 0) {
		vtk_free_all(&p);
		return -1;
	}
	rc = finish(&p, name, o, hb > 0 ? box : NULL, f, flags);
	vtk_free_all(&p);
	return rc < 0 ? -1 : 1;
}

int
gh_vtk_parse(const char *name, const unsigned char *buf, size_t n,
    const gh_pread_opts *o, gh_frame *f, int *flags)
{
	return read_bytes(name, buf, n, NULL, o, f, flags);
}

int
gh_vtk_read(const char *path, const gh_pread_opts *o, gh_frame *f, int *flags)
{
	unsigned char *b;
	size_t n;
	int rc;

	gh_frame_init(f);
	if (flags)
		*flags = 0;
	if (!(b = gh_slurp(path, &n)))
		return -1;
	rc = read_bytes(path, b, n, path, o, f, flags);
	free(b);
	return rc;
}
