/* granheat: the element model's internals (lib/element*.c only). */
#ifndef GH_ELEMENT_INT_H
#define GH_ELEMENT_INT_H

/* ---- the elements of a network ------------------------------------------ */
typedef struct {
	size_t np, nn;          /* particles; nodes: centres 0..np-1, then the others */
	size_t *ps;             /* np+1: particle p's entries ps[p]..ps[p+1]-1 */
	int32_t *node;          /* the entry's node */
	int32_t *edge;          /* the entry's edge, -1 a plate disk, -2 a
				 * plate's gas band */
	double *dx;             /* 3 per entry: the node's flux centre from the particle's */
	size_t *cs;             /* np+1: offsets of the element matrices C */
	double *C;              /* each C's lower triangle by rows (EL_C) */
	int32_t *enode;         /* per edge: its disk's node, -1 none */
	double *fixT;           /* per node: its temperature if held, NAN if not */
	size_t nb;              /* gas bonds: node a to node b, conductance g, */
	int32_t *ba, *bb, *bedge;  /* their edge; the vector from a to b less */
	double *bg, *bl;        /* the edge's branch (3 per bond) */
} elems;

/* entry m, l of a packed symmetric C (its lower triangle by rows) */
#define EL_C(C, m, l) ((m) >= (l) ? (C)[(m) * ((m) + 1) / 2 + (l)] : \
    (C)[(l) * ((l) + 1) / 2 + (m)])

/* the gas (element_gas.c, gh-physics(7)): each side of a gas edge has
 * GH_ELEMENT_RINGS bands of the sphere's surface between the contact's
 * rim (or the axis) and the edge's gas face or the smaller sphere's
 * equator, widths growing as the square; the two sides' bands joined by
 * straight gas lines across the local gap t */
#define GH_ELEMENT_RINGS 12

typedef struct {          /* one entry's flux distribution */
	int band;               /* 0 a disk (angle t1), 1 a band t1..t2 */
	double t1, t2, a;       /* a: the disk's radius */
	double n[3];
	double *mom;            /* a band's Legendre moments 0..nm */
	long nm;
} flux;

/* element_green.c: Legendre series terms */
long el_nmax(double w);
double *el_band_moments(double t1, double t2, long N);
double el_gamma_series(double k, double r, const flux *, const flux *);

/* element_gas.c */
double el_band_gas(double rho0, double rho1, double d, double ri, double rj,
    double kf, double lam, double c);
double el_spread(double ki, double kj, double kf);
double el_lens_radius(double a, double r);
double el_gas_distance(double d, double ri, double rj, double a);
void el_face_radii(const gh_net *, double *rf);
int el_plate_near(const gh_net *, const signed char *role, int ax, const double box[6],
    size_t p, int side, double *delta);
double el_plate_band_gas(double rho0, double rho1, double delta, double r, double kf,
    double lam, double sp, const double *nq, size_t nnq);
size_t el_plate_gas_count(const gh_net *, const signed char *role, int ax,
    const double box[6], size_t *ps);
void el_plate_gas(elems *, const gh_net *, const signed char *role, const double *kp,
    double kf, double lam, int ax, const double box[6], size_t *fill, int32_t *next,
    size_t *nb, flux *);

/* element_build.c */
void elems_free(elems *);
int el_spd_inverse(int Z, double *G, double *C);
int el_plate_cut(const gh_net *, const signed char *role, int ax, const double box[6],
    size_t p, double *depth, double *a);
/* prev (or NULL): the same network's elements along another axis, whose
 * matrices serve where no plate cuts the particle in either */
int elems_build(elems *, const gh_net *, const double *kp, const double *rc,
    const signed char *role, int ax, const double box[6], double kf, double lam,
    const elems *prev);

/* element_assemble.c */
double el_assemble(const elems *, const int32_t *ri, size_t nr, const double *Tfix,
    const unsigned char *cond, gh_spd *A, double *b);
double el_centre_temp(const elems *, size_t p, const double *T, double f);
void el_fold_rhs(const elems *, size_t p, const int32_t *ri, double f, double *b);
void elem_heat(const elems *, size_t p, const double *T, const double *u, double *Q);
size_t el_max_z(const elems *);
void el_node_components(const elems *, size_t *root);
size_t el_matrix(const elems *, size_t p, int cond, int32_t *nd, double *K, double *w);
double el_rhs(const elems *, const int32_t *ri, const double *Tfix,
    const unsigned char *cond, double *b);

/* element_op.c: the free block element by element, for element_cg.c */
#define EL_PARTS 8              /* the product's parts (fixed: the sums' order) */
typedef struct {
	size_t n, ne;           /* unknowns; elements (particles, gas bonds) */
	size_t *eo, *vo;        /* ne+1: element e's unknowns and values */
	int32_t *idx, *agg;     /* agg: each unknown's cell */
	double *v, *d;          /* the packed lower triangles; the diagonal */
	int32_t *perm;          /* the system's unknown u is perm[u] here */
	size_t ncell, kmax;
	size_t e0[EL_PARTS + 1], lo[EL_PARTS], hi[EL_PARTS];
	double *buf[EL_PARTS];  /* part t's product over lo[t]..hi[t]-1 */
	double *scr;            /* the parts' scratch, 2 kmax each */
} el_op;
void el_op_build(el_op *, const elems *, const gh_net *, const int32_t *ri, size_t nr,
    const unsigned char *cond);
void el_op_free(el_op *);
double el_op_part(const el_op *, int t, const double *x);
void el_op_gather(const el_op *, size_t i0, size_t i1, double *q);
typedef struct el_coarse el_coarse;
el_coarse *el_coarse_build(const el_op *);
const int32_t *el_coarse_agg(const el_coarse *);
double el_coarse_solve(el_coarse *, const double *r, size_t n, const double **zc);
void el_coarse_free(el_coarse *);

/* element_cg.c */
int el_cg_solve(const elems *, const gh_net *, const int32_t *ri, size_t nr,
    const unsigned char *cond, const double *b, double *x, gh_solve_opts *);

#endif
