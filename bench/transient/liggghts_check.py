"""Reproduce the bundled LIGGGHTS heat runs (tests/data/heat) independently.

For each of the three runs (dt = 1e-3, 5e-4, 2.5e-4 s):
  - forward Euler in Python at LIGGGHTS' step, from the positions of the dump
    and the network=liggghts conductances: must match f_Temp to rounding;
  - the exact solution (eigen-decomposition of C^-1/2 L_FF C^-1/2, checked
    against scipy.linalg.expm): LIGGGHTS' Euler error per snapshot;
  - Richardson: the error estimated by halving, 2 (T_dt - T_dt/2), against
    the true error.
And the two lone pairs (pairs.dump): both contact-area branches, bit for bit.
Prints TSV tables; bench/transient/results/liggghts.tsv is its output.
  /usr/bin/python3 bench/transient/liggghts_check.py
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ghnet  # noqa: E402

HEAT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                    "tests", "data", "heat")


def params():
    p = {}
    with open(os.path.join(HEAT, "params.txt")) as f:
        for ln in f:
            if ln.startswith("#") or "=" not in ln:
                continue
            k, v = ln.split("=", 1)
            p[k.strip()] = v.strip()
    return p


def parse_hold(s):
    """'z>0.009490:393' -> (2, '>', 0.00949, 393.0)"""
    a = "xyz".index(s[0])
    op = s[1]
    v, T = s[2:].split(":")
    return (a, op, float(v), float(T))


def setup(frame, p):
    d = frame[1]
    x = np.c_[d["x"], d["y"], d["z"]]
    r = d["radius"]
    n = len(r)
    k = np.full(n, float(p["k"]))
    I, J, G = ghnet.liggghts_edges(x, r, k)
    L = ghnet.laplacian(n, I, J, G)
    C = ghnet.capacity(r, float(p["rho"]), float(p["cp"]))
    held, Th = ghnet.hold_mask(x, r, [parse_hold(p["hold.hot"]), parse_hold(p["hold.cold"])])
    S = ghnet.System(L, C, ~held, np.where(held, Th, float(p["t0"])))
    return S, held, (I, J, G)


def main():
    p = params()
    runs = {}
    for s in (1, 2, 4):
        runs[s] = ghnet.read_dump(os.path.join(HEAT, "heat_dt%d.dump.gz" % s))
    S, held, (I, J, G) = setup(runs[1][0], p)
    free = ~held
    TF0 = runs[1][0][1]["f_Temp"][free]
    n = len(held)
    deg = np.bincount(np.concatenate([I, J]), minlength=n)
    print("# %d spheres, %d contacts, %d held (%s, %s), %d free, %d without a contact"
          % (n, len(G), held.sum(), p["hold.hot"], p["hold.cold"], free.sum(), (deg == 0).sum()))
    lmax = S.lambda_max()
    w = S.eig()[0]
    print("# lambda_max(C^-1 L_FF) = %.6g 1/s: forward Euler stable below dt = 2/lambda_max = %.6g s;"
          " slowest mode 1/lambda_min = %.6g s" % (lmax, 2 / lmax, 1 / w.min()))
    times = [st * 1e-3 for st, _ in runs[1]]
    exact = S.exact(TF0, times)
    # an independent check of the exact solution
    e2 = S.exact_expm(TF0, 1.0)
    k1 = times.index(1.0)
    print("# exact by eigh against expm at t = 1 s: max |diff| = %.3g K" % np.abs(exact[k1] - e2).max())
    print("run\tdt\tstep\ttime\tmax_py_minus_liggghts\tmax_err\trms_err\tmax_richardson_est\tmean_free_T_exact")
    for s in (1, 2, 4):
        dt = 1e-3 / s
        T = TF0.copy()
        step = 0
        for q, (st, d) in enumerate(runs[s]):
            if st > step:
                T, _ = S.euler(T, dt, st - step)
                step = st
            lig = d["f_Temp"][free]
            t = st * dt
            ex = exact[times.index(round(t, 12))] if round(t, 12) in times else S.exact(TF0, [t])[0]
            err = lig - ex
            rich = float("nan")
            if s < 4:
                half = runs[2 * s][q][1]["f_Temp"][free]
                rich = np.abs(2 * (lig - half)).max()
            print("dt%d\t%.17g\t%d\t%.17g\t%.3g\t%.6g\t%.6g\t%.6g\t%.9f"
                  % (s, dt, st, t, np.abs(T - lig).max(), np.abs(err).max(),
                     math.sqrt((err ** 2).mean()), rich, ex.mean()))
    # the steady state the runs approach
    Ts = S.steady()
    print("# steady state: mean free T %.9f K; max |T(8 s) - T_steady| = %.4g K"
          % (Ts.mean(), np.abs(exact[-1] - Ts).max()))
    # the lone pairs: both branches of the contact area
    pr = ghnet.read_dump(os.path.join(HEAT, "pairs.dump.gz"))
    d = pr[0][1]
    x = np.c_[d["x"], d["y"], d["z"]]
    r = d["radius"]
    I, J, G = ghnet.liggghts_edges(x, r, np.full(4, 3.0))
    rho = np.where(d["type"] == 1, 2500.0, 5000.0)
    cp = np.where(d["type"] == 1, 800.0, 400.0)
    C = ghnet.capacity(r, rho, cp)
    held = np.array([True, False, True, False])
    Sp = ghnet.System(ghnet.laplacian(4, I, J, G), C, ~held, d["f_Temp"])
    T = d["f_Temp"][~held].copy()
    worst = 0.0
    for st, dd in pr[1:]:
        T, _ = Sp.euler(T, 1e-4, 1)
        worst = max(worst, np.abs(T - dd["f_Temp"][~held]).max())
    A_in = math.pi * min(r[0], r[1]) ** 2
    print("# pairs: A(1-2, centre inside) = pi r_min^2 = %.6g m^2, g = %.9g W/K; "
          "A(3-4) = %.6g m^2, g = %.9g W/K; 10 Euler steps, max |py - liggghts| = %.3g K"
          % (A_in, G[0], G[1] ** 2 / 36.0, G[1], worst))


if __name__ == "__main__":
    main()
