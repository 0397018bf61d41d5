"""Error of backward Euler, Crank-Nicolson and BDF2 against exact solutions,
per step: the table the bench will show for gh-transient.

Problems (all: a hot plate at 393 K, a cold one at 293 K, free particles
starting at 293 K, i.e. a temperature jump of 100 K at t = 0):
  small   5 particles, 6 edges of different conductances and capacities, one
          end held hot, one cold: exact by scipy.linalg.expm of the augmented
          matrix;
  chain   a 1-D chain of 50 free particles between a hot and a cold end
          (g = 1e-3 W/K, C = 2.26e-4 J/K, the size of the block's spheres):
          exact from the sine eigenvectors (ghnet.chain_exact);
  block   the 305-sphere LIGGGHTS block of tests/data/heat (network=liggghts):
          exact by eigen-decomposition.
Output times: small and chain at tau * (0.01 0.03 0.1 0.3 1 3), tau the
slowest time constant; block at LIGGGHTS' snapshots (0.1 ... 8 s).  Every
output time is reached exactly (the last step of an interval shortened).
Error: max over output times and free particles of |T - T_exact| (K).
Columns: problem scheme dt dt_over_tau steps factorisations max_err order
seconds (Python, for the ratios only; the C tool will be measured in bench/).
  /usr/bin/python3 bench/transient/schemes.py > bench/transient/results/schemes.tsv
"""
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ghnet  # noqa: E402
import liggghts_check  # noqa: E402


def small():
    I = np.array([0, 1, 2, 3, 1, 0])
    J = np.array([1, 2, 3, 4, 3, 2])
    G = np.array([2e-3, 5e-4, 1e-3, 3e-3, 2.5e-4, 1e-4])
    C = np.array([2e-4, 1e-4, 4e-4, 2e-4, 3e-4])
    L = ghnet.laplacian(5, I, J, G)
    free = np.array([False, True, True, True, False])
    Th = np.array([393.0, 293, 293, 293, 293.0])
    S = ghnet.System(L, C, free, Th)
    TF0 = np.full(3, 293.0)
    tau = 1 / S.eig()[0].min()
    times = [tau * f for f in (0.01, 0.03, 0.1, 0.3, 1, 3)]
    exact = [S.exact_expm(TF0, t) for t in times]
    return S, TF0, times, exact, tau


def chain(m=50, g=1e-3, C=2.26e-4):
    n = m + 2
    I, J, G = ghnet.chain(n, g, C)
    L = ghnet.laplacian(n, I, J, G)
    free = np.ones(n, dtype=bool)
    free[0] = free[-1] = False
    Th = np.full(n, 293.0)
    Th[0] = 393.0
    S = ghnet.System(L, np.full(n, C), free, Th)
    TF0 = np.full(m, 293.0)
    lam_min = 2 * g / C * (1 - math.cos(math.pi / (m + 1)))
    tau = 1 / lam_min
    times = [tau * f for f in (0.01, 0.03, 0.1, 0.3, 1, 3)]
    exact = [ghnet.chain_exact(m, g, C, 393.0, 293.0, 293.0, t) for t in times]
    return S, TF0, times, exact, tau


def block():
    p = liggghts_check.params()
    fr = ghnet.read_dump(os.path.join(liggghts_check.HEAT, "heat_dt1.dump.gz"))
    S, held, _ = liggghts_check.setup(fr[0], p)
    TF0 = fr[0][1]["f_Temp"][~held]
    times = [0.1, 0.25, 0.5, 1, 2, 4, 8]
    exact = S.exact(TF0, times)
    tau = 1 / S.eig()[0].min()
    return S, TF0, times, exact, tau


PROBLEMS = {"small": small, "chain": chain, "block": block}


def main():
    print("problem\tscheme\tdt\tdt_over_tau\tsteps\tfactorisations\tmax_err\torder\tseconds")
    for name, mk in PROBLEMS.items():
        S, TF0, times, exact, tau = mk()
        lmax = S.lambda_max()
        print("# %s: %d free, tau = %.6g s, lambda_max = %.6g 1/s (explicit limit %.3g s)"
              % (name, len(TF0), tau, lmax, 2 / lmax))
        for scheme in ("be", "cn-plain", "cn", "bdf2"):
            prev = None
            for k in range(1, 12):
                dt = tau * 2.0 ** -k
                t0 = time.perf_counter()
                out, nfac, nst = S.integrate(scheme, TF0, times, dt)
                sec = time.perf_counter() - t0
                err = max(np.abs(o - e).max() for o, e in zip(out, exact))
                order = math.log2(prev / err) if prev and err > 0 else float("nan")
                prev = err
                print("%s\t%s\t%.6g\t%.6g\t%d\t%d\t%.4g\t%.2f\t%.3g"
                      % (name, scheme, dt, dt / tau, nst, nfac, err, order, sec))


def stiff():
    """Outputs only late (tau/4, tau/2, tau) and large steps: the stiff case
    of big packings (lambda_max tau grows as the sample's side squared).
    Crank-Nicolson is A- but not L-stable: the modes excited by the jump at
    the held particles decay as |(1 - h lambda/2)/(1 + h lambda/2)|^n, about
    1 for h lambda >> 1, and ring; the Rannacher start ('cn': the first
    step as two backward Euler half steps) damps them."""
    print("# stiff: outputs at tau/4, tau/2, tau only")
    print("problem\tscheme\tdt_over_tau\th_lambda_max\tsteps\tmax_err")
    for name, mk in (("chain200", lambda: chain(200)), ("block", block)):
        S, TF0, _, _, tau = mk()
        late = [tau * f for f in (0.25, 0.5, 1)]
        if name == "block":
            ex = S.exact(TF0, late)
        else:
            ex = [ghnet.chain_exact(200, 1e-3, 2.26e-4, 393.0, 293.0, 293.0, t) for t in late]
        for sch in ("be", "cn-plain", "cn", "bdf2"):
            for k in (3, 5, 7, 9):
                dt = tau * 2.0 ** -k
                out, nf, ns = S.integrate(sch, TF0, late, dt)
                err = max(np.abs(o - e).max() for o, e in zip(out, ex))
                print("%s\t%s\t%.6g\t%.4g\t%d\t%.4g" % (name, sch, dt / tau, dt * S.lambda_max(), ns, err))


if __name__ == "__main__":
    main()
    stiff()
