"""network=liggghts (issue 18, gh-physics(7)): the conductance of LIGGGHTS
3.8.0 fix heat/gran/conduction, contact_area overlap, against
bench/transient/ghnet.py's brute-force reference (verified against the
LIGGGHTS source) on the bundled heat block, and against LIGGGHTS' own
first Euler step on the two lone pairs of tests/data/heat."""
import math
import os
import sys

from common import ok, close, run, frames, DATA, finish, need_numpy

np = need_numpy()
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bench", "transient"))
import ghnet  # noqa: E402

HEAT = os.path.join(DATA, "heat")
BLOCK = os.path.join(HEAT, "heat_dt1.dump.gz")
PAIRS = os.path.join(HEAT, "pairs.dump.gz")


def first(cmd):
    return frames(cmd)[0]


# ---- the heat block: every conductance to 1e-14 against ghnet.py
fr = first("gh-read --to 0 %s | gh-neighbors --set network=liggghts | gh-resist" % BLOCK)
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
x = np.array([p["x"], p["y"], p["z"]]).T
r = np.array(p["r"])
I, J, G = ghnet.liggghts_edges(x, r, np.full(len(r), 3.0))
want = {(min(i, j), max(i, j)): g for i, j, g in zip(I, J, G)}
got = {(min(i, j), max(i, j)): 1 / R for i, j, R in zip(e["i"], e["j"], e["R"])}
ok("block: the contact set is LIGGGHTS' (d^2 < (r_i + r_j)^2), %d edges" % len(want),
   set(got) == set(want), (len(got), len(want), sorted(set(got) ^ set(want))[:5]))
worst = max(abs(got[q] - want[q]) / want[q] for q in want if q in got)
ok("block: 1/R = 4 k_i k_j / (k_i + k_j) sqrt(A) to 1e-14 (worst rel %.2g)" % worst, worst < 1e-14, worst)
ok("block: no particle resistance (R_pi = R_pj = 0, R = R_m)",
   all(a == 0 and b == 0 and m == R for a, b, m, R in zip(e["R_pi"], e["R_pj"], e["R_m"], e["R"])))
ok("block: the effects are contact only", fr["meta"]["effects"] == "contact", fr["meta"]["effects"])
ok("block: the scene records network=liggghts", " network=liggghts" in fr["meta"]["scene"], fr["meta"]["scene"])
ok("block: gh-neighbors searched contacts only under network=liggghts",
   set(e["kind"]) == {1}, sorted(set(e["kind"])))
# rc_eff is the radius of the area used: pi rc^2 = A
worst = 0
for k in range(len(e["i"])):
    i, j = e["i"][k], e["j"][k]
    d = math.dist(x[i], x[j])
    ri, rj = r[i], r[j]
    if d < max(ri, rj):
        A = math.pi * min(ri, rj) ** 2
    else:  # the intersection circle: a^2 = ri^2 - ((d^2 + ri^2 - rj^2) / (2 d))^2
        A = math.pi * (ri * ri - ((d * d + ri * ri - rj * rj) / (2 * d)) ** 2)
    worst = max(worst, abs(math.pi * e["rc_eff"][k] ** 2 - A) / A)
ok("block: pi rc_eff^2 = A, the intersection circle by hand (worst rel %.2g)" % worst, worst < 1e-9, worst)

# a stream searched for the paper's scene: gh-resist drops the near-contacts
paper = first("gh-read --to 0 %s | gh-neighbors | gh-resist" % BLOCK)
nnear = sum(1 for k in paper["tables"]["edges"]["kind"] if k == 2)
fr2 = first("gh-read --to 0 %s | gh-neighbors | gh-resist --set network=liggghts" % BLOCK)
e2 = fr2["tables"]["edges"]
ok("paper-searched stream: the near-contacts dropped, the same R as a contacts-only search",
   e2["R"] == e["R"] and e2["i"] == e["i"], (len(e2["R"]), len(e["R"])))
ok("paper-searched stream: resist metadata counts the %d near-contacts dropped" % nnear,
   fr2["meta"]["resist"] == "edges=%d dropped=%d network=liggghts (contacts only: near-contacts dropped)"
   % (len(e["R"]), nnear), fr2["meta"]["resist"])
_, err = run("gh-read --to 0 %s | gh-neighbors | gh-resist -v --set network=liggghts > /dev/null" % BLOCK)
ok("-v says contacts only and the near-contacts dropped",
   "network liggghts: contacts only" in err and "%d near-contacts dropped" % nnear in err, err)

# ---- the two lone pairs: per-type k and both area branches, by hand and
# against LIGGGHTS' first step: T_1 = 293 + dt g (393 - 293) / C
ks = {1: 3.0, 2: 7.0}
fr = first("gh-read --to 0 %s | gh-neighbors --set network=liggghts --set solid.k.2=7 | gh-resist" % PAIRS)
e = fr["tables"]["edges"]
ok("pairs: two edges (1-2 centre inside the big sphere, 3-4 the circle)",
   list(zip(e["i"], e["j"])) == [(0, 1), (2, 3)], list(zip(e["i"], e["j"])))
kij = 4 * 3.0 * 7.0 / (3.0 + 7.0)
close("pairs: 1-2, d = 0.25 mm < 0.3 mm: h = 4 k1 k2/(k1 + k2) sqrt(pi) r_small",
      1 / e["R"][0], kij * math.sqrt(math.pi) * 0.2e-3, 1e-14)
d, ri, rj = 0.49e-3, 0.3e-3, 0.2e-3
a2 = ri * ri - ((d * d + ri * ri - rj * rj) / (2 * d)) ** 2
close("pairs: 3-4, the intersection circle", 1 / e["R"][1], kij * math.sqrt(math.pi * a2), 1e-12)
ok("pairs: the scene carries solid.k.2", " solid.k.2=7" in fr["meta"]["scene"], fr["meta"]["scene"])

# LIGGGHTS' own numbers (one k = 3 for both types in its run)
fr = first("gh-read --to 0 %s | gh-neighbors --set network=liggghts | gh-resist" % PAIRS)
g = [1 / R for R in fr["tables"]["edges"]["R"]]
lig = ghnet.read_dump(PAIRS)
T1 = lig[1][1]["f_Temp"]
dt = 1e-4
C = 5000 * 400 * 4.0 / 3.0 * math.pi * 0.2e-3 ** 3     # type 2: rho 5000 (pairs.data), cp 400
for q, (node, name) in enumerate([(1, "1-2"), (3, "3-4")]):
    g_lig = (T1[node] - 293) * C / (dt * (393 - 293))
    close("pairs: %s conductance = LIGGGHTS' first step (to its printed digits)" % name, g[q], g_lig, 1e-11)

# ---- what the model refuses
for s, pat in (("--set network=liggghts --set contact.radius=hertz", "contact.radius=hertz"),
               ("--set network=liggghts --set young.sim=1e7 --set young.real=1e9", "young.sim"),
               ("--set network=liggghts --set effects=+gas", "effects=+gas")):
    out, err = run("gh-read --to 0 %s | gh-neighbors | gh-resist %s" % (PAIRS, s), check=False)
    ok("refused: %s" % s, out == b"" and err.count("\n") == 1 and "network=liggghts" in err and pat in err,
       err, want="one line naming network=liggghts and %s" % pat)
out, err = run("gh-resist --set network=fem < /dev/null; echo $?", check=False)
ok("network=fem: usage error naming the models", out.strip() == b"2" and
   "network: paper, liggghts or element, not 'fem'" in err, (out, err))
finish()
