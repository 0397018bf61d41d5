"""--progress: frames done, CG's iterations and residual on stderr, at most a
line a second a tool; nothing when stderr is not a terminal and the flag is
absent; automatic when stderr is a terminal (a pty here)."""
import os
import pty
import random
import re
import subprocess
import time

from common import ok, run, REAL, TMP, finish

d = os.path.join(TMP, "progress")
os.makedirs(d, exist_ok=True)

# no flag, stderr a pipe: not a byte on stderr from any of the stages
_, err = run("gh-read %s %s | gh-neighbors | gh-resist | gh-solve -z --solver cg --temps -o /dev/null | "
             "gh-directed -z >/dev/null" % (REAL, REAL))
ok("no --progress, stderr not a terminal: stderr empty", err == "", repr(err[:200]))

# the flag: the last line of each stage says how many frames
_, err = run("gh-read --progress %s %s > %s/two.gh" % (REAL, REAL, d))
ok("gh-read --progress: the last line counts the frames read and written",
   re.search(r"^gh-read: 2 frames read, 2 written \([0-9.]+ s\)$", err, re.M), err)
for tool in ("gh-neighbors", "gh-resist | gh-solve -z", "gh-resist | gh-directed -z"):
    _, err = run("gh-neighbors < %s/two.gh | %s --progress > /dev/null" % (d, tool)
                 if tool != "gh-neighbors" else "gh-neighbors --progress < %s/two.gh > /dev/null" % d)
    name = tool.split()[-2] if "|" in tool else tool
    ok("%s --progress: '2 frames done' last" % name,
       re.search(r"^%s: 2 frames done \([0-9.]+ s\)$" % name, err.strip().split("\n")[-1]), err)
_, err = run("gh-read %s | gh-neighbors | gh-resist | gh-transient --progress --times 0:0.1:3 -z "
             "-o /dev/null > /dev/null" % REAL)
ok("gh-transient --progress: '1 frame done' last",
   re.search(r"^gh-transient: 1 frame done \([0-9.]+ s\)$", err.strip().split("\n")[-1]), err)

# a long CG solve: a chain of unequal spheres (badly conditioned, thousands
# of iterations): lines with iterations and residual, increasing, at most
# one a second (plus the last)
random.seed(5)
with open(os.path.join(d, "chain.xyzr"), "w") as fp:
    z, r0 = 0.0, 1e-3
    for i in range(16000):
        r = 1e-3 * (0.5 + random.random())
        if i:
            z += (r0 + r) * random.uniform(0.9, 0.999)
        fp.write("0 0 %.17g %.17g\n" % (z, r))
        r0 = r
run("gh-read -f xyzr %s/chain.xyzr | gh-neighbors | gh-resist > %s/chain.gh" % (d, d))
t0 = time.time()
_, err = run("gh-solve --progress -z --area 1e-6 --solver cg --tol 1e-9 < %s/chain.gh > %s/k.tsv" % (d, d))
wall = time.time() - t0
lines = err.strip().split("\n")
its = [(int(m.group(1)), float(m.group(2))) for m in
       (re.match(r"gh-solve: frame 0, axis z: CG iteration (\d+), residual (\S+) \(", s) for s in lines) if m]
ok("gh-solve --progress: every line is CG's or the last",
   len(its) == len(lines) - 1 and lines[-1].startswith("gh-solve: 1 frame done"), lines[:3])
if wall > 2.5:
    ok("a %.1f s CG solve reports its iterations" % wall, len(its) >= 1, lines)
ok("iterations increase, residuals are relative (< 1)",
   all(a[0] < b[0] for a, b in zip(its, its[1:])) and all(0 < r < 1 for _, r in its), its)
ok("at most a line a second (%d lines in %.1f s)" % (len(lines), wall), len(lines) <= wall + 1.5, lines)
with open(os.path.join(d, "k.tsv")) as fp:
    rows = fp.read().split("\n")
    hdr, row = rows[0].split("\t"), rows[1].split("\t")
n_it = int(row[hdr.index("iterations")])
ok("the last reported iteration is below the solve's count (%d)" % n_it,
   not its or its[-1][0] <= n_it, its[-1:])

# stderr a terminal, no flag: progress on by itself (the same long solve)
t0 = time.time()
master, slave = pty.openpty()
p = subprocess.Popen("gh-solve -z --area 1e-6 --solver cg --tol 1e-9 < %s/chain.gh > /dev/null" % d,
                     shell=True, stderr=slave)
os.close(slave)
out = b""
while True:
    try:
        b = os.read(master, 4096)
    except OSError:
        break
    if not b:
        break
    out += b
p.wait()
os.close(master)
out = out.decode()
wall = time.time() - t0
ok("stderr a terminal (%.1f s): progress without the flag" % wall, "CG iteration" in out and
   "1 frame done" in out if wall > 2 else out == "" or "CG iteration" in out, repr(out[:200]))
# a short run on a terminal stays quiet (nothing in the first second)
master, slave = pty.openpty()
p = subprocess.Popen("gh-read %s > /dev/null" % REAL, shell=True, stderr=slave)
os.close(slave)
out = b""
while True:
    try:
        b = os.read(master, 4096)
    except OSError:
        break
    if not b:
        break
    out += b
p.wait()
os.close(master)
ok("a short run on a terminal prints nothing", out == b"", repr(out))
finish()
