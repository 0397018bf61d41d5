"""gh-solve and gh-directed on samples periodic along some axes only
(boundary p p f, gh-physics(7)): an SC lattice periodic in x and y, walled
in z, with the answers known by hand: plates along z (k = n/(n-1)/(R a),
A the product of the periods), the macroscopic gradient along x and y
(k = 1/(R a)), --tensor's block, gh-directed unwrapped along x and y only."""

from common import ok, close, run, tsv, tsv_frame, finish
import ghtsv


a = 2.0 ** -10          # exact in binary
for n, R in ((4, 2.5), (5, 1.0)):
    L = n * a
    pts = [((i + 0.5) * a, (j + 0.5) * a, (k + 3) * a) for i in range(n) for j in range(n) for k in range(n)]
    meta = {"timestep": "0", "boundary": "pp pp ff",
            "domain": "0 %r 0 %r %r %r" % (L, L, -2 * a, (n + 8) * a)}   # z domain: not the sample's
    text = tsv_frame([ghtsv.particles(pts, a / 2), ghtsv.bonds(pts, a, R, (L, L, 0))], meta)
    rows, err = tsv("gh-read -f tsv | gh-solve -a", text)
    x, y, z = rows
    close("n=%d: k_z between plates = n/(n-1)/(R a) (wrap bonds in the network)" % n, z["k_eff"],
          n / (n - 1) / (R * a), 1e-12)
    close("n=%d: z: A = L_x L_y, the periods" % n, z["area"], L * L, 1e-15)
    close("n=%d: z: length = the tight box n a, not the domain" % n, z["length"], n * a, 1e-15)
    ok("n=%d: z: n^2 inlet and n^2 outlet particles" % n, z["n_inlet"] == n * n and z["n_outlet"] == n * n, z)
    for r in (x, y):
        close("n=%d: k_%s by the gradient = 1/(R a)" % (n, r["axis"]), r["k_eff"], 1 / (R * a), 1e-12)
        close("n=%d: %s: length = the period" % (n, r["axis"]), r["length"], L, 1e-15)
        close("n=%d: %s: area = period x walled extent" % (n, r["axis"]), r["area"], L * n * a, 1e-15)
        close("n=%d: %s: q_in = k G A" % (n, r["axis"]), r["q_in"], r["k_eff"] * 400 * r["area"], 1e-12)
        ok("n=%d: %s: k_bulk = k_eff (no plates)" % (n, r["axis"]), r["k_bulk"] == r["k_eff"], r)
    close("n=%d: z: k_bulk = 1/(R a) (linear field)" % n, z["k_bulk"], 1 / (R * a), 1e-12)
    ok("n=%d: no 'not supported' refusal" % n, "not supported" not in err, err)
    rows, err = tsv("gh-read -f tsv | gh-solve --tensor", text)
    t = rows[0]
    ok("n=%d: --tensor: method mixed, k_xx = k_yy = 1/(R a), k_xy = 0" % n, t["method"] == "mixed" and
       abs(t["k_xx"] - 1 / (R * a)) <= 1e-12 / (R * a) and abs(t["k_yy"] - 1 / (R * a)) <= 1e-12 / (R * a)
       and abs(t["k_xy"]) <= 1e-12 / (R * a), t)
    ok("n=%d: --tensor: the walled entries 0 and a message naming them" % n,
       t["k_zz"] == 0 and t["k_xz"] == 0 and t["k_yz"] == 0 and "not defined" in err and "(z)" in err
       and "gh-solve -z," in err, (t, err))
    rows, _ = tsv("gh-read -f tsv | gh-directed -a", text)
    for r in rows:
        # n^2 chains of n-1 bonds, the wrap bond cut along a periodic axis
        close("n=%d: gh-directed -%s: R = (n-1) R / n^2" % (n, r["axis"]), r["R"], (n - 1) * R / n ** 2, 1e-12)
    # the same lattice shifted by whole periods in x and y (unwrapped): same answers
    sh = [(p[0] + L * (i % 3 - 1), p[1] - 2 * L * (i % 2), p[2]) for i, p in enumerate(pts)]
    text2 = tsv_frame([ghtsv.particles(sh, a / 2), ghtsv.bonds(pts, a, R, (L, L, 0))], meta)
    r2, _ = tsv("gh-read -f tsv | gh-directed -a", text2)
    ok("n=%d: unwrapped along x, y: gh-directed R unchanged" % n,
       all(abs(p["R"] - q["R"]) <= 1e-12 * p["R"] for p, q in zip(rows, r2)), (rows, r2))
    s2, _ = tsv("gh-read -f tsv | gh-solve -a", text2)
    ok("n=%d: unwrapped along x, y: gh-solve k unchanged" % n,
       all(abs(p["k_eff"] - q["k_eff"]) <= 1e-12 * p["k_eff"] for p, q in zip((x, y, z), s2)), s2)

# a mixed frame needs its domain; a wrong forced mask is refused
pts = [((i + 0.5) * a, (j + 0.5) * a, k * a) for i in range(3) for j in range(3) for k in range(3)]
text = tsv_frame([ghtsv.particles(pts, a / 2), ghtsv.bonds(pts, a, 1.0, (3 * a, 3 * a, 0))],
                 {"timestep": "0", "boundary": "pp pp ff"})
out, err = run("gh-read -f tsv | gh-solve -x", text, check=False)
ok("mixed frame without a domain: refused with a message", not out and "needs the frame's domain" in err, err)
finish()
