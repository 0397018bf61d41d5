/* Particle files that are not LIGGGHTS text dumps, into a granheat frame:
 *
 *   vtk.c   LIGGGHTS/LAMMPS `dump custom/vtk` output (with vtklegacy.c,
 *           vtkxml.c, xmllex.c, vtkparse.c): legacy .vtk (ASCII and
 *           BINARY), XML .vtp (PolyData) and .vtu (UnstructuredGrid) with
 *           format ascii, binary (base64, zlib or not, UInt32 or UInt64
 *           headers) and appended (raw or base64); the domain from the
 *           companion NAME_boundingBox_STEP.vtk or .vtr beside the file
 *   csv.c   comma- or semicolon-separated columns with a header line
 *
 * Both make the frame a text dump of the same data gives (table particles:
 * id i64, type i32, x y z r f64, then every other array as f64, in the
 * file's order; metadata timestep, domain, boundary, source).  Neither
 * exits: a reader returns as every reader does (gh.h): 1 a frame, 0 none,
 * -1 with "FILE: what is wrong" (CSV: "FILE:LINE: what is wrong") in
 * gh_error() and the frame left empty. */
#ifndef GH_VTK_H
#define GH_VTK_H

#include "gh.h"

typedef struct {
	int periodic;           /* bit a: axis a periodic (gh-read --periodic) */
	double radius;          /* radius when the file has none; 0: required */
	int have_domain;        /* a domain from the caller: overrides the file's */
	double domain[6];       /* xlo xhi ylo yhi zlo zhi */
} gh_pread_opts;

#define GH_PREAD_SINGLE 1       /* *flags: the points were single precision */

/* 1 legacy VTK, 2 XML VTK, 0 neither, from the first bytes of a file */
int gh_vtk_sniff(const unsigned char *head, size_t n);

/* Read one VTK file (plain or gzip) into f: 1, or 0 when the file is a
 * bounding box (RECTILINEAR_GRID / .vtr), not particles (f stays empty),
 * or -1.  The domain comes from the companion file when it is there. */
int gh_vtk_read(const char *path, const gh_pread_opts *, gh_frame *f,
    int *flags);
/* The same on bytes in memory, no companion lookup (tests, fuzzing);
 * name is the file name for messages and the timestep. */
int gh_vtk_parse(const char *name, const unsigned char *buf, size_t n,
    const gh_pread_opts *, gh_frame *f, int *flags);

/* Read one CSV file (plain or gzip) into f: 1, -1. */
int gh_csv_read(const char *path, const gh_pread_opts *, gh_frame *f);

/* ---- particles.c: shared by vtk.c and csv.c ------------------------------ */
#define GH_PCOLS_MAX 256        /* arrays or columns of one file */
/* columns a particle file may carry beside id type x y z r: the stream's
 * 1024 a table less those 6, their components together (gh-read(1), LIMITS) */
#define GH_CARRY_MAX 1018
typedef struct {
	const char *name;       /* the file's name of the array */
	int ncomp;              /* components: 3 -> NAMEx NAMEy NAMEz */
	int isint;              /* values in i, else in d */
	const double *d;        /* n * ncomp values */
	const int64_t *i;
} gh_pcol;

/* The particles table and the metadata from named arrays of n points.
 * xyz: n*3 interleaved point coordinates, or NULL when x y z are among
 * the columns.  rowline: the line of each point for messages, or NULL
 * ("point K").  step: the timestep; domain: 6 values or NULL.  Checks
 * everything before it touches f.  0, -1 */
int gh_particles_make(gh_frame *f, const char *file, size_t n,
    const double *xyz, const gh_pcol *cols, int ncols, const char *step,
    const double *domain, const gh_pread_opts *, const long *rowline);

/* A whole file (plain or gzip; "-" standard input, named <stdin>) into
 * memory with a NUL after its n bytes: the one whole-file reader of the
 * particle readers; NULL with "FILE: what is wrong" in gh_error(). */
unsigned char *gh_slurp(const char *path, size_t *n);

/* The timestep in a file name NAME_STEP.ext (the digits before the
 * extension); "0" when there are none. */
void gh_step_from_name(const char *path, char *step, size_t len);

#endif
