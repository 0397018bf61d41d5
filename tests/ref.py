"""Independent reference implementations for the tests: gh-physics(7) written
again in Python (contact radius in exact rational arithmetic), a brute-force
O(N^2) neighbour search, and a brute-force directed resistance (Dijkstra
from every inlet).  None of it calls the C code."""
import heapq
import math
import sys
from decimal import Decimal, getcontext
from fractions import Fraction

getcontext().prec = 60
PI = math.pi
DEBUG = False


def rij(ri, rj):
    return 2 * ri * rj / (ri + rj)


def rc_exact(d, ri, rj):
    """r_c = sqrt(ri^2 - a^2), a = (d^2 + ri^2 - rj^2) / (2d), exactly"""
    d, ri, rj = Fraction(d), Fraction(ri), Fraction(rj)
    a = (d * d + ri * ri - rj * rj) / (2 * d)
    q = ri * ri - a * a
    if q <= 0:
        return 0.0
    return float((Decimal(q.numerator) / Decimal(q.denominator)).sqrt())


def resistance(ri, rj, d, h, ks=3.0, kf=0.025, chi=0.5, rc_scale=1.0, vacuum=False):
    """(R_pi, R_m, R_pj) of gh-physics(7), the resistance of one edge"""
    r = rij(ri, rj)
    rpi = ri / (PI * ks * (chi * r) ** 2)
    rpj = rj / (PI * ks * (chi * r) ** 2)
    if h < 0:
        rc = rc_exact(d, ri, rj) * rc_scale
        if vacuum:
            return rpi, 1 / (2 * ks * rc), rpj
        alpha = ks / kf
        beta = alpha * rc / r
        B = 100.0
        if beta < 1:
            lc, dl = 0.22 * beta ** 2, -0.05 * beta ** 2
        elif beta >= B:
            lc, dl = 2 * beta / PI, -2 * math.log(beta)
        else:
            t = (beta - 1) / (B - 1)
            lc = 0.22 + t * (2 * B / PI - 0.22)
            dl = -0.05 + t * (-2 * math.log(B) + 0.05)
        rm = 1 / (PI * kf * r * (lc + dl + math.log(alpha ** 2)))
    else:
        alpha = ks / kf
        kappa = alpha ** 2 * h / r
        if kappa >= 1:
            rm = 1 / (PI * kf * r * math.log(1 + chi ** 2 * r / h))
        else:
            rm = 1 / (PI * kf * r * ((1 - kappa) * math.log(alpha ** 2)
                                     + kappa * math.log(1 + chi ** 2 * alpha ** 2)))
    return rpi, rm, rpj


def brute_neighbors(xyz, r, cutoff, box=None, periodic=(0, 0, 0)):
    """every pair with h < cutoff * r_ij -> {(i, j): d}"""
    out = {}
    n = len(xyz)
    for i in range(n):
        for j in range(i + 1, n):
            dx = [xyz[j][a] - xyz[i][a] for a in range(3)]
            for a in range(3):
                if periodic[a]:
                    L = box[2 * a + 1] - box[2 * a]
                    dx[a] -= L * round(dx[a] / L)
            d = math.sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2])
            h = d - r[i] - r[j]
            if h < 0 or h < cutoff * rij(r[i], r[j]):
                if d > abs(r[i] - r[j]) and d != 0:   # nested: no edge
                    out[(i, j)] = d
    return out


def roles(xyz, r, axis, skin=0.5):
    x = [p[axis] for p in xyz]
    lo = min(x[i] - r[i] for i in range(len(x)))
    hi = max(x[i] + r[i] for i in range(len(x)))
    s = skin * sum(r) / len(r)
    role = []
    for i in range(len(x)):
        inl = x[i] + r[i] >= hi - s
        out = x[i] - r[i] <= lo + s
        if inl and out:
            inl = hi - x[i] <= x[i] - lo
            out = not inl
        role.append(1 if inl else -1 if out else 0)
    return role


def directed(xyz, r, E, axis, mode):
    """E: list of (i, j, R, n_axis).  Dijkstra from every inlet."""
    n = len(xyz)
    x = [p[axis] for p in xyz]
    role = roles(xyz, r, axis)
    out = [[] for _ in range(n)]
    inn = [[] for _ in range(n)]
    g = [0.0] * n
    for i, j, R, na in E:
        if x[i] == x[j]:
            continue
        a, b = (i, j) if x[i] > x[j] else (j, i)
        out[a].append(b)
        inn[b].append(a)
        g[b] += 1 / (R * abs(na))
    rho = [1 / v if v > 0 else math.inf for v in g]

    def dijkstra(src, forward, target):
        cost = {src: 0.0}
        pred = {src: -1}
        done = set()
        hq = [(0.0, src)]
        while hq:
            c, v = heapq.heappop(hq)
            if v in done:
                continue
            done.add(v)
            if v != src and target(v):
                path = []
                u = v
                while u != -1:
                    path.append(u)
                    u = pred[u]
                return v, c, (path[::-1] if forward else path)
            nb = out[v] if forward else inn[v]
            for w in nb:
                nc = c + (rho[w] if forward else rho[v])
                if nc < cost.get(w, math.inf):
                    cost[w] = nc
                    pred[w] = v
                    heapq.heappush(hq, (nc, w))
        return -1, math.inf, []

    inlets = [i for i in range(n) if role[i] > 0]
    outlets = [i for i in range(n) if role[i] < 0]
    best = {}
    for u in inlets:
        end, c, path = dijkstra(u, True, lambda v: role[v] < 0)
        best[u] = (c, end, path)
    if mode == "all":
        res = [best[u][0] for u in inlets if best[u][1] >= 0]
        return 1 / sum(1 / c for c in res) if res else math.inf, len(res)
    order = sorted((u for u in inlets if best[u][1] >= 0), key=lambda u: (best[u][0], u))
    claimed, paths, paired = set(), [], set()
    maxp = min(len(inlets), len(outlets))
    for u in order:
        if len(paths) >= maxp:
            break
        c, end, path = best[u]
        if end in claimed:
            end, c, path = dijkstra(u, True, lambda v: role[v] < 0 and v not in claimed)
            if end < 0:
                continue
        claimed.add(end)
        paired.add(u)
        paths.append([c, path])
    if DEBUG:
        print("ref 170", paths[170][1], paths[170][0])
        print("ref 298", paths[298][1], paths[298][0])
    owner = {}
    for k in range(len(paths) - 1, -1, -1):
        for v in paths[k][1]:
            owner[v] = k
    for i in range(n):
        left = (role[i] > 0 and i not in paired) or (role[i] < 0 and i not in claimed)
        if not left or i in owner or not paths:
            continue
        v, c, _ = dijkstra(i, role[i] > 0, lambda v: v in owner)
        if v >= 0:
            if DEBUG: print("join", i, owner[v], c, v, _)
            paths[owner[v]][0] += c
    if not paths:
        return math.inf, 0
    return 1 / sum(1 / p[0] for p in paths), len(paths)


def lattice(kind, m, a):
    """points of an m x m x m block of SC, BCC or FCC cells, lattice constant a"""
    basis = {"sc": [(0, 0, 0)], "bcc": [(0, 0, 0), (.5, .5, .5)],
             "fcc": [(0, 0, 0), (.5, .5, 0), (.5, 0, .5), (0, .5, .5)]}[kind]
    pts = set()
    for i in range(m + 1):
        for j in range(m + 1):
            for k in range(m + 1):
                for b in basis:
                    p = (i + b[0], j + b[1], k + b[2])
                    if max(p) <= m:
                        pts.add(p)
    return [tuple(c * a for c in p) for p in sorted(pts)]


def nn_distance(kind, a):
    return {"sc": a, "bcc": a * math.sqrt(3) / 2, "fcc": a / math.sqrt(2)}[kind]


if __name__ == "__main__":
    print(resistance(*map(float, sys.argv[1:5])))
