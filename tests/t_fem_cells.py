"""The pipeline (gh-read | gh-neighbors | gh-resist | gh-solve --tensor,
network=element) on the SC, BCC and FCC cells of the FEM cases run after
the element model was built (bench/model/fem_new.jsonl, bench/fem/
lattice.py: P2, three mesh levels, Richardson; k_fem_err the mesh-
convergence uncertainty), against the stored FEM values: k_element within
the FEM's uncertainty plus the issue's 5 % (plus 1 % in vacuum, where the
model is within 0.5 % of every cell), and the paper's network on the same
cell below 0.96 of the FEM (0.43 to 0.95 of it on every lattice cell: the
element model's cells are not the paper's). The FEM values are typed here
as the FEM gave them and checked against fem.tsv's rows (the table says
what the test asserts)."""
import csv
import math
import os

from common import ok, tsv, finish

BASIS = {"sc": [(0, 0, 0)], "bcc": [(0, 0, 0), (.5, .5, .5)],
         "fcc": [(0, 0, 0), (.5, .5, 0), (.5, 0, .5), (0, .5, .5)]}
NN = {"sc": 1.0, "bcc": math.sqrt(3) / 2, "fcc": 1 / math.sqrt(2)}
KS = 3.0

# lattice, case, r_c/r or h/r, k_f, k_fem, k_fem_err (W/(m K), r = 1, k_s 3)
FEM = [
    ("fcc", "contact", 0.3, 0.0, 1.8895324917312546, 0.00221317275022781),
    ("fcc", "contact", 0.05, 0.0, 0.3867528286469443, 0.0011410369983493734),
    ("bcc", "contact", 0.05, 0.0, 0.24484497600908886, 0.0006311708041973826),
    ("bcc", "contact", 0.1, 0.025, 0.6341640162275551, 0.00036803453204725667),
    ("bcc", "gap", 0.1, 0.025, 0.14008461105622377, 6.152029838894096e-05),
    ("fcc", "gap", 0.1, 0.025, 0.16837730741108367, 0.00013749644411562012),
    ("fcc", "contact", 0.1, 0.025, 0.9034680268671699, 0.0006123119960459167),
    ("bcc", "gap", 0.001, 0.025, 0.33513315327376597, 0.00021973948879139282),
    ("bcc", "contact", 0.1, 0.003, 0.49505942364262795, 0.0008589338962732007),
    ("bcc", "contact", 0.1, 0.3, 1.4675711644325757, 0.00013569175595451455),
]


def dump(lat, case, value, n=3, r=1.0):
    """n^3 conventional cells, periodic: fused spheres (contact radius
    value r) or spheres a gap value r apart, as a LIGGGHTS dump"""
    d = 2 * r * math.sqrt(1 - value * value) if case == "contact" else (2 + value) * r
    A = d / NN[lat]
    pts = [((i + u) * A, (j + v) * A, (k + w) * A) for i in range(n) for j in range(n)
           for k in range(n) for (u, v, w) in BASIS[lat]]
    s = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(pts)
    s += "ITEM: BOX BOUNDS pp pp pp\n" + ("0 %.17g\n" % (n * A)) * 3
    s += "ITEM: ATOMS id type x y z radius\n"
    for m, p in enumerate(pts):
        s += "%d 1 %.17g %.17g %.17g %.17g\n" % (m + 1, p[0], p[1], p[2], r)
    return s


def scene(kf, network):
    gas = "gas=vacuum" if kf == 0 else "gas=custom --set gas.k=%.17g" % kf
    return ("--set solid.k=3 --set %s --set effects=-radiation,-rarefaction "
            "--set network=%s" % (gas, network))


here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "..", "bench", "results", "fem.tsv")) as f:
    table = list(csv.DictReader(f, delimiter="\t"))

for lat, case, value, kf, kfem, err in FEM:
    what = "%s %s %s %g in %s" % (lat, case, "r_c/r" if case == "contact" else "h/r", value,
                                  "vacuum" if kf == 0 else "k_s/k_f %g" % (KS / kf))
    rows = [r for r in table if r["lattice"] == lat and r["case"] == case
            and float(r["value"]) == value and float(r["k_f"]) == kf and r["model"] == "element"]
    ok("%s: fem.tsv has its element row with this FEM value" % what,
       len(rows) == 1 and float(rows[0]["k_fem"]) == kfem and float(rows[0]["k_fem_err"]) == err,
       [(r["k_fem"], r["k_fem_err"]) for r in rows], "one row, k_fem %r +- %r" % (kfem, err))
    text = dump(lat, case, value)
    S = scene(kf, "element")
    t, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve --tensor" % (S, S), text)
    k = t[0]["k_xx"]
    tol = err / kfem + (0.01 if kf == 0 else 0.05)
    ok("%s: k_element within the FEM's uncertainty + %d %%" % (what, 1 if kf == 0 else 5),
       abs(k / kfem - 1) <= tol, "k %.6g, FEM %.6g +- %.2g (ratio %.4f, tolerance %.4f)"
       % (k, kfem, err, k / kfem, tol))
    ok("%s: cubic, k_yy = k_zz = k_xx" % what,
       abs(t[0]["k_yy"] - k) <= 1e-9 * k and abs(t[0]["k_zz"] - k) <= 1e-9 * k,
       (k, t[0]["k_yy"], t[0]["k_zz"]))
    if rows:
        ok("%s: k_element as fem.tsv has it (to 1e-6)" % what,
           abs(k / float(rows[0]["k_tnm"]) - 1) <= 1e-6, (k, rows[0]["k_tnm"]))
    S = scene(kf, "paper")
    t, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve --tensor" % (S, S), text)
    ok("%s: the paper's network below 0.96 of the FEM" % what, t[0]["k_xx"] / kfem < 0.96,
       "ratio %.4f" % (t[0]["k_xx"] / kfem))
finish()
