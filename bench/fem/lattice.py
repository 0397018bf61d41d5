#!/usr/bin/python3
"""FEM k_eff of an infinite simple cubic, BCC or FCC lattice of equal spheres
(radius 1) along x, on one octant [0, A/2]^3 of the conventional cube of
side A. The planes x = 0 and x = A/2 are mirror planes of the lattice normal
to the gradient, hence isothermal; the planes y, z = 0, A/2 are mirror planes
along it, hence adiabatic: the octant with fixed T on its x faces and
insulated sides is exactly the infinite lattice. The diagonal plane y = z
is a mirror plane of the three lattices along x too (the swap of y and z),
hence adiabatic: --wedge solves the half z <= y of the octant, 1/16 of the
cube, the same k on about half the elements (checked against the octant
on stored cases: README.md).

  lattice.py sc|bcc|fcc contact|gap VALUE KS KF [--levels N] [--check]
             [--degree 2|3] [--algo 1,10] [--wedge] [--id ID]

VALUE is r_c/r (contact: centre distance 2 r sqrt(1 - (r_c/r)^2)) or h/r
(gap: 2 r + h). KF = 0 is vacuum (no gas domain). Prints one JSON line per
mesh level and a final JSON line with the Richardson extrapolation.
"""
import argparse
import itertools
import json
import math
import sys
import time

sys.path.insert(0, __file__.rsplit("/", 1)[0])
import femcore as fc  # noqa: E402

BASIS = {
    "sc": [(0, 0, 0)],
    "bcc": [(0, 0, 0), (.5, .5, .5)],
    "fcc": [(0, 0, 0), (.5, .5, 0), (.5, 0, .5), (0, .5, .5)],
}
# nearest-neighbour distance in units of the cube side A
NN = {"sc": 1.0, "bcc": math.sqrt(3) / 2, "fcc": 1 / math.sqrt(2)}


def cell(lat, case, value, r=1.0):
    if case == "contact":
        d = 2 * r * math.sqrt(1 - value ** 2)
    else:
        d = 2 * r + value * r
    A = d / NN[lat]
    b = A / 2
    pts = []
    for i, j, k in itertools.product(range(-2, 3), repeat=3):
        for (u, v, w) in BASIS[lat]:
            pts.append(((i + u) * A, (j + v) * A, (k + w) * A))
    tol = 1e-9 * A
    inside = [p for p in pts if all(-tol <= c <= b + tol for c in p)]

    def dist_box(p):
        return math.sqrt(sum(max(0.0, -c, c - b) ** 2 for c in p))
    near = [p for p in pts if dist_box(p) < 3 * r]
    geo = [(x, y, z, r) for (x, y, z) in inside]
    size = [(x, y, z, r) for (x, y, z) in near]
    return geo, size, A, d


def level_params(case, gas, l):
    """Mesh parameters of refinement level l (0 coarsest). The neck-edge
    size halves per level (its error is linear in it: the gradient is
    r^-1/2 there); the gap resolution cw shrinks by 2^(1/3) per level."""
    hn_rel = 0.04 / 2 ** l
    cw = (0.6 if case == "contact" else 0.9) / 2 ** (l / 3)
    hmax = 0.25 / 2 ** (l / 3)
    return dict(hmax=hmax, sizer_kw=dict(hn_rel=hn_rel, grad=0.25, cw=cw))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lattice", choices=["sc", "bcc", "fcc"])
    ap.add_argument("case", choices=["contact", "gap"])
    ap.add_argument("value", type=float)
    ap.add_argument("ks", type=float)
    ap.add_argument("kf", type=float)
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--first", type=int, default=None,
                    help="coarsest level (default -1 for contacts, 0 for gaps)")
    ap.add_argument("--check", action="store_true",
                    help="also P3 on the middle level's mesh")
    ap.add_argument("--degree", type=int, default=2)
    ap.add_argument("--algo", default="1,10",
                    help="gmsh 3D meshers to try in order (1 Delaunay, 10 HXT)")
    ap.add_argument("--wedge", action="store_true",
                    help="the half z <= y of the octant (a mirror plane: exact)")
    ap.add_argument("--id", default=None,
                    help="the result's id (default: the five positional arguments)")
    a = ap.parse_args()
    algos = tuple(int(x) for x in a.algo.split(","))
    gas = a.kf > 0
    geo, size, A, d = cell(a.lattice, a.case, a.value)
    b = A / 2
    rows = []
    t0 = time.time()
    if a.first is None:
        a.first = -1 if a.case == "contact" else 0
    for l in range(a.first, a.first + a.levels):
        par = level_params(a.case, gas, l)
        info = fc.keff(geo, [0, 0, 0], [b, b, b], a.ks, a.kf, gas,
                       par["hmax"], degree=a.degree, algos=algos,
                       sizer_kw=par["sizer_kw"], size_spheres=size,
                       wedge=a.wedge)
        info.update(level=l, h=par["sizer_kw"]["hn_rel"])
        rows.append(info)
        print(json.dumps(dict(kind="level", **info)), flush=True)
    kext, err, p = fc.richardson([(r["h"], r["k"]) for r in rows])
    out = dict(kind="result", id=a.id or " ".join(sys.argv[1:6]), degree=a.degree,
               lattice=a.lattice, case=a.case, value=a.value,
               ks=a.ks, kf=a.kf, k_fem=kext, k_fem_err=err, p=p,
               k_levels=[r["k"] for r in rows],
               elements=[r["elements"] for r in rows],
               algos=[r["algo"] for r in rows],
               fem_s=time.time() - t0, A=A, d=d, wedge=a.wedge)
    if a.check:
        # P3 on the middle level's mesh (the finest one needs > 8 GB with gas)
        l = a.first + a.levels - 2
        par = level_params(a.case, gas, l)
        t1 = time.time()
        other = 10 if rows[-1]["algo"] == 1 else 1
        try:
            info = fc.keff(geo, [0, 0, 0], [b, b, b], a.ks, a.kf, gas,
                           par["hmax"], degree=3,
                           algos=(rows[-2]["algo"],) if isinstance(rows[-2]["algo"], int) else (1, 10),
                           sizer_kw=par["sizer_kw"], size_spheres=size,
                           wedge=a.wedge)
            out["check_p3_k"] = info["k"]
            out["check_level"] = l
            out["check_elements"] = info["elements"]
        except fc.MeshRefused as e:
            out["check_p3_k"] = None
            out["check_p3_err"] = str(e)
        out["check_s"] = time.time() - t1
    print(json.dumps(dict(out)), flush=True)


if __name__ == "__main__":
    main()
