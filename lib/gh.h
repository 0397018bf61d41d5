/* granheat: the shared library.  One header for all of lib/.
 *
 *   util.c     error helpers (eprintf), checked allocation, option parsing
 *   stream.c   the binary frame stream (man/gh-format.5): read, write, tables
 *   dump.c     text readers: LIGGGHTS/LAMMPS dumps, xyzr, the toolkit's tsv
 *   cells.c    cell list for neighbour search
 *   physics.c  scenes, effects, edge resistances, theoretical bounds
 *   plates.c   sample box and inlet/outlet particles of an axis
 *   solver.c   sparse SPD solver: CHOLMOD wrapper and preconditioned CG
 *   linalg.c   symmetric 3x3 eigen-decomposition
 */
#ifndef GH_H
#define GH_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define GH_VERSION "0.1.0"

#ifndef M_PI
#define M_PI 3.14159265358979323846
/* ---- linalg.c ------------------------------------------------------- */
/* eigenvalues (descending) and eigenvectors (columns of v) of a symmetric 3x3 */
void sym3_eigen(double m[3][3], double w[3], double v[3][3]);

#endif

/* ---- util.c ---------------------------------------------------------- */
extern const char *argv0;            /* program name for messages */
void setprogname(const char *);
_Noreturn void eprintf(const char *fmt, ...);  /* "prog: msg\n", exit 1 */
void weprintf(const char *fmt, ...); /* "prog: msg\n", no exit */
_Noreturn void usage_error(const char *fmt, ...); /* message + exit 2 */
void *emalloc(size_t n);
void *bigpages(void *p, size_t n);  /* huge pages for a large block; p */
void *ecalloc(size_t n, size_t size);
void *ereallocarray(void *p, size_t n, size_t size);
char *estrdup(const char *);
int parse_double(const char *s, double *out); /* 1 ok, 0 not a finite number */
int parse_long(const char *s, long *out);     /* 1 ok */
double opt_double(const char *opt, const char *arg);
long opt_long(const char *opt, const char *arg, long min);
void std_options(int argc, char **argv, const char *usage); /* -h, -V */
void close_stdout(void);             /* check stdout at exit */
double now_seconds(void);            /* monotonic clock */
void refuse_tty_stdout(void);        /* binary to a terminal: refuse */
FILE *report_open(const char *path, int stream_on_stdout); /* -o FILE */
void report_close(FILE *, const char *path);

/* ---- stream.c -------------------------------------------------------- */
enum gh_type { GH_F64 = 1, GH_F32 = 2, GH_I64 = 3, GH_I32 = 4, GH_U8 = 5 };

typedef struct {
	char *name;
	int type;
	void *data;            /* nrows values of type */
} gh_col;

typedef struct {
	char *name;
	size_t nrows;
	int ncols;
	gh_col *cols;
} gh_table;

typedef struct {
	int nmeta;
	char **keys, **vals;
	int ntables;
	gh_table *tables;
} gh_frame;

typedef struct {
	FILE *fp;
	const char *name;      /* file name for messages, "<stdin>" */
	long frameno;          /* frames read so far */
} gh_reader;

size_t gh_type_size(int type);
const char *gh_type_name(int type);
int gh_type_parse(const char *s);    /* 0 if unknown */

void gh_reader_open(gh_reader *, FILE *fp, const char *name);
int gh_frame_read(gh_reader *, gh_frame *); /* 1 frame, 0 clean EOF; errors exit */
void gh_frame_write(FILE *, const gh_frame *);
void gh_frame_free(gh_frame *);
void gh_frame_init(gh_frame *);
/* the stage loop: process every frame of stdin, pass it on if asked */
void gh_filter(void (*process)(gh_frame *, long), int pass_on, FILE *report);

const char *gh_meta_get(const gh_frame *, const char *key);
void gh_meta_set(gh_frame *, const char *key, const char *val);
void gh_meta_setf(gh_frame *, const char *key, const char *fmt, ...);
void gh_history_add(gh_frame *, const char *fmt, ...);

gh_table *gh_table_get(gh_frame *, const char *name);
gh_table *gh_table_need(gh_frame *, const char *name);  /* exits if absent */
gh_table *gh_table_add(gh_frame *, const char *name, size_t nrows); /* replaces */
void gh_table_remove(gh_frame *, const char *name);
gh_col *gh_col_get(gh_table *, const char *name);
void *gh_col_add(gh_table *, const char *name, int type); /* zeroed; replaces */
double *gh_f64(gh_table *, const char *name);   /* exits if absent or not f64 */
int32_t *gh_i32(gh_table *, const char *name);
uint8_t *gh_u8(gh_table *, const char *name);
double gh_col_value(const gh_col *, size_t row); /* any type as double */
void gh_table_keep_rows(gh_table *, const unsigned char *keep); /* compact */

/* ---- dump.c ---------------------------------------------------------- */
enum gh_format { FMT_AUTO, FMT_DUMP, FMT_XYZR, FMT_TSV };
typedef struct gh_text gh_text;   /* an open text source, gzip or plain */
gh_text *gh_text_open(const char *path, int format); /* "-" is stdin */
int gh_text_next(gh_text *, gh_frame *);             /* 1 frame, 0 EOF */
void gh_text_close(gh_text *);
void gh_text_set_radius(gh_text *, double r);

/* ---- cells.c --------------------------------------------------------- */
typedef struct {
	double lo[3], len[3];   /* grid origin and extent */
	int n[3];               /* cells per axis */
	int periodic[3];
	double size[3];         /* cell edge */
	size_t *start;          /* n0*n1*n2 + 1 offsets into idx */
	size_t *idx;            /* particle indices sorted by cell */
} gh_cells;

void cells_build(gh_cells *, size_t np, const double *x, const double *y,
    const double *z, const double lo[3], const double hi[3],
    const int periodic[3], double cell);
void cells_free(gh_cells *);
size_t cells_of(const gh_cells *, double x, double y, double z);

/* ---- physics.c ------------------------------------------------------- */
enum { RC_GEOMETRIC, RC_HERTZ };
enum { EFF_GAS = 1, EFF_RAREFACTION = 2, EFF_RADIATION = 4 };

typedef struct {
	double ks;              /* solid conductivity W/(m K) */
	char gas[16];           /* air helium nitrogen argon vacuum custom */
	double kf;              /* gas conductivity; <0: from the gas table */
	double pressure;        /* Pa */
	double temperature;     /* K */
	double emissivity;
	double chi;
	double cutoff;          /* near-contact cutoff c, in r_ij */
	int rc_model;
	double young_sim, young_real; /* 0: not given */
	double accommodation;   /* thermal accommodation coefficient; <0 gas table */
	double tol;             /* effects tolerance */
	int force_on, force_off; /* EFF_* masks from the effects key */
} gh_scene;

typedef struct {          /* a scene resolved for one frame */
	int effects;            /* EFF_* included */
	double ks, kf;          /* kf = 0 when gas not included */
	double mfp, M;          /* mean free path, Smoluchowski factor */
	double hrad;            /* 4 sigma eps' T^3, W/(m2 K); 0 if off */
	double chi, rc_scale;
	int rc_model;
	double rare_ratio, rad_ratio; /* the criteria that chose the effects */
} gh_physics;

void scene_default(gh_scene *);
void scene_load(gh_scene *, const char *path);       /* exits on error */
int scene_set(gh_scene *, const char *key, const char *val, char *err, size_t errlen);
void scene_resolve(const gh_scene *, double rmean, gh_physics *);
void scene_describe(const gh_scene *, const gh_physics *, gh_frame *);
char *effects_string(int effects, char *buf, size_t len);
int scene_wants_near(const gh_physics *);

double pair_rij(double ri, double rj);
double contact_radius_geom(double d, double ri, double rj);
double contact_radius(const gh_physics *, double d, double h, double ri, double rj);
double resist_particle(const gh_physics *, double rn, double rij);
double resist_middle(const gh_physics *, double h, double rc, double rij);

double bound_series(double n, double ks, double kf);
double bound_parallel(double n, double ks, double kf);
double bound_geometric(double n, double ks, double kf);
double bound_hs(double f1, double k1, double k2);
double bound_self_consistent(double n, double ks, double kf);

/* ---- plates.c -------------------------------------------------------- */
enum { BND_TOUCH, BND_LAYER };
typedef struct {
	int kind;               /* BND_TOUCH or BND_LAYER */
	double value;           /* skin in mean radii, or layer depth in m */
	int have_box;
	double box[6];          /* xlo xhi ylo yhi zlo zhi */
} gh_plates;

void plates_option(gh_plates *, const char *opt, const char *arg);
void sample_box(const gh_plates *, size_t np, double *const xyz[3],
    const double *r, double box[6]);
/* role[i]: 1 inlet (high face), -1 outlet (low face), 0 free */
void plates_roles(const gh_plates *, int axis, size_t np, double *const xyz[3],
    const double *r, const double box[6], signed char *role,
    size_t *nin, size_t *nout);
int axis_parse(int c);     /* 'x' -> 0 */
int axes_option(const char *arg, int axes[3]); /* -x -y -z -a -xz ... */
int frame_periodic(gh_frame *); /* periodic axes, bit a for axis a */
int frame_domain(gh_frame *, double d[6]); /* BOX BOUNDS; 1 if present */

/* ---- solver.c -------------------------------------------------------- */
typedef struct {          /* symmetric matrix, lower triangle, CSC */
	size_t n;
	size_t *colp;           /* n+1 */
	int32_t *rowi;
	double *val;
} gh_spd;

enum { SOLVE_CHOLMOD, SOLVE_CG };
typedef struct {
	int method;
	double tol;             /* CG relative residual */
	long maxit;
	int ordering;           /* 0 amd, 1 metis */
	double mem_limit;       /* bytes the factor may take; 0: physical memory */
	int guess;              /* CG: start from the x passed in, not from 0 */
	const int32_t *perm;    /* CHOLMOD: an ordering to use, or NULL */
	long iterations;        /* out */
	double residual;        /* out: ||b - Ax|| / ||b|| */
} gh_solve_opts;

int spd_solve(const gh_spd *, const double *b, double *x, int nrhs,
    gh_solve_opts *);     /* 0 ok; errors exit */
int32_t *spd_order(const gh_spd *, const gh_solve_opts *); /* fill-reducing */


/* ---- linalg.c ------------------------------------------------------- */
/* eigenvalues (descending) and eigenvectors (columns of v) of a symmetric 3x3 */
void sym3_eigen(double m[3][3], double w[3], double v[3][3]);

#endif
