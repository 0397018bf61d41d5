"""Several materials (issue 15 part 4, gh-physics(7)): solid.k.TYPE.  A
simple cubic lattice whose x layers alternate between two types has three
bond resistances, computed here by hand from the formulas (R_p with each
particle's k, R_m with the pair's harmonic mean), and known k_eff:
along x every bond joins the two types, k_x = n^2 a / (R_12 s^2); along y
each x layer conducts alone, k_y = n (n/2) (1/R_11 + 1/R_22) a / s^2 (n
even, L between the end planes' centres, s the tight box's side)."""
import math
import os

from common import ok, close, run, frames, tsv, TMP, finish

n, a = 4, 1e-3
r = 0.5005 * a                      # overlap 0.1 %: contacts with a circle
k1, k2, kf, chi = 1.0, 20.0, 0.025, 0.5


def dump(path, types):
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n%d\n" % n ** 3)
        f.write("ITEM: BOX BOUNDS ff ff ff\n" + ("-0.001 0.005\n" * 3))
        f.write("ITEM: ATOMS id type x y z radius\n")
        q = 0
        for ix in range(n):
            for iy in range(n):
                for iz in range(n):
                    q += 1
                    f.write("%d %d %.17g %.17g %.17g %.17g\n" % (q, types(ix, iy, iz), ix * a, iy * a, iz * a, r))


# ---- the formulas by hand (gh-physics(7) sections on one edge and on
# several materials), independent of the tools
def R_p(k):
    return r / (math.pi * k * (chi * r) ** 2)


rc = math.sqrt(r * r - (a / 2) ** 2)   # intersection circle of two equal spheres at d = a


def R_m(kij, gas=True):
    if not gas:
        return 1 / (2 * kij * rc)
    alpha = kij / kf
    beta = alpha * rc / r               # r_ij = r for equal spheres
    B = 100.0
    if beta < 1:
        lc, dl = 0.22 * beta ** 2, -0.05 * beta ** 2
    elif beta >= B:
        lc, dl = 2 * beta / math.pi, -2 * math.log(beta)
    else:
        t = (beta - 1) / (B - 1)
        lc = 0.22 + t * (2 * B / math.pi - 0.22)
        dl = -0.05 + t * (-2 * math.log(B) + 0.05)
    return 1 / (math.pi * kf * r * (lc + dl + math.log(alpha ** 2)))


def hmean(x, y):
    return 2 * x * y / (x + y)


def R(ka, kb, gas=True):
    return R_p(ka) + R_m(hmean(ka, kb), gas) + R_p(kb)


R11, R12, R22 = R(k1, k1), R(k1, k2), R(k2, k2)
side = (n - 1) * a + 2 * r

path = os.path.join(TMP, "binary.dump")
dump(path, lambda ix, iy, iz: 1 + ix % 2)
scene = "--set solid.k.1=%r --set solid.k.2=%r" % (k1, k2)
fr = frames("gh-read %s | gh-neighbors | gh-resist %s" % (path, scene))[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
ok("binary lattice: the 3 n^2 (n-1) nearest-neighbour contacts only",
   len(e["i"]) == 3 * n * n * (n - 1) and set(e["kind"]) == {1}, (len(e["i"]), set(e["kind"])))
want = {(1, 1): R11, (1, 2): R12, (2, 1): R12, (2, 2): R22}
worst = max(abs(Rk - want[(p["type"][i], p["type"][j])]) / want[(p["type"][i], p["type"][j])]
            for i, j, Rk in zip(e["i"], e["j"], e["R"]))
ok("every bond's R = R_p(k_i) + R_m(2 k_i k_j/(k_i + k_j)) + R_p(k_j) by hand, to 1e-13 (worst %.2g)" % worst,
   worst < 1e-13, worst)
worst = max(abs(x - R_p(k1 if p["type"][i] == 1 else k2)) / x for i, x in zip(e["i"], e["R_pi"]))
ok("R_pi takes particle i's own k (worst %.2g)" % worst, worst < 1e-14, worst)
ok("the scene carries solid.k.1 and solid.k.2",
   fr["meta"]["scene"].endswith(" solid.k.1=1 solid.k.2=20"), fr["meta"]["scene"])

rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist %s | gh-solve -a --length centres" % (path, scene))
k = {row["axis"]: row["k_eff"] for row in rows}
close("binary lattice: k_x = n^2 a / (R_12 s^2) (every x bond 1-2)", k["x"], n * n * a / (R12 * side ** 2), 1e-10)
ky = n * (n / 2) * (1 / R11 + 1 / R22) * a / side ** 2
close("binary lattice: k_y = n (n/2) (1/R_11 + 1/R_22) a / s^2 (layers in parallel)", k["y"], ky, 1e-10)
close("binary lattice: k_z = k_y", k["z"], ky, 1e-10)

# vacuum: the junction is the two half-space constrictions in series,
# 1/(4 k_1 r_c) + 1/(4 k_2 r_c) = 1/(2 k_12 r_c)
fr = frames("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist %s" % (path, scene))[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
q = next(q for q in range(len(e["i"])) if p["type"][e["i"][q]] != p["type"][e["j"][q]])
close("vacuum 1-2 contact: R_m = 1/(4 k_1 r_c) + 1/(4 k_2 r_c)", e["R_m"][q], 1 / (4 * k1 * rc) + 1 / (4 * k2 * rc), 1e-13)
rows, _ = tsv("gh-read %s | gh-neighbors --set gas=vacuum | gh-resist %s | gh-solve -x --length centres"
              % (path, scene))
close("vacuum binary lattice: k_x = n^2 a / (R_12 s^2)", rows[0]["k_eff"],
      n * n * a / (R(k1, k2, gas=False) * side ** 2), 1e-10)

# a checkerboard: every bond joins the two types, k = n^2 a / (R_12 s^2) on every axis
path2 = os.path.join(TMP, "checker.dump")
dump(path2, lambda ix, iy, iz: 1 + (ix + iy + iz) % 2)
rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist %s | gh-solve -a --length centres" % (path2, scene))
for row in rows:
    close("checkerboard: k_%s = n^2 a / (R_12 s^2)" % row["axis"], row["k_eff"], n * n * a / (R12 * side ** 2), 1e-10)

# ---- one material: bit for bit the scene without types
def Rcol(cmd):
    return frames(cmd)[0]["tables"]["edges"]["R"]


base = Rcol("gh-read %s | gh-neighbors | gh-resist" % path)
ok("solid.k.1 = solid.k.2 = solid.k: R bit for bit the one-material R",
   Rcol("gh-read %s | gh-neighbors | gh-resist --set solid.k.1=3 --set solid.k.2=3" % path) == base)
ok("a type no particle has changes nothing",
   Rcol("gh-read %s | gh-neighbors | gh-resist --set solid.k.7=50" % path) == base)
ok("solid.k.1 = 20 and solid.k.2 = 20: bit for bit solid.k = 20",
   Rcol("gh-read %s | gh-neighbors | gh-resist --set solid.k.1=20 --set solid.k.2=20" % path)
   == Rcol("gh-read %s | gh-neighbors | gh-resist --set solid.k=20" % path))
# no type column: every particle is of type 1
xyzr = os.path.join(TMP, "binary.xyzr")
with open(xyzr, "w") as f:
    for ix in range(n):
        for iy in range(n):
            for iz in range(n):
                f.write("%.17g %.17g %.17g %.17g\n" % (ix * a, iy * a, iz * a, r))
noty = Rcol("gh-read -f xyzr %s | gh-neighbors | gh-resist" % xyzr)
ok("no type column: solid.k.2 does not apply", Rcol("gh-read -f xyzr %s | gh-neighbors | gh-resist "
   "--set solid.k.2=20" % xyzr) == noty)
ok("no type column: the particles are of type 1 (solid.k.1 = 20 is solid.k = 20)",
   Rcol("gh-read -f xyzr %s | gh-neighbors | gh-resist --set solid.k.1=20" % xyzr)
   == Rcol("gh-read -f xyzr %s | gh-neighbors | gh-resist --set solid.k=20" % xyzr))

# a type that is not an integer (a tsv column of doubles) is refused where
# it is read, naming its line, as every reader does (lib/particles.c)
text = "# frame 0\n# timestep = 1\n# table particles\nx\ty\tz\tr\ttype\n0\t0\t0\t1\t1\n1.9\t0\t0\t1\t1.5\n"
out, err = run("gh-read -f tsv | gh-neighbors | gh-resist > /dev/null", text, check=False)
ok("a non-integer type is refused naming its line",
   err.strip() == "gh-read: <stdin>:6: type 1.5 is not a 32-bit integer", err)
finish()
