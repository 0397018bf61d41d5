#!/usr/bin/python3
"""Prototype of the particle-element network model (network=element).

Each particle is an element: its nodes are its contact disks (and, in a gas,
one gas patch per bond side) coupled through the sphere's surface Green's
function (Neumann function of the ball, Legendre series),

    Gamma_ml = 1/(4 pi k r) sum_{n>=1} (2n+1)/n p_n^m p_n^l P_n(cos g_ml)

p_n^m the Legendre moments of node m's flux distribution about its axis.
A disk of angular radius t carries the isothermal-disk distribution
1/sqrt(cos th - cos t): p_n = sin((n+1/2) t) / ((2n+1) sin(t/2)) (Mehler);
its self term has a closed form (self_disk), which tends to 1/(4 k a).
Heat into the particle Q = C (T_nodes - T0), C = Gamma^-1, sum Q = 0;
the centre node T0 is the particle's mean (surface = volume) temperature.
"""
import math
import numpy as np

LN2 = math.log(2.0)


def self_disk(t):
    """sum_{n>=1} sin^2((n+1/2)t) / (n (2n+1)), closed form (0 < t < pi)."""
    c1 = -math.cos(t) * math.log(2 * math.sin(t)) + math.sin(t) * (t - math.pi / 2)
    c2 = -0.5 * math.log(math.tan(t / 2)) - math.cos(t)
    return 0.5 * (2 - 2 * LN2 - c1 + 2 * c2)


def gamma_self(k, r, a):
    t = math.asin(min(a / r, 1.0))
    return self_disk(t) / (4 * math.pi * k * r * math.sin(t / 2) ** 2)


def gamma_point(k, r, s, A=0.0):
    """Point kernel between two surface points a chord s apart (n >= 1
    series, closed form); A^2 = a_m^2 + a_l^2 widens 1/s to the
    disk-averaged arcsin(A/s)/A."""
    inv = 1 / s if A <= 0 else math.asin(min(A / s, 1.0)) / A
    return (2 * r * inv - 2 + math.log(4 * r * r / (s * (s + 2 * r)))) / (4 * math.pi * k * r)


def legendre_moments_disk(t, N):
    n = np.arange(0, N + 1)
    return np.sin((n + 0.5) * t) / ((2 * n + 1) * math.sin(t / 2))


def legendre_P(x, N):
    P = np.empty(N + 1)
    P[0] = 1
    if N >= 1:
        P[1] = x
    for n in range(1, N):
        P[n + 1] = ((2 * n + 1) * x * P[n] - n * P[n - 1]) / (n + 1)
    return P


def gamma_series(k, r, pm, pl, x, N):
    n = np.arange(1, N + 1)
    P = legendre_P(x, N)[1:]
    return float(np.sum((2 * n + 1) / n * pm[1:N + 1] * pl[1:N + 1] * P)) / (4 * math.pi * k * r)


# ---- the network of elements -------------------------------------------
def pairs_periodic(pos, r, L, cutoff=0.0):
    """All pairs with gap h < cutoff * r_ij, minimum image in a cube of side
    L (periodic) -- brute force, for the small cells here."""
    out = []
    n = len(r)
    for i in range(n):
        dv = pos - pos[i]
        dv -= L * np.round(dv / L)
        dist = np.linalg.norm(dv, axis=1)
        for j in range(i + 1, n):
            rij = 2 * r[i] * r[j] / (r[i] + r[j])
            h = dist[j] - r[i] - r[j]
            if h < cutoff * rij:
                out.append((i, j, dist[j], dv[j] / dist[j], h))
    return out


def contact_geom(d, ri, rj):
    """plane distance from i's centre, contact radius (intersecting spheres)"""
    di = (d * d + ri * ri - rj * rj) / (2 * d)
    a2 = ri * ri - di * di
    return di, math.sqrt(max(a2, 0.0))


class Model:
    """c: the self term's constant (fitted on SC vacuum; 0 = pure
    Legendre); series: exact Legendre off-diagonal terms (else the
    closed-form point kernel with the disk-averaged 1/s)."""

    def __init__(self, ks, kf=0.0, c=0.0, series=True, gas=None):
        self.ks, self.kf, self.c, self.series, self.gas = ks, kf, c, series, gas

    def gamma(self, k, r, nodes):
        """nodes: list of (unit normal, moments or None, angular radius,
        self value).  Returns Gamma (Z x Z)."""
        Z = len(nodes)
        G = np.empty((Z, Z))
        for m in range(Z):
            G[m, m] = nodes[m][3] + self.c / (4 * math.pi * k * r)
            for l in range(m + 1, Z):
                x = float(np.dot(nodes[m][0], nodes[l][0]))
                x = max(-1.0, min(1.0, x))
                if self.series and nodes[m][1] is not None and nodes[l][1] is not None:
                    N = min(len(nodes[m][1]), len(nodes[l][1])) - 1
                    g = gamma_series(k, r, nodes[m][1], nodes[l][1], x, N)
                else:
                    s = r * math.sqrt(max(2 * (1 - x), 1e-300))
                    A = r * math.hypot(math.sin(nodes[m][2]), math.sin(nodes[l][2]))
                    g = gamma_point(k, r, s, A)
                G[m, l] = G[l, m] = g
        return G

    def nmax(self, t):
        return int(min(20000, max(200, 40 / t)))

    def disk_node(self, k, r, n, a):
        t = math.asin(min(a / r, 1.0))
        mom = legendre_moments_disk(t, self.nmax(t)) if self.series else None
        return (n, mom, t, gamma_self(k, r, a))

    def build(self, np_, r, edges, kpart=None):
        """edges: (i, j, d, n(i->j), h).  Returns the node list per particle
        [(node, normal, moments, t, self, delta)], the bonds [(A, B, g,
        xA-rel, xB-rel)] between nodes, and the node count.  Node p < np_ is
        particle p's centre."""
        ks = self.ks
        kk = kpart if kpart is not None else [ks] * np_
        per = [[] for _ in range(np_)]
        bonds = []
        nn = np_
        for (i, j, d, n, h) in edges:
            n = np.asarray(n, float)
            if h < 0:
                di, a = contact_geom(d, r[i], r[j])
                node = nn
                nn += 1
                Ni = self.disk_node(kk[i], r[i], n, a)
                Nj = self.disk_node(kk[j], r[j], -n, a)
                per[i].append((node,) + Ni + (di,))
                per[j].append((node,) + Nj + (d - di,))
            if self.gas is not None and self.kf > 0:
                nn = self.gas(self, i, j, d, n, h, r, kk, per, bonds, nn)
        return per, bonds, nn

    def solve_periodic(self, np_, r, edges, V, axis=0, kpart=None):
        import scipy.sparse as sp
        import scipy.sparse.linalg as spl
        per, bonds, nn = self.build(np_, r, edges, kpart)
        kk = kpart if kpart is not None else [self.ks] * np_
        rows, cols, vals = [], [], []
        b = np.zeros(nn)
        elem = []
        for p in range(np_):
            nodes = per[p]
            if len(nodes) < 2:
                elem.append(None)
                continue
            G = self.gamma(kk[p], r[p], [x[1:5] for x in nodes])
            C = np.linalg.inv(G)
            idx = [x[0] for x in nodes]
            u = np.array([-x[5] * x[1][axis] for x in nodes])   # -G.(x_m - x_p)
            c1 = C.sum(axis=1)
            Z = len(idx)
            M = np.empty((Z + 1, Z + 1))
            M[:Z, :Z] = C
            M[:Z, Z] = -c1
            M[Z, :Z] = -c1
            M[Z, Z] = c1.sum()
            ids = idx + [p]
            bb = -np.r_[C @ u, -(c1 @ u)]
            for a_ in range(Z + 1):
                b[ids[a_]] += bb[a_]
                for c_ in range(Z + 1):
                    rows.append(ids[a_]); cols.append(ids[c_]); vals.append(M[a_, c_])
            elem.append((idx, C, u, [x[5] * x[1] for x in nodes]))
        for (A, B, g, xa, xb) in bonds:       # 1-D bonds: T_A - T_B = -G.(xA - xB) + ...
            du = -(xa[axis] - xb[axis])
            rows += [A, B, A, B]; cols += [A, B, B, A]; vals += [g, g, -g, -g]
            b[A] -= g * du
            b[B] += g * du
        K = sp.coo_matrix((vals, (rows, cols)), shape=(nn, nn)).tocsr()
        used = np.unique(np.r_[rows])
        free = used[1:]
        phi = np.zeros(nn)
        phi[free] = spl.spsolve(K[free][:, free].tocsc(), b[free])
        flux = np.zeros(3)
        for p in range(np_):
            if elem[p] is None:
                continue
            idx, C, u, dx = elem[p]
            w = phi[idx] - phi[p] + u
            Q = C @ w
            for m in range(len(idx)):
                flux -= dx[m] * Q[m]
        for (A, B, g, xa, xb) in bonds:
            q = g * (phi[A] - phi[B] - (xa[axis] - xb[axis]))
            flux += q * (np.asarray(xb) - np.asarray(xa))
        return flux / V, phi


# ---- the FEM's lattice cells --------------------------------------------
BASIS = {
    "sc": [(0, 0, 0)],
    "bcc": [(0, 0, 0), (.5, .5, .5)],
    "fcc": [(0, 0, 0), (.5, .5, 0), (.5, 0, .5), (0, .5, .5)],
}
NN = {"sc": 1.0, "bcc": math.sqrt(3) / 2, "fcc": 1 / math.sqrt(2)}


def lattice(lat, case, value, n=2, r=1.0):
    d = 2 * r * math.sqrt(1 - value ** 2) if case == "contact" else 2 * r + value * r
    A = d / NN[lat]
    pts = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                for (u, v, w) in BASIS[lat]:
                    pts.append(((i + u) * A, (j + v) * A, (k + w) * A))
    return np.array(pts), np.full(len(pts), r), n * A


def lattice_k(model, lat, case, value, cutoff=0.5, n=3):
    pos, r, L = lattice(lat, case, value, n)
    e = pairs_periodic(pos, r, L, cutoff if model.kf > 0 else 0.0)
    f, _ = model.solve_periodic(len(r), r, e, L ** 3)
    return f[0]


# ---- gas ---------------------------------------------------------------
def band_moments(t1, t2, N):
    """Legendre moments of a uniform flux on the band t1 < theta < t2."""
    x1, x2 = math.cos(t1), math.cos(t2)
    P1, P2 = legendre_P(x1, N + 1), legendre_P(x2, N + 1)
    n = np.arange(0, N + 1)
    Pm1_1 = np.r_[1.0, P1[:-2]]          # P_{n-1}, with P_{-1} := 1 (n = 0 unused)
    Pm1_2 = np.r_[1.0, P2[:-2]]
    I = ((P1[1:] - Pm1_1) - (P2[1:] - Pm1_2)) / (2 * n + 1)
    I[0] = x1 - x2
    return I / (x1 - x2)


def gap_at(rho, d, ri, rj):
    """axial gap between the spheres along a line at distance rho from the axis"""
    if rho >= min(ri, rj):
        return math.inf
    return d - math.sqrt(ri * ri - rho * rho) - math.sqrt(rj * rj - rho * rho)


def gas_rings(nring=8, tout=math.pi / 4, lateral=0.0, mfp2=0.0):
    """Gas by straight lines between the two surfaces, in nring bands per
    side out to polar angle tout (of the smaller sphere), each band a node
    of its particle's element, the bands of the two sides joined by the
    band's gas conductance (local gap + 2 M l, lateral: a length added to
    the gap in units of the band's rho)."""
    def f(model, i, j, d, n, h, r, kk, per, bonds, nn):
        kf = model.kf
        if h < 0:
            di, a = contact_geom(d, r[i], r[j])
        else:
            di, a = r[i] + 0.5 * h, 0.0
        rmin = min(r[i], r[j])
        rho_out = rmin * math.sin(tout)
        if rho_out <= a:
            return nn
        # bands equally spaced in log(rho - a) near the neck, linear outside
        edges_rho = a + (rho_out - a) * (np.linspace(0, 1, nring + 1) ** 2)
        for b in range(nring):
            ra, rb = edges_rho[b], edges_rho[b + 1]
            # conductance of the band by Gauss quadrature in rho
            xs, ws = np.polynomial.legendre.leggauss(16)
            g = 0.0
            for x, w in zip(xs, ws):
                rho = 0.5 * (ra + rb) + 0.5 * (rb - ra) * x
                t = gap_at(rho, d, r[i], r[j])
                g += 0.5 * (rb - ra) * w * 2 * math.pi * rho * kf / (t + mfp2 + lateral * rho)
            A_, B_ = nn, nn + 1
            nn += 2
            for (p, rp, sgn) in ((i, r[i], 1.0), (j, r[j], -1.0)):
                t1, t2 = math.asin(min(ra / rp, 1)), math.asin(min(rb / rp, 1))
                N = model.nmax(max(t2 - t1, 1e-3))
                mom = band_moments(t1, t2, N)
                n_out = sgn * n
                node = A_ if p == i else B_
                # self term by the series (bands are wide)
                P = np.arange(1, N + 1)
                selfv = float(np.sum((2 * P + 1) / P * mom[1:] ** 2)) / (4 * math.pi * kk[p] * rp)
                dl = rp * mom[1]   # flux centroid along the axis: r <cos theta>
                per[p].append((node, n_out, mom, 0.5 * (t1 + t2), selfv - model.c / (4 * math.pi * kk[p] * rp), dl))
            xa = di * 0 + per[i][-1][5] * n
            xb = (d - per[j][-1][5]) * n
            bonds.append((A_, B_, g, xa, xb))
        return nn
    return f
