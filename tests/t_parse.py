"""The dump parser's fast decimal path gives the correctly rounded double
(Python's float() is correctly rounded), for every shape of number."""
import os
import random

from common import ok, run, TMP, finish

rnd = random.Random(1)
lines, vals = [], []
fmts = ["%.10e", "%.6e", "%.15g", "%.17g", "%.3f", "%g", "%.12e", "%.16e", "%.1f"]
for i in range(20000):
    v = [rnd.choice(fmts) % (rnd.uniform(-1, 1) * 10 ** rnd.randint(-30, 30)) for _ in range(3)]
    r = "%.10e" % (rnd.uniform(0.1, 2) * 10 ** rnd.randint(-8, 3))
    lines.append(" ".join(v + [r]))
    vals.append([float(x) for x in v + [r]])
path = os.path.join(TMP, "fp.xyzr")
open(path, "w").write("\n".join(lines) + "\n")
out, _ = run("gh-read -f xyzr %s | gh-cat -t particles" % path)
rows = out.decode().split("\n")[1:-1]
bad = [(l, r) for l, r, v in zip(lines, rows, vals)
       if [float(c) for c in r.split("\t")[3:7]] != v]
ok("20000 decimals of every shape parse to the correctly rounded double", not bad and
   len(rows) == 20000, bad[:3])
finish()
