"""What accuracy costs in time: gh-transient against exact solutions.

For every problem, scheme and step (and the adaptive BDF2 at several
tolerances, including the default), runs gh-transient on the problem's frame
(median wall time of REPEAT runs, the whole pipeline from the stored stream),
takes the max error over output times and free particles against the exact
solution (ghnet, independent of the tool), and states the time as a ratio
against a baseline run in the same command: gh-solve on the same frame (one
steady solve: "this transient costs N steady solves").

Problems: chain (50 free particles between a hot and a cold end, exact sine
series), chain200, and the LIGGGHTS block of tests/data/heat (network=liggghts,
exact by eigen-decomposition).  Writes TSV on stdout:
  problem scheme setting max_err seconds ratio_to_steady steps factorisations
  python3 bench/transient/tool_bench.py [REPEAT] > bench/transient/results/tool.tsv
gh-transient, gh-solve, gh-read, gh-neighbors, gh-resist from PATH.
"""
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "tests"))
import ghnet  # noqa: E402
import ghtsv  # noqa: E402
import liggghts_check  # noqa: E402

REPEAT = int(sys.argv[1]) if len(sys.argv) > 1 else 3
MAT = "--set solid.rho=2500 --set solid.cp=800"
R0 = 3e-4                                   # chain particles: C = 2.262e-4 J/K


def sh(cmd, data=None):
    p = subprocess.run(cmd, shell=True, input=data, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode:
        raise RuntimeError("%s: %s" % (cmd, p.stderr.decode()))
    return p.stdout


def timed(cmd, path):
    ts = []
    out = None
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        out = sh(cmd.replace("{in}", path))
        ts.append(time.perf_counter() - t0)
    return out, statistics.median(ts)


def chain_problem(m, g=1e-3):
    n = m + 2
    x = [q * 2 * R0 for q in range(n)]
    P = ("particles", [("id", "i64", list(range(1, n + 1))), ("type", "i32", [1] * n),
                       ("x", "f64", x), ("y", "f64", [0.0] * n), ("z", "f64", [0.0] * n),
                       ("r", "f64", [R0] * n)])
    cols = {k: [] for k in ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind", "R")}
    for i in range(n - 1):
        for k, v in (("i", i), ("j", i + 1), ("d", 2 * R0), ("h", -1e-9), ("rc", 0.0), ("nx", 1.0),
                     ("ny", 0.0), ("nz", 0.0), ("kind", 1), ("R", 1 / g)):
            cols[k].append(v)
    ty = {"i": "i32", "j": "i32", "kind": "u8"}
    E = ("edges", [(k, ty.get(k, "f64"), v) for k, v in cols.items()])
    import io
    s = io.StringIO()
    ghtsv.write_frame(s, [P, E], {"timestep": "0"})
    C = ghnet.capacity(R0, 2500.0, 800.0)
    lam1 = 2 * g / C * (1 - math.cos(math.pi / (m + 1)))
    tau = 1 / lam1
    times = [tau * f for f in (0.01, 0.03, 0.1, 0.3, 1, 3)]
    exact = [ghnet.chain_exact(m, g, C, 393.0, 293.0, 293.0, t) for t in times]
    hold = "--t0 293 --hold 'x<%r:393' --hold 'x>%r:293'" % (0.5 * R0 - R0, x[-1] + R0 - 0.5 * R0)
    free = slice(1, n - 1)
    return s.getvalue().encode(), "gh-read -f tsv", hold, times, exact, free, tau, "-x"


def block_problem():
    p = liggghts_check.params()
    fr = ghnet.read_dump(os.path.join(liggghts_check.HEAT, "heat_dt1.dump.gz"))
    S, held, _ = liggghts_check.setup(fr[0], p)
    TF0 = fr[0][1]["f_Temp"][~held]
    times = [0.1, 0.25, 0.5, 1, 2, 4, 8]
    exact = S.exact(TF0, times)
    tau = 1 / S.eig()[0].min()
    data = sh("gh-read --first %s | gh-neighbors --set network=liggghts | gh-resist --set network=liggghts"
              % os.path.join(liggghts_check.HEAT, "heat_dt1.dump.gz"))
    hold = "--t0 %s --hold '%s' --hold '%s'" % (p["t0"], p["hold.hot"], p["hold.cold"])
    return data, None, hold, times, exact, ~held, tau, "-z"


def main():
    w = tempfile.mkdtemp()
    print("problem\tscheme\tsetting\tmax_err\tseconds\tratio_to_steady\tsteps\tfactorisations")
    for name, mk in (("chain", lambda: chain_problem(50)), ("chain200", lambda: chain_problem(200)),
                     ("block", block_problem)):
        data, reader, hold, times, exact, free, tau, ax = mk()
        path = os.path.join(w, name + ".gh")
        with open(path, "wb") as f:
            f.write(sh(reader, data) if reader else data)
        _, base = timed("gh-solve %s < {in}" % ax, path)
        tl = ",".join("%.17g" % t for t in times)
        runs = [("bdf2", "--tol %g" % tol, "tol=%g" % tol) for tol in (1.0, 0.1, 0.01, 1e-3)]
        runs.append(("bdf2", "", "default"))
        for scheme in ("be", "cn", "bdf2"):
            for k in (4, 6, 8, 10):
                dt = tau * 2.0 ** -k
                runs.append((scheme, "--scheme %s --dt %.17g" % (scheme, dt), "dt=tau/%d" % 2 ** k))
        for scheme, args, setting in runs:
            cmd = "gh-transient %s %s --times %s %s -o %s/rows.tsv < {in} | gh-cat -t particles" % (
                MAT, hold, tl, args, w)
            out, sec = timed(cmd, path)
            rows = ghtsv.read_tsv(open(os.path.join(w, "rows.tsv")).readlines())
            # gh-cat -t particles: one header (frame id type ...), then the
            # rows of every frame, the frame number first
            lines = out.decode().splitlines()
            head = lines[0].split("\t")
            kF, kT = head.index("frame"), head.index("T")
            byframe = {}
            for ln in lines[1:]:
                c = ln.split("\t")
                byframe.setdefault(int(c[kF]), []).append(float(c[kT]))
            if len(byframe) != len(exact):
                raise RuntimeError("%s %s: %d frames for %d times" % (name, setting, len(byframe), len(exact)))
            err = max(float(np.abs(np.array(byframe[f])[free] - e).max())
                      for f, e in zip(sorted(byframe), exact))
            print("%s\t%s\t%s\t%.4g\t%.4g\t%.3g\t%d\t%d" % (
                name, scheme, setting, err, sec, sec / base, int(rows[-1]["steps"]), int(rows[-1]["factorisations"])))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
