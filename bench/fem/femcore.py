"""Finite-element core of bench/fem: geometry (gmsh/OpenCASCADE), graded
second-order meshes with checks, steady conduction (DOLFINx 0.5.2).

A problem is a box [lo, hi] (3-vectors) and a list of spheres (x, y, z, r)
that may be cut by the box; the solid is the union of the spheres inside the
box, the gas the rest of the box (only when gas=True). Temperatures are
fixed on the two faces normal to x (T = 1 at x = hi[0], T = 0 at x = lo[0]),
every other face insulated. k_eff = Q L / (A dT) with Q the heat through the
hot face, computed as the discrete energy a(T, T) / dT, which equals the
consistent (reaction) flux of the Galerkin solution and converges from above.

Run with /usr/bin/python3 (Debian's python3-gmsh and python3-dolfinx-real).
"""
import math
import os
import sys
import time

import numpy as np

os.environ.setdefault("OMP_NUM_THREADS", "1")

import gmsh  # noqa: E402


class MeshRefused(Exception):
    pass


def pairs_of(spheres, gas, gapmax):
    """Contact (h < 0) and near (0 <= h < gapmax * r_ij, gas only) pairs."""
    out = []
    n = len(spheres)
    s = np.asarray(spheres, float)
    for i in range(n):
        for j in range(i + 1, n):
            ci, cj = s[i, :3], s[j, :3]
            ri, rj = s[i, 3], s[j, 3]
            d = float(np.linalg.norm(cj - ci))
            h = d - ri - rj
            rij = 2 * ri * rj / (ri + rj)
            if h < 0 or (gas and h < gapmax * rij):
                nrm = (cj - ci) / d
                a = (d * d + ri * ri - rj * rj) / (2 * d)
                rc = math.sqrt(max(ri * ri - a * a, 0.0)) if h < 0 else 0.0
                out.append(dict(i=i, j=j, ci=ci, cj=cj, ri=ri, rj=rj, d=d,
                                h=h, rij=rij, n=nrm, a=a, rc=rc,
                                mid=ci + a * nrm if h < 0 else
                                ci + (ri + h / 2) * nrm))
    return out


class Sizer:
    """Mesh size field: hmax far away; linear grading (slope grad) toward
    every neck edge, size hn_rel * r_c on the edge; across every gas gap
    (and the gas wedge around a contact) cw times the local gap width."""

    def __init__(self, pairs, gas, hmax, hn_rel=0.04, grad=0.25, cw=0.5,
                 hmin=1e-5):
        self.hmax = hmax
        self.grad = grad
        self.items = []
        for p in pairs:
            rc = p["rc"]
            hn = hn_rel * rc if p["h"] < 0 else None
            self.items.append((p["mid"], p["n"], p["ci"], p["cj"], p["ri"],
                               p["rj"], p["d"], rc, hn, p["rij"], p["h"]))
        self.gas = gas
        self.cw = cw
        self.hmin = hmin
        if self.items:
            self.mids = np.array([it[0] for it in self.items])
            # beyond `reach` of its mid-point a pair cannot lower the size:
            # in vacuum only the neck grading acts (hn + grad * distance to
            # the neck circle >= hn + grad * (|p - mid| - r_c))
            self.reach = np.array([
                it[4] + it[5] if gas or it[8] is None else
                min(it[4] + it[5], it[7] + (hmax - it[8]) / grad + 1e-9)
                for it in self.items])
        self.calls = 0

    def __call__(self, dim, tag, x, y, z, *rest):
        self.calls += 1
        s = self.hmax
        if not self.items:
            return s
        p = np.array((x, y, z))
        dv = self.mids - p
        dd = np.einsum("ij,ij->i", dv, dv)
        for k in np.nonzero(dd < self.reach ** 2)[0]:
            mid, n, ci, cj, ri, rj, d, rc, hn, rij, h = self.items[k]
            v = p - mid
            t = float(v @ n)
            rho = math.sqrt(max(float(v @ v) - t * t, 0.0))
            if hn is not None:
                dist = math.sqrt(t * t + (rho - rc) ** 2)
                s = min(s, hn + self.grad * dist)
            if self.gas and rho < 0.95 * min(ri, rj):
                # local gap width between the two surfaces at radius rho
                wi = math.sqrt(ri * ri - rho * rho)
                w = d - wi - math.sqrt(rj * rj - rho * rho)
                if w > 0:
                    ti = float((p - ci) @ n)
                    excess = max(0.0, abs(ti - wi - w / 2) - w / 2)
                    sg = self.cw * w + self.grad * excess
                    if hn is not None:
                        sg = max(sg, hn)
                    s = min(s, sg)
        return max(s, self.hmin)


def build(spheres, lo, hi, gas, per_sphere=False, wedge=False):
    """OpenCASCADE geometry. Returns dict of volume tag -> (material, set of
    sphere indices), and surface tags of the cold and hot faces. wedge:
    the half z - lo_z <= y - lo_y of the box (a square cross-section): the
    prism between the faces y = hi_y, z = lo_z and the diagonal plane."""
    occ = gmsh.model.occ
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    L = hi - lo
    if wedge:
        pts = [occ.addPoint(lo[0], y, z) for (y, z) in
               ((lo[1], lo[2]), (hi[1], lo[2]), (hi[1], hi[2]))]
        lines = [occ.addLine(pts[i], pts[(i + 1) % 3]) for i in range(3)]
        tri = occ.addPlaneSurface([occ.addCurveLoop(lines)])
        box = [t for (d, t) in occ.extrude([(2, tri)], L[0], 0, 0) if d == 3][0]
    else:
        box = occ.addBox(*lo, *L)
    balls = []
    for (x, y, z, r) in spheres:
        balls.append(occ.addSphere(x, y, z, r))
    # pieces of every ball inside the box, the gas around them
    objs = [(3, box)]
    tools = [(3, b) for b in balls]
    out, omap = occ.fragment(objs, tools)
    occ.synchronize()
    # omap[0] -> pieces of the box; omap[1 + k] -> pieces of ball k
    boxpieces = set(t for (d, t) in omap[0] if d == 3)
    owner = {}
    for k in range(len(balls)):
        for (d, t) in omap[1 + k]:
            if d == 3:
                owner.setdefault(t, set()).add(k)
    vols = {}
    for (d, t) in gmsh.model.getEntities(3):
        inbox = t in boxpieces
        if not inbox:
            continue  # outside the box: part of a ball sticking out
        if t in owner:
            vols[t] = ("solid", owner[t])
        else:
            vols[t] = ("gas", set())
    remove = [(3, t) for (d, t) in gmsh.model.getEntities(3) if t not in vols]
    if not gas:
        remove += [(3, t) for t, (m, _) in vols.items() if m == "gas"]
        vols = {t: v for t, v in vols.items() if v[0] == "solid"}
    if remove:
        occ.remove(remove, recursive=True)
        occ.synchronize()
    tol = 1e-5 * float(np.max(L)) + 3e-7
    cold, hot = [], []
    for (d, t) in gmsh.model.getEntities(2):
        bb = gmsh.model.getBoundingBox(2, t)
        if abs(bb[0] - lo[0]) < tol and abs(bb[3] - lo[0]) < tol:
            cold.append(t)
        elif abs(bb[0] - hi[0]) < tol and abs(bb[3] - hi[0]) < tol:
            hot.append(t)
    return vols, cold, hot


def check_mesh(order):
    """Refuse duplicated nodes and non-positive Jacobians."""
    from scipy.spatial import cKDTree
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    xyz = xyz.reshape(-1, 3)
    ext = float(np.max(np.ptp(xyz, axis=0)))
    tree = cKDTree(xyz)
    dup = tree.query_pairs(1e-9 * ext)
    if dup:
        raise MeshRefused("%d duplicated node pairs" % len(dup))
    etype = 11 if order == 2 else 4
    types, etags, _ = gmsh.model.mesh.getElements(3)
    nel = 0
    for ty, et in zip(types, etags):
        if ty != etype:
            raise MeshRefused("unexpected element type %d" % ty)
        nel += len(et)
    # Jacobian determinant at the 4 vertices, 6 mid-edges and an order-4
    # Gauss rule: for P2 tets it is a cubic, these points catch any sign change
    pts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,
           .5, 0, 0, 0, .5, 0, 0, 0, .5, .5, .5, 0, .5, 0, .5, 0, .5, .5]
    gp, _ = gmsh.model.mesh.getIntegrationPoints(etype, "Gauss4")
    pts = list(pts) + list(gp)
    npts = len(pts) // 3
    _, det, _ = gmsh.model.mesh.getJacobians(etype, pts)
    det = np.asarray(det)
    if det.size == 0:
        raise MeshRefused("no elements")
    repaired = 0
    # repair: straighten the curved edges of the few tangled elements
    # (mid-edge node to the midpoint of its edge), then check again; a
    # mid-edge node is shared, so straightening one element can tangle a
    # neighbour: up to 5 rounds, at most 200 elements in all
    for _round in range(5):
        badel = np.nonzero((det.reshape(-1, npts) <= 0).any(axis=1))[0]
        if not (badel.size and order == 2 and repaired + badel.size <= 200):
            break
        if _round == 0:
            etags2, enodes = gmsh.model.mesh.getElementsByType(11)
            enodes = np.asarray(enodes).reshape(-1, 10)
        for e in badel:
            nd = enodes[e]
            X = np.array([gmsh.model.mesh.getNode(int(t))[0] for t in nd])
            # gmsh's 10-node tetrahedron: nodes 4..9 on edges 01 12 20 30 32 31
            for k, (ea, eb) in enumerate(((0, 1), (1, 2), (2, 0), (3, 0), (3, 2), (3, 1))):
                m = 0.5 * (X[ea] + X[eb])
                gmsh.model.mesh.setNode(int(nd[4 + k]), list(m), [])
            repaired += 1
        _, det, _ = gmsh.model.mesh.getJacobians(etype, pts)
        det = np.asarray(det)
    bad = int(np.sum(det <= 0))
    if bad:
        raise MeshRefused("%d non-positive Jacobian determinants (min %.3g)%s" %
                          (bad, det.min(), " after repair" if repaired else ""))
    check_mesh.repaired = repaired
    # every node used by an element (a stray node means a broken mesh)
    return nel, len(tags), float(det.min())


def mesh_problem(spheres, lo, hi, gas, hmax, algo=1, order=2,
                 gapmax=0.5, sizer_kw=None, verbose=False, mshfile=None,
                 size_spheres=None, hoopt=False, wedge=False):
    """Build and mesh; return (vols, cold, hot, info). gmsh stays
    initialised (the caller converts and finalises)."""
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 1 if verbose else 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.model.add("cell")
    t0 = time.time()
    vols, cold, hot = build(spheres, lo, hi, gas, wedge=wedge)
    if not hot or not cold:
        raise MeshRefused("no hot or cold face found")
    pairs = pairs_of(spheres if size_spheres is None else size_spheres,
                     gas, gapmax)
    sz = Sizer(pairs, gas, hmax, **(sizer_kw or {}))
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.MeshSizeMax", hmax)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.option.setNumber("Mesh.Algorithm3D", algo)
    gmsh.model.mesh.setSizeCallback(sz)
    for t, (m, owners) in vols.items():
        pass
    solid = [t for t, v in vols.items() if v[0] == "solid"]
    gasv = [t for t, v in vols.items() if v[0] == "gas"]
    # one physical group per volume piece (tag = 100 + piece), faces 1 / 2
    for t in vols:
        gmsh.model.addPhysicalGroup(3, [t], 100 + t)
    gmsh.model.addPhysicalGroup(2, cold, 1)
    gmsh.model.addPhysicalGroup(2, hot, 2)
    gmsh.model.mesh.generate(3)
    if order == 2:
        if hoopt:
            # untangle curved elements (elastic analogy, then optimisation)
            gmsh.option.setNumber("Mesh.HighOrderOptimize", 2)
        gmsh.model.mesh.setOrder(2)
    tm = time.time() - t0
    nel, nnodes, jmin = check_mesh(order)
    if mshfile:
        gmsh.write(mshfile)
    info = dict(elements=nel, nodes=nnodes, jmin=jmin, mesh_s=tm,
                repaired=getattr(check_mesh, "repaired", 0),
                size_calls=sz.calls, nsolid=len(solid), ngas=len(gasv))
    return vols, cold, hot, info


def solve(vols, ks, kf, degree=2, rtol=1e-12, means=None, verbose=False):
    """Convert the gmsh model, solve, return (Q, info). Q = heat through the
    hot face for dT = 1. means: list of sets of volume tags; returns the mean
    temperature over each set too."""
    from mpi4py import MPI
    from petsc4py import PETSc
    import ufl
    from dolfinx import fem
    import dolfinx.fem.petsc  # noqa: F401
    from dolfinx.io import gmshio
    t0 = time.time()
    msh, ct, ft = gmshio.model_to_mesh(gmsh.model, MPI.COMM_WORLD, 0, gdim=3)
    gmsh.finalize()
    V = fem.FunctionSpace(msh, ("Lagrange", degree))
    Q0 = fem.FunctionSpace(msh, ("DG", 0))
    kfun = fem.Function(Q0)
    kv = np.zeros(len(ct.values))
    for t, (m, _) in vols.items():
        kv[ct.values == 100 + t] = ks if m == "solid" else kf
    if np.any(kv == 0):
        raise MeshRefused("cells without a material")
    kfun.x.array[ct.indices] = kv
    fdim = 2
    cold = ft.indices[ft.values == 1]
    hot = ft.indices[ft.values == 2]
    one = fem.Constant(msh, PETSc.ScalarType(1.0))
    zero = fem.Constant(msh, PETSc.ScalarType(0.0))
    bc1 = fem.dirichletbc(one, fem.locate_dofs_topological(V, fdim, hot), V)
    bc0 = fem.dirichletbc(zero, fem.locate_dofs_topological(V, fdim, cold), V)
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    a = kfun * ufl.inner(ufl.grad(u), ufl.grad(v)) * ufl.dx
    Lf = zero * v * ufl.dx
    prob = fem.petsc.LinearProblem(
        a, Lf, bcs=[bc1, bc0],
        petsc_options={"ksp_type": "cg", "pc_type": "hypre",
                       "pc_hypre_type": "boomeramg", "ksp_rtol": rtol,
                       "ksp_atol": 1e-50, "ksp_max_it": 5000})
    T = prob.solve()
    its = prob.solver.getIterationNumber()
    reason = prob.solver.getConvergedReason()
    if reason <= 0:
        raise RuntimeError("KSP did not converge (reason %d)" % reason)
    E = fem.assemble_scalar(fem.form(kfun * ufl.inner(ufl.grad(T), ufl.grad(T)) * ufl.dx))
    info = dict(iterations=its, dofs=V.dofmap.index_map.size_global,
                solve_s=time.time() - t0)
    if means is not None:
        # cell integrals of 1 and T by one DG0 form each (no form per tag)
        w = ufl.TestFunction(Q0)
        vc = fem.petsc.assemble_vector(fem.form(w * ufl.dx))
        tc = fem.petsc.assemble_vector(fem.form(T * w * ufl.dx))
        vc, tc = vc.array.copy(), tc.array.copy()
        tags_of_cell = np.full(len(vc), -1)
        tags_of_cell[ct.indices] = ct.values
        # DG0 dof of a cell: the cell index (one dof per cell, serial)
        cells = np.arange(len(vc))
        dofs = Q0.dofmap.list.array.reshape(-1)[:len(vc)]
        byv = np.zeros(len(vc))
        byt = np.zeros(len(vc))
        byv[cells] = vc[dofs]
        byt[cells] = tc[dofs]
        res = []
        for tags in means:
            m = np.isin(tags_of_cell, [100 + t for t in tags])
            vol = float(byv[m].sum())
            res.append((float(byt[m].sum()) / vol, vol))
        info["means"] = res
    return float(E), info


def keff(spheres, lo, hi, ks, kf, gas, hmax, degree=2, algos=(1, 10),
         sizer_kw=None, means_of=None, verbose=False, size_spheres=None,
         wedge=False):
    """Mesh (first mesher whose mesh passes the checks), solve, k_eff.
    wedge: the box's half z - lo_z <= y - lo_y (build()), of half the area;
    exact for a cell whose plane y - lo_y = z - lo_z is a mirror plane
    along the gradient (adiabatic)."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    L = hi[0] - lo[0]
    A = (hi[1] - lo[1]) * (hi[2] - lo[2]) * (0.5 if wedge else 1.0)
    errs = []
    # attempts: each mesher as is; then HXT with high-order untangling
    attempts = [(a, False) for a in algos] + [(10, True)]
    for algo, hoopt in attempts:
        try:
            vols, cold, hot, info = mesh_problem(spheres, lo, hi, gas,
                                                 hmax, algo=algo, hoopt=hoopt,
                                                 sizer_kw=sizer_kw,
                                                 verbose=verbose,
                                                 size_spheres=size_spheres,
                                                 wedge=wedge)
        except MeshRefused as e:
            errs.append("algo %d: %s" % (algo, e))
            print("fem: mesh refused (algo %d): %s" % (algo, e), file=sys.stderr)
            gmsh.finalize()
            continue
        info["algo"] = algo if not hoopt else "%d+hoopt" % algo
        means = None
        if means_of is not None:
            means = [[t for t, (m, own) in vols.items() if m == "solid" and k in own]
                     for k in means_of]
        Q, sinfo = solve(vols, ks, kf, degree=degree, means=means, verbose=verbose)
        info.update(sinfo)
        info["Q"] = Q
        info["k"] = Q * L / A
        return info
    raise MeshRefused("; ".join(errs))


def richardson(levels):
    """levels: list of (elements, k) from coarse to fine, constant
    refinement ratio of the mesh size h. Returns (k_ext, err, p)."""
    h = np.array([l[0] for l in levels], float)
    k = np.array([l[1] for l in levels], float)
    if len(k) < 3:
        return float(k[-1]), float(np.ptp(k)) if len(k) > 1 else float("nan"), float("nan")
    k1, k2, k3 = k[-3], k[-2], k[-1]
    q12 = h[-3] / h[-2]
    q23 = h[-2] / h[-1]
    e12, e23 = k1 - k2, k2 - k3
    if e12 != 0 and e23 != 0 and e12 * e23 > 0 and abs(e23) < abs(e12):
        # plain estimate with the last ratio (ratios are nearly equal)
        p = math.log(abs(e12 / e23)) / math.log(0.5 * (q12 + q23))
        p = min(max(p, 0.5), 8.0)
        kext = k3 - e23 / (q23 ** p - 1)
        err = 1.25 * abs(kext - k3)  # GCI-like safety factor
        return kext, max(err, 1e-12 * abs(k3)), p
    # not in the asymptotic range: the finest value, the spread as error
    return k3, float(np.ptp(k[-3:])), float("nan")
