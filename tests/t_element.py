"""network=element (lib/element.c, gh-physics(7)): the particle-element
model against the stored FEM values (bench/results/fem.tsv), the
Batchelor-O'Brien small-contact limit, and a walled chain by hand from the
Legendre series summed here term by term; in air against the FEM's SC
cells."""
import math

from common import ok, close, run, tsv, finish

KS = 3.0
SCENE = ("--set solid.k=3 --set gas=vacuum --set effects=-radiation,-rarefaction "
         "--set network=element")
BASIS = {"sc": [(0, 0, 0)], "bcc": [(0, 0, 0), (.5, .5, .5)],
         "fcc": [(0, 0, 0), (.5, .5, 0), (.5, 0, .5), (0, .5, .5)]}
NN = {"sc": 1.0, "bcc": math.sqrt(3) / 2, "fcc": 1 / math.sqrt(2)}


def dump(lat, a, n=3, periodic=True, r=1.0, gap=None):
    """n^3 conventional cells of a lattice of fused spheres (contact radius
    a r), or of spheres a gap h = gap r apart, a LIGGGHTS dump's text"""
    d = 2 * r * math.sqrt(1 - a * a) if gap is None else (2 + gap) * r
    A = d / NN[lat]
    pts = [((i + u) * A, (j + v) * A, (k + w) * A) for i in range(n) for j in range(n)
           for k in range(n) for (u, v, w) in BASIS[lat]]
    s = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(pts)
    s += "ITEM: BOX BOUNDS %s\n" % ("pp pp pp" if periodic else "ff ff ff")
    for _ in range(3):
        s += "0 %.17g\n" % (n * A) if periodic else "%.17g %.17g\n" % (-r, (n - 1) * A + r)
    s += "ITEM: ATOMS id type x y z radius\n"
    for m, p in enumerate(pts):
        s += "%d 1 %.17g %.17g %.17g %.17g\n" % (m + 1, p[0], p[1], p[2], r)
    return s, d


def tensor(lat, a, scene=SCENE, gap=None):
    text, _ = dump(lat, a, gap=gap)
    rows, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve --tensor"
                  % (scene, scene), text)
    return rows[0]


# the FEM (bench/results/fem.tsv: k_fem, k_fem_err), k_s 3, r 1, vacuum
FEM = [("sc", 0.1, 0.28173145625634644, 0.0002949717094517107),
       ("sc", 0.3, 0.8675840602445406, 0.0014612739625860516),
       ("bcc", 0.2, 0.9183561716807398, 0.0017956915564754095),
       ("fcc", 0.1, 0.726724664356845, 0.0017250846829590383)]
for lat, a, kfem, err in FEM:
    r = tensor(lat, a)
    k = r["k_xx"]
    ok("%s r_c/r %g: k_element within the FEM's uncertainty + 1 %%" % (lat, a),
       abs(k / kfem - 1) <= err / kfem + 0.01, "k %.6g, FEM %.6g +- %.2g (ratio %.4f)"
       % (k, kfem, err, k / kfem))
    close("%s r_c/r %g: cubic, k_yy = k_xx" % (lat, a), r["k_yy"], k, 1e-9)
    close("%s r_c/r %g: cubic, k_zz = k_xx" % (lat, a), r["k_zz"], k, 1e-9)
    ok("%s r_c/r %g: cubic, k_xy = 0" % (lat, a), abs(r["k_xy"]) < 1e-9 * k, r["k_xy"])

# the paper's network on the same cell is the paper's (0.709 of the FEM)
r = tensor("sc", 0.1, SCENE.replace("network=element", "network=paper"))
close("sc r_c/r 0.1, network=paper: the paper's 0.19977", r["k_xx"], 0.199770, 1e-5)

# Batchelor-O'Brien: k / (k_s a / r) -> 1, sqrt 3, 2 sqrt 2 as a / r -> 0
for lat, lim in (("sc", 1.0), ("bcc", math.sqrt(3)), ("fcc", 2 * math.sqrt(2))):
    vals = [tensor(lat, a)["k_xx"] / (KS * a) for a in (0.05, 0.01, 1e-3, 1e-4)]
    close("%s: k / (k_s a/r) at a/r 1e-4 -> %.6g" % (lat, lim), vals[-1], lim, 1e-3)
    ok("%s: k / (k_s a/r) rises toward the limit as a/r falls" % lat,
       all(x < y for x, y in zip(vals, vals[1:])) and vals[-1] < lim, vals)


# a walled chain by hand: Gamma from the Legendre series summed here
def g_self(k, r, a, N=400000):
    t = math.asin(a / r)
    s = sum(math.sin((n + 0.5) * t) ** 2 / (n * (2 * n + 1)) for n in range(N, 0, -1))
    s += 1 / (4 * N)
    return s / (4 * math.pi * k * r * math.sin(t / 2) ** 2) - 0.5 / (4 * math.pi * k * r)


def g_anti(k, r, a1, a2):   # antipodal disks: P_n(-1) = (-1)^n, the point kernel widened
    A = math.hypot(a1, a2)
    return (2 * r * math.asin(A / (2 * r)) / A - 2 - math.log(2)) / (4 * math.pi * k * r)


n, a = 4, 0.1
text, d = dump("sc", a, n, periodic=False)
rows, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve -x" % (SCENE, SCENE),
              text)
Gs = g_self(KS, 1.0, a)
R_end = Gs                                  # centre held, one disk
R_in = 2 * Gs - 2 * g_anti(KS, 1.0, a, a)   # two antipodal disks
Rchain = 2 * R_end + (n - 2) * R_in
L = (n - 1) * d + 2
close("walled SC chain 4^3: k = n^2 L / (A R_chain), R by the series", rows[0]["k_eff"],
      n * n / Rchain * L / (L * L), 1e-6)
close("walled SC chain: q_in = q_out", rows[0]["q_in"], rows[0]["q_out"], 1e-9)

# 10^3 spheres: auto solves the element system by CG (GH_ELEMENT_CG_FROM,
# the free centres condensed out), its stop on the inlet's heat: k as the
# series gives it to CG's tolerance (1e-8), the solver named
n10 = 10
text10, _ = dump("sc", a, n10, periodic=False)
rows, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve -x" % (SCENE, SCENE),
              text10)
L10 = (n10 - 1) * d + 2
close("walled SC chain 10^3 by auto's CG: k = n^2 L / (A R_chain)", rows[0]["k_eff"],
      n10 * n10 / (2 * R_end + (n10 - 2) * R_in) * L10 / (L10 * L10), 1e-7)
ok("walled SC chain 10^3: auto chose CG for the element model", rows[0]["solver"] == "cg",
   rows[0]["solver"])

# the plates cut the end spheres (--box): a cut disk held at the plate's T
depth = 0.8
ap = math.sqrt(1 - depth * depth)
x0, x1 = -depth, (n - 1) * d + depth
box = "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g" % (x0, x1, -1, (n - 1) * d + 1, -1, (n - 1) * d + 1)
rows, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-solve -x --box %s "
              "--boundary touch:1e-9" % (SCENE, SCENE, box), text)
R_cut = g_self(KS, 1.0, ap) + Gs - 2 * g_anti(KS, 1.0, ap, a)
Rchain = 2 * R_cut + (n - 2) * R_in
Lc, Ac = x1 - x0, ((n - 1) * d + 2) ** 2
close("cut plates: k = n^2 L / (A R_chain), the cut disks as contacts", rows[0]["k_eff"],
      n * n / Rchain * Lc / Ac, 1e-6)

# one sphere (r 1) cut by the hot plate 0.8 from its centre, the cold plate
# a gap of 0.2 r below it, in air: at k_s = 1e5 the sphere is isothermal
# at the hot plate's T and all the heat crosses the plate's gas to the cold
# plate, by straight lines to its equator, G = 2 pi k_f (D ln(D / (D - r))
# - r) + pi sp k_f r (D = 1.2 r, sp = SPREAD (beta + 1) / 2, the spreading
# to a plate as to a sphere of infinite radius), k = G L / A
SPREAD = 0.3793
kf1, ks1, D1 = 0.025, 1e5, 1.2
sp1 = SPREAD * 0.5 * ((ks1 - kf1) / (ks1 + 2 * kf1) + 1)
G1 = 2 * math.pi * kf1 * (D1 * math.log(D1 / (D1 - 1)) - 1) + math.pi * sp1 * kf1
AIR1 = SCENE.replace("gas=vacuum", "gas=custom --set gas.k=0.025").replace(
    "solid.k=3", "solid.k=1e5")
rows, _ = tsv("gh-read -f xyzr - | gh-neighbors %s | gh-resist %s | gh-solve -x --box "
              "-1.2,0.8,-1.5,1.5,-1.5,1.5 --boundary touch:1e-9" % (AIR1, AIR1), "0 0 0 1\n")
close("one sphere on a plate in air: k = G L / A, G the plate's gas by hand",
      rows[0]["k_eff"], G1 * 2.0 / 9.0, 1e-4)
# (to 1e-6: the element's conductances span 4e6, the factor's rounding)
close("one sphere on a plate in air: the heat in is the heat out", rows[0]["q_out"],
      rows[0]["q_in"], 1e-6)

# in air (k_s/k_f 120): the gas by bands and straight lines with its one
# fitted constant (GH_ELEMENT_SPREAD, fitted on the SC cells in air): the
# FEM's SC training cells (bench/results/fem.tsv) within 1 %, and cells it
# was not fitted to (BCC across a gap, SC at k_s/k_f 1000) within 5 %
AIR = SCENE.replace("gas=vacuum", "gas=custom --set gas.k=0.025")
for lat, a, h, scene, kfem, tol, what in (
        ("sc", 0.05, None, AIR, 0.2946334177635659, 0.01, "fit"),
        ("sc", 0.1, None, AIR, 0.39625488983194224, 0.01, "fit"),
        ("sc", 0, 0.01, AIR, 0.1683133496834701, 0.01, "fit"),
        ("sc", 0, 0.1, AIR, 0.09854592726890886, 0.01, "fit"),
        ("bcc", 0, 0.01, AIR, 0.25837127187574294, 0.05, "test"),
        ("sc", 0, 0.01, SCENE.replace("gas=vacuum", "gas=custom --set gas.k=0.003"),
         0.022578865723948866, 0.05, "test")):
    k = tensor(lat, a, scene, gap=h)["k_xx"]
    ok("%s %s in %s (%s cell): k_element within %g %% of the FEM" % (
       lat, "r_c/r %g" % a if h is None else "h/r %g" % h,
       "air" if "0.025" in scene else "k_s/k_f 1000", what, 100 * tol),
       abs(k / kfem - 1) < tol, "k %.6g, FEM %.6g (ratio %.4f)" % (k, kfem, k / kfem))
# contacts scaled below the spheres' intersection circle (young.real: the
# DEM's soft spheres overlap more than the real ones): the gas sees the
# real spheres, which meet on the contact's rim, so the cell conducts as
# the cell of fused spheres built at the scaled contact radius a' (its
# k d the same conductance per bond, d' its period); it used to stop with
# a matrix that is not positive definite (negative gaps inside the circle)
GLASS = " --set young.sim=1e9 --set young.real=6.3e10"
for lat in ("sc", "bcc", "fcc"):
    text, d = dump(lat, 0.1)
    rows, _ = tsv("gh-read -f dump - | gh-neighbors %s | gh-resist %s | gh-cat -t edges"
                  % (AIR + GLASS, AIR + GLASS), text)
    a2 = rows[0]["rc_eff"]
    close("%s r_c/r 0.1, young.real 63 young.sim: r_c_eff = r_c 63^(-1/3)" % lat, a2,
          0.1 * (1e9 / 6.3e10) ** (1 / 3), 1e-9)
    _, d2 = dump(lat, a2)
    kg = tensor(lat, 0.1, AIR + GLASS)["k_xx"]
    k2 = tensor(lat, a2, AIR)["k_xx"]
    close("%s in air, contacts scaled by young.real: k d = k' d' of the cell fused at "
          "r_c_eff (the gas between the real spheres)" % lat, kg * d, k2 * d2, 3e-3)
# radiation is not in the model: refused, not computed
_, err = run("gh-read -f dump - | gh-neighbors --set network=element --set temperature=1500 | "
             "gh-resist --set network=element --set temperature=1500 | gh-solve -x", text,
             check=False)
ok("network=element with radiation: refused with a message",
   "network=element" in err and "radiation" in err, err)
finish()
