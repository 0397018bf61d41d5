"""gh-neighbors against a brute-force search and LIGGGHTS' own contacts."""
import gzip
import math
import random

from common import ok, close, run, frames, tsv_frame, REAL, DATA, finish
import ghtsv
import ref


def edge_set(fr):
    e = fr["tables"]["edges"]
    return {(i, j): d for i, j, d in zip(e["i"], e["j"], e["d"])}


def random_packing(n, rmin, rmax, box, seed):
    rnd = random.Random(seed)
    xyz = [tuple(rnd.uniform(0, box) for _ in range(3)) for _ in range(n)]
    # log-uniform radii: ratio rmax / rmin
    r = [math.exp(rnd.uniform(math.log(rmin), math.log(rmax))) for _ in range(n)]
    return xyz, r


for seed, periodic in ((1, False), (2, False), (3, True), (4, True)):
    xyz, r = random_packing(700, 0.01, 0.1, 1.0, seed)
    meta = {"timestep": "0", "boundary": "pp pp pp" if periodic else "ff ff ff",
            "domain": "0 1 0 1 0 1"}
    text = tsv_frame([ghtsv.particles(xyz, r)], meta)
    for cut in (0.0, 0.5):
        fr = frames("gh-read -f tsv | gh-neighbors --cutoff %g" % cut, text)[0]
        got = edge_set(fr)
        want = ref.brute_neighbors(xyz, r, cut, (0, 1, 0, 1, 0, 1),
                                   (1, 1, 1) if periodic else (0, 0, 0))
        name = "neighbors = brute force (seed %d, %s, cutoff %g, ratio 1:10, %d pairs)" % (
            seed, "periodic" if periodic else "walls", cut, len(want))
        ok(name, got == want, "%d vs %d pairs, %d differ" % (
            len(got), len(want), len(set(got.items()) ^ set(want.items()))))

# every edge has i < j, and normals of unit length from i to j
fr = frames("gh-read %s | gh-neighbors" % REAL)[0]
e, p = fr["tables"]["edges"], fr["tables"]["particles"]
ok("edges have i < j", all(i < j for i, j in zip(e["i"], e["j"])))
worst = max(abs(e["nx"][k] ** 2 + e["ny"][k] ** 2 + e["nz"][k] ** 2 - 1) for k in range(len(e["i"])))
ok("unit normals", worst < 1e-15, worst)
k = 0
i, j = e["i"][k], e["j"][k]
dx = p["x"][j] - p["x"][i]
ok("normal points from i to j", abs(e["nx"][k] - dx / e["d"][k]) < 1e-15)

# the contacts are LIGGGHTS' own contact list, and pi rc^2 its contact area
ids = p["id"]
mine = {}
for k in range(len(e["i"])):
    if e["kind"][k] == 1:
        a, b = ids[e["i"][k]], ids[e["j"][k]]
        mine[(min(a, b), max(a, b))] = e["rc"][k]
theirs = {}
with gzip.open(DATA + "/iso_N6000_s3_iso1500kPa.contacts.gz", "rt") as f:
    lines = f.read().split("\n")
for line in lines[9:]:
    if not line.strip():
        continue
    c = line.split()
    a, b = int(float(c[6])), int(float(c[7]))
    theirs[(min(a, b), max(a, b))] = (float(c[12]), float(c[13]))
ok("contacts = LIGGGHTS contact list (%d)" % len(theirs), set(mine) == set(theirs),
   "%d vs %d" % (len(mine), len(theirs)))
# LIGGGHTS prints the area to 7 significant digits (5e-7 relative) and the
# positions to 11 (coordinates near 1e-2 m: 5e-13 m): the distance, so an
# overlap delta, is known to 6 x 5e-13 = 3e-12 m at worst (two particles,
# three coordinates), and the area, proportional to delta, to 3e-12 / delta.
bad = [(k, math.pi * mine[k] ** 2, theirs[k]) for k in theirs if k in mine and
       abs(math.pi * mine[k] ** 2 - theirs[k][0]) / theirs[k][0] > 5e-7 + 3e-12 / theirs[k][1]]
med = sorted(abs(math.pi * mine[k] ** 2 - theirs[k][0]) / theirs[k][0] for k in theirs)[len(theirs) // 2]
ok("pi rc^2 = LIGGGHTS contact area to its printed precision (median rel %.2g)" % med,
   not bad and med < 5e-7, bad[:3])

# contacts only: no near-contacts, same contacts
fr2 = frames("gh-read %s | gh-neighbors --contacts-only" % REAL)[0]
e2 = fr2["tables"]["edges"]
ok("--contacts-only: contacts only", set(e2["kind"]) == {1} and len(e2["i"]) == len(theirs))
fr3 = frames("gh-read %s | gh-neighbors --set gas=vacuum" % REAL)[0]
ok("vacuum scene: no near-contacts", set(fr3["tables"]["edges"]["kind"]) == {1})

# degenerate geometry: coincident and nested spheres are skipped, counted
xyz = [(0, 0, 0), (0, 0, 0), (5, 0, 0), (5.1, 0, 0), (9, 0, 0), (10.5, 0, 0)]
r = [1, 1, 1, 0.2, 1, 1]
out, err = run("gh-read -f tsv | gh-neighbors | gh-cat", tsv_frame([ghtsv.particles(xyz, r)],
                                                                   {"timestep": "0"}))
fr = ghtsv.read(out.decode().splitlines(True))[0]
ok("coincident and nested spheres skipped and reported",
   "skipped 2 pairs" in err and "skipped=2" in fr["meta"]["neighbors"]
   and list(zip(fr["tables"]["edges"]["i"], fr["tables"]["edges"]["j"])) == [(4, 5)], err)
finish()
