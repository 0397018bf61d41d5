"""k_bulk (issue 15 section 5): (Q/A)/|dT/dx_a|, the least-squares slope of
the solved particles' temperatures over the middle half of the box.  On
lattices whose field is linear it is known by hand: SC 1/(R a) while the
plates give n/(n-1) times that; BCC and FCC k_eff with L between the
plates' centres."""
import math

from common import ok, close, tsv, tsv_frame, REAL, finish
import ghtsv
import ref


def lattice(kind, m, a, R):
    pts = ref.lattice(kind, m, a)
    dnn = ref.nn_distance(kind, a)
    pairs = [(i, j) for i in range(len(pts)) for j in range(i + 1, len(pts))
             if abs(math.dist(pts[i], pts[j]) - dnn) < 1e-9 * a]
    return tsv_frame([ghtsv.particles(pts, dnn / 2), ghtsv.edges(pairs, pts, [R] * len(pairs))],
                     {"timestep": "0"})


a, R = 1e-3, 2.5
for n in (5, 8):
    rows, _ = tsv("gh-read -f tsv | gh-solve -a", lattice("sc", n - 1, a, R))
    for r in rows:
        close("SC %d^3, %s: k_bulk = 1/(R a)" % (n, r["axis"]), r["k_bulk"], 1 / (R * a), 1e-12)
        close("SC %d^3, %s: k_eff (box) = n/(n-1) k_bulk" % (n, r["axis"]), r["k_eff"] / r["k_bulk"],
              n / (n - 1), 1e-12)
    rows, _ = tsv("gh-read -f tsv | gh-solve -z --tin 500 --gradient 7 --length centres",
                  lattice("sc", n - 1, a, R))
    close("SC %d^3: k_bulk independent of T_in, the gradient, --length" % n, rows[0]["k_bulk"],
          1 / (R * a), 1e-12)
for kind in ("bcc", "fcc"):
    rows, _ = tsv("gh-read -f tsv | gh-solve -a --length centres", lattice(kind, 4, a, R))
    for r in rows:
        close("%s: k_bulk = k_eff with L between the plates' centres (linear field)" % kind.upper(),
              r["k_bulk"], r["k_eff"], 1e-11)
# three layers: the middle half holds one plane of centres, no slope: 0
rows, _ = tsv("gh-read -f tsv | gh-solve -x", lattice("sc", 2, a, R))
ok("SC 3^3: one plane in the middle half: k_bulk = 0 (no slope to fit)", rows[0]["k_bulk"] == 0, rows)
# the real walled sample: a sanity band only (measured 0.95 on each axis)
rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist | gh-solve -a" % REAL)
ok("real sample: 0.8 < k_bulk / k_eff < 1.25 on every axis (%s)" %
   " ".join("%.3f" % (r["k_bulk"] / r["k_eff"]) for r in rows),
   all(0.8 * r["k_eff"] < r["k_bulk"] < 1.25 * r["k_eff"] for r in rows), rows)
finish()
