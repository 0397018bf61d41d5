"""Random perturbation tests: a hundred random packings and scenes through
the whole pipeline; every printed number finite, heat balance to 1e-9,
temperatures within [T_out, T_in]."""
import math
import random

import os

from common import ok, run, tsv_frame, finish, TMP
import ghtsv

rnd = random.Random(2026)
gases = ["air", "helium", "nitrogen", "argon", "vacuum"]
bad = []
worst_balance = 0.0
n_ok = 0
n_refused = 0
for case in range(100):
    n = rnd.randint(30, 250)
    rmin = 10 ** rnd.uniform(-5, -2)
    ratio = rnd.choice([1, 1.2, 2, 10])
    box = rmin * (n ** (1 / 3)) * rnd.uniform(1.2, 2.5) * (1 + ratio) / 2
    pts = [tuple(rnd.uniform(0, box) for _ in range(3)) for _ in range(n)]
    r = [rmin * rnd.uniform(1, ratio) for _ in range(n)]
    scene = "--set gas=%s --set solid.k=%r --set gas.pressure=%r --set temperature=%r" % (
        rnd.choice(gases), 10 ** rnd.uniform(-1, 2.5), 10 ** rnd.uniform(1, 6), rnd.uniform(200, 1500))
    if rnd.random() < 0.3:
        scene += " --set contact.radius=hertz"
    solver = rnd.choice(["cholmod", "cg --tol 1e-13"])
    text = tsv_frame([ghtsv.particles(pts, r)], {"timestep": str(case)})
    kfile = os.path.join(TMP, "random_k.tsv")
    cmd = ("gh-read -f tsv | gh-neighbors %s | gh-resist %s | gh-solve -a --solver %s --temps -o %s"
           " 2>/dev/null | gh-cat" % (scene, scene, solver, kfile))
    out, err = run(cmd, text, check=False)
    frames = ghtsv.read(out.decode().splitlines(True))
    rows = [l.rstrip("\n").split("\t") for l in open(kfile)][1:] if os.path.exists(kfile) else []
    if not frames and "need k_s > k_f" in err and len(err.strip().splitlines()) == 1:
        n_refused += 1     # solid.k below the gas: outside the models' range, refused
        continue
    if len(rows) != 3 or not frames:
        bad.append((case, "no output", err[:200]))
        continue
    nums = [float(v) for row in rows for k, v in enumerate(row[:17]) if k not in (2, 11, 15)]  # axis, solver, status
    if any(row[15] == "maxit" for row in rows):
        bad.append((case, "CG stopped at maxit", [row[15] for row in rows]))
        continue
    if not all(math.isfinite(v) for v in nums):
        bad.append((case, "non-finite", rows))
        continue
    fr = frames[0]
    good = True
    for row in rows:
        kq, qin, qout, L = float(row[3]), float(row[4]), float(row[5]), float(row[9])
        if qin > 0:
            bal = abs(qin - qout) / qin
            worst_balance = max(worst_balance, bal)
            good &= bal < 1e-9
        else:
            good &= kq == 0 and qin == 0
        ax = row[2]
        T = fr["tables"]["particles"]["T_" + ax]
        tin, tout = 293.0, 293.0 - 400 * L
        good &= all(tout - 1e-9 * 293 <= t <= tin + 1e-9 * 293 for t in T)
        good &= all(math.isfinite(v) for col in fr["tables"]["edges"].values() for v in col)
    if good:
        n_ok += 1
    else:
        bad.append((case, "balance or maximum principle", rows))
ok("100 random packings and scenes: finite, balanced to 1e-9, maximum principle "
   "(worst balance %.2g)" % worst_balance, not bad, bad[:3])
ok("the scenes with solid.k below the gas (%d) refused, naming k_s > k_f" % n_refused,
   n_ok + n_refused == 100 and n_refused < 20, (n_ok, n_refused))
finish()
