"""The silent traps of issue 28, each a one-line warning naming the fix:
per-type scene keys that match no particle type; plates whose layers differ
by more than a factor 3; a sample covering less than 90 % of the
cross-section k_eff is divided by (a cylinder), and --area for it."""
import math
import os

from common import ok, run, tsv, tsv_frame, TMP, finish

d = os.path.join(TMP, "traps")
os.makedirs(d, exist_ok=True)
R0, STEP = 0.5e-3, 0.99e-3          # SC lattice, overlapping contacts


def lattice(path, keep, n=10, types=None):
    """xyzr of the SC lattice sites (i, j, k) < n with keep(i, j, k)"""
    rows = []
    with open(path, "w") as fp:
        for k in range(n):
            for j in range(n):
                for i in range(n):
                    if keep(i, j, k):
                        rows.append((i, j, k))
                        fp.write("%.17g %.17g %.17g %.17g\n" % (i * STEP, j * STEP, k * STEP, R0))
    return rows


# ---- per-type keys (solid.k.TYPE, solid.rho.TYPE, solid.cp.TYPE)
lattice(os.path.join(d, "cube.xyzr"), lambda i, j, k: True, n=4)
run("gh-read -f xyzr %s/cube.xyzr | gh-neighbors > %s/cube.gh" % (d, d))
for key in ("solid.k.3", "solid.k.0"):
    _, err = run("gh-resist --set %s=5 < %s/cube.gh > /dev/null" % (key, d))
    ok("%s on a file of type 1: one warning naming the types present" % key,
       err.count("\n") == 1 and "scene key %s matches no particle type (types present: 1)" % key in err,
       err)
_, err = run("gh-resist --set solid.k.1=5 < %s/cube.gh > /dev/null" % d)
ok("solid.k.1 on type 1: no warning", err == "", err)
# two types, solid.k.3
two = os.path.join(d, "two.tsv")
pts = {"id": [1, 2, 3], "type": [1, 2, 1], "x": [0.0, STEP, 2 * STEP], "y": [0.0] * 3,
       "z": [0.0] * 3, "r": [R0] * 3}
with open(two, "w") as fp:
    fp.write(tsv_frame([("particles", [(c, "i64" if c == "id" else "i32" if c == "type" else "f64",
                                         pts[c]) for c in ("id", "type", "x", "y", "z", "r")])]))
_, err = run("gh-read -f tsv %s | gh-neighbors | gh-resist --set solid.k.3=5 > /dev/null" % two)
ok("solid.k.3 on a 2-type file: the warning lists types 1 2",
   err.count("\n") == 1 and "(types present: 1 2)" in err and "solid.k.TYPE" in err, err)
# no type column: every particle is type 1
notype = os.path.join(d, "notype.tsv")
with open(notype, "w") as fp:
    fp.write(tsv_frame([("particles", [(c, "f64", pts[c]) for c in ("x", "y", "z", "r")])]))
_, err = run("gh-read -f tsv %s | gh-neighbors | gh-resist --set solid.k.2=5 > /dev/null" % notype)
ok("solid.k.2 without a type column: the warning says so and names solid.k",
   err.count("\n") == 1 and "no type column" in err and "use solid.k for all" in err, err)
# gh-transient: solid.rho.TYPE / solid.cp.TYPE (solid.k.TYPE is gh-resist's)
_, err = run("gh-resist < %s/cube.gh | gh-transient --set solid.cp.7=900 --hold 'x<0.0001:300' "
             "--times 1 -o /dev/null > /dev/null" % d)
ok("gh-transient: solid.cp.7 matches no type: one warning",
   "scene key solid.cp.7 matches no particle type (types present: 1)" in err, err)
ok("... besides the override note, nothing else", len(err.strip().split("\n")) == 2, err)

# ---- plates more than a factor 3 apart: a cube with a sparse top layer
n = 6
sites = lattice(os.path.join(d, "heap.xyzr"), lambda i, j, k: k < n - 1 or (i < 2 and j < 2), n=n)
ntop = sum(1 for s in sites if s[2] == n - 1)
nbot = sum(1 for s in sites if s[2] == 0)
run("gh-read -f xyzr %s/heap.xyzr | gh-neighbors | gh-resist > %s/heap.gh" % (d, d))
rows, err = tsv("gh-solve -z < %s/heap.gh" % d)
ok("the top layer holds %d particles, the bottom %d (rows agree)" % (ntop, nbot),
   int(rows[0]["n_inlet"]) == ntop and int(rows[0]["n_outlet"]) == nbot, rows[0])
ok("gh-solve: one warning with both counts and the fix",
   err.count("factor 3") == 1 and "%d inlet and %d outlet particles, more than a factor 3 apart" % (ntop, nbot)
   in err and "--box" in err, err)
_, err = run("gh-directed -z < %s/heap.gh > /dev/null" % d)
ok("gh-directed: the same warning", "more than a factor 3 apart" in err and err.count("\n") == 1, err)
rows, err = tsv("gh-solve -x < %s/heap.gh" % d)
ok("along x the plates are balanced: no plates warning", "factor 3" not in err, err)

# ---- a cylinder in its square box: 79 % of the cross-section
n, Rc = 20, 9.5                       # sites within a radius of 9.5 spacings of the axis
cx = (n - 1) / 2.0
sites = lattice(os.path.join(d, "cyl.xyzr"),
                lambda i, j, k: (i - cx) ** 2 + (j - cx) ** 2 <= Rc ** 2, n=n)
run("gh-read -f xyzr %s/cyl.xyzr | gh-neighbors | gh-resist > %s/cyl.gh" % (d, d))
rows, err = tsv("gh-solve -z < %s/cyl.gh" % d)
A_box = float(rows[0]["area"])
ncol = sum(1 for s in sites if s[2] == 0)
ext = [(max(s[a] for s in sites) - min(s[a] for s in sites)) * STEP + 2 * R0 for a in (0, 1)]
ok("the box's cross-section is the columns' extent, %.4g m2" % (ext[0] * ext[1]),
   abs(A_box - ext[0] * ext[1]) < 1e-12 * A_box, A_box)
m = [ln for ln in err.split("\n") if "cover" in ln]
cover = float(m[0].split("cover ")[1].split(" %")[0]) / 100 if m else 1
# the projected squares tile the columns' squares of side STEP (plus a
# fringe of 2 r - STEP), over the box
want = ncol * STEP ** 2 / A_box
ok("the cover warning: %.1f %% (the columns' squares: %.1f %%), --area named" % (100 * cover, 100 * want),
   len(m) == 1 and abs(cover - want) < 0.01 and "--area A" in err, err)
ok("... the only warning (the plates are balanced)", err.count("\n") == 1, err)
# k with --area: the columns in parallel, each a chain of n-1 edges in series
E = tsv("gh-cat -t edges < %s/cyl.gh" % d)[0]
Rz = [float(e["R"]) for e in E if abs(float(e["nz"])) > 0.5]
Redge = sum(Rz) / len(Rz)
L = float(rows[0]["length"])
A_true = ncol * STEP ** 2             # the columns' own squares of side STEP
k_true = ncol / ((n - 1) * Redge) * L / A_true
rows2, err2 = tsv("gh-solve -z --area %.17g < %s/cyl.gh" % (A_true, d))
k2 = float(rows2[0]["k_eff"])
ok("--area A: k_eff = columns / ((n-1) R) L / A: %.6g against %.6g" % (k2, k_true),
   abs(k2 - k_true) < 1e-9 * k_true, (k2, k_true))
ok("--area A: the row's area is A, k_eff scaled by A_box / A exactly",
   float(rows2[0]["area"]) == A_true and
   abs(k2 - float(rows[0]["k_eff"]) * A_box / A_true) < 1e-12 * k2, rows2[0])
ok("--area A: no cover warning", "cover" not in err2, err2)
_, err = run("gh-solve -a --area 1e-4 < %s/cyl.gh" % d, check=False)
ok("--area with several axes: usage error", "--area goes with one axis" in err, err)
_, err = run("gh-solve -z --area -1 < %s/cyl.gh" % d, check=False)
ok("--area -1: usage error", "--area: a cross-section" in err, err)
# a box-filling lattice covers all: no warning
_, err = run("gh-read -f xyzr %s/cube.xyzr | gh-neighbors | gh-resist | gh-solve -a > /dev/null" % d)
ok("a cube of spheres: no warning on any axis", err == "", err)

# ---- a VTK file of a periodic run read without --periodic
import random  # noqa: E402
random.seed(3)
a_, n_ = 1e-3, 6
L_ = n_ * a_
with open(os.path.join(d, "per.xyzr"), "w") as fp:
    for k in range(n_):
        for j in range(n_):
            for i in range(n_):
                fp.write("%.17g %.17g %.17g %.17g\n" % tuple(
                    [(q + 0.5 + random.uniform(-0.25, 0.25)) * a_ for q in (i, j, k)] + [0.45 * a_]))
run("gh-read -f xyzr %s/per.xyzr | gh-vtk -o %s/per > /dev/null" % (d, d))
vtr = ('<?xml version="1.0"?>\n<VTKFile type="RectilinearGrid" version="0.1" byte_order="LittleEndian">\n'
       '<RectilinearGrid WholeExtent="0 1 0 1 0 1"><Piece Extent="0 1 0 1 0 1"><Coordinates>\n' +
       "".join('<DataArray type="Float64" format="ascii">0 %.17g</DataArray>\n' % L_ for _ in range(3)) +
       '</Coordinates></Piece></RectilinearGrid></VTKFile>\n')
with open(os.path.join(d, "per_boundingBox_0000.vtr"), "w") as fp:
    fp.write(vtr)
_, err = run("gh-read %s/per_0000.vtp | gh-cat | grep '^# domain'" % d)
ok("the VTK file's domain comes from its boundingBox companion", "domain" in _.decode(), _)
ok("spheres across both faces of x, y, z without --periodic: one warning naming --periodic xyz",
   err.count("\n") == 1 and "cross both faces of the domain along xyz" in err and "--periodic xyz" in err, err)
_, err = run("gh-read --periodic xyz %s/per_0000.vtp > /dev/null" % d)
ok("with --periodic xyz: no warning", err == "", err)
_, err = run("gh-read --periodic none %s/per_0000.vtp > /dev/null" % d)
ok("with --periodic none (walled on purpose): no warning", err == "", err)
# the same spheres pulled inside the domain: no warning
with open(os.path.join(d, "per.xyzr")) as fp:
    pts = [list(map(float, ln.split())) for ln in fp]
with open(os.path.join(d, "in.xyzr"), "w") as fp:
    for p in pts:
        fp.write("%.17g %.17g %.17g %.17g\n" % tuple(
            [min(max(c, p[3]), L_ - p[3]) for c in p[:3]] + [p[3]]))
run("gh-read -f xyzr %s/in.xyzr | gh-vtk -o %s/in > /dev/null" % (d, d))
with open(os.path.join(d, "in_boundingBox_0000.vtr"), "w") as fp:
    fp.write(vtr)
_, err = run("gh-read %s/in_0000.vtp > /dev/null" % d)
ok("spheres inside the domain: no warning", err == "", err)

# ---- x beside xu (issue 28: "column 'x' given twice"): x used, xu carried, a note
hdr = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 10\n"
with open(os.path.join(d, "xxu.dump"), "w") as fp:
    fp.write(hdr + "ITEM: ATOMS id type x y z xu yu zu radius\n1 1 1 1 1 11 1 1 0.6\n2 1 2 1 1 2 1 1 0.6\n")
rows, err = tsv("gh-read %s/xxu.dump | gh-cat -t particles" % d)
ok("x beside xu: x used (1, 2), xu carried (11, 2)",
   [float(r_["x"]) for r_ in rows] == [1, 2] and [float(r_["xu"]) for r_ in rows] == [11, 2], rows)
ok("x beside xu: one note naming both", err.count("\n") == 1 and "both x and xu: using x" in err, err)
with open(os.path.join(d, "xsxu.dump"), "w") as fp:
    fp.write(hdr + "ITEM: ATOMS id type xs ys zs xu yu zu radius\n1 1 0.1 0.1 0.1 11 1 1 0.6\n"
             "2 1 0.2 0.1 0.1 2 1 1 0.6\n")
rows, err = tsv("gh-read %s/xsxu.dump | gh-cat -t particles" % d)
ok("xs beside xu: xu used (unwrapped), xs carried, a note",
   [float(r_["x"]) for r_ in rows] == [11, 2] and "both xu and xs: using xu" in err, (rows, err))
with open(os.path.join(d, "xu.dump"), "w") as fp:
    fp.write(hdr + "ITEM: ATOMS id type xu yu zu radius\n1 1 11 1 1 0.6\n2 1 2 1 1 0.6\n")
out, err = run("gh-read %s/xu.dump | gh-cat | grep coordinates" % d)
ok("xu alone: unwrapped, no note", err == "" and "unwrapped" in out.decode(), (out, err))
finish()
