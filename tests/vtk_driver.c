/* vtk_driver: VTK and CSV particle files into the granheat stream through
 * lib/vtk.c and lib/csv.c, as gh-read will once they are hooked in:
 *   vtk_driver [-f vtk|csv] [--periodic AXES] [--radius R] [--fuzz] FILE...
 * .csv / .csv.gz files go to the CSV reader, everything else to the VTK
 * reader (which checks the content).  A bounding-box file is skipped.  A
 * bad file: one line "vtk_driver: FILE: what is wrong", exit 1, nothing
 * written for it.  --fuzz: read stdin as one VTK file in memory. */
#include <stdlib.h>
#include <string.h>

#include "gh.h"
#include "vtk.h"

static int
is_csv(const char *path)
{
	size_t n = strlen(path);

	return (n > 4 && !strcmp(path + n - 4, ".csv")) ||
	    (n > 7 && !strcmp(path + n - 7, ".csv.gz"));
}

int
main(int argc, char **argv)
{
	gh_pread_opts o = { 0 };
	char msg[1024];
	gh_frame f;
	int i, rc, flags, fuzz = 0, csv = -1;

	setprogname(getenv("GH_DRIVER_NAME") ? getenv("GH_DRIVER_NAME") : "gh-read");
	for (i = 1; i < argc && argv[i][0] == '-' && argv[i][1]; i++) {
		if (!strcmp(argv[i], "--periodic") && i + 1 < argc) {
			const char *s = argv[++i];
			for (; *s; s++) {
				if (*s < 'x' || *s > 'z')
					usage_error("--periodic: axes are x, y, z: '%s'", argv[i]);
				o.periodic |= 1 << (*s - 'x');
			}
		} else if (!strcmp(argv[i], "--radius") && i + 1 < argc) {
			o.radius = opt_double("--radius", argv[++i]);
		} else if (!strcmp(argv[i], "-f") && i + 1 < argc) {
			i++;
			if (!strcmp(argv[i], "csv")) csv = 1;
			else if (!strcmp(argv[i], "vtk")) csv = 0;
			else usage_error("-f: vtk or csv, not '%s'", argv[i]);
		} else if (!strcmp(argv[i], "--fuzz")) {
			fuzz = 1;
		} else
			usage_error("usage: vtk_driver [--periodic AXES] [--radius R] FILE...");
	}
	if (fuzz) {
		static unsigned char buf[1 << 24];
		size_t n = fread(buf, 1, sizeof buf, stdin);
		rc = gh_vtk_parse("<stdin>", buf, n, &o, &f, &flags, msg, sizeof msg);
		if (rc == GH_PREAD_ERR)
			eprintf("%s", msg);
		if (rc == GH_PREAD_OK)
			gh_frame_free(&f);
		return 0;
	}
	refuse_tty_stdout();
	for (; i < argc; i++) {
		flags = 0;
		if (csv == 1 || (csv < 0 && is_csv(argv[i])))
			rc = gh_csv_read(argv[i], &o, &f, msg, sizeof msg);
		else
			rc = gh_vtk_read(argv[i], &o, &f, &flags, msg, sizeof msg);
		if (rc == GH_PREAD_ERR)
			eprintf("%s", msg);
		if (rc == GH_PREAD_SKIP)
			continue;
		if (flags & GH_PREAD_SINGLE)
			weprintf("%s: warning: points in single precision (about 7 "
			    "digits): contacts and k_eff may differ from the DEM's "
			    "(gh-read(1), PRECISION)", argv[i]);
		gh_history_add(&f, "%s", argv[i]);
		gh_frame_write(stdout, &f);
		gh_frame_free(&f);
	}
	close_stdout();
	return 0;
}
