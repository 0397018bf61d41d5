"""CG iterations per implicit step on the bundled 6000-sphere sample (paper
network, plates along z, rho cp = 2e6 J/(m^3 K)): the matrix 1.5 C/h + L_FF of
the fixed-coefficient BDF2 for steps h from 1e-3 s to 10 s (lambda_1 h from
4e-5 to 0.4), Jacobi-preconditioned CG to ||b - A x|| <= 1e-10 ||b||, started
from 0 and from the extrapolation 2 T_n - T_n-1 (the warm start proposed for
gh-transient), over five steps from the start of a heating run.
Also prints nnz(A): a CG iteration costs about 2 nnz(A) flops plus the
Jacobi scaling; compare with a CHOLMOD solve, about 4 nnz(factor)
(0.81 M at 6000 spheres, README's gh-solve measurements).
  python3 bench/transient/cg.py net.tsv     (net.tsv as for diffusivity.py)
"""
import os
import sys

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests"))
import ghnet  # noqa: E402
import ghtsv  # noqa: E402


def pcg(A, b, x0, d, tol=1e-10, maxit=10000):
    x = x0.copy()
    r = b - A @ x
    z = r / d
    p = z.copy()
    rz = r @ z
    nb = np.linalg.norm(b)
    for k in range(maxit):
        if np.linalg.norm(r) <= tol * nb:
            return x, k
        Ap = A @ p
        a = rz / (p @ Ap)
        x += a * p
        r -= a * Ap
        z = r / d
        rz2 = r @ z
        p = z + (rz2 / rz) * p
        rz = rz2
    return x, maxit


def main():
    with open(sys.argv[1]) as f:
        fr = ghtsv.read(f)[0]
    P, E = fr["tables"]["particles"], fr["tables"]["edges"]
    n = len(P["r"])
    r = np.array(P["r"])
    role = np.array(P["role_z"])
    Tz = np.array(P["T_z"])
    L = ghnet.laplacian(n, np.array(E["i"]), np.array(E["j"]), 1 / np.array(E["R"]))
    S = ghnet.System(L, ghnet.capacity(r, 2500.0, 800.0), role == 0, np.where(role != 0, Tz, Tz[role == -1][0]))
    C = S.CF
    TF0 = np.full(len(S.F), Tz[role == -1][0])
    print("# %d free particles, nnz(L_FF) = %d" % (len(C), S.LFF.nnz))
    print("h\tlambda1_h\tit_cold_mean\tit_warm_mean\tit_warm_list")
    for h in (1e-3, 1e-2, 1e-1, 1.0, 10.0):
        A = (sp.diags(1.5 * C / h) + S.LFF).tocsr()
        d = A.diagonal()
        Ab = (sp.diags(C / h) + S.LFF).tocsr()
        T, _ = pcg(Ab, C / h * TF0 + S.f, TF0, Ab.diagonal())
        Tm = TF0
        cold, warm = [], []
        for q in range(5):
            b = C / h * (2 * T - 0.5 * Tm) + S.f
            _, kc = pcg(A, b, np.zeros_like(T), d)
            x, kw = pcg(A, b, 2 * T - Tm, d)
            cold.append(kc)
            warm.append(kw)
            Tm, T = T, x
        print("%g\t%.3g\t%.1f\t%.1f\t%s" % (h, h * 0.0383, np.mean(cold), np.mean(warm),
                                             ",".join(map(str, warm))))


if __name__ == "__main__":
    main()
