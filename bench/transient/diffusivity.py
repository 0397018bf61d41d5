"""Effective diffusivity from a heating run against k_eff / ((1 - n) rho cp).

The run: gh-solve's plates along AXIS (inlet at T_in, outlet at T_out), every
other particle starting at T_out; at t = 0 the inlet plate is switched on.
For a uniform slab of length L with both faces held, the capacity-weighted
mean temperature of the interior approaches its steady value as
    theta_inf - theta(t) = (T_in - T_out) sum_{n odd} 4/(n^2 pi^2) exp(-n^2 lambda_1 t),
    lambda_1 = pi^2 D / L^2,
so after t ~ 1/lambda_1 (the n = 3 term is then e^-8 of the first) a straight
line through log(theta_inf - theta) gives lambda_1 and D_fit = lambda_1 L^2 / pi^2.
The fit window: theta_inf - theta between 25 % and 0.5 % of (T_in - T_out)/2.
The run here is this directory's reference BDF2 (ghnet, adaptive, tol 1e-4 of
the span); lambda_1 is also computed directly (scipy eigsh, shift-invert) as a
check of the fit.  Compared with D = k_eff / ((1 - n) rho cp), k_eff from
gh-solve (L the box length, gh-solve's default), n the porosity of the same
tight box (gh-stats --sample), rho cp of the scene.

Input: the gh-cat view of `gh-solve -AXIS --temps` (edges with R, particles
with T_AXIS and role_AXIS), the gh-solve row, and the porosity:
  gh-read tests/data/iso_N6000_s3_iso1500kPa.dump.gz | gh-neighbors | gh-resist |
      gh-solve -z --temps -o solve.tsv | gh-cat > net.tsv
  python3 bench/transient/diffusivity.py net.tsv solve.tsv POROSITY [rho cp]
"""
import math
import os
import sys

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests"))
import ghnet  # noqa: E402
import ghtsv  # noqa: E402


def fit_lambda(times, theta, theta_inf, half_span):
    """least squares of log(theta_inf - theta) on t over the window"""
    u = theta_inf - np.asarray(theta)
    m = (u < 0.25 * half_span) & (u > 0.005 * half_span)
    t = np.asarray(times)[m]
    y = np.log(u[m])
    A = np.c_[t, np.ones_like(t)]
    (s, c), *_ = np.linalg.lstsq(A, y, rcond=None)
    return -s, int(m.sum())


def heating(S, TF0, span, lam1_guess, tol_frac=1e-4):
    """mean temperature of the free particles over 0 .. 6/lambda_1"""
    times = list(np.linspace(0.0, 6.0 / lam1_guess, 121)[1:])
    out, cnt = S.adaptive_bdf2(TF0, times, tol_frac * span, span)
    w = S.CF / S.CF.sum()
    return times, [float(w @ T) for T in out], cnt


def lambda1(S):
    """smallest eigenvalue of C^-1/2 L_FF C^-1/2 by shift-invert"""
    s = 1.0 / np.sqrt(S.CF)
    M = scipy.sparse.diags(s) @ S.LFF @ scipy.sparse.diags(s)
    w = scipy.sparse.linalg.eigsh(M.tocsc(), k=1, sigma=0.0, which="LM",
                                  return_eigenvectors=False)
    return float(w[0])


def main():
    net, solve, poro = sys.argv[1], sys.argv[2], float(sys.argv[3])
    rho = float(sys.argv[4]) if len(sys.argv) > 4 else 2500.0
    cp = float(sys.argv[5]) if len(sys.argv) > 5 else 800.0
    with open(net) as f:
        fr = ghtsv.read(f)[0]
    with open(solve) as f:
        row = ghtsv.read_tsv(f.readlines())
    row = {k: v[0] for k, v in row.items()} if isinstance(row, dict) else row[0]
    axis = row["axis"]
    k_eff = float(row["k_eff"])
    L = float(row["length"])
    P = fr["tables"]["particles"]
    E = fr["tables"]["edges"]
    n = len(P["r"])
    r = np.array(P["r"], dtype=float)
    role = np.array(P["role_" + axis], dtype=int)
    Tz = np.array(P["T_" + axis], dtype=float)
    I = np.array(E["i"], dtype=int)
    J = np.array(E["j"], dtype=int)
    G = 1.0 / np.array(E["R"], dtype=float)
    Lap = ghnet.laplacian(n, I, J, G)
    C = ghnet.capacity(r, rho, cp)
    held = role != 0
    T_in, T_out = Tz[role == 1][0], Tz[role == -1][0]
    span = T_in - T_out
    # gh-solve removes particles not connected to a plate: keep them free but
    # they do not matter for the mean (their T stays T_out; excluded below)
    S = ghnet.System(Lap, C, ~held, np.where(held, Tz, T_out))
    TF0 = np.full(len(S.F), T_out)
    steady = S.steady()
    dsteady = np.abs(steady - Tz[S.F]).max()
    lam_e = lambda1(S)
    times, theta, cnt = heating(S, TF0, span, lam_e)
    w = S.CF / S.CF.sum()
    theta_inf = float(w @ steady)
    lam_f, npts = fit_lambda(times, theta, theta_inf, span / 2)
    D_fit = lam_f * L * L / math.pi ** 2
    D_eig = lam_e * L * L / math.pi ** 2
    D_pred = k_eff / ((1 - poro) * rho * cp)
    print("# %s: %d particles, %d edges, %d held (%d inlet, %d outlet); rho %g, cp %g"
          % (os.path.basename(net), n, len(G), held.sum(), (role == 1).sum(), (role == -1).sum(), rho, cp))
    print("# steady state of the network (spsolve) against gh-solve --temps: max |dT| = %.3g K" % dsteady)
    print("# heating run: %d steps, %d factorisations; fit over %d of 120 output times"
          % (cnt["steps"], cnt["factorisations"], npts))
    print("axis\tk_eff\tporosity\tL\tlambda1_fit\tlambda1_eig\tD_fit\tD_eig\tD_pred\tD_fit_over_pred")
    print("%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.4f"
          % (axis, k_eff, poro, L, lam_f, lam_e, D_fit, D_eig, D_pred, D_fit / D_pred))


if __name__ == "__main__":
    main()
