"""gh-read warns on text dumps whose coordinates carry too few digits to
resolve the contacts (issue 28): the bundled sample rewritten with 6, 7, 8
digits warns (and loses contacts, counted independently below), with 10
it does not; a hand-written lattice with few digits does not warn."""
import gzip
import os
import re

from common import ok, run, REAL, TMP, finish

d = os.path.join(TMP, "digits")
os.makedirs(d, exist_ok=True)
lines = gzip.open(REAL, "rt").read().splitlines()


def rewrite(p):
    path = os.path.join(d, "d%d.dump" % p)
    with open(path, "w") as f:
        f.write("\n".join(lines[:9]) + "\n")
        for ln in lines[9:]:
            v = ln.split()
            f.write(" ".join(v[:2] + ["%.*g" % (p, float(x)) for x in v[2:5]] + v[5:]) + "\n")
    return path


def contacts(path):
    """brute force over the dump's own columns: d < r_i + r_j"""
    L = open(path).read().splitlines() if not path.endswith(".gz") else lines
    rows = [list(map(float, ln.split()[2:6])) for ln in L[9:]]
    rows.sort(key=lambda q: q[0])
    rmax = max(q[3] for q in rows)
    n, c = len(rows), 0
    for i in range(n):
        xi, yi, zi, ri = rows[i]
        j = i + 1
        while j < n and rows[j][0] - xi < ri + rmax:
            xj, yj, zj, rj = rows[j]
            if (xi - xj) ** 2 + (yi - yj) ** 2 + (zi - zj) ** 2 < (ri + rj) ** 2:
                c += 1
            j += 1
    return c


full = contacts(REAL)
for p, warn in ((6, True), (7, True), (8, True), (10, False)):
    path = rewrite(p)
    out, err = run("gh-read %s | gh-neighbors --contacts-only | gh-cat | grep '^# neighbors'" % path)
    n = int(re.search(r"contacts=(\d+)", out.decode()).group(1))
    if warn:
        ok("%d digits: one warning naming the digits and the fix" % p,
           err.count("\n") == 1 and "coordinates written with %d significant digits" % p in err and
           "dump_modify" in err, err)
        ok("%d digits: the contacts moved, %d against %d (brute force on the full dump)" % (p, n, full),
           n != full and n == contacts(path), (n, full))
    else:
        ok("%d digits: no warning, all %d contacts" % (p, full), err == "" and n == full, (err, n))
ok("the full dump: no warning", run("gh-read %s > /dev/null" % REAL)[1] == "")
# a lattice written by hand: 1000 sites at 0.001 m with 1 to 3 digits
with open(os.path.join(d, "lat.dump"), "w") as f:
    f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1000\nITEM: BOX BOUNDS ff ff ff\n"
            "0 0.01\n0 0.01\n0 0.01\nITEM: ATOMS id type x y z radius\n")
    for k in range(1000):
        f.write("%d 1 %g %g %g 0.0005\n" % (k + 1, (k % 10) * 1e-3, (k // 10 % 10) * 1e-3, (k // 100) * 1e-3))
_, err = run("gh-read %s/lat.dump > /dev/null" % d)
ok("a hand-written lattice (%g of multiples of 1 mm): no warning", err == "", err)
finish()
