/* granheat: the particle-element network model (scene key network=element,
 * man/gh-physics.7).  Each particle is an element whose nodes are its
 * contact disks and its centre; the disks of one particle are coupled
 * through the sphere's surface Green's function, a contact disk is one
 * node shared by its two particles.  Included by gh.h. */
#ifndef GH_ELEMENT_H
#define GH_ELEMENT_H

/* the lens constant: the cap a fused contact cuts off, in series with the
 * disk, 1/(8 pi k r) per side (in units of 1/(4 pi k r)) */
#define GH_ELEMENT_LENS (-0.5)
/* the gas's spreading beyond straight lines, on an edge whose gas face
 * reaches beyond the smaller sphere: k_f / (t + 2 M l) per area of a local
 * gap t times 1 + SPREAD beta t / r (r the smaller sphere's radius, beta
 * = (k_s - k_f) / (k_s + 2 k_f) the sphere's polarizability), the model's
 * one fitted constant (least squares on the seven SC cells in air of
 * bench/results/fem.tsv, k_s / k_f 120: SPREAD beta = 0.37, beta(120) =
 * 119/122) */
#define GH_ELEMENT_SPREAD 0.3793

/* The Green's-function terms (unit tests): the mean temperature of an
 * isothermal-disk flux Q = 1 on a disk of radius a on a sphere of radius r
 * and conductivity k (the Legendre series, closed form; tends to
 * 1/(4 k a) as a/r -> 0), without the lens term; and the point kernel
 * between two surface points a chord s apart, 1/s widened to the
 * disk-averaged asin(A/s)/A (A = 0: the point). */
double element_self(double k, double r, double a);
double element_mutual(double k, double r, double s, double A);

/* k along axis ax between the plates (gh_conduct_axis's contract: T the
 * particles' mean temperatures, role the plates); q (ne, or NULL) the
 * heat through each edge.  Needs NET_GEOM | NET_NORMAL; kpart (np) the
 * particles' conductivities, rc (ne) the contact radii (0: no contact).
 * A plate particle that the box face cuts has the cut disk as one more
 * node at the plate's temperature, its centre free; one that the face
 * does not cut is held at it.  kf > 0: the gas between the surfaces of
 * every edge (contacts and near-contacts), by straight lines, k_f / (t +
 * lam) per area of a local gap t (lam = 2 M l: the rarefaction; 0 none).
 * 0, or -1 */
typedef struct gh_element_keep gh_element_keep;
int gh_element_axis(const gh_net *, const double *kpart, const double *rc,
    double kf, double lam, int ax, const double box[6], gh_conduct_opts *,
    double *T, signed char *role, double *q, gh_axis_result *, gh_element_keep **);
/* *keep (NULL at first, or NULL not to keep): the axis's elements kept for
 * the same network's next axis, whose particles that no plate cuts reuse
 * their matrices; freed by gh_element_keep_free */
void gh_element_keep_free(gh_element_keep *);
/* the conductivity tensor of a periodic cell (pmask 7) or the periodic
 * block of a mixed sample (pmask the periodic axes): T = -G.x + phi */
int gh_element_gradient(const gh_net *, const double *kpart, const double *rc,
    double kf, double lam, int pmask, double V, gh_solve_opts *, gh_tensor_result *);

#endif
