"""gh-transient's replay of LIGGGHTS' heatTransfer_1 against LIGGGHTS itself.
python3 compare.py REPLAY.tsv FROZEN_DT1 FROZEN_DT2 MOVING > compare.tsv

REPLAY.tsv: gh-cat -t particles of gh-transient's output (one frame per
output time, column frame = output index); the dumps: LIGGGHTS' text dumps
(id type x y z radius f_Temp, sorted by id), frame k at t = k * 0.05 s.
Prints per time: the largest |T_gh - T_L| over the particles against the
frozen run at the example's step, LIGGGHTS' own Euler error estimate
2 max|T_dt - T_dt/2|, the deviation from the extrapolation
2 T_dt/2 - T_dt, and the deviations from the example as it is (moving
particles)."""
import gzip
import sys


def dump(path):
    op = gzip.open if path.endswith(".gz") else open
    with op(path, "rt") as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        n = int(lines[k + 3])
        cols = lines[k + 8].split()[2:]
        rows = [ln.split() for ln in lines[k + 9:k + 9 + n]]
        out.append({c: [float(r[q]) for r in rows] for q, c in enumerate(cols)})
        k += 9 + n
    return out


def replay(path):
    with open(path) as f:
        hdr = f.readline().rstrip("\n").split("\t")
        fi, ii, ti = hdr.index("frame"), hdr.index("id"), hdr.index("T")
        frames = {}
        for ln in f:
            v = ln.rstrip("\n").split("\t")
            frames.setdefault(int(v[fi]), {})[int(float(v[ii]))] = float(v[ti])
    return [frames[k] for k in sorted(frames)]


rep = replay(sys.argv[1])
l1, l2, mv = dump(sys.argv[2]), dump(sys.argv[3]), dump(sys.argv[4])
print("time\tmax_dev_frozen\teuler_estimate\tmax_dev_extrapolated\tmax_dev_moving\t"
      "mean_dev_moving\tT_range")
for k, T in enumerate(rep):
    ids = [int(v) for v in l1[k]["id"]]
    g = [T[i] for i in ids]
    a, b, m = l1[k]["f_Temp"], l2[k]["f_Temp"], mv[k]["f_Temp"]
    dev = max(abs(x - y) for x, y in zip(g, a))
    est = max(2 * abs(x - y) for x, y in zip(a, b))
    ext = max(abs(x - (2 * z - y)) for x, y, z in zip(g, a, b))
    dm = [abs(x - y) for x, y in zip(g, m)]
    print("%.17g\t%.3g\t%.3g\t%.3g\t%.3g\t%.3g\t%.6g" % (
        k * 0.05, dev, est, ext, max(dm), sum(dm) / len(dm), max(g) - min(g)))
