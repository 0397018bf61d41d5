#!/usr/bin/python3
"""The network side of bench/fem: the toolkit's own k_tnm (gh-read |
gh-neighbors | gh-resist | gh-solve, from $GH_BIN, default the work tree's
build/) for every model with scene keys, checked on every run against a
small Python network solver on the tool's own edges (every edge's R and
k to 1e-10), and that solver alone for a variant without a scene key.

Models (R_ij = R_p(i) + R_m + R_p(j), gh-physics(7), THE RESISTANCE OF ONE EDGE; model_keys):
  paper     chi = 0.5 everywhere (the toolkit's default)
  chi0.71   chi = 0.71 everywhere (scene key chi=0.71)
  rp0       R_p = 0 (scene key particle.model=none)
  pchi      R_p(n) = r_n / (pi k_s (chi_p r_ij)^2) with its own chi_p, R_m as the
            paper's (chi = 0.5 in the near-contact formula): scene key
            particle.chi; chi_p fitted on the SC vacuum contact cells only
            (make_tsv.py), tested on every other case.
  pchi_log  pchi with the gas term dlambda_g of a contact blended linearly
            in ln(beta) (no scene key; a proposed contact.blend=log).
"""
import math
import os
import subprocess
import sys
import time

import numpy as np

GH = os.environ.get("GH_BIN", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))
SCENE_OFF = ["--set", "effects=-radiation,-rarefaction"]


def scene_args(kf, ks=3.0, chi=None, keys=()):
    a = ["--set", "solid.k=%.17g" % ks]
    if kf == 0:
        a += ["--set", "gas=vacuum"]
    else:
        a += ["--set", "gas=custom", "--set", "gas.k=%.17g" % kf]
    if chi is not None:
        a += ["--set", "chi=%.17g" % chi]
    for kv in keys:
        a += ["--set", kv]
    return a + SCENE_OFF


def model_keys(m):
    """The scene keys that give model m in the toolkit (gh-physics(7)), or
    None when the toolkit has no key for it (pchi_log: a proposed
    contact.blend=log)."""
    if m.get("blend", "linear") != "linear":
        return None
    keys = []
    if m.get("chi", 0.5) != 0.5:
        keys.append("chi=%.17g" % m["chi"])
    cp = m.get("chi_p")
    if cp is not None and math.isinf(cp):
        keys.append("particle.model=none")
    elif cp is not None:
        keys.append("particle.chi=%.17g" % cp)
    return keys


def lattice_dump(lat, A, n, path, r=1.0):
    from lattice import BASIS
    pts = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                for (u, v, w) in BASIS[lat]:
                    pts.append(((i + u) * A, (j + v) * A, (k + w) * A))
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(pts))
        f.write("ITEM: BOX BOUNDS pp pp pp\n")
        for _ in range(3):
            f.write("0 %.17g\n" % (n * A))
        f.write("ITEM: ATOMS id type x y z radius\n")
        for m, p in enumerate(pts):
            f.write("%d 1 %.17g %.17g %.17g %.17g\n" % (m + 1, *p, r))
    return len(pts)


def run(cmd, stdin=None):
    p = subprocess.run(cmd, input=stdin, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, check=False)
    if p.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(cmd), p.stderr.decode()))
    return p.stdout


def tables(text):
    """Parse gh-cat's text: {table name: (header, rows as lists of str)}."""
    out = {}
    cur = None
    lines = text.decode().split("\n")
    i = 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("# table "):
            name = ln[8:].strip()
            hdr = lines[i + 2].split("\t")
            rows = []
            i += 3
            while i < len(lines) and lines[i] and not lines[i].startswith("#"):
                rows.append(lines[i].split("\t"))
                i += 1
            out[name] = (hdr, rows)
            continue
        i += 1
    return out


def col(tab, name, typ=float):
    hdr, rows = tab
    k = hdr.index(name)
    return np.array([typ(r[k]) for r in rows])


def tool_network(src, kf, ks=3.0, chi=None, fmt=None, keys=()):
    """gh-read SRC | gh-neighbors | gh-resist: the network frame (bytes)."""
    rd = [GH + "/gh-read"] + (["-f", fmt] if fmt else []) + [src]
    a = run(rd)
    b = run([GH + "/gh-neighbors"] + scene_args(kf, ks, chi, keys), a)
    c = run([GH + "/gh-resist"] + scene_args(kf, ks, chi, keys), b)
    return c


def tool_tensor(net):
    t0 = time.time()
    out = run([GH + "/gh-solve", "--tensor"], net).decode().split("\n")
    dt = time.time() - t0
    hdr = out[0].split("\t")
    row = out[1].split("\t")
    return float(row[hdr.index("k_xx")]), dt


def edges_of(net):
    tx = tables(run([GH + "/gh-cat"], net))
    P, E = tx["particles"], tx["edges"]
    parts = dict(x=col(P, "x"), y=col(P, "y"), z=col(P, "z"), r=col(P, "r"))
    e = {k: col(E, k) for k in ("d", "h", "rc", "nx", "ny", "nz", "R")}
    e["i"] = col(E, "i", int)
    e["j"] = col(E, "j", int)
    return parts, e


# ---- gh-physics(7), THE RESISTANCE OF ONE EDGE, in Python (the model variants) ---------------
def g_contact(kf, ks, rc, rij, blend="linear"):
    """blend linear: the paper's asymptotes joined linearly in beta on
    [1, 100] (the toolkit); blend log: dlambda_g joined linearly in ln beta
    instead (it is -2 ln beta at large beta; the linear join overstates the
    gas conductance of a neck at beta ~ 10 several times)."""
    alpha = ks / kf
    beta = alpha * rc / rij
    B = 100.0
    if beta < 1:
        lc, dl = 0.22 * beta ** 2, -0.05 * beta ** 2
    elif beta >= B:
        lc, dl = 2 * beta / math.pi, -2 * math.log(beta)
    else:
        f = (beta - 1) / (B - 1)
        lc = 0.22 + f * (2 * B / math.pi - 0.22)
        if blend == "log":
            f = math.log(beta) / math.log(B)
        dl = -0.05 + f * (-2 * math.log(B) + 0.05)
    return math.pi * kf * rij * (lc + dl + 2 * math.log(alpha))


def g_near(kf, ks, h, chi, rij):
    alpha = ks / kf
    a2 = alpha * alpha
    kappa = a2 * h / rij
    if kappa >= 1:
        return math.pi * kf * rij * math.log1p(chi * chi * rij / h)
    return math.pi * kf * rij * ((1 - kappa) * math.log(a2) + kappa * math.log1p(chi * chi * a2))


def edge_R(ri, rj, h, rc, ks, kf, chi=0.5, chi_p=None, blend="linear"):
    rij = 2 * ri * rj / (ri + rj)
    cp = chi if chi_p is None else chi_p
    Rp = lambda rn: rn / (math.pi * ks * (cp * rij) ** 2)  # noqa: E731
    if h < 0:
        g = g_contact(kf, ks, rc, rij, blend) if kf > 0 else 2 * ks * rc
    else:
        g = g_near(kf, ks, h, chi, rij) if kf > 0 else 0.0
    Rm = 1 / g if g > 0 else math.inf
    return Rp(ri) + Rm + Rp(rj)


MODELS = {
    "paper": dict(chi=0.5),
    "chi0.71": dict(chi=0.71),
}


def model_R(parts, e, ks, kf, model):
    r = parts["r"]
    out = np.empty(len(e["d"]))
    for m in range(len(out)):
        out[m] = edge_R(r[e["i"][m]], r[e["j"][m]], e["h"][m], e["rc"][m],
                        ks, kf, **model)
    return out


def periodic_kxx(parts, e, R, V):
    """K_xx of a periodic cell (gh-physics(7), THE THERMAL NETWORK MODEL: periodic cells), G = e_x."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spl
    n = len(parts["r"])
    i, j = e["i"], e["j"]
    g = 1 / R
    lx = e["d"] * e["nx"]
    Lap = sp.coo_matrix((np.r_[g, g, -g, -g], (np.r_[i, j, i, j], np.r_[i, j, j, i])),
                        shape=(n, n)).tocsr()
    b = np.zeros(n)
    # Kirchhoff at i: sum_j (G.l_ij + phi_i - phi_j) g_ij = 0 (heat leaving i)
    np.add.at(b, i, -g * lx)
    np.add.at(b, j, g * lx)
    # pin node 0 of each component (lattices: one component)
    free = np.arange(1, n)
    phi = np.zeros(n)
    phi[free] = spl.spsolve(Lap[free][:, free].tocsc(), b[free])
    q = (lx + phi[i] - phi[j]) * g
    return float(np.sum(q * lx) / V)


def plates_k(parts, e, R, role, L, A, axis="x"):
    """k between the tool's inlet (role 1) and outlet (role -1) particles,
    with particle temperatures; Tin = 1, Tout = 0."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spl
    n = len(parts["r"])
    i, j = e["i"], e["j"]
    g = 1 / R
    Lap = sp.coo_matrix((np.r_[g, g, -g, -g], (np.r_[i, j, i, j], np.r_[i, j, j, i])),
                        shape=(n, n)).tocsr()
    T = np.full(n, np.nan)
    inl = role == 1
    outl = role == -1
    T[inl], T[outl] = 1.0, 0.0
    fixed = inl | outl
    # particles connected to a plate
    ncomp, lab = sp.csgraph.connected_components(Lap != 0, directed=False)
    good = np.isin(lab, np.unique(lab[fixed]))
    free = np.nonzero(good & ~fixed)[0]
    fx = np.nonzero(fixed)[0]
    rhs = -Lap[free][:, fx] @ T[fx]
    T[free] = spl.spsolve(Lap[free][:, free].tocsc(), rhs)
    Q = float((Lap[np.nonzero(inl)[0]] @ np.nan_to_num(T)).sum())
    return Q * L / A, T


def bulk_slope(xc, T, lo, hi, keep):
    """Least-squares slope of T against the centre coordinate over the
    particles whose centres lie in the middle half of the box."""
    c = 0.5 * (lo + hi)
    Lb = hi - lo
    m = keep & (np.abs(xc - c) <= Lb / 4)
    p = np.polyfit(xc[m], T[m], 1)
    return float(p[0]), int(m.sum())


def lattice_tnm(lat, case, value, ks, kf, models, tmpdir="/tmp", n=3,
                check=True, tool=True):
    """k_xx of the infinite lattice by the periodic tensor of the tool
    (every model with scene keys, model_keys) and by the Python solver
    (the others, and the check of the tool's: every edge's R and k_xx to
    1e-10). Returns {model: (k, seconds, source)}; with tool=False (the
    chi_p fit) every model by the Python solver."""
    from lattice import cell
    _, _, A, d = cell(lat, case, value)
    path = os.path.join(tmpdir, "lat_%s_%s_%g_%d.dump" % (lat, case, value, os.getpid()))
    lattice_dump(lat, A, n, path)
    V = (n * A) ** 3
    res = {}
    net = tool_network(path, kf, ks)
    parts, e = edges_of(net)
    worst = [0.0, 0.0]
    for name, m in models.items():
        keys = model_keys(m) if tool else None
        if keys is not None:
            # seconds: the whole pipeline, gh-read to gh-solve --tensor
            t0 = time.time()
            netm = tool_network(path, kf, ks, keys=keys)
            kt, _ = tool_tensor(netm)
            dt = time.time() - t0
            res[name] = (kt, dt, "gh-solve" + "".join(" " + k for k in keys))
            if check:
                _, em = edges_of(netm)
                Rm = model_R(parts, em, ks, kf, m)
                errR = float(np.max(np.abs(Rm / em["R"] - 1)))
                kp = periodic_kxx(parts, em, Rm, V)
                if errR > 1e-10 or abs(kp / kt - 1) > 1e-10:
                    raise RuntimeError("%s: python network disagrees with the tool: R %.3g, k %.3g"
                                       % (name, errR, abs(kp / kt - 1)))
                worst = [max(worst[0], errR), max(worst[1], abs(kp / kt - 1))]
            continue
        t0 = time.time()
        Rm = model_R(parts, e, ks, kf, m)
        res[name] = (periodic_kxx(parts, e, Rm, V), time.time() - t0, "network.py")
    if check:
        res["check"] = tuple(worst)
    os.unlink(path)
    return res


if __name__ == "__main__":
    # self-check: python network against the tool, and the SC hand value
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    for lat, case, v, kf in (("sc", "contact", 0.1, 0.0), ("sc", "contact", 0.1, 0.025),
                             ("bcc", "contact", 0.2, 0.0), ("fcc", "contact", 0.1, 0.0),
                             ("sc", "gap", 0.01, 0.025)):
        r = lattice_tnm(lat, case, v, 3.0, kf, dict(MODELS, rp0=dict(chi=0.5, chi_p=math.inf),
                                                    pchi=dict(chi=0.5, chi_p=1.83)))
        print(lat, case, v, kf, "paper", r["paper"][0], "chi0.71", r["chi0.71"][0],
              "python-vs-tool R %.2g k %.2g" % r["check"])
    # SC vacuum by hand: R = 2 R_p + 1/(2 k_s r_c), k = 1/(R a)
    rc, ks = 0.1, 3.0
    a = 2 * math.sqrt(1 - rc * rc)
    R = 2 * 1 / (math.pi * ks * 0.25) + 1 / (2 * ks * rc)
    print("sc vacuum 0.1 by hand", 1 / (R * a))
