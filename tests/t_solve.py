"""gh-solve: exact lattice answers, invariances and the hard cases."""
import math
import re
import random

from common import ok, close, run, frames, tsv, tsv_frame, REAL, finish
import ghtsv
import ref

COLS = ("frame timestep axis k_eff q_in q_out n_inlet n_outlet n_removed length area "
        "solver residual seconds iterations status").split()


def lattice_frame(kind, m, a, R=2.5, extra=(), extra_edges=()):
    pts = ref.lattice(kind, m, a)
    dnn = ref.nn_distance(kind, a)
    pairs = [(i, j) for i in range(len(pts)) for j in range(i + 1, len(pts))
             if abs(math.dist(pts[i], pts[j]) - dnn) < 1e-9 * a]
    pts = pts + list(extra)
    pairs = pairs + list(extra_edges)
    r = [dnn / 2] * len(pts)
    return pts, pairs, r, tsv_frame([ghtsv.particles(pts, r), ghtsv.edges(pairs, pts, [R] * len(pairs))],
                                    {"timestep": "7"})


def solve(text, args="-a"):
    rows, err = tsv("gh-read -f tsv | gh-solve " + args, text)
    return rows, err


# header and columns, in order
rows, _ = solve(lattice_frame("sc", 4, 1.0)[3], "-x")
ok("-x: one row, axis x, status ok", len(rows) == 1 and rows[0]["axis"] == "x" and rows[0]["status"] == "ok",
   [(r["axis"], r["status"]) for r in rows], want="[('x', 'ok')]")
out, _ = run("gh-read -f tsv | gh-solve -x", lattice_frame("sc", 4, 1.0)[3])
ok("columns in the order of the interface",
   out.decode().split("\n")[0].split("\t")[:len(COLS)] == COLS, out.decode().split("\n")[0])

# simple cubic: k = 1 / (R a) with L between end planes; n/(n-1) x with the box
for n in (3, 6):
    text = lattice_frame("sc", n - 1, 1e-3)[3]
    rows, _ = solve(text, "-a --length centres")
    for row in rows:
        close("SC %d^3: k_%s = 1/(R a) (L centres)" % (n, row["axis"]), row["k_eff"], 1 / (2.5 * 1e-3), 1e-12)
    rows, _ = solve(text, "-a")
    for row in rows:
        close("SC %d^3: k_%s = n/(n-1) / (R a) (L box)" % (n, row["axis"]), row["k_eff"],
              n / (n - 1) / (2.5 * 1e-3), 1e-12)

# BCC and FCC: the linear field is exact, so Q = g N_cross dT delta / L:
# k = g N_cross delta / A (L between the end planes), N_cross the bonds
# crossing a plane between two layers, delta the layer spacing a/2
for kind in ("bcc", "fcc"):
    m, a = 3, 1e-3
    pts, pairs, r, text = lattice_frame(kind, m, a)
    rows, _ = solve(text, "-a --length centres")
    for ax, row in zip("xyz", rows):
        c = "xyz".index(ax)
        mid = (m * a) / 2 + a / 4           # between layers at m a/2 and m a/2 + a/2
        ncross = sum(1 for i, j in pairs if (pts[i][c] - mid) * (pts[j][c] - mid) < 0)
        side = m * a + 2 * r[0]             # tight box: lattice plus a radius each side
        close("%s %d^3 cells: k_%s = g N_cross delta / A" % (kind.upper(), m, ax), row["k_eff"],
              (1 / 2.5) * ncross * (a / 2) / side ** 2, 1e-11)

# the real sample: invariances
fr_text, _ = run("gh-read %s | gh-cat" % REAL)
frame = ghtsv.read(fr_text.decode().splitlines(True))[0]
p = frame["tables"]["particles"]
base, _ = tsv("gh-read %s | gh-neighbors | gh-resist | gh-solve -a" % REAL)
k = {r["axis"]: r["k_eff"] for r in base}
ok("heat balance |q_in - q_out| / q_in < 1e-9 on the real sample",
   all(abs(r["q_in"] - r["q_out"]) / r["q_in"] < 1e-9 for r in base))
ok("residual < 1e-10 on the real sample", all(r["residual"] < 1e-10 for r in base))
close("isotropic sample: k_x ~ k_y (2 %)", k["x"], k["y"], 0.02)
close("isotropic sample: k_x ~ k_z (2 %)", k["x"], k["z"], 0.02)

xyz = list(zip(p["x"], p["y"], p["z"]))
perm = [(q[1], q[2], q[0]) for q in xyz]      # x' = y, y' = z, z' = x
text = tsv_frame([ghtsv.particles(perm, p["r"], p["id"])], {"timestep": "1"})
rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve -a", text)
kp = {r["axis"]: r["k_eff"] for r in rows}
ok("relabelling axes permutes (k_x, k_y, k_z)",
   all(abs(kp[a] - k[b]) <= 1e-12 * k[b] for a, b in (("x", "y"), ("y", "z"), ("z", "x"))), (kp, k))
mir = [(-q[0], q[1], q[2]) for q in xyz]
rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve -a",
              tsv_frame([ghtsv.particles(mir, p["r"], p["id"])], {"timestep": "1"}))
km = {r["axis"]: r["k_eff"] for r in rows}
ok("mirroring changes nothing", all(abs(km[a] - k[a]) <= 1e-9 * k[a] for a in "xyz"), (km, k))
s = 1000.0
sc = [(q[0] * s, q[1] * s, q[2] * s) for q in xyz]
# (effects held fixed: radiation, chosen by size, would switch on at 0.3 m)
fixed = "--set effects=-radiation,-rarefaction"
rows, _ = tsv("gh-read -f tsv | gh-neighbors %s | gh-resist %s | gh-solve -a" % (fixed, fixed),
              tsv_frame([ghtsv.particles(sc, [x * s for x in p["r"]], p["id"])], {"timestep": "1"}))
ks = {r["axis"]: r["k_eff"] for r in rows}
ok("scaling every length leaves k unchanged", all(abs(ks[a] - k[a]) <= 1e-9 * k[a] for a in "xyz"), (ks, k))

# every temperature lies between T_out and T_in
t = frames("gh-read %s | gh-neighbors | gh-resist | gh-solve -z --temps 2>/dev/null" % REAL)[0]
T = t["tables"]["particles"]["T_z"]
L = base[2]["length"]
tin, tout = 293, 293 - 400 * L
ok("maximum principle: T_out <= T <= T_in", all(tout - 1e-9 <= x <= tin + 1e-9 for x in T),
   (min(T), max(T), tout, tin))
q = t["tables"]["edges"]["q_z"]
ok("--temps: edge heat flows carried", len(q) == len(t["tables"]["edges"]["i"]) and max(q) > 0)

# CG agrees with the direct solution
rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist | gh-solve -a --solver cg --tol 1e-12" % REAL)
ok("CG at 1e-12 = CHOLMOD to 1e-9", all(abs(r["k_eff"] - k[r["axis"]]) < 1e-9 * k[r["axis"]]
                                       for r in rows), [r["k_eff"] for r in rows])

# rattlers and floating clusters: removed, counted, k unchanged
a = 1e-3
void = [(0.5 * a, 0.5 * a, 0.5 * a), (0.5 * a, 0.5 * a, 1.5 * a), (0.5 * a, 1.5 * a, 1.5 * a),
        (1.5 * a, 1.5 * a, 1.5 * a), (2.5 * a, 1.5 * a, 0.5 * a)]
pts, pairs, r, text0 = lattice_frame("sc", 3, a)
n0 = len(pts)
_, _, _, text1 = lattice_frame("sc", 3, a, extra=void, extra_edges=[(n0, n0 + 1), (n0 + 1, n0 + 2)])
r0, _ = solve(text0, "-x")
r1, _ = solve(text1, "-x")
ok("rattlers and a floating cluster removed and counted (n_removed = 5)", r1[0]["n_removed"] == 5, r1[0])
close("rattlers change nothing else", r1[0]["k_eff"], r0[0]["k_eff"], 1e-13)

# no path from inlet to outlet: k = 0 exactly, with a message
pts = [(0, 0, 0), (1e-3, 0, 0), (3e-3, 0, 0), (4e-3, 0, 0)]
text = tsv_frame([ghtsv.particles(pts, 5e-4), ghtsv.edges([(0, 1), (2, 3)], pts, [1.0, 1.0])],
                 {"timestep": "0"})
rows, err = solve(text, "-x")
ok("no path: k_eff = 0 exactly and a message", rows[0]["k_eff"] == 0.0 and rows[0]["q_in"] == 0.0
   and "no path from inlet to outlet" in err, (rows, err))

# huge contrasts: conductances spanning 12 orders of magnitude
fr_edges = frames("gh-read %s | gh-neighbors" % REAL)[0]
e = fr_edges["tables"]["edges"]
rnd = random.Random(5)
Rs = [10 ** rnd.uniform(-6, 6) for _ in e["i"]]
cols = [(c, "i32" if c in "ij" else "u8" if c == "kind" else "f64", e[c]) for c in
        ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind")] + [("R", "f64", Rs)]
text = tsv_frame([ghtsv.particles(xyz, p["r"], p["id"]), ("edges", cols)], {"timestep": "0"})
for solver in ("cholmod", "cg --tol 1e-13"):
    rows, _ = solve(text, "-a --solver " + solver)
    ok("12 orders of magnitude, %s: residual < 1e-10 and balance < 1e-9" % solver.split()[0],
       all(r["residual"] < 1e-10 and abs(r["q_in"] - r["q_out"]) <= 1e-9 * r["q_in"] for r in rows),
       [(r["residual"], abs(r["q_in"] - r["q_out"]) / r["q_in"]) for r in rows])
rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist --set gas.k=3e-6 | gh-solve -a" % REAL)
ok("conductivity ratio 1e6: residual < 1e-10, balance < 1e-9",
   all(r["residual"] < 1e-10 and abs(r["q_in"] - r["q_out"]) <= 1e-9 * r["q_in"] and r["k_eff"] > 0
       for r in rows), rows)

# exactly touching spheres (h = 0 exactly) and tiny overlaps
# (a = 2^-10 m: coordinates, distances and radii exact in binary)
a = 2.0 ** -10
for label, rad in (("exactly touching", a / 2), ("overlap 1e-12 r", a / 2 * (1 + 1e-12))):
    pts = ref.lattice("sc", 3, a)
    text = tsv_frame([ghtsv.particles(pts, rad)], {"timestep": "0"})
    rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve -a --length centres", text)
    R0 = sum(ref.resistance(a / 2, a / 2, a, 0.0))
    ok("%s: k = 1/(R a) with R of h = 0" % label,
       all(abs(r["k_eff"] - 1 / (R0 * a)) < 1e-9 / (R0 * a) for r in rows),
       [(r["k_eff"], 1 / (R0 * a)) for r in rows])

# a sample one particle thick along z: each particle goes to the nearer
# face, ties to the inlet: no outlet, k_z = 0 with a message
pts = [(i * 1e-3, j * 1e-3, 0.0) for i in range(3) for j in range(3)]
text = tsv_frame([ghtsv.particles(pts, 5e-4)], {"timestep": "0"})
rows, err = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve -z", text)
ok("one particle thick: all inlet, k_z = 0, message", rows[0]["n_inlet"] == 9 and rows[0]["n_outlet"] == 0
   and rows[0]["k_eff"] == 0.0 and "no path" in err, (rows, err))

# memory bound before factorising
out, err = run("gh-read %s | gh-neighbors | gh-resist | gh-solve -x --mem-limit 1e5" % REAL, check=False)
ok("a factor too large is refused before trying, suggesting cg", "use --solver cg" in err, err)

# several frames: one row per frame and axis
rows, _ = tsv("gh-read %s %s | gh-neighbors | gh-resist | gh-solve -a" % (REAL, REAL))
ok("two frames, three axes: six rows", [r["frame"] for r in rows] == [0, 0, 0, 1, 1, 1], rows)
# CG stopped at --maxit: a warning on stderr and the row marked
rows, err = tsv("gh-read %s | gh-neighbors | gh-resist | gh-solve -z --solver cg --maxit 2" % REAL)
ok("CG at maxit: row status maxit", rows[0]["status"] == "maxit" and rows[0]["iterations"] == 2,
   (rows[0]["status"], rows[0]["iterations"]), want="('maxit', 2)")
ok("CG at maxit: warned on stderr", "CG stopped at 2 iterations" in err, err, want="a warning")
# the default solver: auto, CHOLMOD at this size
rows, _ = solve(lattice_frame("sc", 3, 1e-3)[3], "-x")
ok("default solver at small size: cholmod", rows[0]["solver"] == "cholmod", rows[0]["solver"], want="cholmod")
# CG's coarse level: from the first iteration from the linear profile (a
# cold start), not for a warm start that converges in Jacobi's 20 (the
# second of two identical frames, --warm)
_, err = run("gh-read %s %s | gh-neighbors | gh-resist | GH_DEBUG=1 gh-solve -z --solver cg "
             "--warm" % (REAL, REAL))
its = [tuple(map(int, m)) for m in
       re.findall(r"CG: (\d+) iterations \((\d+) with the coarse level", err)]
ok("CG: the coarse level from the first iteration of a cold start, none for a fast warm one",
   len(its) == 2 and its[0][0] == its[0][1] > 20 and its[1][0] < 20 and its[1][1] == 0, its)
# the direct solution whatever the BLAS's threads: a small factor is
# factored on one (with OpenBLAS on two threads the last digits of k moved
# by 1-3 units; on another BLAS the variable is ignored, the same holds)
net, _ = run("gh-read %s | gh-neighbors | gh-resist" % REAL)
ks = []
for t in (1, 2, 4):
    rows, _ = tsv("OPENBLAS_NUM_THREADS=%d gh-solve -a --solver cholmod" % t, net)
    ks.append([(r["k_eff"], r["q_in"], r["q_out"]) for r in rows])
ok("CHOLMOD: k, q_in, q_out to the last digit on 1, 2 and 4 BLAS threads",
   ks[0] == ks[1] == ks[2] and len(ks[0]) == 3, ks)
finish()
