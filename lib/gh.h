/* granheat: the shared library.  One header for all of lib/.
 *
 *   util.c      messages, checked allocation, number parsing, the last error
 *   stream.c    the binary frame stream (man/gh-format.5): read, write, tables
 *   meta.c      frame metadata: one encode/decode pair per key
 *   textread.c  the text readers' source: lines, errors, the format
 *   textfield.c fields and numbers of a text line
 *   dump.c      LIGGGHTS/LAMMPS text dumps
 *   xyzr.c      plain x y z r columns (through particles.c)
 *   tsvread.c   the toolkit's tsv view (gh-cat) read back
 *   particles.c the particles table built and checked for the readers
 *   cells.c     cell list for neighbour search
 *   network.c   the network of a frame: checked views, neighbour search,
 *               union-find, the Dirichlet and periodic assembly
 *   conduct.c   k_eff along an axis and the conductivity tensor (solves)
 *   element.c   the particle-element model: the sphere's Green's function
 *   directed.c  the directed network: DAG, Dijkstra, paired forest, R
 *   scene.c     the scene's keys as one table: parse, print, defaults
 *   scenefile.c scene files, a tool's scene options
 *   resolve.c   a scene resolved for a frame: effects, the gas table
 *   scenemeta.c the scene's record in the stream
 *   edge.c      the formulas of one edge and the network's answers
 *   sample.c    the sample's geometry and the bounds (man/gh-physics.7)
 *   plates.c    sample box and inlet/outlet particles of an axis
 *   solver.c    sparse SPD solver: CHOLMOD wrapper and preconditioned CG
 *   linalg.c    symmetric 3x3 eigen-decomposition
 *   transient.c the transient solver
 *   vtk.c       VTK particle files (vtk.h; vtklegacy.c, vtkxml.c,
 *               xmllex.c, vtkparse.c), csv.c CSV files
 *
 * Errors, one convention: a function that can fail returns -1 (a NULL
 * pointer) with the message in gh_error() (set by gh_fail; never an
 * out-parameter), and 0 (or a count, or a pointer) when it did its job.
 * A reader of frames (gh_frame_read, gh_text_next, gh_vtk_read,
 * gh_csv_read, gh_read_particles) returns 1 a frame, 0 no frame (the end
 * of the input, or a file that holds none: a VTK bounding box), -1 bad
 * input.  Nothing in lib/ exits, except the e* allocators when memory
 * runs out.  Only tools decide to exit.  Messages speak of quantities
 * ("the contact cutoff", "the axis"), not of a tool's flags: the tool
 * adds its name and, where it helps, its flag.
 */
#ifndef GH_H
#define GH_H

#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define GH_VERSION "0.2.0"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- names of the stream's tables and columns ------------------------- */
#define GH_PARTICLES "particles"
#define GH_EDGES "edges"
extern const char *const gh_xyz_col[3];    /* "x" "y" "z" */
extern const char *const gh_normal_col[3]; /* "nx" "ny" "nz" */

/* ---- util.c ---------------------------------------------------------- */
extern _Thread_local const char *argv0; /* program name for messages, history */
/* timings on stderr: the tools set it from the environment's GH_DEBUG
 * (lib/ reads no environment) */
extern int gh_debug;
void setprogname(const char *);
_Noreturn void eprintf(const char *fmt, ...);  /* "prog: msg\n", exit 1 */
void weprintf(const char *fmt, ...); /* "prog: msg\n", no exit */
int gh_fail(const char *fmt, ...);   /* set the last error; returns -1 */
const char *gh_error(void);          /* the last error's message (per thread) */
/* gh_fail for a message about a quantity a tool may take from its command
 * line (GH_ABOUT_*): the tool names its flag (tools/tool.c, tool_error);
 * a message that wraps it ("FILE: %s") keeps it */
int gh_fail_about(const char *about, const char *fmt, ...);
/* the readers' gh_fail: "FILE:LINE: what is wrong" (line < 0: "FILE:
 * what is wrong") */
int gh_vfail_at(const char *file, long line, const char *fmt, va_list ap);
/* the last error's quantity, or NULL; *at (if not NULL): where in
 * gh_error() the message about it begins */
const char *gh_error_about(size_t *at);
/* the quantities: */
#define GH_ABOUT_RADIUS "radius"     /* no radius in the file */
#define GH_ABOUT_BOX "box"           /* the sample box given */
#define GH_ABOUT_BOUNDARY "boundary" /* the plates' skin or layer */
#define GH_ABOUT_SCENE_ARG "scene-arg" /* one key=value of a scene */
#define GH_ABOUT_FACTOR "factor"     /* the Cholesky factor's memory */
#define GH_ABOUT_EDGES "edges"       /* no contacts searched yet */
#define GH_ABOUT_TABLE "table"       /* another table missing */
#define GH_ABOUT_R "R"               /* no edge resistances yet */
#define GH_ABOUT_STREAM "stream"     /* a particle file, not a stream */
#define GH_ABOUT_NOT_STREAM "not-stream" /* not a stream at all */
/* and the stages' (the tool puts its flag or name for lib's words) */
#define GH_ABOUT_T0_COLUMN "t0-column" /* the initial-temperature column */
#define GH_ABOUT_HOLD "hold"         /* a hold that selects no particle */
#define GH_ABOUT_TOUT "tout"         /* T_out from T_in and the gradient */
#define GH_ABOUT_DIRECTED "directed" /* the directed R on a tilted cell */
#define GH_ABOUT_WALLS_TENSOR "walls-tensor" /* element tensor between walls */
extern volatile sig_atomic_t gh_interrupted; /* stop long loops: -1 "interrupted" */
void *emalloc(size_t n);
void *bigpages(void *p, size_t n);  /* huge pages for a large block; p */
void gh_heap_setup(void);  /* a tool's heap: reused, in huge pages (util.c) */
void *ecalloc(size_t n, size_t size);
void *ereallocarray(void *p, size_t n, size_t size);
char *estrdup(const char *);
int parse_double(const char *s, double *out); /* 1 ok, 0 not a finite number */
int parse_long(const char *s, long *out);     /* 1 ok */
double now_seconds(void);            /* monotonic clock */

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
	int *mslot;             /* hash index of keys: 0 empty, else index + 1 */
	int mcap;               /* its slots (a power of 2; 0: none yet) */
	int ntables;
	gh_table *tables;
} gh_frame;

typedef struct {
	FILE *fp;
	const char *name;      /* file name for messages, "<stdin>" */
	long frameno;          /* frames read so far */
	/* NULL, or names (NULL-terminated) of columns whose data are checked
	 * (the CRC) and not kept: the tables read as without them.  For a
	 * stage that passes nothing on and reads none of them: the frame's
	 * memory is what it reads (gh_reader_open: NULL) */
	const char *const *skip;
} gh_reader;

size_t gh_type_size(int type);
const char *gh_type_name(int type);
int gh_type_parse(const char *s);    /* 0 if unknown */

void gh_reader_open(gh_reader *, FILE *fp, const char *name);
/* 1 a frame, 0 clean end of input, -1 bad input (gh_error(); f freed) */
int gh_frame_read(gh_reader *, gh_frame *);
int gh_frame_write(FILE *, const gh_frame *);  /* 0, or -1 write error */
void gh_frame_free(gh_frame *);
void gh_frame_init(gh_frame *);
/* The stage loop: every frame of stdin to process(frame, number, ctx),
 * written on to stdout when pass_on, the report flushed after each.
 * Returns 0 at the end of input, process's status if it returned non-zero,
 * -1 on bad input or a write error (gh_error()).  gh_filter_from reads
 * in, called name in messages, instead of stdin. */
typedef int gh_process(gh_frame *, long frameno, void *ctx);
int gh_filter(gh_process *, void *ctx, int pass_on, FILE *report);
int gh_filter_from(FILE *in, const char *name, gh_process *, void *ctx,
    int pass_on, FILE *report);
/* gh_filter_from whose reader skips the columns named in skip (gh_reader)
 * when pass_on is 0 */
int gh_filter_skip(FILE *in, const char *name, const char *const *skip,
    gh_process *, void *ctx, int pass_on, FILE *report);

/* at most GH_MAX_META_KEYS keys a frame (gh-format(5)): readers refuse
 * more, gh_frame_write too; get and set are O(1) (a hash index) */
#define GH_MAX_META_KEYS 4096
const char *gh_meta_get(const gh_frame *, const char *key);
void gh_meta_set(gh_frame *, const char *key, const char *val);
void gh_meta_setf(gh_frame *, const char *key, const char *fmt, ...);
void gh_history_add(gh_frame *, const char *fmt, ...);

/* tables and columns; the lookups return NULL with gh_error() set */
gh_table *gh_table_get(gh_frame *, const char *name);   /* NULL, no error */
gh_table *gh_table_need(gh_frame *, const char *name);
gh_table *gh_table_add(gh_frame *, const char *name, size_t nrows); /* replaces */
void gh_table_remove(gh_frame *, const char *name);
gh_col *gh_col_get(gh_table *, const char *name);
void *gh_col_add(gh_table *, const char *name, int type); /* zeroed; replaces */
double *gh_f64(gh_table *, const char *name);   /* NULL if absent or not f64 */
int32_t *gh_i32(gh_table *, const char *name);
uint8_t *gh_u8(gh_table *, const char *name);
double gh_col_value(const gh_col *, size_t row); /* any type as double */
void gh_table_keep_rows(gh_table *, const unsigned char *keep); /* compact */
/* keep 1: every table keeps only the named columns; 0: the named columns
 * leave their tables; a table left with none leaves the frame.  -1 when a
 * name is no column of the frame */
int gh_frame_select_cols(gh_frame *, char *const *names, int n, int keep);

/* ---- meta.c: metadata, one encode/decode pair per key ----------------- */
/* "domain": the simulation box, xlo xhi ylo yhi zlo zhi.
 * get: 1 present, 0 absent, -1 malformed */
void gh_meta_set_domain(gh_frame *, const double d[6]);
int gh_meta_domain(const gh_frame *, double d[6]);
/* "boundary": the dump's boundary flags per axis, "pp ff fs" */
void gh_meta_set_boundary(gh_frame *, const char *flags[3]);
int gh_meta_boundary(const gh_frame *, int *periodic_mask); /* 1, 0, -1 */
/* "neighbors": what gh-neighbors searched and found */
typedef struct {
	double cutoff;          /* near-contact cutoff searched, in r_ij */
	int periodic;           /* axes searched periodic: bit a for axis a */
	size_t contacts, near, skipped;
} gh_nbinfo;
void gh_meta_set_neighbors(gh_frame *, const gh_nbinfo *);
int gh_meta_neighbors(const gh_frame *, gh_nbinfo *);   /* 1, 0, -1 */
/* the frame's periodic axes (bit a): what gh-neighbors searched, else the
 * dump's boundary flags, else none */
int gh_frame_periodic(const gh_frame *);

/* ---- textread.c: the text readers (dump.c, xyzr.c, tsvread.c) --------- */
enum gh_format { FMT_AUTO, FMT_DUMP, FMT_XYZR, FMT_TSV };
typedef struct gh_text gh_text;   /* an open text source, gzip or plain */
gh_text *gh_text_open(const char *path, int format); /* NULL: gh_error() */
int gh_text_next(gh_text *, gh_frame *);  /* 1 frame, 0 end, -1 gh_error() */
int gh_text_close(gh_text *);             /* 0, -1 gh_error() */
void gh_text_set_radius(gh_text *, double r);

/* ---- particles.c: the rules every reader shares ------------------------ */
/* the role of a column of particles by its name (id, type, x, y, z,
 * radius or r, diameter); GH_ROLE_OTHER: carried along as it is */
enum { GH_ROLE_OTHER, GH_ROLE_ID, GH_ROLE_TYPE, GH_ROLE_X, GH_ROLE_Y,
	GH_ROLE_Z, GH_ROLE_R, GH_ROLE_D };
int gh_particle_role(const char *name);
/* a type value as a 32-bit integer: 1, or 0 when it is not one (the
 * message everywhere: "type V is not a 32-bit integer") */
int gh_particle_type(double v, int32_t *type);
/* the row of the second of the smallest id given twice, n when none */
size_t gh_duplicate_id(const int64_t *id, size_t n);

/* ---- cells.c --------------------------------------------------------- */
/* a hashed grid: only occupied cells are stored, O(n) whatever the extent */
typedef struct {
	double lo[3];           /* periodic axes: the box's origin */
	double size[3];         /* cell edge (periodic: the period / n) */
	int64_t n[3];           /* periodic axes: cells per period; else 1 */
	int periodic[3];
	int dense;              /* slots: the keys' box (compact samples) */
	int64_t kmin[3], ext[3];/* that box */
	size_t nslot, ncell;    /* slots (hash: a power of 2), occupied cells */
	uint32_t *slot;         /* 0 empty, else cell + 1 */
	int64_t (*key)[3];      /* integer key of each occupied cell */
	size_t *start;          /* ncell + 1 offsets into idx */
	size_t *idx;            /* particle indices sorted by cell */
} gh_cells;

/* the n particles member[0..n) (NULL: 0..n) of xyz into cells of edge
 * cell (periodic axes: the period len[a] tiled exactly) */
int cells_build(gh_cells *, size_t n, const size_t *member, double *const xyz[3],
    const double lo[3], const double len[3], const int periodic[3],
    double cell);                            /* 0, -1 */
int cells_key(const gh_cells *, double x, double y, double z, int64_t k[3]);
/* the particles of the cell of key k (wrapped on periodic axes) */
size_t cells_find(const gh_cells *, const int64_t k[3], const size_t **idx);
void cells_free(gh_cells *);

/* ---- scene.c, resolve.c, scenemeta.c: scenes -------------------------- */
enum { RC_GEOMETRIC, RC_HERTZ };
enum { EFF_GAS = 1, EFF_RAREFACTION = 2, EFF_RADIATION = 4 };
/* edge models (scene key network): the paper's (gh-physics(7)), or
 * LIGGGHTS 3.8 fix heat/gran/conduction (contacts only, no R_p, no gas) */
enum { NETWORK_PAPER = 0, NETWORK_LIGGGHTS = 1, NETWORK_ELEMENT = 2 };
/* particle resistance of the paper's network (scene key particle.model):
 * Batchelor and O'Brien's r / (pi k (chi r_ij)^2), or none (R_p = 0, the
 * FEM study's rp0 variant, bench/fem) */
enum { PARTICLE_BATCHELOR = 0, PARTICLE_NONE = 1 };
#define GH_MAX_TYPES 64         /* particle types a scene may name */
typedef struct {          /* the values a scene gives one particle type */
	int32_t type;
	double k, rho, cp;      /* 0: not given (the scene's solid.k, ...) */
} gh_material;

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
	int network;            /* NETWORK_*: the edge model */
	double rho, cp;         /* solid density kg/m^3, heat capacity J/(kg K) */
	int nmat;               /* per-type values (solid.k.TYPE ...), by type */
	gh_material mat[GH_MAX_TYPES];
	int particle_model;     /* PARTICLE_*: the R_p of the paper's network */
	double particle_chi;    /* chi of R_p; 0: the scene's chi */
} gh_scene;

typedef struct {          /* a scene resolved for one frame */
	int effects;            /* EFF_* included */
	double ks, kf;          /* kf = 0 when gas not included */
	double mfp, M;          /* mean free path, Smoluchowski factor */
	double hrad;            /* 4 sigma eps' T^3, W/(m2 K); 0 if off */
	double chi, rc_scale;
	int rc_model;
	double rare_ratio, rad_ratio; /* the criteria that chose the effects */
	int network;            /* NETWORK_* */
	double kf_gas;          /* the scene's gas conductivity, used or not */
	double rho, cp;         /* the scene's solid.rho, solid.cp */
	int nmat;               /* per-type values, 0 where the scene's apply */
	gh_material mat[GH_MAX_TYPES];
	int particle_model;     /* PARTICLE_* */
	double particle_chi;    /* chi of R_p (the scene's chi when not given) */
} gh_physics;

void scene_default(gh_scene *);
int scene_load(gh_scene *, const char *path);   /* 0, -1 "path:line: ..." */
int scene_set(gh_scene *, const char *key, const char *val, char *err, size_t errlen);
int scene_resolve(const gh_scene *, double rmean, gh_physics *); /* 0, -1 */
char *effects_string(int effects, char *buf, size_t len);
int scene_wants_near(const gh_physics *);
/* "scene", "effects", "effects.criteria": the scene travels in the stream.
 * gh_meta_scene: 1 the frame's scene decoded into s, 0 none, -1 malformed */
void gh_meta_set_scene(gh_frame *, const gh_scene *, const gh_physics *);
void gh_meta_set_effects(gh_frame *, const gh_scene *, const gh_physics *);
int gh_meta_scene(const gh_frame *, gh_scene *);
/* A tool's scene options (-s FILE, --set key=value) in command-line order,
 * applied on top of the frame's scene (or the defaults). */
typedef struct {
	int n;
	char **key, **val;
} gh_scene_args;
int scene_args_set(gh_scene_args *, const char *key_eq_value); /* 0, -1 */
int scene_args_load(gh_scene_args *, const char *path);         /* 0, -1 */
void scene_args_free(gh_scene_args *);
/* s := the frame's scene (or the defaults) with the args applied.  Returns
 * 1 when the frame had a scene, 0 when not, -1 on error; *changed (if not
 * NULL) gets the keys the args changed, "gas vacuum -> air, ...", or "" */
int scene_for_frame(const gh_frame *, const gh_scene_args *, gh_scene *s,
    char *changed, size_t len);

/* ---- edge.c: one edge ------------------------------------------------- */
double pair_rij(double ri, double rj);
double contact_radius_geom(double d, double ri, double rj);
double contact_radius(const gh_physics *, double d, double h, double ri, double rj);
double resist_particle(const gh_physics *, double k, double rn, double rij);
double resist_middle(const gh_physics *, double h, double rc, double rij);
/* several materials (gh-physics(7)): a particle's conductivity and heat
 * capacity rho cp (4/3) pi r^3 (J/K) by its type (1 when the particles
 * have no type column) */
double particle_k(const gh_physics *, int type);
double particle_rho(const gh_physics *, int type);
double particle_cp(const gh_physics *, int type);
double particle_capacity(const gh_physics *, int type, double r);
/* the harmonic mean 2 k_i k_j / (k_i + k_j); k_i itself when equal */
double pair_k(double ki, double kj);
/* one edge under the scene's network model, particles of conductivities
 * ki, kj.  Returns 1 with the resistances in *e (R = R_pi + R_m + R_pj,
 * not yet checked), or 0 when the model excludes the edge: a near-contact
 * across which nothing is carried (vacuum without radiation; network =
 * liggghts, contacts only) */
typedef struct { double rc, Rpi, Rm, Rpj, R; } gh_edge_r;
int edge_resistance(const gh_physics *, double ki, double kj, double ri,
    double rj, double d, double h, gh_edge_r *e);
/* volume-weighted solid conductivity of np particles (type NULL: all of
 * type 1): sum k_t r^3 / sum r^3, exactly k when every particle has the
 * same k (the solid of the bounds, gh-stats(1)) */
double scene_mean_ks(const gh_physics *, size_t np, const int32_t *type,
    const double *r);
const char *network_name(int network);
/* the particles' type column as int32 (a new array, np entries; all 1
 * when the table has none); NULL with gh_error() "particle K: type ..."
 * when a value is not an integer */
int32_t *particle_types(gh_table *particles);

/* the network's answers */
double k_from_heat(double q, double area, double dT, double L);
double heat_from_k(double k, double gradient, double area);
double directed_edge_resistance(double R, double cos_axis);
double resist_local(double sum_in_conductance);     /* rho of a node, Eq. 4 */
double resist_parallel(double sum_conductance);     /* R of the resistors */

/* ---- sample.c: the sample ------------------------------------------------ */
double sphere_cap_volume(double r, double c);
double lens_volume(double r1, double r2, double d);
double z_mech(size_t np, size_t ncontacts, size_t n0, size_t n1);
double fabric_anisotropy(double F[3][3]);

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
#define GH_PLATES_DEFAULT { BND_TOUCH, 0.5, 0, { 0 } }

void sample_box(const gh_plates *, size_t np, double *const xyz[3],
    const double *r, double box[6]);
/* -1 when a --box leaves some centre outside it along a walled axis */
int gh_box_check(const gh_plates *, int pmask, size_t np, double *const xyz[3]);
/* role[i]: 1 inlet (high face), -1 outlet (low face), 0 free */
void plates_roles(const gh_plates *, int axis, size_t np, double *const xyz[3],
    const double *r, const double box[6], signed char *role,
    size_t *nin, size_t *nout);
int axis_parse(int c);     /* 'x' -> 0, else -1 */
int axes_parse(const char *s); /* "xz" -> mask 5, "none" -> 0, -1 bad */

/* ---- network.c ------------------------------------------------------- */
enum { NET_EDGES = 1, NET_GEOM = 2, NET_R = 4, NET_KIND = 8, NET_NORMAL = 16 };
typedef struct {          /* typed, checked view of a frame's tables */
	size_t np, ne;
	double *xyz[3], *r;     /* particles */
	int32_t *i, *j;         /* edges (NET_EDGES): 0 <= i, j < np, i != j */
	double *d, *h;          /* NET_GEOM: centre distance, gap */
	double *n[3];           /* NET_NORMAL: unit normal i -> j */
	double *R;              /* NET_R: positive and finite */
	double *g;              /* NET_R: 1/R, owned by the view */
	uint8_t *kind;          /* NET_KIND: 1 contact, 2 near */
} gh_net;
/* the periodic axes of pmask (bit a) along which some connected component
 * of the edges wraps onto its own image, the periods L[a] (needs the
 * view's d and n): along the others nothing spans the cell */
int gh_periodic_spans(const gh_net *, int pmask, const double L[3]); /* -1: edges not of these particles */
/* 0, or -1 with "edge K: ..." or the missing table/column in gh_error() */
int gh_net_view(gh_frame *, int need, gh_net *);
void gh_net_free(gh_net *);
/* the porosity of a box (sample.c): edges with NET_GEOM take the lenses
 * of the contacts off */
double sample_porosity(const gh_net *, const double box[6]);

/* neighbour search: every pair with gap h < cutoff r_ij (contacts h < 0),
 * periodic axes by minimum image in [lo, hi); sorted by (i, j), i < j */
typedef struct { int32_t i, j; double d, h, n[3]; } gh_pair;
/* the bounds of a packing (gh-format(5), gh-neighbors(1)): pairs found
 * (edges and skipped coincident spheres) at most this many a particle on
 * average, the near-contact cutoff at most GH_MAX_CUTOFF r_ij */
#define GH_MAX_EDGES_PER_PARTICLE 32
#define GH_MAX_CUTOFF 1
typedef struct {
	gh_pair *e;
	size_t n, cap, skipped;
	size_t limit;           /* pairs at most (n + skipped) */
	int32_t *drop;          /* per skipped pair of coincident or nested */
	size_t ndrop, dcap;     /* spheres: the inner one (equal: the later row) */
} gh_pairs;
int gh_neighbors(size_t np, double *const xyz[3], const double *r,
    const double lo[3], const double hi[3], const int periodic[3],
    double cutoff, gh_pairs *);              /* 0, -1 */
/* the box searched: periodic axes the frame's domain, others the centres */
int gh_search_box(const gh_frame *, const int periodic[3], size_t np,
    double *const xyz[3], double lo[3], double hi[3]);  /* 0, -1 */
void gh_pairs_free(gh_pairs *);

/* union-find; a union's root is the lower index */
typedef struct { size_t *parent; size_t n; } gh_uf;
void gh_uf_init(gh_uf *, size_t n);
size_t gh_uf_find(gh_uf *, size_t);
void gh_uf_union(gh_uf *, size_t a, size_t b);
void gh_uf_free(gh_uf *);
/* root[i]: the lowest particle index of i's connected component */
void gh_components(size_t np, size_t ne, const int32_t *ei, const int32_t *ej,
    size_t *root);
/* keep[i]: i's component holds a fixed particle (role != 0); returns 1 if
 * some component holds both an inlet (> 0) and an outlet (< 0) */
int gh_dirichlet_connect(const gh_net *, const signed char *role,
    unsigned char *keep);
/* free[i]: the unknown of particle i (kept, role 0), else -1; returns the
 * count.  *nremoved (if not NULL): particles neither kept nor fixed */
size_t gh_free_index(size_t np, const signed char *role,
    const unsigned char *keep, int32_t *free_, size_t *nremoved);

typedef struct {          /* symmetric matrix, lower triangle, CSC */
	size_t n;
	size_t *colp;           /* n+1 */
	int32_t *rowi;
	double *val;
} gh_spd;
void gh_spd_free(gh_spd *);
/* The Laplacian's free block (rows sorted, duplicates summed) and the
 * right-hand side b (added to) of the Dirichlet problem: fixed particles
 * (role != 0) at T, free particle i the unknown free_[i]; edges with an
 * end not kept left out. */
void gh_assemble_dirichlet(const gh_net *, const signed char *role,
    const unsigned char *keep, const double *T, const int32_t *free_,
    size_t nf, gh_spd *A, double *b);
/* Right-hand side of a unit temperature gradient along axis g,
 * T = -x_g + phi: with any periodic axis (pmask != 0) by the branch
 * vectors d n (b_i = -sum g l_g; phi periodic along pmask, the walled faces
 * insulated), else by Dirichlet values T = -(x_g - c_g) on the fixed
 * particles (c: the centre).  Added to b. */
void gh_assemble_gradient(const gh_net *, int pmask, int g, const double c[3],
    const signed char *role, const unsigned char *keep, const int32_t *free_,
    double *b);
/* role[i] = 1 for one particle per connected component (phi = 0), else 0 */
void gh_pin_components(const gh_net *, signed char *role);

/* plates.c, on the network's view: */
/* the sample box of a frame (gh-physics(7)): along the periodic axes of
 * pmask the frame's domain (the period), along the others the plates' box
 * (tight, or --box).  0, or -1: a domain that is not a box, or missing */
int gh_sample_cell(const gh_frame *, int pmask, const gh_plates *,
    const gh_net *, double box[6]);
/* refuses (-1) plates that take every particle with some particle within
 * both plates (a skin or layer as deep as the sample) */
int gh_plates_check(const gh_plates *, int ax, const gh_net *, const double box[6],
    const signed char *role, size_t nin, size_t nout);

/* ---- solver.c -------------------------------------------------------- */
enum { SOLVE_AUTO, SOLVE_CHOLMOD, SOLVE_CG };
/* SOLVE_AUTO: CHOLMOD below GH_AUTO_CG_FROM particles, CG at
 * GH_AUTO_CG_TOL from there up (man/gh-solve.1 says why) */
#define GH_AUTO_CG_FROM 20000
#define GH_AUTO_CG_TOL 1e-8
/* network=element: CG from this many particles (bench/results/model_cost.md:
 * at 1434 spheres CG takes half CHOLMOD's time, at 6000 a seventh) */
#define GH_ELEMENT_CG_FROM 1000
typedef struct {
	int method;
	double tol;             /* CG relative residual */
	long maxit;
	int ordering;           /* 0 amd, 1 metis, 2 CHOLMOD's choice */
	double mem_limit;       /* bytes the factor may take; 0: physical memory */
	int guess;              /* CG: start from the x passed in, not from 0 */
	int cold;               /* CG: that x no previous solution: the coarse level at once */
	const int32_t *perm;    /* CHOLMOD: an ordering to use, or NULL */
	/* CG: called after every iteration with the iterations so far and
	 * ||r||/||b|| (a tool's progress report), or NULL */
	void (*progress)(void *ctx, long iterations, double residual);
	void *progress_ctx;
	double qconst;          /* > 0: the caller reports q = qconst - b.x (CG
	                         * bounds q's relative error); 0: ||x||_A's */
	int threads;            /* CG: threads of the product; 0 by its size */
	int precond;            /* CG: 0 Jacobi + the coarse correction, 1 Jacobi */
	int fallback;           /* CG chosen by auto: CHOLMOD when CG does not
	                         * converge within cg_budget(n) iterations */
	long iterations;        /* out */
	double residual;        /* out: ||b - Ax|| / ||b|| */
	double error;           /* out: CG's estimated relative error (above) */
	int used;               /* out: the method that gave the answer */
} gh_solve_opts;
#define GH_CG_THREADS 8         /* at most */
#define GH_CG_THREADS_FROM 200000 /* nonzeros from which CG uses every core */
enum { GH_CONVERGED = 0, GH_NOT_CONVERGED = 1 };
/* the method and tolerance SOLVE_AUTO means for a network of np particles */
void spd_choose(gh_solve_opts *, size_t np, int tol_given);
/* GH_CONVERGED; GH_NOT_CONVERGED (CG stopped at maxit, x the last
 * iterate); -1 failed (gh_error(): out of memory, not positive definite) */
/* y = A x, A stored as its lower triangle (CG's and gh-transient's product) */
void spd_mul(const gh_spd *, const double *x, double *y);
/* CHOLMOD for every user (solver.c, transient.c): started with its output
 * on stderr and our allocator; a call's status checked, with its message
 * (gh_error()): 0, -1 */
struct cholmod_common_struct;
void gh_cholmod_start(struct cholmod_common_struct *);
int gh_cholmod_check(struct cholmod_common_struct *, const char *what);
int spd_solve(const gh_spd *, const double *b, double *x, int nrhs,
    gh_solve_opts *);
int32_t *spd_order(const gh_spd *, const gh_solve_opts *); /* NULL: gh_error() */
/* a factor of fewer flops than this with OpenBLAS on one thread:
 * gh_blas_serial(flops) returns a token for gh_blas_restore (0: nothing
 * changed); safe from several threads at once */
#define GH_BLAS_THREADS_FROM 1e10
int gh_blas_serial(double flops);
void gh_blas_restore(int token);
/* spd_solve's CG alone, one right-hand side (cg.c): 0, GH_NOT_CONVERGED,
 * -1 (gh_error()) */
int solve_cg(const gh_spd *, const double *b, double *x, gh_solve_opts *);
/* CG's error still to come, from its last CG_WINDOW terms alpha r.z
 * (win, it the iteration): INFINITY not known (cg.c; element_cg.c too) */
#define CG_WINDOW 10
double cg_tail(const double *win, long it);
/* sum `which' of nb blocks' 4 partial sums, in block order (linalg.c) */
double cg_part_sum(const double *part, size_t nb, int which);
const char *spd_method_name(int method);

/* ---- conduct.c ------------------------------------------------------- */
typedef struct {
	gh_plates plates;
	int length_centres;     /* L between the plates' mean centres, not the box */
	double tin, tout, gradient;
	int have_tout;          /* tout given, else tin - gradient L */
	gh_solve_opts solve;
	const double *guess;    /* CG warm start: theta (np) per particle, NaN
	                         * where unknown (linear profile); or NULL */
	double *theta;          /* out (np, or NULL): theta = (T - T_out)/(T_in - T_out) */
} gh_conduct_opts;
enum { AXIS_OK = 0, AXIS_MAXIT = 1, AXIS_NO_PATH = 2 };
typedef struct {
	double k, qin, qout, L, area, seconds, residual;
	size_t nin, nout, nremoved;
	long iterations;
	int solver;             /* SOLVE_CHOLMOD or SOLVE_CG: the one that solved */
	int status;             /* AXIS_* */
	double kbulk;           /* (Q/A) / |dT/dx_a| over the middle half */
	size_t nbulk;           /* solved particles in the middle half */
} gh_axis_result;
/* k_bulk: the slope of theta over the solved particles in the box's middle half */
void gh_bulk_slope(const gh_net *N, int ax, double lo, double hi, const int32_t *fi,
    const double *T, double qin, gh_axis_result *res);
/* k_eff along axis ax between the plates; T (np) the temperatures, role
 * (np) the plates, q (ne, or NULL) each edge's heat; perm: an ordering of
 * the whole network (gh_network_order) or NULL.  0, or -1 solver failed. */
int gh_conduct_axis(const gh_net *, int ax, const double box[6],
    gh_conduct_opts *, const int32_t *perm, double *T, signed char *role,
    double *q, gh_axis_result *);
int32_t *gh_network_order(const gh_net *, const gh_solve_opts *);
typedef struct {
	double K[3][3];          /* <q>_i = K_ij G_j */
	double residual, seconds;
	size_t nremoved;
	int status;              /* AXIS_OK or AXIS_MAXIT */
	int nopath;              /* periodic axes (bit a) nothing spans: row and
	                          * column a of K are 0 */
	const char *method;      /* "periodic" or "walls" */
} gh_tensor_result;
/* the conductivity tensor of a periodic cell (pmask 7, needs NET_GEOM) or
 * between affine walls (pmask 0); V the volume.  0, or -1 */
int gh_conduct_tensor(const gh_net *, int pmask, const gh_plates *,
    const double box[6], double V, gh_solve_opts *, gh_tensor_result *);
/* a sample periodic along pmask only (gh-physics(7), mixed samples): the
 * columns g of pmask of K by the macroscopic gradient, the walled faces
 * insulated, phi periodic along pmask; V the sample box volume (periods
 * times walled extents); the other columns 0.  0, or -1 */
int gh_conduct_mixed(const gh_net *, int pmask, double V, gh_solve_opts *,
    gh_tensor_result *);

/* ---- element.c: the particle-element model (network=element) ---------- */
#include "element.h"


/* ---- directed.c ------------------------------------------------------ */
typedef struct {          /* the directed graph of one axis, CSR both ways, */
	size_t n;               /* its nodes numbered in sweep order (ascending */
	int32_t *order, *rank;  /* coordinate, ties by particle): the particle */
	size_t *op, *ip;        /* at each position and back; out- and in-edge */
	int32_t *oj, *ii;       /* offsets (n+1), heads of out-edges, tails of */
	double *rho;            /* in-edges; each node's local resistance (Eq. 4) */
	size_t cap_n, cap_e;    /* kept for the next build (zeroed: none yet) */
	void *tmp;              /* the sort's scratch */
} gh_dag;
/* edges directed from the higher coordinate x to the lower; equal x, or
 * crossing a periodic face (period L > 0), dropped; R_d = R |n_a|.  Every
 * out-edge leads to a lower position; a node's edges in the net's order.
 * G zeroed, or built before: its arrays are reused (freed by gh_dag_free) */
void gh_dag_build(gh_dag *, const gh_net *, int axis, double period);
void gh_dag_free(gh_dag *);
/* least path to any outlet (role < 0, by particle) from every position:
 * dist, nxt (next position, -1), by one sweep in position order */
void gh_least_to_outlet(const gh_dag *, const signed char *role, double *dist,
    int32_t *nxt);

typedef struct {          /* an entry of the heap */
	double c;
	int32_t v;
} gh_hent;
typedef struct {          /* 4-ary min-heap of (cost, node): ties by node */
	gh_hent *e;
	size_t n, cap;
} gh_heap;
typedef struct {          /* Dijkstra's scratch, reset through `touched` */
	double *cost;
	int32_t *pred;
	unsigned char *done;
	int32_t *touched;
	size_t nt;
	gh_heap h;
} gh_search;
enum { GH_FNODE_E = 7 };
typedef struct {          /* a particle of the forest, in one cache line: */
	double rho;             /* its resistance, */
	double dist;            /* the last sweep's least resistance to an outlet, */
	double cost;            /* the search's cost to it (INFINITY: not reached), */
	int32_t root, pred;     /* the outlet of the sweep's path; the search's step */
	int32_t deg;            /* its out-edges, */
	int32_t e[GH_FNODE_E];  /* the first of them (the rest in the forest's oj) */
} gh_fnode;
typedef struct {          /* least paths to the unclaimed outlets */
	size_t n;               /* particles; below, numbered in sweep order: */
	const int32_t *order;   /* the particle at each position (the DAG's) */
	const int32_t *rank;    /* the position of each particle (the DAG's) */
	const size_t *op;       /* the DAG's out-edges */
	const int32_t *oj;
	gh_fnode *nd;           /* what the search reads of a particle */
	int32_t *nxt;           /* next position of the last sweep's path */
	double *up;             /* rho + dist, and */
	int32_t *rt;            /* root: what the sweep reads of a neighbour */
	unsigned char *outlet;  /* 1 a free outlet, 2 a claimed one */
	int32_t *path;          /* gh_forest_dist's least path (particles), */
	size_t npath;           /* npath of them */
	gh_search S;
	size_t searched;        /* particles settled by the searches, for the cost */
	size_t since, sweeps;   /* settled since the last sweep; sweeps, */
	double sweep_s;         /* their CPU seconds */
	size_t cap;             /* kept for the next init (zeroed: none yet) */
} gh_forest;
/* from the sweep's dist and nxt (by position); uses G's arrays; F zeroed,
 * or initialised before: its arrays are reused (freed by gh_forest_free) */
void gh_forest_init(gh_forest *, const gh_dag *, const double *dist,
    const int32_t *nxt);
void gh_forest_claim(gh_forest *, int32_t outlet);
/* the least resistance from v to an unclaimed outlet, its path in
 * F->path (v first); INFINITY when none is left */
double gh_forest_dist(gh_forest *, int32_t v);
void gh_forest_free(gh_forest *);
void gh_search_init(gh_search *, size_t n);
void gh_search_free(gh_search *);
/* from position src, forward (entering w costs rho_w) or backward
 * (stepping from v back to w costs rho_v), equal costs settled in the
 * order of their particles; the first settled position != src with
 * target(position, arg), or -1; costs and predecessors (positions) in S */
int32_t gh_dijkstra(const gh_dag *, gh_search *S, int32_t src, int forward,
    int (*target)(int32_t, const void *), const void *arg);

enum { R_PAIRED, R_ALL };
enum { PATH_RESISTOR = 1, PATH_INLET = 2, PATH_OUTLET = 3 };
typedef struct {
	int32_t *nodes;         /* node sequence inlet -> outlet */
	size_t n;
	double R;
	int kind, joins;        /* PATH_*; the resistor a segment joins */
} gh_path;
typedef struct { gh_path *p; size_t n, cap; } gh_paths;
typedef struct {
	double R, mean_hops, seconds;
	size_t nres, nin, nout, nunreached;
} gh_directed_result;
typedef struct {          /* an axis' arrays, kept for the next axis: */
	gh_dag G;               /* pages touched once a frame, not once an axis */
	gh_forest F;
	gh_search S;
	size_t cap, scap;
	double *dist;
	int32_t *nxt, *owner;
	signed char *claim;
	unsigned char *paired;
} gh_directed_ws;
/* R along axis ax with plates role; paths appended to P; ws zeroed or
 * used before (NULL: the call's own) */
void gh_directed_axis(const gh_net *, int ax, const signed char *role,
    size_t nin, size_t nout, double period, int mode, gh_directed_result *,
    gh_paths *P, gh_directed_ws *ws);
void gh_directed_ws_free(gh_directed_ws *);
void gh_paths_free(gh_paths *);

/* ---- linalg.c -------------------------------------------------------- */
/* eigenvalues (descending) and eigenvectors (columns of v) of a symmetric 3x3 */
void sym3_eigen(double m[3][3], double w[3], double v[3][3]);

/* ---- transient.c ----------------------------------------------------- */
/* C dT/dt = -L T on the free particles (man/gh-transient.1) */
#define GH_TRANSIENT_MAXSTEPS 1e7   /* --dt: refused beyond this many steps */
enum { TR_BDF2, TR_CN, TR_BE };
typedef struct {
	int scheme;             /* TR_* */
	double dt;              /* > 0: the fixed step (s); else adaptive bdf2 */
	double tol;             /* adaptive: the largest error aimed at (K) */
	double span;            /* the temperature span the tolerance scales with */
	gh_solve_opts solve;    /* method SOLVE_CHOLMOD or SOLVE_CG, tol: CG's */
} gh_transient_opts;
typedef struct {
	long steps, rejected, factorisations, iterations;  /* iterations: CG's */
	double h0, hmax, hlast, seconds;
} gh_transient_stats;
/* called at each output time k (t = times[k]) with the whole field T (np);
 * non-zero stops the run and is returned */
typedef int gh_transient_emit(size_t k, double t, const double *T, void *ctx);
/* Integrates from t = 0, T (np) the initial field, to times[nt-1]; fixed[i]
 * particles keep T[i] (held, or without an edge); C (np) the capacities
 * (J/K) of the others, > 0; times increasing, >= 0.  T is overwritten by
 * the field at each output.  0, -1 (gh_error()), or emit's status. */
int gh_transient(const gh_net *, const double *C, const unsigned char *fixed,
    double *T, const double *times, size_t nt, const gh_transient_opts *,
    gh_transient_emit *, void *ctx, gh_transient_stats *);

#endif
