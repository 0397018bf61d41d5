"""gh-solve and gh-directed on hostile input (issue 14, families 4 5 7 8):
no nan with exit 0, unwrapped periodic coordinates, methods that do not
fit the frame, options and plates out of range, domains that are not boxes.
Expected values are independent: the SC lattice answers of gh-physics(7)."""
import subprocess

from common import ok, close, run, tsv, tsv_frame, finish
import ghtsv
import ref


def proc(cmd, text):
    p = subprocess.run(cmd, shell=True, input=text.encode(), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def refused(name, cmd, text, pat, codes=(1,)):
    rc, out, err = proc(cmd, text)
    lines = [l for l in err.splitlines() if l.strip()]
    ok(name, rc in codes and pat in err and "nan" not in out and len(lines) == 1,
       "exit %d, stderr %r, stdout %r" % (rc, err[:300], out[:200]),
       want="exit %s and one line with %r" % (codes, pat))


a, R, n = 1e-3, 2.5, 4
pts = ref.lattice("sc", n - 1, a)
walled = tsv_frame([ghtsv.particles(pts, a / 2), ghtsv.bonds(pts, a, R)], {"timestep": "3"})
k_plates = n / (n - 1) / (R * a)

# family 4: T_in - T_out that rounds to 0 or overflows; k from the theta flows
rows, err = tsv("gh-read -f tsv | gh-solve -a --gradient 1e-15", walled)
ok("--gradient 1e-15: k_eff finite and = n/(n-1)/(R a)",
   all(abs(r["k_eff"] - k_plates) <= 1e-12 * k_plates for r in rows), rows)
ok("--gradient 1e-15: q_in = k A G (not 0, not nan)",
   all(abs(r["q_in"] - k_plates * r["area"] * 1e-15) <= 1e-9 * r["q_in"] for r in rows), rows)
refused("--tin 1e308 --tout -1e308: refused, T_in - T_out not finite",
        "gh-read -f tsv | gh-solve -x --tin 1e308 --tout -1e308", walled, "not a finite positive temperature difference")
rc, out, err = proc("gh-read -f tsv | gh-solve -z --tin 1e308 --gradient 1e308", walled)
ok("--tin 1e308 --gradient 1e308: T_out finite, row finite", rc == 0 and "nan" not in out and "inf" not in out,
   (rc, out, err))
# radii far below a nanometre: the same k (scale invariance), not nan
s = 1e-21
tiny = tsv_frame([ghtsv.particles([(x * s, y * s, z * s) for x, y, z in pts], a * s / 2),
                  ghtsv.bonds([(x * s, y * s, z * s) for x, y, z in pts], a * s, R)], {"timestep": "0"})
rows, _ = tsv("gh-read -f tsv | gh-solve -a", tiny)
ok("radii 5e-25 m: k = n/(n-1)/(R a s), finite", all(abs(r["k_eff"] - k_plates / s) <= 1e-9 * k_plates / s
                                                     for r in rows), rows)
rc, out, err = proc("gh-read -f tsv | gh-solve -a --tin 1e300 --gradient 1e300", walled)
ok("a heat that overflows is refused, never printed as inf", (rc == 1 and "not finite" in err) or
   (rc == 0 and "inf" not in out and "nan" not in out), (rc, out[:300], err))

# family 5: unwrapped coordinates (xu yu zu) give the R of the wrapped cell
# (a = 2^-10 m: the shifts by whole periods and back are exact in binary,
# so the edges normal to an axis stay exactly normal to it)
a = 2.0 ** -10
m, L = 4, 4 * a
cell = [(i * a + a / 2, j * a + a / 2, k * a + a / 2) for i in range(m) for j in range(m) for k in range(m)]
meta = {"timestep": "0", "boundary": "pp pp pp", "domain": "0 %r 0 %r 0 %r" % (L, L, L)}
wrapped = tsv_frame([ghtsv.particles(cell, a / 2), ghtsv.bonds(cell, a, 1.0, (L, L, L))], meta)
shift = [((p[0] + L * ((i % 3) - 1), p[1] + 2 * L * (i % 2), p[2] - L * ((i // 3) % 3)))
         for i, p in enumerate(cell)]
unwr = tsv_frame([ghtsv.particles(shift, a / 2), ghtsv.bonds(cell, a, 1.0, (L, L, L))], meta)
for mode in ("paired", "all"):
    r0, _ = tsv("gh-read -f tsv | gh-directed -a --mode " + mode, wrapped)
    r1, _ = tsv("gh-read -f tsv | gh-directed -a --mode " + mode, unwr)
    ok("unwrapped by whole periods, --mode %s: R = wrapped R, every axis" % mode,
       all(abs(x["R"] - y["R"]) <= 1e-12 * x["R"] and x["n_inlet"] == y["n_inlet"] for x, y in zip(r0, r1)),
       [(x["R"], y["R"]) for x, y in zip(r0, r1)])
close("wrapped periodic SC cell: R_z = 3/16 (16 chains of 3 cut at the face)", r0[2]["R"], 3 / 16, 1e-12)
r2, _ = tsv("gh-read -f tsv | gh-solve -a", unwr)
ok("gh-solve on the unwrapped cell: K_aa = 1/(R a)", all(abs(r["k_eff"] - 1 / a) <= 1e-12 / a for r in r2), r2)

aw, a = a, 1e-3
# family 7: a method that does not fit the frame
refused("--tensor --periodic xyz on a walled frame: refused",
        "gh-read -f tsv | gh-solve --tensor --periodic xyz", walled, "needs edges searched periodic")
refused("-x --periodic xyz on a walled frame: refused",
        "gh-read -f tsv | gh-solve -x --periodic xyz", walled, "this frame: none")
refused("--tensor --walls on a periodic frame: refused",
        "gh-read -f tsv | gh-solve --tensor --walls", wrapped, "the edges wrap across the periodic faces")
refused("-a --periodic none on a periodic frame: refused",
        "gh-read -f tsv | gh-solve -a --periodic none", wrapped, "--walls and --periodic none need a walled frame")
rows, _ = tsv("gh-read -f tsv | gh-solve --tensor --periodic xyz", wrapped)
ok("--periodic xyz on a periodic frame: accepted, K_xx = 1/(R a)", abs(rows[0]["k_xx"] - 1 / aw) <= 1e-12 / aw, rows)

# family 8: options and plates out of range
for arg in ("--tol 0", "--tol 1", "--tol 2", "--tol -1e-8"):
    refused("gh-solve %s: usage error" % arg, "gh-read -f tsv | gh-solve -x " + arg, walled, "--tol", (2,))
for arg in ("--mem-limit -5", "--mem-limit 0"):
    refused("gh-solve %s: usage error" % arg, "gh-read -f tsv | gh-solve -x " + arg, walled, "--mem-limit", (2,))
for b in ("layer:1", "touch:1e6", "layer:0.01"):
    for tool in ("gh-solve -z", "gh-directed -z"):
        refused("%s --boundary %s: every particle on a plate, refused" % (tool.split()[0], b),
                "gh-read -f tsv | %s --boundary %s" % (tool, b), walled, "puts every particle on a plate")
refused("gh-solve --tensor --boundary layer:1 (walls): every particle on a plate, refused",
        "gh-read -f tsv | gh-solve --tensor --boundary layer:1", walled, "puts every particle on a plate")
rows, _ = tsv("gh-read -f tsv | gh-solve -z --boundary layer:1e-4", walled)
ok("--boundary layer:1e-4 (one layer each side) accepted, k = n/(n-1)/(R a)",
   abs(rows[0]["k_eff"] - k_plates) <= 1e-12 * k_plates, rows)
two = ref.lattice("sc", 1, a)
rows, _ = tsv("gh-read -f tsv | gh-solve -z", tsv_frame([ghtsv.particles(two, a / 2), ghtsv.bonds(two, a, R)],
                                                       {"timestep": "0"}))
close("two layers, every particle on a plate but none on both: accepted, k = 2/(R a)",
      rows[0]["k_eff"], 2 / (R * a), 1e-12)
big = ref.lattice("sc", 7, a)
E = ghtsv.bonds(big, a, R)
E[1][-1] = ("R", "f64", [R * (1 + (k * 7919 % 13) / 4.0) for k in range(len(E[1][0][2]))])
rc, out, err = proc("gh-read -f tsv | gh-solve -z --solver cg --maxit 1",
                    tsv_frame([ghtsv.particles(big, a / 2), E], {"timestep": "0"}))
ok("CG stopped unconverged: a warning on stderr, status maxit",
   rc == 0 and "not converged" in err and "maxit" in out, (rc, err))

# domain metadata that is not a box
for dom in ("0 nan 0 1 0 1", "0 1 0 inf 0 1", "1 0 0 1 0 1", "0 1 0 1 0"):
    bad = tsv_frame([ghtsv.particles(cell, a / 2), ghtsv.bonds(cell, a, 1.0, (L, L, L))],
                    {"timestep": "0", "boundary": "pp pp pp", "domain": dom})
    for tool in ("gh-solve -x", "gh-directed -x", "gh-solve --tensor"):
        rc, out, err = proc("gh-read -f tsv | " + tool, bad)
        ok("domain '%s': %s refuses" % (dom, tool), rc == 1 and "domain" in err and not out.strip()
           and "nan" not in out, (rc, out[:100], err))

# the last guard: nothing non-finite on any row of the tools
rc, out, err = proc("gh-read -f tsv | gh-solve -a && gh-read -f tsv | gh-directed -a", walled)
ok("rows hold no nan or inf", rc == 0 and "nan" not in out.lower() and "inf" not in out.lower(), out)
finish()
