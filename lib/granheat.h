/* granheat.h: the C API of libgranheat.so (man/granheat.3).
 *
 * The stages of the tools on frames in memory: read a file's frames
 * (gh-read), neighbours (gh-neighbors), resistances under a scene
 * (gh-resist), k_eff along axes or the tensor (gh-solve), the directed R
 * (gh-directed), the fabric and bounds (gh-stats), the transient
 * (gh-transient).  Each stage runs on a copy of its input the lib/ calls of
 * the tool, in the tool's order, so that its numbers are the tool's bit
 * for bit.  Options are NULL-terminated arrays of "key=value" strings named
 * like the tools' long options ("cutoff=0.05", "axes=xz", "solver=cg").
 *
 * Nothing here exits or prints: a call that fails returns -1 (or NULL)
 * with a one-line message in granheat_error(), kept per thread.  Only
 * running out of memory still ends the process, as in the tools.
 * granheat_interrupt() (from a signal handler or another thread) makes a
 * running CG solve return -1 "interrupted"; granheat_clear_interrupt()
 * before the next call.
 *
 * The ABI is stable within a major version (the soname libgranheat.so.0):
 * frames are opaque, options are strings, new options are new keys.
 */
#ifndef GRANHEAT_H
#define GRANHEAT_H

#include <stddef.h>

#if defined(GRANHEAT_BUILD) && defined(__GNUC__)
#define GRANHEAT_API __attribute__((visibility("default")))
#else
#define GRANHEAT_API
#endif

#define GRANHEAT_ABI 4        /* granheat_abi(): bumped on any change */

typedef struct granheat_frame granheat_frame;
typedef struct granheat_reader granheat_reader;

/* column types (gh-format(5)) */
enum { GRANHEAT_F64 = 1, GRANHEAT_F32 = 2, GRANHEAT_I64 = 3, GRANHEAT_I32 = 4,
	GRANHEAT_U8 = 5 };

GRANHEAT_API const char *granheat_version(void);   /* "0.2.0" */
GRANHEAT_API int granheat_abi(void);
GRANHEAT_API const char *granheat_error(void);     /* this thread's last */
/* the warnings of this thread's last call, a line each ("" none) */
GRANHEAT_API const char *granheat_warnings(void);
GRANHEAT_API void granheat_interrupt(void);        /* async-signal-safe */
GRANHEAT_API void granheat_clear_interrupt(void);

/* ---- reading: gh-read's formats (dump, VTK, CSV, xyzr, tsv) --------------
 * paths: NULL-terminated, read in order as one sequence.  Options:
 * format=auto|dump|vtk|csv|xyzr|tsv, radius=R, periodic=AXES|none, every=N,
 * from=STEP, to=STEP, first=1, last=1.  next: 1 a frame in *out (the
 * caller frees it), 0 the end, -1 an error (the reader is then done). */
GRANHEAT_API granheat_reader *granheat_open(const char *const *paths,
    const char *const *opts);
GRANHEAT_API int granheat_next(granheat_reader *, granheat_frame **out);
GRANHEAT_API void granheat_close(granheat_reader *);

/* ---- frames -------------------------------------------------------------- */
GRANHEAT_API granheat_frame *granheat_frame_new(void);
GRANHEAT_API granheat_frame *granheat_frame_copy(const granheat_frame *);
GRANHEAT_API void granheat_frame_free(granheat_frame *);
GRANHEAT_API int granheat_meta_count(const granheat_frame *);
GRANHEAT_API const char *granheat_meta_key(const granheat_frame *, int k);
GRANHEAT_API const char *granheat_meta_value(const granheat_frame *, int k);
GRANHEAT_API const char *granheat_meta_get(const granheat_frame *, const char *key);
GRANHEAT_API int granheat_meta_set(granheat_frame *, const char *key,
    const char *value);                      /* 0, -1 */
GRANHEAT_API int granheat_table_count(const granheat_frame *);
GRANHEAT_API const char *granheat_table_name(const granheat_frame *, int t);
GRANHEAT_API size_t granheat_table_rows(const granheat_frame *, int t);
GRANHEAT_API int granheat_col_count(const granheat_frame *, int t);
GRANHEAT_API const char *granheat_col_name(const granheat_frame *, int t, int c);
GRANHEAT_API int granheat_col_type(const granheat_frame *, int t, int c);
/* the column's rows, owned by the frame, valid until it is freed */
GRANHEAT_API void *granheat_col_data(const granheat_frame *, int t, int c);
/* a new table (its index, or -1) and a new zeroed column (NULL: error) */
GRANHEAT_API int granheat_table_add(granheat_frame *, const char *name, size_t nrows);
GRANHEAT_API void *granheat_col_add(granheat_frame *, int t, const char *name, int type);

/* ---- stages: a new frame in *out (the caller frees it), 0; or -1 ------- */
/* gh-neighbors.  opts: cutoff=C contacts-only=1 periodic=AXES|none.
 * scene: "key=value" scene keys (gh-scene(5)) or "@FILE" (a scene file), in
 * order, over the frame's own scene or the defaults; NULL: none */
GRANHEAT_API int granheat_neighbors(const granheat_frame *, const char *const *opts,
    const char *const *scene, granheat_frame **out);
/* gh-resist.  opts: none yet */
GRANHEAT_API int granheat_resist(const granheat_frame *, const char *const *opts,
    const char *const *scene, granheat_frame **out);
/* gh-solve.  opts: axes=xyz (or x, xz, a) | tensor=1 [periodic=AXES|none
 * walls=1], boundary=touch:SKIN|layer:DEPTH box=xlo,xhi,ylo,yhi,zlo,zhi
 * length=box|centres tin=T tout=T gradient=G solver=auto|cholmod|cg tol=T
 * maxit=N ordering=auto|amd|metis mem-limit=BYTES temps=1 area=A.
 * *out: a frame with the table "solve" (one row an axis: the columns of
 * gh-solve's TSV, axis 0..2, solver and status as numbers) or "tensor";
 * with temps=1 the input's tables too, with T_a, q_a and role_a. */
GRANHEAT_API int granheat_solve(const granheat_frame *, const char *const *opts,
    granheat_frame **out);
/* gh-solve --warm: CG starts from the previous frame's theta (by particle
 * id), CHOLMOD reuses the previous ordering while the edges are the same;
 * a frame loop's state, from granheat_warm_new, one per loop (and thread) */
typedef struct granheat_warm granheat_warm;
GRANHEAT_API granheat_warm *granheat_warm_new(void);
GRANHEAT_API void granheat_warm_free(granheat_warm *);
GRANHEAT_API int granheat_solve_warm(const granheat_frame *, const char *const *opts,
    granheat_warm *, granheat_frame **out);
/* gh-directed.  opts: axes=..., mode=paired|all, boundary=..., box=...,
 * paths=1.  *out: the table "directed" (gh-directed's columns); with
 * paths=1 the input's tables too, with "paths" and "path_nodes". */
GRANHEAT_API int granheat_directed(const granheat_frame *, const char *const *opts,
    granheat_frame **out);
/* gh-stats.  opts: tables=sample,coord,orient,fabric,bounds,heat (a list,
 * or all: all but heat, as --all), bin=DEG (orient, heat), box=xlo,...,zhi
 * (the sample box), ref=lx,ly,lz (the extents the strains e_xx.. e_vol are
 * measured from: the tool's first frame's; absent, this frame's).  scene:
 * as granheat_neighbors' (bounds: k_s, k_f).  *out: a frame of the tables
 * asked for, each named as the table, gh-stats' columns but frame,
 * timestep and source; counts i64, axis (0 x, 1 y, 2 z) and kind (1
 * contact, 2 near) i32, the rest f64 */
GRANHEAT_API int granheat_stats(const granheat_frame *, const char *const *opts,
    const char *const *scene, granheat_frame **out);
/* gh-transient.  opts: times=LIST (t, FIRST:LAST:N, comma separated),
 * hold=AXIS<VALUE[:T] (one entry a hold, as many as wanted) or axis=x|y|z
 * (the plates, with boundary, box, tin, tout, gradient), t0=T|column:NAME,
 * scheme=bdf2|cn|be, dt=STEP | tol=TOL, solver=auto|cholmod|cg (auto: CG
 * from 1000 free particles), cg-tol=T, fields=1.  scene: the capacities'
 * keys (solid.rho, solid.cp and per type).  *out: the frame at the last
 * output time as gh-transient writes it (T, held, time, transient), with
 * the table "transient" (gh-transient's TSV columns time .. seconds, a row
 * an output time) and, with fields=1, "fields" (T_0, T_1, ..: T at every
 * output time, a row a particle) */
GRANHEAT_API int granheat_transient(const granheat_frame *, const char *const *opts,
    const char *const *scene, granheat_frame **out);

#endif
