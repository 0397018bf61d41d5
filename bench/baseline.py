"""The baseline: the same physics as a competent researcher would write it
with SciPy (cKDTree + scipy.sparse, vectorised), to time granheat against
and to check that both give the same k_eff.  Reads x y z r columns; prints
TSV, and "#total" the seconds of the work after the file is loaded (the
neighbour search, resistances, the three solves and R; not the load, not
Python's start).  CG: Jacobi-preconditioned at --rtol (default 1e-8, the
tolerance granheat's auto uses from 20000 spheres), from the linear
profile; the connected components once for the three axes.

With --directed also the directed network thermal resistance R of every
axis in gh-directed's `--mode all` (least inlet-outlet paths by Dijkstra of
scipy.sparse.csgraph from all outlets on the reversed graph).

usage: baseline.py FILE.xyzr [--solver direct|cg] [--rtol T] [--cutoff C] [--directed]"""
import sys
import time

import numpy as np
from scipy.spatial import cKDTree
import scipy.sparse as sp
import scipy.sparse.linalg as spla

KS, KF, CHI = 3.0, 0.025, 0.5


def resistance(ri, rj, d, h):
    rij = 2 * ri * rj / (ri + rj)
    rpi = ri / (np.pi * KS * (CHI * rij) ** 2)
    rpj = rj / (np.pi * KS * (CHI * rij) ** 2)
    alpha = KS / KF
    rm = np.empty_like(d)
    c = h < 0
    a = (d[c] ** 2 + ri[c] ** 2 - rj[c] ** 2) / (2 * d[c])
    rc = np.sqrt(np.maximum(ri[c] ** 2 - a ** 2, 0))
    beta = alpha * rc / rij[c]
    t = (beta - 1) / 99
    lc = np.where(beta < 1, 0.22 * beta ** 2,
                  np.where(beta >= 100, 2 * beta / np.pi, 0.22 + t * (200 / np.pi - 0.22)))
    dl = np.where(beta < 1, -0.05 * beta ** 2,
                  np.where(beta >= 100, -2 * np.log(beta), -0.05 + t * (-2 * np.log(100) + 0.05)))
    rm[c] = 1 / (np.pi * KF * rij[c] * (lc + dl + np.log(alpha ** 2)))
    n = ~c
    kappa = alpha ** 2 * h[n] / rij[n]
    with np.errstate(divide="ignore", invalid="ignore"):
        big = np.log1p(CHI ** 2 * rij[n] / np.where(h[n] > 0, h[n], 1))
    small = (1 - kappa) * np.log(alpha ** 2) + kappa * np.log1p(CHI ** 2 * alpha ** 2)
    rm[n] = 1 / (np.pi * KF * rij[n] * np.where(kappa >= 1, big, small))
    return rpi + rm + rpj


def directed_all(x, i, j, d, R, ax, inlet, outlet):
    """R in gh-directed's all mode: every edge from the particle of larger
    coordinate to the smaller (equal: dropped), R_d = R |dx_a| / d; rho_j the
    in-edges of j in parallel; a path costs the rho of the particles it
    enters; every inlet's least path to any outlet is one resistor; R their
    parallel sum."""
    n = len(x)
    keep = x[i, ax] != x[j, ax]
    a, b = i[keep], j[keep]
    hi_first = x[a, ax] > x[b, ax]
    a, b = np.where(hi_first, a, b), np.where(hi_first, b, a)   # a -> b
    Rd = R[keep] * np.abs(x[i[keep], ax] - x[j[keep], ax]) / d[keep]
    gin = np.bincount(b, weights=1 / Rd, minlength=n)
    with np.errstate(divide="ignore"):
        rho = np.where(gin > 0, 1 / gin, np.inf)
    # reversed graph b -> a, the cost of entering b forwards: rho[b]; no
    # path continues past an outlet
    m = ~outlet[a]
    G = sp.csr_matrix((rho[b[m]], (b[m], a[m])), shape=(n, n))
    dist = sp.csgraph.dijkstra(G, directed=True, indices=np.flatnonzero(outlet), min_only=True)
    res = dist[inlet]
    res = res[np.isfinite(res)]
    return 1 / np.sum(1 / res) if len(res) else np.inf


def main():
    path = sys.argv[1]
    solver = "direct"
    cutoff = 0.5
    if "--solver" in sys.argv:
        solver = sys.argv[sys.argv.index("--solver") + 1]
    rtol = 1e-8
    if "--rtol" in sys.argv:
        rtol = float(sys.argv[sys.argv.index("--rtol") + 1])
    if "--cutoff" in sys.argv:
        cutoff = float(sys.argv[sys.argv.index("--cutoff") + 1])
    t = {}
    t0 = time.perf_counter()
    data = np.loadtxt(path)
    x, r = data[:, :3], data[:, 3]
    t["read"] = time.perf_counter() - t0

    c0 = time.process_time()
    t0 = time.perf_counter()
    tree = cKDTree(x)
    pairs = tree.query_pairs(2 * r.max() * (1 + cutoff / 2), output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    d = np.linalg.norm(x[j] - x[i], axis=1)
    h = d - r[i] - r[j]
    rij = 2 * r[i] * r[j] / (r[i] + r[j])
    keep = (h < cutoff * rij) & (d > np.abs(r[i] - r[j]))
    i, j, d, h = i[keep], j[keep], d[keep], h[keep]
    t["neighbors"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    g = 1 / resistance(r[i], r[j], d, h)
    t["resist"] = time.perf_counter() - t0

    n = len(r)
    lo = (x - r[:, None]).min(axis=0)
    hi = (x + r[:, None]).max(axis=0)
    skin = 0.5 * r.mean()
    W = sp.coo_matrix((np.r_[g, g], (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    Lap = (sp.diags(np.asarray(W.sum(axis=1)).ravel()) - W).tocsr()
    ncomp, lab = sp.csgraph.connected_components(W, directed=False)
    t["assemble"] = time.perf_counter() - t0
    print("axis\tk_eff\tseconds\tsolver")
    for ax in range(3):
        t0 = time.perf_counter()
        inlet = x[:, ax] + r >= hi[ax] - skin
        outlet = (x[:, ax] - r <= lo[ax] + skin) & ~inlet
        # keep the particles connected to a plate
        good = np.zeros(ncomp, bool)
        good[np.unique(lab[inlet | outlet])] = True
        free = ~inlet & ~outlet & good[lab]
        L = hi[ax] - lo[ax]
        tin, tout = 1.0, 0.0     # theta: the relative residual of T = 293 K would be loose
        T = np.where(inlet, tin, tout).astype(float)
        rows = Lap[free]
        A = rows[:, free]
        b = -(rows[:, ~free] @ T[~free])
        if solver == "direct":
            T[free] = spla.spsolve(A.tocsc(), b)
        else:
            dinv = 1 / A.diagonal()
            M = spla.LinearOperator(A.shape, matvec=lambda v: dinv * v)
            # the start: the linear profile between the plates (as granheat)
            xi = x[free, ax]
            x0 = np.clip((xi - x[outlet, ax].mean()) / (x[inlet, ax].mean() - x[outlet, ax].mean()), 0, 1) \
                * (tin - tout) + tout
            kw = {"rtol": rtol} if "rtol" in spla.cg.__code__.co_varnames else {"tol": rtol}
            T[free], _ = spla.cg(A, b, x0=x0, M=M, maxiter=10 * len(b) + 100, **kw)
        q = g * (T[i] - T[j])
        qin = q[inlet[i] & ~inlet[j]].sum() - q[inlet[j] & ~inlet[i]].sum()
        area = np.prod([hi[a] - lo[a] for a in range(3) if a != ax])
        k = qin / area / ((tin - tout) / L)
        t["solve_" + "xyz"[ax]] = time.perf_counter() - t0
        print("%s\t%.17g\t%.6f\t%s" % ("xyz"[ax], k, t["solve_" + "xyz"[ax]], solver))
    if "--directed" in sys.argv:
        for ax in range(3):
            t0 = time.perf_counter()
            inlet = x[:, ax] + r >= hi[ax] - skin
            outlet = (x[:, ax] - r <= lo[ax] + skin) & ~inlet
            Rv = directed_all(x, i, j, d, 1 / g, ax, inlet, outlet)
            t["directed_" + "xyz"[ax]] = time.perf_counter() - t0
            print("R_%s\t%.17g\t%.6f\tdijkstra" % ("xyz"[ax], Rv, t["directed_" + "xyz"[ax]]))
    for k, v in t.items():
        print("#stage\t%s\t%.6f" % (k, v))
    print("#total\t%.6f" % sum(v for k, v in t.items() if k != "read"))
    print("#cpu\t%.6f" % (time.process_time() - c0))


main()
