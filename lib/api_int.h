/* api_int.h: what the C API's files (lib/api*.c) share: the frame's
 * struct, a call's beginning, the options' parsers, the copy a stage runs
 * on and its end.  Not installed: granheat.h is the API. */
#ifndef GH_API_INT_H
#define GH_API_INT_H

#include "gh.h"
#include "stage.h"
#define GRANHEAT_BUILD
#include "granheat.h"

struct granheat_frame {
	gh_frame f;
};

/* ---- api.c ---- */
/* a call begins: its name in messages, no warnings yet */
void api_begin(const char *prog);

/* ---- api_opts.c: options are "key=value" ---- */
/* the value of the last key=value for key, or NULL */
const char *api_opt(const char *const *o, const char *key);
/* every option is key=value with a key of known (NULL-terminated): 0, -1 */
int api_opts_check(const char *stage, const char *const *o, const char *const *known);
/* 0 absent, 1 set, -1 not a number */
int api_opt_num(const char *const *o, const char *key, double *v);
/* set and not 0, false or no */
int api_opt_flag(const char *const *o, const char *key);
/* axes=x|xz|a|xyz into a[3]; 0, -1 */
int api_opt_axes(const char *const *o, int a[3]);
/* boundary=touch:SKIN|layer:DEPTH, box=xlo,...,zhi: 0, -1 */
int api_opt_plates(const char *const *o, gh_plates *p);
/* periodic=AXES|none: the mask, or -1 when absent; -2 bad */
int api_opt_periodic(const char *const *o);
/* the scene's "key=value" and "@FILE" entries: 0, -1 */
int api_scene_args(const char *const *scene, gh_scene_args *a);

/* ---- api_frame.c ---- */
/* dst := src's metadata and (tables) tables, in order; 0, -1 */
int api_frame_copy(gh_frame *dst, const gh_frame *src, int tables);
/* a new frame with in's metadata and (tables) tables, or NULL */
granheat_frame *api_copy_of(const granheat_frame *in, int tables);
/* a stage's end: rc 0, *out = g; else g freed, *out NULL, -1 */
int api_finish(granheat_frame *g, int rc, granheat_frame **out);
/* the frame's scene resolved for it (tools/tool.c's frame_physics, without
 * the override note): 0, -1 */
int api_frame_physics(gh_frame *f, const gh_scene_args *a, gh_scene *s, gh_physics *p);

#endif
