"""gh-transient --t0 column:NAME: a LIGGGHTS heat run replayed from its own
temperature field.  tests/data/replay: LIGGGHTS' heatTransfer_1 example
(examples/replay/run.sh), frozen after half the bed was set to 800 K, at the
example's step and at half of it; frames at t = 0, 0.1, 0.75 s.  The replay
starts from the first frame's f_Temp with nothing held: its temperatures
must match LIGGGHTS' within LIGGGHTS' own forward Euler error (estimated
from the two steps), and the extrapolation 2 T_dt/2 - T_dt closely; the
heat content is conserved (no held particle, no wall)."""
import gzip
import os

from common import ok, run, frames, DATA, finish

R = os.path.join(DATA, "replay")
NET = "--set network=liggghts --set solid.k=100"
MAT = "--set solid.rho=8000 --set solid.cp=10"


def dump(path):
    with gzip.open(path, "rt") as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        n = int(lines[k + 3])
        cols = lines[k + 8].split()[2:]
        rows = [ln.split() for ln in lines[k + 9:k + 9 + n]]
        out.append({c: [float(r[q]) for r in rows] for q, c in enumerate(cols)})
        k += 9 + n
    return out


l1 = dump(os.path.join(R, "heatgran_dt1.dump.gz"))
l2 = dump(os.path.join(R, "heatgran_dt2.dump.gz"))
T0 = l1[0]["f_Temp"]
ok("the data: half the bed at 800 K, half at 300 K (%d particles)" % len(T0),
   set(T0) == {300.0, 800.0} and abs(T0.count(800.0) - T0.count(300.0)) < 0.1 * len(T0))
net = "gh-read --first %s | gh-neighbors %s | gh-resist %s %s 2>/dev/null" % (
    os.path.join(R, "heatgran_dt1.dump.gz"), NET, NET, MAT)
out = frames(net + " | gh-transient --t0 column:f_Temp --times 0,0.1,0.75 --tol 1e-5 "
             "-o /dev/null")
ok("three output frames", len(out) == 3, len(out))
P0 = out[0]["tables"]["particles"]
ok("t = 0: T is the column f_Temp, particle by particle", P0["T"] == P0["f_Temp"] == T0)
ok("nothing held", not any(P0["held"]))
mean0 = sum(T0) / len(T0)      # equal radii and materials: the capacity-weighted mean
for q, t in ((1, 0.1), (2, 0.75)):
    T = out[q]["tables"]["particles"]["T"]
    a, b = l1[q]["f_Temp"], l2[q]["f_Temp"]
    est = max(2 * abs(x - y) for x, y in zip(a, b))
    dev = max(abs(x - y) for x, y in zip(T, a))
    ext = max(abs(x - (2 * z - y)) for x, y, z in zip(T, a, b))
    ok("t = %g s: |T - LIGGGHTS| %.3g K within LIGGGHTS' Euler error %.3g K" % (t, dev, est),
       0 < est and dev <= 1.05 * est + 1e-4)
    ok("t = %g s: |T - (2 T_dt/2 - T_dt)| = %.3g K < 1e-4 K" % (t, ext), ext < 1e-4)
    m = sum(T) / len(T)
    ok("t = %g s: heat conserved, mean T %.12g = %.12g" % (t, m, mean0), abs(m - mean0) < 1e-9 * mean0)
    ok("t = %g s: the field has moved (max |T - T0| %.3g K > 1 K)" % (t, max(abs(x - y) for x, y in zip(T, T0))),
       max(abs(x - y) for x, y in zip(T, T0)) > 1)

# the same start, replayed from a later frame: --t0 column from any frame
# (the state at 0.1 s run on by 0.65 s gives the state at 0.75 s)
net1 = "gh-read --from 24000 --to 24000 %s | gh-neighbors %s | gh-resist %s %s 2>/dev/null" % (
    os.path.join(R, "heatgran_dt1.dump.gz"), NET, NET, MAT)
o2 = frames(net1 + " | gh-transient --t0 column:f_Temp --times 0.65 --tol 1e-5 -o /dev/null")
T = o2[0]["tables"]["particles"]["T"]
a = l1[2]["f_Temp"]
est = max(2 * abs(x - y) for x, y in zip(a, l2[2]["f_Temp"]))
dev = max(abs(x - y) for x, y in zip(T, a))
ok("from t = 0.1 s by 0.65 s: LIGGGHTS' state at 0.75 s within %.3g K (%.3g)" % (est, dev),
   dev <= 1.05 * est + 1e-4 + 2 * est)

# holds without :T keep the initial (column) temperature
o3 = frames(net + " | gh-transient --t0 column:f_Temp --hold 'x>0.03' --times 0.1 --tol 1e-5 "
            "-o /dev/null")
P = o3[0]["tables"]["particles"]
held = [i for i, h in enumerate(P["held"]) if h]
ok("--hold 'x>0.03' without :T: %d held at their f_Temp" % len(held),
   held and all(P["T"][i] == T0[i] for i in held) and all(P["x"][i] + P["r"][i] > 0.03 for i in held))

# errors: one line each
_, err = run(net + " | gh-transient --t0 column:Temp --times 1 -o /dev/null", check=False)
ok("a column that is not there: one line naming the columns there",
   err.count("\n") == 1 and "no column 'Temp'" in err and "f_Temp" in err, err)
_, err = run(net + " | gh-transient --t0 column:type --times 1 -o /dev/null", check=False)
ok("--t0 column:type (1 K) is accepted as kelvin > 0", err == "", err)
_, err = run(net + " | gh-transient --t0 column:x --times 1 -o /dev/null", check=False)
ok("a column with temperatures <= 0 K: one line naming the particle",
   err.count("\n") == 1 and "particle" in err and "outside (0, 1e9] K" in err, err)
_, err = run(net + " | gh-transient --times 1 -o /dev/null", check=False)
ok("no hold, no plates, no column: usage error naming --t0 column:NAME",
   "--t0 column:NAME" in err, err)
finish()
