/* stage.h: one function a tool's job, on a frame in memory (lib/stage_*.c).
 *
 * Each tool's process() and the C API (lib/api.c) call these: the choices
 * a job makes (which search, which solve, the warm start, unwrapping, the
 * solver of the transient, porosity from the search's contacts) are made
 * here once.  A stage returns 0, or -1 with gh_error() (no frame number:
 * the caller adds where it is); what a tool prints as a warning a stage
 * says through gh_warn(), which the caller routes (the tools: "frame N:
 * ..." on stderr; the API: kept for granheat_warnings()).
 */
#ifndef GH_STAGE_H
#define GH_STAGE_H

#include "gh.h"

/* ---- stage_frame.c: what the stages share ---------------------------- */
/* warnings: per thread, the handler gets each line; without one, stderr */
typedef void gh_warn_fn(void *ctx, const char *msg);
void gh_warn_to(gh_warn_fn *, void *ctx);
void gh_warn(const char *fmt, ...);
/* the frame's mean particle radius (0 without particles) */
double gh_mean_radius(const gh_frame *);
/* the frame's scene with the args applied (scene_for_frame), resolved
 * for its mean radius; *changed as scene_for_frame's.  0, -1 */
int gh_frame_physics(const gh_frame *, const gh_scene_args *, gh_scene *,
    gh_physics *, char *changed, size_t len);
/* the "tilt" metadata (LAMMPS' xy xz yz): 1 tilted, 0 not or absent, -1
 * malformed */
int gh_meta_tilt(const gh_frame *, double t[3]);
/* -1 with a message naming what when the cell is tilted (or the tilt is
 * malformed), else 0 */
int gh_refuse_tilt(const gh_frame *, const char *about, const char *what);
/* the axes of a mask as letters, "xz", or "none" */
const char *gh_axes_name(int mask, char buf[4]);

/* ---- stage_neighbors.c: gh-neighbors ----------------------------------- */
typedef struct {
	int contacts_only;      /* no near-contacts whatever the scene */
	int periodic;           /* the axes' mask; -1: the frame's boundary */
	int scene_given;        /* the scene was given: it travels on */
} gh_neighbors_opts;
/* the table "edges" and the "neighbors" metadata from the particles,
 * under the resolved scene (its cutoff, whether it wants near-contacts);
 * a tilted periodic cell by its images.  *nb what was found */
int gh_stage_neighbors(gh_frame *, const gh_scene *, const gh_physics *,
    const gh_neighbors_opts *, gh_nbinfo *nb);

/* ---- stage_resist.c: gh-resist ------------------------------------------ */
typedef struct { size_t edges, dropped; } gh_resist_info;
/* every edge's rc_eff, R_pi, R_m, R_pj and R under the scene; the edges
 * the scene carries nothing across dropped; the scene, effects and
 * "resist" metadata.  Warns (once: *once's bit 1) of a per-type scene key
 * that matches no particle */
int gh_stage_resist(gh_frame *, const gh_scene *, const gh_physics *,
    unsigned *once, gh_resist_info *);
/* the warning of a per-type scene value (keys: 'k' solid.k.T, 'r'
 * solid.rho.T, 'c' solid.cp.T) for a type no particle has: 1 said, 0 not */
int gh_check_types(const gh_physics *, const int32_t *type, size_t np,
    int has_type, const char *keys);

/* ---- stage_solve.c: gh-solve --------------------------------------------- */
typedef struct {          /* a frame's theta by particle id (warm starts) */
	double id, theta;
} gh_idtheta;
/* what the solve stage keeps from frame to frame: with warm, CG starts from
 * the previous frame's theta (by particle id) and CHOLMOD reuses the
 * previous ordering while the edges are the same (stage_warm.c) */
typedef struct {
	int warm;
	gh_idtheta *prev[3];    /* the previous frame's theta, sorted by id */
	size_t nprev[3];
	double *pid;            /* the previous frame's ids, edges, ordering */
	int32_t *pi, *pj, *pperm;
	size_t pnp, pne;
	long reused, ordered;   /* orderings reused and computed */
} gh_solve_state;
void gh_solve_state_free(gh_solve_state *);
/* what the stage says as it goes, to the caller's hook (which prints a
 * row, or adds it to a table; -1 stops the stage with gh_error()) */
enum { GH_SOLVE_START,    /* an axis' solve begins (ax) */
	GH_SOLVE_GRADIENT,      /* the periodic axes' gradient solve done (tr) */
	GH_SOLVE_AXIS,          /* an axis' row (ax, res; from_gradient) */
	GH_SOLVE_TENSOR };      /* the tensor (tr) */
typedef struct {
	int what, ax, pmask, method, from_gradient;
	const gh_net *N;
	const double *box;
	const gh_axis_result *res;
	const gh_tensor_result *tr;
} gh_solve_event;
typedef int gh_solve_hook(void *ctx, const gh_solve_event *);
typedef struct {
	int axes[3], temps, tensor;
	int periodic;           /* -1 the frame's; else the mask it must have */
	int tol_given;          /* tol given: auto keeps it */
	double area;            /* the container's cross-section, else 0 */
	gh_conduct_opts co;
	gh_solve_hook *hook;
	void *hook_ctx;
} gh_solve_stage_opts;
/* k_eff along the axes (between plates; a periodic axis by the gradient
 * solve) or the tensor (periodic, walls or mixed), the paper's network or
 * the element model's (the frame's scene); with temps, T_a, q_a and role_a
 * into the frame.  state: NULL, or the run's (warm starts) */
int gh_stage_solve(gh_frame *, const gh_solve_stage_opts *, gh_solve_state *);
/* -1 (with the message) when a value of an axis' row is not finite */
int gh_axis_finite(int ax, const gh_axis_result *);
/* the tensor's symmetric part, eigenvalues and vectors as gh-solve prints
 * them: k_xx k_xy k_xz k_yy k_yz k_zz k_1 k_2 k_3 v1_x .. v3_z anisotropy
 * asymmetry (20 values); -1 when K is not finite */
int gh_tensor_values(const gh_tensor_result *, double v[20]);

/* ---- stage_directed.c: gh-directed --------------------------------------- */
typedef struct {
	int ax;
	const gh_net *N;        /* the coordinates wrapped into a periodic cell */
	const double *box;
	size_t nin, nout;
	const gh_directed_result *res;
} gh_directed_event;
typedef int gh_directed_hook(void *ctx, const gh_directed_event *);
typedef struct {
	int axes[3], mode, paths;
	gh_plates plates;
	gh_directed_hook *hook; /* each axis' result; -1 stops the stage */
	void *hook_ctx;
	int threads;            /* the axes at once; 0: every core */
} gh_directed_opts;
/* R along the axes between the plates; along a periodic axis the
 * coordinates wrapped into the cell first (unwrapped dumps, xu yu zu) and
 * the edges across its faces directed by the period; with paths the
 * tables "paths" and "path_nodes" into the frame */
int gh_stage_directed(gh_frame *, const gh_directed_opts *);
/* an axis' result, before its row: warns (gh_warn) when no path reached
 * the outlet (R = inf); -1 (the message) when R is not a number (only R
 * may be inf: no path) or mean_hops is not finite */
int gh_directed_check(int ax, const gh_directed_result *);

/* ---- stage_stats.c: gh-stats ------------------------------------------- */
/* the porosity of the sample box: the union of the spheres (the nested
 * left out), the lenses of the frame's contacts (N viewed with NET_GEOM)
 * or, without edges, of a contact search: one answer either way.  0, -1 */
int gh_porosity(const gh_frame *, const gh_net *, const double box[6], double *n);
/* the tables of gh-stats, each a table of the result frame by its name
 * (gh_stats_names): its TSV's columns but frame, timestep and source;
 * counts i64, axis (0..2) and kind (1 contact, 2 near) i32, else f64 */
enum { GH_STATS_SAMPLE, GH_STATS_COORD, GH_STATS_ORIENT, GH_STATS_FABRIC,
	GH_STATS_BOUNDS, GH_STATS_HEAT, GH_NSTATS };
extern const char *const gh_stats_names[GH_NSTATS];
/* where the stage calls the caller's hook: the scene of the bounds taken
 * (s), the heat table's flows about to be checked (s NULL); -1 stops it */
enum { GH_STATS_SCENE, GH_STATS_Q };
typedef int gh_stats_hook(void *ctx, int what, gh_frame *, const gh_scene *s);
typedef struct {
	int want[GH_NSTATS];
	double bin;             /* orient and heat: the bins' width in degrees */
	gh_plates plates;       /* the sample box */
	const gh_scene_args *scene;     /* over the frame's scene (bounds) */
	double len0[3];         /* the strains' reference extents: the first */
	int have_len0;          /* frame's with the table sample, or given */
	gh_stats_hook *hook;
	void *hook_ctx;
} gh_stats_opts;
/* the tables o->want of the frame into out, all checked before any is
 * made; the first frame's extents into o (the strains of the next) */
int gh_stage_stats(gh_frame *, gh_stats_opts *o, gh_frame *out);

/* ---- stage_transient.c: gh-transient -------------------------------------- */
/* a hold, AXIS<VALUE[:T] or AXIS>VALUE[:T]: the particles reaching below
 * (above) VALUE held, at T, or (T NaN) at their initial temperature */
typedef struct { int axis; char op; double value, T; const char *text; } gh_hold;
/* the list of output times ("0.1,0.5", "FIRST:LAST:N", or both, comma
 * separated) appended to *times: 0, -1 */
int gh_parse_times(const char *s, double **times, size_t *nt);
int gh_parse_hold(const char *s, gh_hold *);    /* 0, -1 */
/* 1 when the scene's key=value is one the transient uses (solid.rho,
 * solid.cp and their per-type keys: the conductances are the edges' R) */
int gh_transient_key(const char *kv);
/* an output time's row, the field T (np) in the frame's column T */
typedef struct {
	size_t k, np;           /* the time's index in the list; particles */
	double t, mean_T, mean_T_free, heat, q_held;
	const gh_transient_stats *st;
	const double *T;
} gh_transient_event;
typedef struct {
	const double *times;
	size_t nt;
	double t0;              /* the initial field (have_t0), else the */
	int have_t0;            /* column t0col, else 293 K (holds) or T_out */
	const char *t0col;
	const gh_hold *holds;   /* the holds, or (axis >= 0) the plates */
	int nholds, axis;
	gh_plates plates;
	double tin, tout, gradient;
	int have_tout, have_tol;
	gh_transient_opts op;   /* its solver SOLVE_AUTO: CG from 1000 free */
	const gh_scene_args *scene;     /* the capacities' keys over the frame's */
	/* the caller's: the scene about to be taken (said), each output time
	 * (emit, the frame's metadata time and transient set); -1 stops */
	int (*said)(void *ctx, gh_frame *);
	int (*emit)(void *ctx, gh_frame *, const gh_transient_event *);
	void *ctx;
	/* the stage's: the warning of a type said, the run's start (s), the
	 * work arrays kept from frame to frame (gh_transient_stage_free) */
	unsigned once;
	double start;
	double *wC, *wT, *wT0;
	unsigned char *wheld, *wfixed;
	signed char *wrole;
} gh_transient_stage;
/* the frame's heat capacities and held particles, its columns T and held,
 * integrated to the times; *st the run's counts */
int gh_stage_transient(gh_frame *, gh_transient_stage *, gh_transient_stats *st);
void gh_transient_stage_free(gh_transient_stage *);

/* ---- stage_read.c: gh-read ----------------------------------------------- */
enum { GH_FMT_VTK = 100, GH_FMT_CSV };  /* beside gh.h's FMT_* */
/* the format of path under format (FMT_AUTO: VTK and CSV by name, then VTK
 * by its first bytes, else FMT_AUTO for the text reader to tell) */
int gh_file_format(int format, const char *path);
/* one VTK or CSV file ("-": stdin) into f: 1 a frame, 0 none (a VTK
 * bounding box), -1; *flags GH_PREAD_SINGLE (vtk.h) */
int gh_read_particles(const char *path, int fmt, double radius, int periodic,
    gh_frame *f, int *flags);
/* the axes of the mask periodic, the others walled (periodic < 0: the
 * frame's flags kept); -1 (no message) when periodic axes need the
 * domain the frame does not give */
int gh_set_periodic(gh_frame *, int periodic);

#endif
