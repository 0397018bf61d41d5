#!/usr/bin/python3
"""Smoke test of the finite-element reference (bench/fem), seconds on a
coarse mesh. A counted skip when Debian's gmsh and dolfinx are not
importable (`make deps` does not install them: `make fem` does).

1. patch test: a simple cubic octant cell (r_c/r = 0.1) with k_f = k_s = 3
   conducts exactly k_s (the linear field is in the P2 space): |k - 3| < 1e-9.
2. the same cell in vacuum on a coarse mesh against its converged value
   0.28173 +- 0.0003 W/(m K) (bench/results/fem.tsv, Richardson over three
   levels to 61 k elements): the coarse P2 energy is an upper bound, and
   within 2 % of it.
3. the same two on the wedge (lattice.py --wedge: the half z <= y of the
   octant, bounded by the mirror plane y = z, half the area): k_s exactly,
   and the coarse vacuum k within 2 % above the octant's converged value.
"""
import os
import sys

try:
    import gmsh  # noqa: F401
    import dolfinx  # noqa: F401
except Exception:
    # the runner's python3 may not see Debian's modules: try Debian's own
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    print("skip fem smoke: no gmsh/dolfinx (apt-get install python3-gmsh python3-dolfinx-real, or make fem)")
    sys.exit(0)

os.environ["OMP_NUM_THREADS"] = "1"
here = os.path.dirname(os.path.abspath(__file__))
for cand in (os.path.join(here, "..", "..", "bench", "fem"),
             os.path.join(here, "..", "bench", "fem")):
    if os.path.exists(os.path.join(cand, "femcore.py")):
        sys.path.insert(0, cand)
        break
import femcore as fc  # noqa: E402
import lattice  # noqa: E402

K_CONV, K_CONV_ERR = 0.28173, 0.0003   # SC vacuum, r_c/r = 0.1, k_s = 3

fails = 0
geo, size, A, d = lattice.cell("sc", "contact", 0.1)
b = A / 2
kw = dict(hn_rel=0.2, grad=0.4, cw=0.8)

info = fc.keff(geo, [0, 0, 0], [b, b, b], 3.0, 3.0, True, 0.5, sizer_kw=kw,
               size_spheres=size)
err = abs(info["k"] - 3.0)
if err < 1e-9:
    print("ok fem patch test: k = %.15g (k_s 3, %d elements)" % (info["k"], info["elements"]))
else:
    print("FAIL fem patch test: k = %.15g, expected 3 (error %.3g)" % (info["k"], err))
    fails += 1

info = fc.keff(geo, [0, 0, 0], [b, b, b], 3.0, 0.0, False, 0.4,
               sizer_kw=dict(hn_rel=0.1, grad=0.3, cw=0.8), size_spheres=size)
k = info["k"]
if K_CONV - K_CONV_ERR <= k <= K_CONV * 1.02:
    print("ok fem sc vacuum 0.1: coarse k = %.6g, converged %.5g (%+.2f %%, %d elements)"
          % (k, K_CONV, 100 * (k / K_CONV - 1), info["elements"]))
else:
    print("FAIL fem sc vacuum 0.1: coarse k = %.6g, converged %.5g +- %.1g"
          % (k, K_CONV, K_CONV_ERR))
    fails += 1
for name, kf, gas, hmax, kw0, lo, hi in (
        ("patch test", 3.0, True, 0.5, kw, 3.0 - 1e-9, 3.0 + 1e-9),
        ("sc vacuum 0.1", 0.0, False, 0.4, dict(hn_rel=0.1, grad=0.3, cw=0.8),
         K_CONV - K_CONV_ERR, K_CONV * 1.02)):
    info = fc.keff(geo, [0, 0, 0], [b, b, b], 3.0, kf, gas, hmax, sizer_kw=kw0,
                   size_spheres=size, wedge=True)
    k = info["k"]
    if lo <= k <= hi:
        print("ok fem wedge %s: k = %.15g (in [%.15g, %.15g], %d elements)"
              % (name, k, lo, hi, info["elements"]))
    else:
        print("FAIL fem wedge %s: expected k in [%.15g, %.15g], got %.15g"
              % (name, lo, hi, k))
        fails += 1
sys.exit(1 if fails else 0)
