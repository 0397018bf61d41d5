"""LAMMPS triclinic boxes (ITEM: BOX BOUNDS xy xz yz): zero tilt read as
orthogonal; a tilted periodic cell through gh-neighbors (periodic images
with tilt) and gh-solve --tensor, checked on a simple-cubic lattice sheared
by whole lattice spacings (still SC in the tilted cell: every sphere keeps
its six contacts, K = g/a I exactly, g = 1/R of one contact); the stages
that do not support tilt say so in one line."""
import math
import os

from common import ok, run, tsv, frames, TMP, finish

d = os.path.join(TMP, "triclinic")
os.makedirs(d, exist_ok=True)
n, a, r = 5, 1e-3, 0.5005e-3          # contacts along the axes only
L = n * a


def wrap(p, H):
    """p into the cell of edge vectors H (columns), lo = 0"""
    sz = p[2] / H[2][2]
    sy = (p[1] - H[1][2] * sz) / H[1][1]
    sx = (p[0] - H[0][1] * sy - H[0][2] * sz) / H[0][0]
    s = [sx - math.floor(sx), sy - math.floor(sy), sz - math.floor(sz)]
    return [sum(H[i][j] * s[j] for j in range(3)) for i in range(3)]


def dump(path, tilt, flags="pp pp pp", header=None):
    """the lattice in a LAMMPS dump of the tilted cell (positions wrapped
    into it, BOX BOUNDS as LAMMPS writes them: the bounding box)"""
    xy, xz, yz = tilt
    H = [[L, xy, xz], [0, L, yz], [0, 0, L]]
    pts = [wrap([i * a + 0.3 * a, j * a + 0.3 * a, k * a + 0.3 * a], H)
           for k in range(n) for j in range(n) for i in range(n)]
    xlo_b = 0 + min(0, xy, xz, xy + xz)
    xhi_b = L + max(0, xy, xz, xy + xz)
    ylo_b, yhi_b = 0 + min(0, yz), L + max(0, yz)
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n%d\n" % len(pts))
        f.write(header or "ITEM: BOX BOUNDS xy xz yz %s\n" % flags)
        f.write("%.17g %.17g %.17g\n%.17g %.17g %.17g\n%.17g %.17g %.17g\n"
                % (xlo_b, xhi_b, xy, ylo_b, yhi_b, xz, 0, L, yz))
        f.write("ITEM: ATOMS id type x y z radius\n")
        for q, p in enumerate(pts):
            f.write("%d 1 %.17g %.17g %.17g %.17g\n" % (q + 1, p[0], p[1], p[2], r))
    return path


def tensor(path, extra=""):
    rows, err = tsv("gh-read %s | gh-neighbors %s | gh-resist | gh-solve --tensor" % (path, extra))
    return rows[0], err


# the orthogonal lattice: the reference, K = g/a I from one contact's R
ref = dump(os.path.join(d, "ortho.dump"), (0, 0, 0), header="ITEM: BOX BOUNDS pp pp pp\n")
with open(ref) as f:      # an orthogonal header: two numbers a line
    lines = f.read().split("\n")
lines[5:8] = ["0 %.17g" % L] * 3
open(ref, "w").write("\n".join(lines))
fr = frames("gh-read %s | gh-neighbors | gh-resist" % ref)[0]
R = fr["tables"]["edges"]["R"]
ok("orthogonal SC: 3 contacts a sphere (%d)" % len(R), len(R) == 3 * n ** 3, len(R))
g = 1 / R[0]
want = g / a
K0, _ = tensor(ref)
ok("orthogonal SC: K_xx = K_yy = K_zz = g/a = %.6g" % want,
   all(abs(float(K0[c]) - want) < 1e-9 * want for c in ("k_xx", "k_yy", "k_zz")), K0)

# zero tilt in a triclinic header: read as orthogonal, the same numbers
z = dump(os.path.join(d, "zero.dump"), (0, 0, 0))
out, err = run("gh-read %s | gh-cat | grep '^# '" % z)
ok("zero tilt: no tilt metadata, the domain the orthogonal box's",
   "tilt" not in out.decode() and "# domain = 0 %.17g 0 %.17g 0 %.17g" % (L, L, L) in out.decode(),
   out.decode())
Kz, _ = tensor(z)
ok("zero tilt: the orthogonal tensor, bit for bit",
   all(Kz[c] == K0[c] for c in ("k_xx", "k_yy", "k_zz", "k_xy", "k_xz", "k_yz")), (Kz, K0))

# sheared by whole lattice spacings: still SC, K unchanged
for tilt in ((a, 0, 0), (0, 2 * a, 0), (0, 0, -a), (2 * a, -a, 3 * a)):
    p = dump(os.path.join(d, "tilt.dump"), tilt)
    out, _ = run("gh-read %s | gh-cat | grep '^# '" % p)
    ok("tilt %s: the tilt metadata, the domain from the bounds" % (tilt,),
       "# tilt = %.17g %.17g %.17g" % tilt in out.decode() and
       "# domain = 0 %.17g 0 %.17g 0 %.17g" % (L, L, L) in out.decode(), out.decode())
    fr = frames("gh-read %s | gh-neighbors | gh-resist" % p)[0]
    E = fr["tables"]["edges"]
    ok("tilt %s: 3 contacts a sphere, every d = a (the images across the tilted faces)" % (tilt,),
       len(E["i"]) == 3 * n ** 3 and all(abs(x - a) < 1e-15 for x in E["d"]), (len(E["i"]), min(E["d"]), max(E["d"])))
    normals = sorted(set((round(abs(x)), round(abs(y)), round(abs(zz)))
                         for x, y, zz in zip(E["nx"], E["ny"], E["nz"])))
    ok("tilt %s: every normal along an axis" % (tilt,), normals == [(0, 0, 1), (0, 1, 0), (1, 0, 0)], normals)
    K, err = tensor(p)
    ok("tilt %s: K = g/a I (diagonal to 1e-9, off-diagonal < 1e-9 g/a)" % (tilt,),
       all(abs(float(K[c]) - want) < 1e-9 * want for c in ("k_xx", "k_yy", "k_zz")) and
       all(abs(float(K[c])) < 1e-9 * want for c in ("k_xy", "k_xz", "k_yz")), K)

# any tilt: the edges against a brute-force search over the 27 images of
# every pair (the tilted cell's lattice), contacts and near-contacts
def brute(path):
    with open(path) as f:
        L_ = f.read().split("\n")
    b = [list(map(float, L_[k].split())) for k in (5, 6, 7)]
    xy, xz, yz = b[0][2], b[1][2], b[2][2]
    lo = [b[0][0] - min(0, xy, xz, xy + xz), b[1][0] - min(0, yz), b[2][0]]
    hi = [b[0][1] - max(0, xy, xz, xy + xz), b[1][1] - max(0, yz), b[2][1]]
    A, B, C = (hi[0] - lo[0], 0, 0), (xy, hi[1] - lo[1], 0), (xz, yz, hi[2] - lo[2])
    P = [list(map(float, ln.split()[2:6])) for ln in L_[9:] if ln.strip()]
    E = {}
    for i in range(len(P)):
        for j in range(i + 1, len(P)):
            ri, rj = P[i][3], P[j][3]
            rij = 2 * ri * rj / (ri + rj)
            for u in (-1, 0, 1):
                for v in (-1, 0, 1):
                    for w in (-1, 0, 1):
                        dx = [P[j][q] + u * A[q] + v * B[q] + w * C[q] - P[i][q] for q in range(3)]
                        dd = math.sqrt(sum(c * c for c in dx))
                        if dd - ri - rj < 0.5 * rij:
                            E[(i, j)] = E.get((i, j), []) + [dd]
    return E


for tilt in ((0.5 * a, 0, 0), (0.37 * a, -0.81 * a, 1.3 * a)):
    p = dump(os.path.join(d, "odd.dump"), tilt)
    want_e = brute(p)
    fr = frames("gh-read %s | gh-neighbors" % p)[0]
    E = fr["tables"]["edges"]
    got = {(i, j): dd for i, j, dd in zip(E["i"], E["j"], E["d"])}
    ok("tilt %s: the edges of a brute-force search over the images (%d)" % (tilt, len(want_e)),
       set(got) == set(want_e) and all(len(v) == 1 for v in want_e.values()) and
       all(abs(got[e] - want_e[e][0]) < 1e-15 for e in got),
       (len(got), len(want_e), sorted(set(got) ^ set(want_e))[:4]))
    ok("tilt %s: the lattice no longer meets its images: fewer contacts than 3 a sphere" % (tilt,),
       sum(1 for h in E["h"] if h < 0) < 3 * n ** 3, len(E["h"]))

# stages without tilt support: one line each
p = dump(os.path.join(d, "tilt.dump"), (a, 0, 0))
_, err = run("gh-read %s | gh-neighbors | gh-resist | gh-directed -x > /dev/null" % p, check=False)
ok("gh-directed on a tilted periodic cell: one line", err.count("\n") == 1 and "tilted" in err, err)
p2 = dump(os.path.join(d, "mixed.dump"), (a, 0, 0), flags="pp pp ff")
_, err = run("gh-read %s | gh-neighbors | gh-resist | gh-solve --tensor > /dev/null" % p2, check=False)
ok("gh-solve on a tilted cell periodic along x y only: one line", err.count("\n") == 1 and "tilted" in err, err)
_, err = run("gh-read %s | gh-neighbors | gh-resist | gh-solve -z > /dev/null" % p2, check=False)
ok("... also along its walled axis", err.count("\n") == 1 and "tilted" in err, err)
# walled (--periodic none): the tilt does not matter to a search without images
_, err = run("gh-read --periodic none %s | gh-neighbors | gh-resist | gh-solve -z > /dev/null" % p)
ok("--periodic none on a tilted box: walled, no tilt message", "tilt" not in err, err)
# malformed triclinic headers
bad = dump(os.path.join(d, "bad.dump"), (a, 0, 0))
with open(bad) as f:
    lines = f.read().split("\n")
lines[5] = "0 0.005"
open(bad, "w").write("\n".join(lines))
_, err = run("gh-read %s > /dev/null" % bad, check=False)
ok("a triclinic header with two numbers on a line: one line naming the line", err.count("\n") == 1 and
   ":6:" in err, err)
finish()
