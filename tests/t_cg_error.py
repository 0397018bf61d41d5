"""CG's stopping test bounds the error of k_eff, and auto does not keep CG
on a network it cannot solve in reasonable time (issue 23, items 10 and
12).  A chain of n spheres along x with random series resistances R_k (1 to 10 ohm-like units):
q_in = (T_in - T_out) / sum R_k exactly, so k_eff = L / (A sum R_k)
(here L = n a, A = a^2, theta units), an answer computed without any
solver.  Jacobi CG on a chain needs about n iterations (the coarse
correction: 801 at n = 5000, 3.8e-4 off at 200); a residual of 1e-8 left
the old CG 1.9e-4 off with status ok."""
import random

from common import ok, tsv, tsv_frame, finish
import ghtsv

a = 1e-3


def chain(n):
    rnd = random.Random(7)
    R = [10 ** rnd.uniform(0, 1) for _ in range(n - 1)]
    pts = [(k * a, 0.0, 0.0) for k in range(n)]
    frame = tsv_frame([ghtsv.particles(pts, a / 2),
                       ghtsv.edges([(k, k + 1) for k in range(n - 1)], pts, R)],
                      {"timestep": "1"})
    return frame, n * a / (a * a * sum(R))


# auto picks CG from 20000 particles
frame, k_exact = chain(20000)
rows, err = tsv("gh-read -f tsv | gh-solve -x", frame)
r = rows[0]
ok("chain, --solver auto: solved by CHOLMOD after CG's budget (solver column)",
   r["solver"] == "cholmod" and r["status"] == "ok", r)
# the chain's condition number (about n^2 times the contrast) leaves any
# solve in doubles about 1e-9 off: CHOLMOD is 9.6e-10 off here
ok("chain, --solver auto: k_eff = L / (A sum R) to 1e-8",
   abs(r["k_eff"] - k_exact) <= 1e-8 * k_exact, (r["k_eff"], k_exact))
ok("chain, --solver auto: the fallback says so on stderr",
   "solved by CHOLMOD" in (err.decode() if isinstance(err, bytes) else err), err)

frame, k_exact = chain(5000)     # CG itself: about n iterations
for tol in (1e-6, 1e-8):
    rows, _ = tsv("gh-read -f tsv | gh-solve -x --solver cg --tol %g" % tol, frame)
    r = rows[0]
    e = abs(r["k_eff"] - k_exact) / k_exact
    ok("chain, --solver cg --tol %g: status ok and k_eff within --tol (%.1e)" % (tol, e),
       r["status"] == "ok" and e <= tol, r)
rows, _ = tsv("gh-read -f tsv | gh-solve -x --solver cg --tol 1e-8 --maxit 200", frame)
r = rows[0]
ok("chain, --solver cg --maxit 200: not converged is said (status maxit)",
   r["status"] == "maxit" and abs(r["k_eff"] - k_exact) > 1e-8 * k_exact, r)
finish()
