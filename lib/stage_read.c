/* The read stage's choices (gh-read, granheat_open/next): a file's format
 * (VTK and CSV by name, then VTK by its first bytes; the text formats are
 * textread.c's to tell apart), one VTK or CSV file ("-": stdin) into a
 * frame, and the periodic axes given on a text frame. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "stage.h"
#include "vtk.h"

static int
ends_with(const char *s, const char *tail)
{
	size_t n = strlen(s), m = strlen(tail);

	return n >= m && !strcmp(s + n - m, tail);
}

int
gh_file_format(int format, const char *path)
{
	static const char *vtk[] = { ".vtk", ".vtp", ".vtu", ".vtr", ".vtk.gz",
	    ".vtp.gz", ".vtu.gz", ".vtr.gz" };
	unsigned char head[64];
	size_t k;
	gzFile gz;
	int got;

	if (format != FMT_AUTO)
		return format;
	if (ends_with(path, ".csv") || ends_with(path, ".csv.gz"))
		return GH_FMT_CSV;
	for (k = 0; k < sizeof vtk / sizeof *vtk; k++)
		if (ends_with(path, vtk[k]))
			return GH_FMT_VTK;
	if (!strcmp(path, "-") || !(gz = gzopen(path, "rb")))
		return FMT_AUTO;      /* textread.c says what is wrong */
	got = gzread(gz, head, sizeof head);
	gzclose(gz);
	return got > 0 && gh_vtk_sniff(head, (size_t)got) ? GH_FMT_VTK : FMT_AUTO;
}

int
gh_read_particles(const char *path, int fmt, double radius, int periodic,
    gh_frame *f, int *flags)
{
	gh_pread_opts po;
	int rc;

	memset(&po, 0, sizeof po);
	po.periodic = periodic > 0 ? periodic : 0;
	po.radius = radius;
	*flags = 0;
	gh_frame_init(f);
	if (fmt == GH_FMT_CSV)
		rc = gh_csv_read(strcmp(path, "-") ? path : "/dev/stdin", &po, f);
	else if (!strcmp(path, "-")) {
		size_t n;
		unsigned char *buf = gh_slurp("-", &n);
		if (!buf)
			return -1;
		rc = gh_vtk_parse("<stdin>", buf, n, &po, f, flags);
		free(buf);
	} else
		rc = gh_vtk_read(path, &po, f, flags);
	return rc;
}

int
gh_set_periodic(gh_frame *f, int periodic)
{
	const char *flags[3];
	double d[6];
	int a;

	if (periodic < 0)
		return 0;
	if (periodic && gh_meta_domain(f, d) <= 0)
		return -1;
	for (a = 0; a < 3; a++)
		flags[a] = periodic >> a & 1 ? "pp" : "ff";
	gh_meta_set_boundary(f, flags);
	return 0;
}
