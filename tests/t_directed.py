"""gh-directed: hand-built networks with known R, invariances, and the real
sample against a brute-force Dijkstra from every inlet."""
import math
import subprocess

from common import ok, close, run, frames, tsv, tsv_frame, REAL, finish
import ghtsv
import ref


def net(pts, pairs, R, r=0.1):
    return tsv_frame([ghtsv.particles(pts, r), ghtsv.edges(pairs, pts, R)], {"timestep": "0"})


def directed(text, args="-z"):
    rows, err = tsv("gh-read -f tsv | gh-directed " + args, text)
    return rows, err


# one chain along z, R = 1 per edge: rho = 1 at each of 3 nodes: R = 3
chain = [(0, 0, 3), (0, 0, 2), (0, 0, 1), (0, 0, 0)]
rows, _ = directed(net(chain, [(0, 1), (1, 2), (2, 3)], [1, 1, 1]))
close("one chain: R = 3", rows[0]["R"], 3, 1e-15)
ok("one chain: 1 resistor of 3 hops", rows[0]["n_resistors"] == 1 and rows[0]["mean_hops"] == 3, rows)

# two disjoint parallel chains: R = 3/2 (both modes)
two = chain + [(5, 0, 3), (5, 0, 2), (5, 0, 1), (5, 0, 0)]
pairs = [(0, 1), (1, 2), (2, 3), (4, 5), (5, 6), (6, 7)]
for mode in ("paired", "all"):
    rows, _ = directed(net(two, pairs, [1] * 6), "-z --mode " + mode)
    close("two parallel chains (%s): R = 3/2" % mode, rows[0]["R"], 1.5, 1e-15)

# a diamond A -> B, C -> D at 45 degrees: R_d = R cos = 1/sqrt2;
# rho_B = rho_C = 1/sqrt2, rho_D = (2 sqrt2)^-1: R = 1/sqrt2 + 1/(2 sqrt2)
dia = [(0, 0, 2), (1, 0, 1), (-1, 0, 1), (0, 0, 0)]
dpairs = [(0, 1), (0, 2), (1, 3), (2, 3)]
rows, _ = directed(net(dia, dpairs, [1] * 4))
close("diamond: local parallel combination (Eq. 4)", rows[0]["R"], 1.5 / math.sqrt(2), 1e-15)
# an edge perpendicular to the axis (B - C, same z) is dropped
rows, _ = directed(net(dia, dpairs + [(1, 2)], [1] * 5))
close("perpendicular edge dropped", rows[0]["R"], 1.5 / math.sqrt(2), 1e-15)

# unequal inlet and outlet counts: inlets A1, A2 -> M -> O.
# R_d(A1 M) = 1, R_d(A2 M) = 2: rho_M = 2/3, rho_O = 1; both inlets 5/3.
# paired: A1 (tie broken by index) claims O: 5/3; A2 joins the resistor
# at M with 2/3 in series: R = 7/3.  all: two resistors of 5/3: R = 5/6.
un = [(0, 0, 2), (0.001, 0, 2), (0, 0, 1), (0, 0, 0)]
upairs = [(0, 2), (1, 2), (2, 3)]
# (R of A2 M chosen so that R cos = 2)
rows, _ = directed(net(un, upairs, [1, 2 / (1 / math.dist(un[1], un[2])), 1]))
close("pairing rule: unpaired inlet joins in series (R = 7/3)", rows[0]["R"], 7 / 3, 1e-14)
ok("pairing rule: min(#inlet, #outlet) = 1 resistor", rows[0]["n_resistors"] == 1, rows)
rows, _ = directed(net(un, upairs, [1, 2 / (1 / math.dist(un[1], un[2])), 1]), "-z --mode all")
close("mode all: R = 5/6", rows[0]["R"], 5 / 6, 1e-14)
# an unpaired outlet joins by the least path into it: chain plus a second
# outlet O2 below B: O2 is fed by B (R_d 1): segment 1 added: R = 3 + 1
pts2 = chain + [(0.001, 0, 0)]
rows, _ = directed(net(pts2, [(0, 1), (1, 2), (2, 3), (2, 4)], [1, 1, 1, 1.0 / (1 / math.dist(pts2[2], pts2[4]))]))
close("unpaired outlet joins by its least path in (R = 4)", rows[0]["R"], 4, 1e-14)

# an unreachable inlet is counted and changes nothing else
lone = chain + [(9, 0, 3)]
rows, _ = directed(net(lone, [(0, 1), (1, 2), (2, 3)], [1, 1, 1]))
ok("unreachable inlet counted in n_unreached", rows[0]["n_unreached"] == 1 and rows[0]["n_inlet"] == 2, rows)
close("unreachable inlet changes nothing else", rows[0]["R"], 3, 1e-15)

# --paths carries the resistors
fr = frames("gh-read -f tsv | gh-directed -z --paths 2>/dev/null", net(dia, dpairs, [1] * 4))[0]
pn = fr["tables"]["path_nodes"]
ok("--paths: the resistor's particles in order", pn["particle"] == [0, 1, 3] or pn["particle"] == [0, 2, 3], pn)
close("--paths: the resistor's R", fr["tables"]["paths"]["R"][0], 1.5 / math.sqrt(2), 1e-15)

# the real sample: both modes = brute-force Dijkstra from every inlet
fr = frames("gh-read %s | gh-neighbors | gh-resist" % REAL)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
xyz = list(zip(p["x"], p["y"], p["z"]))
res = {}
for ax in "xyz":
    c = "xyz".index(ax)
    E = list(zip(e["i"], e["j"], e["R"], e["n" + ax]))
    for mode in ("all", "paired"):
        want, nres = ref.directed(xyz, p["r"], E, c, mode)
        rows, _ = tsv("gh-read %s | gh-neighbors | gh-resist | gh-directed -%s --mode %s" % (REAL, ax, mode))
        res[(ax, mode)] = rows[0]["R"]
        ok("real sample R_%s (%s) = brute force to 1e-12 (%d resistors)" % (ax, mode, nres),
           abs(rows[0]["R"] - want) <= 1e-12 * want and rows[0]["n_resistors"] == nres,
           (rows[0]["R"], want, rows[0]["n_resistors"], nres))

# --paths on all three axes: every resistor starts at an inlet particle of
# its axis (the rule of ref.roles), and its nodes are its own
fr = frames("gh-read %s | gh-neighbors | gh-resist | gh-directed -a --paths 2>/dev/null" % REAL)[0]
pt, pn = fr["tables"]["paths"], fr["tables"]["path_nodes"]
roles = [ref.roles(xyz, p["r"], c) for c in range(3)]
first = {(a, q): v for a, q, pos, v in zip(pn["axis"], pn["path"], pn["pos"], pn["particle"]) if pos == 0}
ok("--paths -a: each resistor starts at an inlet of its axis",
   set(pt["axis"]) == {0, 1, 2} and
   all(roles[a][i] == 1 and first[(a, q)] == i
       for a, q, k, i in zip(pt["axis"], pt["path"], pt["kind"], pt["inlet"]) if k == 1))

# relabelling axes permutes (R_x, R_y, R_z)
perm = [(q[1], q[2], q[0]) for q in xyz]
text = tsv_frame([ghtsv.particles(perm, p["r"], p["id"])], {"timestep": "1"})
rows, _ = tsv("gh-read -f tsv | gh-neighbors | gh-resist | gh-directed -a", text)
Rp = {r["axis"]: r["R"] for r in rows}
ok("relabelling axes permutes (R_x, R_y, R_z)",
   all(abs(Rp[a] - res[(b, "paired")]) <= 1e-12 * Rp[a] for a, b in (("x", "y"), ("y", "z"), ("z", "x"))),
   (Rp, res))
# --threads: the axes at once, each alone: the rows (seconds aside) and the
# --paths tables the same on 1, 2 and 3 threads, in axis order
def cut_seconds(out):
    return [l.split("\t")[:9] + l.split("\t")[10:] for l in out.decode().splitlines()]
res_cmd = "gh-read %s | gh-neighbors | gh-resist" % REAL
outs = {n: run("%s | gh-directed -a --threads %d" % (res_cmd, n))[0] for n in (1, 2, 3)}
ok("--threads 1, 2, 3: the same rows, axes x y z in order",
   cut_seconds(outs[1]) == cut_seconds(outs[2]) == cut_seconds(outs[3]) and
   [r[2] for r in cut_seconds(outs[3])[1:]] == ["x", "y", "z"], outs)
p1 = run("%s | gh-directed -a --threads 1 --paths -o /dev/null | gh-cat -t path_nodes" % res_cmd)[0]
p3 = run("%s | gh-directed -a --threads 3 --paths -o /dev/null | gh-cat -t path_nodes" % res_cmd)[0]
ok("--threads 3 --paths: path_nodes byte for byte those of one thread", p1 == p3 and len(p1) > 1000)
# a zigzag along x, plates layer:1: x is computed (R_d = rho = c =
# 1/sqrt(1.01) each; inlets 3, 2; outlets 1, 0: 2 claims 1 with c, 3
# claims 0 through 2 and 1 with 3c: R = 3c/4), y is refused (every particle on both plates): x's row comes
# first, then y's error, as on one thread (a version that checked every
# axis' plates before computing printed no row)
xchain = [(0, 0, 0), (1, 0.1, 0), (2, 0, 0), (3, 0.1, 0)]
text = net(xchain, [(0, 1), (1, 2), (2, 3)], [1, 1, 1])
got = {}
for n in (1, 3):
    p = subprocess.run("gh-read -f tsv | gh-directed -a --boundary layer:1 --threads %d" % n, shell=True,
                       input=text.encode(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    got[n] = (p.returncode, cut_seconds(p.stdout), p.stderr)
ok("refused axis y: x's row, then the error (exit 1), on 1 and 3 threads alike",
   got[1] == got[3] and got[3][0] == 1 and [r[2] for r in got[3][1][1:]] == ["x"] and
   b"axis y" in got[3][2] and abs(float(got[3][1][1][3]) - 0.75 / math.sqrt(1.01)) < 1e-15, got)
rc = subprocess.run("gh-directed -a --threads 4 < /dev/null", shell=True,
                    stderr=subprocess.PIPE).returncode
ok("--threads 4: a usage error (exit 2)", rc == 2, rc)
finish()
