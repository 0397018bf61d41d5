#!/usr/bin/python3
"""FEM and network k_eff of a small random packing cut from the real
LIGGGHTS sample (tests/data/iso_N6000_s3_iso1500kPa.dump.gz), walled along x.

  random_pack.py NAME XC YC ZC WX WYZ KF [--levels N] [--first L]

The spheres whose centres lie in the box centred at (XC, YC, ZC) (in mean
radii from the sample's centre) of length WX along x and WYZ sideways (mean
radii) are kept, lengths scaled by the mean radius (k is scale-invariant).
The heat axis is x. Plates: x = X0 and x = X1 cut the end spheres; X1 lies a
skin s (0.4..0.6 mean radii, chosen so that no sphere surface is within
0.03 radii of a plate) below the highest sphere surface, X0 likewise above
the lowest. The FEM holds the plate faces at T = 1 and 0 (only the cut
faces: a sphere touching a plate is not isothermal), every other face is
insulated; the lateral box is the tight box of the spheres plus 0.05 mean
radii. The network gets the same box (gh-solve --box), its inlet and outlet
the spheres that reach the plates (--boundary touch:1e-9 from the box
faces): the same spheres the FEM plates cut.

Sphere clusters that reach no plate are dropped from both (rattlers).
Prints JSON lines (levels, result) with k_fem, k_fem_bulk (interior slope),
k_tnm and k_tnm_bulk per model.
"""
import argparse
import gzip
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import femcore as fc  # noqa: E402
import network as nw  # noqa: E402

# GH_FEM_DUMP: another packing (its first frame), e.g. examples/data/k0_N1000_sB_K0_end.dump.gz
DUMP = os.environ.get("GH_FEM_DUMP") or os.path.join(HERE, "..", "..", "tests", "data",
                                                   "iso_N6000_s3_iso1500kPa.dump.gz")


def read_dump(path):
    with gzip.open(path, "rt") as f:
        lines = f.read().split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[k + 1:] if l.strip()])
    c = {n: data[:, i] for i, n in enumerate(cols)}
    return np.c_[c["x"], c["y"], c["z"], c["radius"]]


def cut(P, centre, wx, wyz):
    rm = P[:, 3].mean()
    S = P.copy()
    S[:, :3] = (S[:, :3] - S[:, :3].mean(axis=0)) / rm
    S[:, 3] /= rm
    c = np.asarray(centre, float)
    half = np.array([wx, wyz, wyz]) / 2
    m = np.all(np.abs(S[:, :3] - c) <= half, axis=1)
    return S[m], rm


def contacts(S):
    n = len(S)
    d = np.linalg.norm(S[:, None, :3] - S[None, :, :3], axis=2)
    h = d - S[:, None, 3] - S[None, :, 3]
    np.fill_diagonal(h, np.inf)
    return h


def choose_plates(S):
    top = S[:, 0] + S[:, 3]
    bot = S[:, 0] - S[:, 3]
    best = None
    for s in np.linspace(0.4, 0.6, 41):
        X1 = top.max() - s
        X0 = bot.min() + s
        m = min(np.min(np.abs(top - X1)), np.min(np.abs(bot - X0)))
        if best is None or m > best[0]:
            best = (m, s, X0, X1)
    return best


def connected_to_plates(S, X0, X1):
    import scipy.sparse as sp
    h = contacts(S)
    n = len(S)
    adj = sp.csr_matrix(h < 0)
    ncomp, lab = sp.csgraph.connected_components(adj, directed=False)
    plate = (S[:, 0] + S[:, 3] > X1) | (S[:, 0] - S[:, 3] < X0)
    keep = np.isin(lab, np.unique(lab[plate]))
    return keep


def network_side(S, X0, X1, lo, hi, kf, ks, models, tmp):
    """k and k_bulk of every model on the same spheres, same box."""
    path = os.path.join(tmp, "rand_%d.xyzr" % os.getpid())
    with open(path, "w") as f:
        for x, y, z, r in S:
            f.write("%.17g %.17g %.17g %.17g\n" % (x, y, z, r))
    box = "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g" % (X0, X1, lo[1], hi[1], lo[2], hi[2])
    out = {}
    L = X1 - X0
    A = (hi[1] - lo[1]) * (hi[2] - lo[2])
    for name, m in models.items():
        keys = nw.model_keys(m)
        t0 = time.time()  # seconds: the whole pipeline, gh-read to gh-solve
        net = nw.tool_network(path, kf, ks, fmt="xyzr", keys=keys or ())
        rowf = path + ".rows"
        frame = nw.run([nw.GH + "/gh-solve", "-x", "--box", box, "--boundary", "touch:1e-9",
                        "--temps", "-o", rowf], net)
        dt = time.time() - t0
        rows = open(rowf).read().split("\n")
        os.unlink(rowf)
        hdr, row = rows[0].split("\t"), rows[1].split("\t")
        k_tool = float(row[hdr.index("k_eff")])
        tx = nw.tables(nw.run([nw.GH + "/gh-cat"], frame))
        parts = dict(x=nw.col(tx["particles"], "x"), r=nw.col(tx["particles"], "r"))
        role = nw.col(tx["particles"], "role_x", int)
        parts_e, e = nw.edges_of(net)
        if keys is not None:
            # the tool's value, checked against the Python network on its edges
            R = nw.model_R(parts_e, e, ks, kf, m)
            errR = float(np.max(np.abs(R / e["R"] - 1)))
            kpy, T = nw.plates_k(parts_e, e, e["R"], role, L, A)
            if abs(kpy / k_tool - 1) > 1e-10 or errR > 1e-10:
                raise RuntimeError("%s: python network disagrees with gh-solve: %g %g (R %g)"
                                   % (name, kpy, k_tool, errR))
            k, src = k_tool, "gh-solve" + "".join(" " + kv for kv in keys)
        else:
            # no scene key (pchi_log): the Python network on the paper's edges
            t0 = time.time()
            R = nw.model_R(parts_e, e, ks, kf, m)
            k, T = nw.plates_k(parts_e, e, R, role, L, A)
            dt = time.time() - t0
            src = "network.py"
        good = np.isfinite(T)
        slope, nb = nw.bulk_slope(parts["x"], np.nan_to_num(T), X0, X1, good)
        Q = k * A / L  # dT = 1
        out[name] = dict(k=k, k_bulk=(Q / A) / abs(slope), s=dt, src=src,
                         n_inlet=int(np.sum(role == 1)), n_outlet=int(np.sum(role == -1)),
                         n_bulk=nb)
    os.unlink(path)
    return out


def sample(xc, yc, zc, wx, wyz, kf, full=False):
    """The spheres (scaled to mean radius 1), the plates and the box."""
    P = read_dump(DUMP)
    S, rm = cut(P, (xc, yc, zc), wx, wyz)
    margin, skin, X0, X1 = choose_plates(S)
    keep = connected_to_plates(S, X0, X1) if kf == 0 else np.ones(len(S), bool)
    S = S[keep]
    lo = np.array([X0, (S[:, 1] - S[:, 3]).min() - 0.05, (S[:, 2] - S[:, 3]).min() - 0.05])
    hi = np.array([X1, (S[:, 1] + S[:, 3]).max() + 0.05, (S[:, 2] + S[:, 3]).max() + 0.05])
    if full:
        return S, X0, X1, lo, hi, (keep, skin, margin, rm)
    return S, X0, X1, lo, hi


def level_params(l, gas):
    """As lattice.py, coarser (70-120 necks): the neck-edge size halves per
    level, the rest shrinks by 2^(1/3)."""
    return dict(hmax=0.5 / 2 ** (l / 3),
                sizer_kw=dict(hn_rel=0.2 / 2 ** l, grad=0.4,
                              cw=0.8 / 2 ** (l / 3)))


def mirrored(S, X0, X1):
    """The spheres and the mirror images of the plate spheres across their
    plate: the sizer then grades toward the edge of every plate face (a
    neck with the image) and across the gas gap to a plate."""
    out = [tuple(s) for s in S]
    for x, y, z, r in S:
        if x + r > X1 - 0.5 * r:
            out.append((2 * X1 - x, y, z, r))
        if x - r < X0 + 0.5 * r:
            out.append((2 * X0 - x, y, z, r))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("name")
    ap.add_argument("xc", type=float)
    ap.add_argument("yc", type=float)
    ap.add_argument("zc", type=float)
    ap.add_argument("wx", type=float)
    ap.add_argument("wyz", type=float)
    ap.add_argument("kf", type=float)
    ap.add_argument("--ks", type=float, default=3.0)
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--first", type=int, default=-1)
    ap.add_argument("--network-only", action="store_true")
    ap.add_argument("--models", default="")
    a = ap.parse_args()
    gas = a.kf > 0
    S, X0, X1, lo, hi, info = sample(a.xc, a.yc, a.zc, a.wx, a.wyz, a.kf, full=True)
    keep, skin, margin, rm = info
    h = contacts(S)
    ncont = int(np.sum(h < 0) / 2)
    rij = 2 * S[:, None, 3] * S[None, :, 3] / (S[:, None, 3] + S[None, :, 3])
    nnear = int(np.sum((h >= 0) & (h < 0.5 * rij)) / 2)
    head = dict(kind="sample", name=a.name, n=len(S), dropped=int(np.sum(~keep)),
                contacts=ncont, near=nnear, skin=skin, plate_margin=margin,
                L=X1 - X0, A=(hi[1] - lo[1]) * (hi[2] - lo[2]), rmean_m=rm,
                min_overlap=float(-h[h < 0].max()) if ncont else None)
    print(json.dumps(head), flush=True)
    models = dict(nw.MODELS)
    if a.models:
        models.update(json.loads(a.models))
    femtmp = os.environ.get("FEMTMP") or os.path.join(os.environ.get("TMPDIR", "/tmp"), "granheat-fem")
    os.makedirs(femtmp, exist_ok=True)
    net = network_side(S, X0, X1, lo, hi, a.kf, a.ks, models, femtmp)
    print(json.dumps(dict(kind="network", name=a.name, models=net)), flush=True)
    if a.network_only:
        return
    spheres = [tuple(s) for s in S]
    rows = []
    t0 = time.time()
    # levels done already (the mesh is deterministic: same parameters, same mesh)
    done = {}
    jl = os.path.join(femtmp, "random.jsonl")
    if os.path.exists(jl):
        for line in open(jl):
            if line.startswith("{"):
                d = json.loads(line)
                if d.get("kind") == "level" and d.get("name") == a.name:
                    done[d["level"]] = d
    for l in range(a.first, a.first + a.levels):
        par = level_params(l, gas)
        tl = time.time()
        if l in done and done[l]["h"] == par["sizer_kw"]["hn_rel"]:
            rows.append(done[l])
            continue
        info = fc.keff(spheres, lo, hi, a.ks, a.kf, gas, par["hmax"], degree=2,
                       algos=(10,), sizer_kw=par["sizer_kw"],
                       means_of=list(range(len(S))), size_spheres=mirrored(S, X0, X1))
        means = info.pop("means")
        Tm = np.array([m[0] for m in means])
        slope, nb = nw.bulk_slope(S[:, 0], Tm, X0, X1, np.ones(len(S), bool))
        L = X1 - X0
        A = (hi[1] - lo[1]) * (hi[2] - lo[2])
        info["k_bulk"] = (info["Q"] / A) / abs(slope)
        info.update(level=l, h=par["sizer_kw"]["hn_rel"], wall_s=time.time() - tl)
        rows.append(info)
        print(json.dumps(dict(kind="level", name=a.name, **info)), flush=True)
    kext, err, p = fc.richardson([(r["h"], r["k"]) for r in rows])
    kb, errb, pb = fc.richardson([(r["h"], r["k_bulk"]) for r in rows])
    print(json.dumps(dict(kind="result", id=a.name, name=a.name, kf=a.kf, ks=a.ks, k_fem=kext,
                          k_fem_err=err, p=p, k_fem_bulk=kb, k_fem_bulk_err=errb,
                          k_levels=[r["k"] for r in rows],
                          kb_levels=[r["k_bulk"] for r in rows],
                          elements=[r["elements"] for r in rows],
                          algos=[r["algo"] for r in rows],
                          fem_s=sum(r.get("wall_s", r["mesh_s"] + r["solve_s"]) for r in rows))),
          flush=True)


if __name__ == "__main__":
    main()
