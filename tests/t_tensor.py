"""gh-solve --tensor: periodic cells and affine walls, against lattices."""
import math
import random

from common import ok, close, run, tsv, tsv_frame, REAL, finish
import ghtsv
import ref


def sc_periodic(m, a, Rdir, rot=None, shift=(0, 0, 0)):
    """explicit periodic SC network: m^3 nodes, bonds along x, y, z with
    resistances Rdir, wrap bonds by minimum image; rot rotates everything"""
    idx = lambda i, j, k: (i % m) * m * m + (j % m) * m + (k % m)
    pts = [((i + shift[0]) * a, (j + shift[1]) * a, (k + shift[2]) * a)
           for i in range(m) for j in range(m) for k in range(m)]
    cols = {c: [] for c in ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind", "R")}
    for i in range(m):
        for j in range(m):
            for k in range(m):
                for ax, off in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
                    p, q = idx(i, j, k), idx(i + off[0], j + off[1], k + off[2])
                    nvec = list(off)
                    if p > q:
                        p, q, nvec = q, p, [-c for c in nvec]
                    if rot:
                        nvec = [sum(rot[r][c] * nvec[c] for c in range(3)) for r in range(3)]
                    cols["i"].append(p); cols["j"].append(q); cols["d"].append(a)
                    cols["h"].append(-1e-9 * a); cols["rc"].append(0.0)
                    cols["nx"].append(nvec[0]); cols["ny"].append(nvec[1]); cols["nz"].append(nvec[2])
                    cols["kind"].append(1); cols["R"].append(Rdir[ax])
    if rot:
        pts = [tuple(sum(rot[r][c] * p[c] for c in range(3)) for r in range(3)) for p in pts]
    types = {"i": "i32", "j": "i32", "kind": "u8"}
    L = m * a
    meta = {"timestep": "0", "boundary": "pp pp pp", "domain": "0 %r 0 %r 0 %r" % (L, L, L)}
    return tsv_frame([ghtsv.particles(pts, a / 2), ("edges", [(c, types.get(c, "f64"), v)
                                                              for c, v in cols.items()])], meta)


def K_of(row):
    return [[row["k_xx"], row["k_xy"], row["k_xz"]], [row["k_xy"], row["k_yy"], row["k_yz"]],
            [row["k_xz"], row["k_yz"], row["k_zz"]]]


a, Rd = 1e-3, (2.0, 3.0, 5.0)
rows, _ = tsv("gh-read -f tsv | gh-solve --tensor", sc_periodic(4, a, (2.0, 2.0, 2.0)))
r = rows[0]
ok("periodic SC: K = 1/(R a) I exactly", r["method"] == "periodic" and
   all(abs(r[k] - 1 / (2.0 * a)) < 1e-12 / (2.0 * a) for k in ("k_xx", "k_yy", "k_zz")) and
   all(abs(r[k]) < 1e-12 / a for k in ("k_xy", "k_xz", "k_yz")), r)
rows, _ = tsv("gh-read -f tsv | gh-solve --tensor", sc_periodic(4, a, Rd))
K = K_of(rows[0])
ok("periodic SC, R_x R_y R_z: K = diag(1/(R a))", all(abs(K[i][i] - 1 / (Rd[i] * a)) < 1e-12 / a
                                                      for i in range(3)), K)
ok("K symmetric (asymmetry %.2g)" % rows[0]["asymmetry"], rows[0]["asymmetry"] < 1e-12)

# rotation by arbitrary angles: K' = Q K Q^T
al, be, ga = 0.3, 1.1, -0.7
Rz = lambda t: [[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]]
Rx = lambda t: [[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]]
mul = lambda A, B: [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
Q = mul(Rz(al), mul(Rx(be), Rz(ga)))
rows, _ = tsv("gh-read -f tsv | gh-solve --tensor", sc_periodic(4, a, Rd, rot=Q))
Kr = K_of(rows[0])
D = [[1 / (Rd[i] * a) if i == j else 0 for j in range(3)] for i in range(3)]
want = mul(Q, mul(D, [list(c) for c in zip(*Q)]))
err = max(abs(Kr[i][j] - want[i][j]) for i in range(3) for j in range(3)) * a
ok("rotated sample: K transforms as a tensor (err %.2g)" % err, err < 1e-12, (Kr, want))
close("principal conductivities survive the rotation", rows[0]["k_1"], 1 / (2.0 * a), 1e-12)
close("anisotropy ratio k_1/k_3 = R_z/R_x", rows[0]["anisotropy"], 5.0 / 2.0, 1e-12)

# a periodic cell cut out of a lattice anywhere gives the same K
def cut(shift, m=4):
    L = m * a
    pts = [(((i + shift[0]) * a) % L, ((j + shift[1]) * a) % L, ((k + shift[2]) * a) % L)
           for i in range(m) for j in range(m) for k in range(m)]
    meta = {"timestep": "0", "boundary": "pp pp pp", "domain": "0 %r 0 %r 0 %r" % (L, L, L)}
    rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve --tensor",
                  tsv_frame([ghtsv.particles(pts, 0.5005 * a)], meta))
    return rows[0]


k0, k1 = cut((0, 0, 0)), cut((0.37, 0.81, 0.55))
ok("a cell cut anywhere: same K", all(abs(k0[c] - k1[c]) <= 1e-9 * k0["k_xx"] for c in
                                      ("k_xx", "k_yy", "k_zz", "k_xy", "k_xz", "k_yz")), (k0, k1))
# and gh-solve -a on a periodic cell reports K_aa (no plates)
rows, _ = tsv("gh-read -f tsv | gh-solve -a", sc_periodic(4, a, Rd))
ok("periodic cell, gh-solve -a: k_eff = K_aa", all(abs(r["k_eff"] - 1 / (Rd[i] * a)) < 1e-12 / a
                                                   for i, r in enumerate(rows)), rows)

# a jittered FCC periodic cell: statistically isotropic, eigenvalues agree
rnd = random.Random(3)
m, L = 4, 4 * a
pts = [tuple(((c + rnd.gauss(0, 0.02 * a)) % L) for c in p) for p in ref.lattice("fcc", m, a)
       if max(p) < L - 1e-12 * a]
meta = {"timestep": "0", "boundary": "pp pp pp", "domain": "0 %r 0 %r 0 %r" % (L, L, L)}
rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-solve --tensor",
              tsv_frame([ghtsv.particles(pts, 0.51 * ref.nn_distance("fcc", a))], meta))
r = rows[0]
ok("jittered FCC cell: eigenvalues within 5 %% (k_1/k_3 = %.4f)" % r["anisotropy"],
   r["anisotropy"] < 1.05 and r["asymmetry"] < 1e-10, r)

# walls: affine T on the six plates of a finite SC lattice: the linear
# field is exact: K_xx = (n-1)/n g/a (n^2 (n-1) bonds of q = g a, V = (n a)^3)
n = 5
pts = ref.lattice("sc", n - 1, a)
pairs = [(i, j) for i in range(len(pts)) for j in range(i + 1, len(pts))
         if abs(math.dist(pts[i], pts[j]) - a) < 1e-9 * a]
rows, _ = tsv("gh-read -f tsv | gh-solve --tensor", tsv_frame(
    [ghtsv.particles(pts, a / 2), ghtsv.edges(pairs, pts, [2.0] * len(pairs))], {"timestep": "0"}))
r = rows[0]
ok("walls on SC: K = (n-1)/n / (R a) I", r["method"] == "walls" and
   all(abs(r[k] - (n - 1) / n / (2.0 * a)) < 1e-12 / a for k in ("k_xx", "k_yy", "k_zz")), r)

# the real sample: the walls tensor is symmetric, and cubic-isotropic here
rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist | gh-solve --tensor" % REAL)
ok("real sample, walls: K symmetric (asymmetry %.2g), k_1/k_3 = %.4f" % (rows[0]["asymmetry"],
   rows[0]["anisotropy"]), rows[0]["asymmetry"] < 1e-9 and rows[0]["anisotropy"] < 1.05, rows[0])

# gh-directed on a periodic cell: edges across the cell face are dropped
text = sc_periodic(4, a, (1.0, 1.0, 1.0))
rows, _ = tsv("gh-read -f tsv | gh-directed -z", text)
# 16 chains along z of 3 interior edges each (the wrap edge is cut): R = 3 / 16
close("periodic cell, gh-directed: unwrapped at the face (R = 3/16)", rows[0]["R"], 3 / 16, 1e-12)
finish()
