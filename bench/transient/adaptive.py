"""The proposed adaptive BDF2 (ghnet.System.adaptive_bdf2) against the exact
solutions of schemes.py: achieved max error over the output times against the
tolerance asked, steps, rejections, factorisations.
  /usr/bin/python3 bench/transient/adaptive.py > bench/transient/results/adaptive.tsv"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ghnet  # noqa: E402,F401
import schemes  # noqa: E402


def main():
    probs = dict(schemes.PROBLEMS)
    probs["chain200"] = lambda: schemes.chain(200)
    print("# ltol = 4 tol sqrt(tol / span), span = 100 K (ghnet.System.adaptive_bdf2)")
    print("problem\tvariant\ttol\tmax_err\terr_over_tol\tsteps\trejected\tfactorisations\th0\thlast\tseconds")
    for name, mk in probs.items():
        S, TF0, times, exact, tau = mk()
        if name == "chain200":
            exact = [ghnet.chain_exact(200, 1e-3, 2.26e-4, 393.0, 293.0, 293.0, t) for t in times]
        for tol in (1.0, 0.1, 0.01, 1e-3, 1e-4):  # span 100 K: 1e-2 .. 1e-6 of it
            for flc in (True, False):
                t0 = time.perf_counter()
                out, c = S.adaptive_bdf2(TF0, times, tol, 100.0, flc=flc)
                sec = time.perf_counter() - t0
                err = max(np.abs(o - e).max() for o, e in zip(out, exact))
                print("%s\t%s\t%g\t%.4g\t%.3g\t%d\t%d\t%d\t%.3g\t%.3g\t%.3g"
                      % (name, "fixed-coef" if flc else "variable-coef", tol, err, err / tol,
                         c["steps"], c["rejected"], c["factorisations"], c["h0"], c["hlast"], sec))


if __name__ == "__main__":
    main()
