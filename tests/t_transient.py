"""gh-transient: exact solutions of small networks, the schemes' recurrences,
the steady limit against gh-solve, and LIGGGHTS' own heat conduction
(tests/data/heat, network=liggghts) to LIGGGHTS' explicit Euler error.

Every expected value is computed here, independently of the tool: closed
forms (one exponential; the 2x2 matrix exponential by Sylvester's formula),
the scalar recurrences of backward Euler, Crank-Nicolson with Rannacher's
start and BDF2 as man/gh-transient.1 defines them, a brute-force O(n^2)
contact search with LIGGGHTS 3.8.0's conductance, and the LIGGGHTS runs
themselves (forward Euler at dt, dt/2, dt/4).
"""
import gzip
import math
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, ".."))
from common import ok, close, run, frames, tsv, tsv_frame, REAL, DATA, finish  # noqa: E402
import common  # noqa: E402

HEAT = os.path.join(DATA, "heat")
RHO, CP = 2500.0, 800.0
MAT = "--set solid.rho=%g --set solid.cp=%g" % (RHO, CP)


def cap(r, rho=RHO, cp=CP):
    return rho * cp * 4.0 / 3.0 * math.pi * r ** 3


def section(name, fn):
    """run one group of checks; an exception is one FAIL, not the end"""
    try:
        fn()
    except Exception as e:  # noqa: BLE001
        ok(name, False, "%s: %s" % (type(e).__name__, str(e).splitlines()[0] if str(e) else ""))


def net_frame(x, r, edges, types=None, timestep=1):
    """particles on the x axis; edges (i, j, R)"""
    n = len(x)
    types = types or [1] * n
    P = ("particles", [("id", "i64", list(range(1, n + 1))), ("type", "i32", types),
                       ("x", "f64", x), ("y", "f64", [0.0] * n), ("z", "f64", [0.0] * n),
                       ("r", "f64", r)])
    cols = {k: [] for k in ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind", "R")}
    for i, j, R in edges:
        d = abs(x[j] - x[i])
        cols["i"].append(i); cols["j"].append(j); cols["d"].append(d)
        cols["h"].append(d - r[i] - r[j]); cols["rc"].append(0.0)
        cols["nx"].append(1.0 if x[j] > x[i] else -1.0); cols["ny"].append(0.0); cols["nz"].append(0.0)
        cols["kind"].append(1); cols["R"].append(R)
    types_ = {"i": "i32", "j": "i32", "kind": "u8"}
    E = ("edges", [(k, types_.get(k, "f64"), v) for k, v in cols.items()])
    return tsv_frame([P, E], {"timestep": str(timestep)})


def transient(text, args):
    """gh-transient on a tsv frame -> (list of output frames, summary rows)"""
    out, err = run("gh-read -f tsv | gh-transient %s -o %s/tr.tsv | gh-cat" % (args, common.TMP), text)
    import ghtsv
    fr = ghtsv.read(out.decode().splitlines(True))
    with open(os.path.join(common.TMP, "tr.tsv")) as f:
        rows = ghtsv.read_tsv(f.readlines())
    return fr, rows


def T_of(fr):
    return fr["tables"]["particles"]["T"]


# ------------------------------------------------------------------ 2 particles

def two():
    # particle 0 held at 393 K, particle 1 free from 293 K through R = 2000 K/W,
    # particle 2 alone (no edge): keeps its initial temperature
    x, r = [0.0, 1e-3, 5e-3], [5e-4, 5e-4, 5e-4]
    R = 2000.0
    g = 1 / R
    C = cap(r[1])
    tau = R * C
    text = net_frame(x, r, [(0, 1, R)])
    times = [0.5, 1, 2, 4, 8]
    hold = "--t0 293 --hold 'x<-0.0004:393'"
    fr, rows = transient(text, "%s %s --times %s --tol 1e-6" % (MAT, hold, ",".join(map(str, times))))
    ok("2 particles: one output frame per time", len(fr) == len(times), len(fr))
    ok("2 particles: metadata time", [float(f["meta"]["time"]) for f in fr] == [float(t) for t in times],
       [f["meta"].get("time") for f in fr])
    worst = max(abs(T_of(f)[1] - (393 - 100 * math.exp(-t / tau))) for f, t in zip(fr, times))
    ok("2 particles, bdf2 --tol 1e-6: T = 393 - 100 exp(-t/(R C)) within the tolerance",
       worst <= 1e-6, "max err %.3g" % worst)
    ok("held particle keeps 393 K, held column", all(T_of(f)[0] == 393.0 for f in fr)
       and fr[0]["tables"]["particles"]["held"] == [1, 0, 0])
    ok("a particle with no edge keeps T0", all(T_of(f)[2] == 293.0 for f in fr))
    # heat stored: C (T - T0) of the free particle
    close("summary: heat stored = C (T - T0)", rows[-1]["heat"], C * (T_of(fr[-1])[1] - 293.0), 1e-9)
    close("summary: q_held = (393 - T) / R", rows[-1]["q_held"], (393.0 - T_of(fr[-1])[1]) / R, 1e-6)

    # the schemes' recurrences at a fixed step (h = 1/8 s: every time a whole
    # number of steps, no shortened step)
    h = 0.125
    a = C / h

    def be(T):
        return (a * T + g * 393.0) / (a + g)

    def cn(T):
        return ((a - g / 2) * T + g * 393.0) / (a + g / 2)

    for scheme in ("be", "cn", "bdf2"):
        fr, _ = transient(text, "%s %s --times %s --scheme %s --dt 0.125"
                          % (MAT, hold, ",".join(map(str, times)), scheme))
        want = []
        T, Tm, t, q = 293.0, None, 0.0, 0
        for tout in times:
            while t < tout - 1e-12:
                if scheme == "be":
                    T, Tm = be(T), T
                elif scheme == "cn":
                    if q == 0:      # Rannacher: two BE half steps
                        a2 = 2 * C / h
                        T1 = (a2 * T + g * 393.0) / (a2 + g)
                        T, Tm = (a2 * T1 + g * 393.0) / (a2 + g), T
                    else:
                        T, Tm = cn(T), T
                else:
                    if q == 0:
                        T, Tm = be(T), T
                    else:
                        T, Tm = (a * (2 * T - 0.5 * Tm) + g * 393.0) / (1.5 * a + g), T
                t += h
                q += 1
            want.append(T)
        worst = max(abs(T_of(f)[1] - w) / 100 for f, w in zip(fr, want))
        ok("2 particles, --scheme %s --dt 0.125: the scheme's recurrence (1e-12)" % scheme,
           worst < 1e-12, "max rel %.3g" % worst)

    # per-type capacity: the free particle of type 2 with cp.2 = 400
    text2 = net_frame(x, r, [(0, 1, R)], types=[1, 2, 1])
    fr, _ = transient(text2, "%s --set solid.cp.2=400 %s --times 1 --tol 1e-7" % (MAT, hold))
    close("solid.cp.TYPE: tau halves", T_of(fr[0])[1], 393 - 100 * math.exp(-1 / (R * cap(r[1], RHO, 400))), 1e-9)


# ------------------------------------------------------------------ 3 particles

def expm2(A, u0, t):
    """exp(-A t) u0 for a 2x2 A with distinct real eigenvalues (Sylvester)"""
    tr = A[0][0] + A[1][1]
    det = A[0][0] * A[1][1] - A[0][1] * A[1][0]
    s = math.sqrt(tr * tr - 4 * det)
    l1, l2 = (tr + s) / 2, (tr - s) / 2
    e1, e2 = math.exp(-l1 * t), math.exp(-l2 * t)
    M = [[(e1 * (A[i][j] - (l2 if i == j else 0)) - e2 * (A[i][j] - (l1 if i == j else 0))) / (l1 - l2)
          for j in range(2)] for i in range(2)]
    return [M[0][0] * u0[0] + M[0][1] * u0[1], M[1][0] * u0[0] + M[1][1] * u0[1]]


def three():
    # held (393) - free - free, the chain's far end insulated
    x, r = [0.0, 1e-3, 1.9e-3], [5e-4, 5e-4, 4e-4]
    R1, R2 = 2000.0, 3000.0
    g1, g2 = 1 / R1, 1 / R2
    C1, C2 = cap(r[1]), cap(r[2])
    A = [[(g1 + g2) / C1, -g2 / C1], [-g2 / C2, g2 / C2]]
    text = net_frame(x, r, [(0, 1, R1), (1, 2, R2)])
    times = [0.25, 0.5, 1, 2, 4, 8, 16]
    exact = [[393 + v for v in expm2(A, [-100.0, -100.0], t)] for t in times]
    hold = "--t0 293 --hold 'x<-0.0004:393'"
    for tol in (1e-3, 1e-6):
        fr, rows = transient(text, "%s %s --times %s --tol %g" % (MAT, hold, ",".join(map(str, times)), tol))
        worst = max(abs(T_of(f)[k] - e[k - 1]) for f, e in zip(fr, exact) for k in (1, 2))
        ok("3-particle chain, bdf2 --tol %g: exact 2x2 exponential within the tolerance" % tol,
           worst <= tol, "max err %.3g" % worst)
    # orders of the schemes at fixed steps
    for scheme, lo, hi in (("be", 1.6, 2.4), ("cn", 3.2, 4.8), ("bdf2", 3.2, 4.8)):
        errs = []
        for h in (0.0625, 0.03125):
            fr, _ = transient(text, "%s %s --times %s --scheme %s --dt %g"
                              % (MAT, hold, ",".join(map(str, times)), scheme, h))
            errs.append(max(abs(T_of(f)[k] - e[k - 1]) for f, e in zip(fr, exact) for k in (1, 2)))
        ratio = errs[0] / errs[1]
        ok("3-particle chain: %s error ratio on halving the step in [%g, %g]" % (scheme, lo, hi),
           lo <= ratio <= hi, "errors %s ratio %.3g" % (errs, ratio))
    # held - free - held: one exponential to the weighted mean
    text = net_frame([0.0, 1e-3, 2e-3], [5e-4] * 3, [(0, 1, R1), (1, 2, R2)])
    C = cap(5e-4)
    Tinf = (g1 * 393 + g2 * 293) / (g1 + g2)
    fr, _ = transient(text, "%s --t0 293 --hold 'x<-0.0004:393' --hold 'x>0.0024:293' --times 1,3 --tol 1e-7" % MAT)
    worst = max(abs(T_of(f)[1] - (Tinf + (293 - Tinf) * math.exp(-(g1 + g2) * t / C))) for f, t in zip(fr, (1, 3)))
    ok("held-free-held: T_inf + (T0 - T_inf) exp(-(g1 + g2) t / C)", worst <= 1e-7, "max err %.3g" % worst)
    # the last hold wins
    fr, _ = transient(text, "%s --hold 'x<-0.0004:393' --hold 'x<-0.0004:353' --times 1" % MAT)
    ok("a particle selected by two holds takes the last one's temperature", T_of(fr[0])[0] == 353.0, T_of(fr[0]))
    # two input frames: frame-major output
    fr, _ = transient(text + text, "%s --hold 'x<-0.0004:393' --times 1,2" % MAT)
    ok("two input frames x two times = four output frames, in order",
       [float(f["meta"]["time"]) for f in fr] == [1.0, 2.0, 1.0, 2.0], [f["meta"].get("time") for f in fr])


# ------------------------------------------------------------------ steady limit

def steady():
    # gh-solve's field on the real sample, and the transient at t >> tau_1
    # (tau_1 = 26 s for rho cp = 2e6 J/(m^3 K), bench/transient/results/diffusivity.tsv)
    base = "gh-read %s | gh-neighbors | gh-resist" % REAL
    s = frames(base + " | gh-solve -z --temps -o /dev/null")[0]["tables"]["particles"]
    # at the default tolerance (1e-3 of the 4.4 K span): at t >> tau_1 every
    # BDF2 step of any size leaves the steady field fixed, so the error is
    # that of the solver (the reference BDF2: 5.7e-9 K in 192 steps)
    t = frames(base + " | gh-transient %s -z --times 3000 -o /dev/null" % MAT)
    p = t[0]["tables"]["particles"]
    worst = max(abs(a - b) for a, b in zip(p["T"], s["T_z"]))
    ok("real sample, -z at t = 3000 s: T equals gh-solve's T_z (1e-7 K)", worst <= 1e-7, "max %.3g K" % worst)
    ok("real sample: held = the plates of gh-solve", [abs(v) for v in s["role_z"]] == list(p["held"]))


# ------------------------------------------------------------------ LIGGGHTS

def read_dump(path):
    with gzip.open(path, "rt") as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        step, n = int(lines[k + 1]), int(lines[k + 3])
        cols = lines[k + 8].split()[2:]
        rows = [ln.split() for ln in lines[k + 9:k + 9 + n]]
        out.append((step, {c: [float(rw[q]) for rw in rows] for q, c in enumerate(cols)}))
        k += 9 + n
    return out


def params():
    p = {}
    with open(os.path.join(HEAT, "params.txt")) as f:
        for ln in f:
            if "=" in ln and not ln.startswith("#"):
                a, b = ln.split("=", 1)
                p[a.strip()] = b.strip()
    return p


def liggghts_g(xyz, r, k):
    """brute force: LIGGGHTS 3.8.0 fix heat/gran/conduction, contact_area overlap"""
    g = {}
    n = len(r)
    for i in range(n):
        for j in range(i + 1, n):
            d2 = sum((xyz[i][a] - xyz[j][a]) ** 2 for a in range(3))
            if d2 >= (r[i] + r[j]) ** 2:
                continue
            d = math.sqrt(d2)
            ri, rj = r[i], r[j]
            if d < max(ri, rj):
                A = math.pi * min(ri, rj) ** 2
            else:
                A = -math.pi / 4 * (d - ri - rj) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj) / (d * d)
            g[(i, j)] = 4 * k * k / (2 * k) * math.sqrt(A)
    return g


def liggghts():
    p = params()
    runs = {s: read_dump(os.path.join(HEAT, "heat_dt%d.dump.gz" % s)) for s in (1, 2, 4)}
    d0 = runs[1][0][1]
    xyz = list(zip(d0["x"], d0["y"], d0["z"]))
    r = d0["radius"]
    k = float(p["k"])
    pipe = ("gh-read --first %s | gh-neighbors --set network=liggghts | gh-resist --set network=liggghts"
            % os.path.join(HEAT, "heat_dt1.dump.gz"))
    fr = frames(pipe)[0]
    E = fr["tables"]["edges"]
    P = fr["tables"]["particles"]
    ids = [int(v) for v in P["id"]]
    ok("network=liggghts keeps the particles in dump order", ids == [int(v) for v in d0["id"]])
    g = liggghts_g(xyz, r, k)
    got = {(i, j): 1 / R for i, j, R in zip(E["i"], E["j"], E["R"])}
    ok("network=liggghts: the contacts of LIGGGHTS (d^2 < (r_i + r_j)^2), %d" % len(g),
       set(got) == set(g), "%d edges against %d" % (len(got), len(g)))
    worst = max(abs(got[e] - g[e]) / g[e] for e in g if e in got) if got else 1
    ok("network=liggghts: R = 1/h, h = 4 k k/(k + k) sqrt(A) (1e-12)", worst < 1e-12, "max rel %.3g" % worst)

    times = [st * 1e-3 for st, _ in runs[1]]
    tol = 1e-5
    args = "%s --t0 %s --hold '%s' --hold '%s' --times %s --tol %g -o /dev/null" % (
        MAT, p["t0"], p["hold.hot"], p["hold.cold"], ",".join("%.17g" % t for t in times), tol)
    out = frames(pipe + " | gh-transient " + args)
    ok("LIGGGHTS run: one frame per snapshot", len(out) == len(times), len(out))
    free = [h == 0 for h in out[0]["tables"]["particles"]["held"]]
    ok("LIGGGHTS run: the held layers are the groups of groups.in (%s + %s)" % (p["n.hot"], p["n.cold"]),
       free.count(False) == int(p["n.hot"]) + int(p["n.cold"]))
    for q, f in enumerate(out):
        T = f["tables"]["particles"]["T"]
        l1 = runs[1][q][1]["f_Temp"]
        l2 = runs[2][q][1]["f_Temp"]
        l4 = runs[4][q][1]["f_Temp"]
        est = max(2 * abs(a - b) for a, b, fr_ in zip(l1, l2, free) if fr_)
        dev = max(abs(a - b) for a, b, fr_ in zip(T, l1, free) if fr_)
        ok("t = %g s: |T - LIGGGHTS(dt)| %.3g K within its Euler error (2 |T_dt - T_dt/2| = %.3g K)"
           % (times[q], dev, est), dev <= 1.05 * est + tol)
        rich = max(abs(a - (2 * c - b)) for a, b, c, fr_ in zip(T, l2, l4, free) if fr_)
        ok("t = %g s: |T - (2 LIGGGHTS(dt/4) - LIGGGHTS(dt/2))| = %.3g K < 1e-4 K" % (times[q], rich),
           rich <= 1e-4 + tol)

    # the two lone pairs: the branch d < max(r_i, r_j) and per-type capacities
    pr = read_dump(os.path.join(HEAT, "pairs.dump.gz"))
    d = pr[0][1]
    pipe = ("gh-read --first %s | gh-neighbors --set network=liggghts | gh-resist --set network=liggghts"
            % os.path.join(HEAT, "pairs.dump.gz"))
    E = frames(pipe)[0]["tables"]["edges"]
    gg = {(i, j): 1 / R for i, j, R in zip(E["i"], E["j"], E["R"])}
    close("pair 1-2 (centre inside): h = 2 k sqrt(pi r_min^2)", gg.get((0, 1), 0),
          2 * 3.0 * math.sqrt(math.pi) * 2e-4, 1e-12)
    dd = 4.9e-4
    A = -math.pi / 4 * (dd - 5e-4) * (dd + 1e-4) * (dd - 1e-4) * (dd + 5e-4) / dd ** 2
    close("pair 3-4: h = 2 k sqrt(pi a^2)", gg.get((2, 3), 0), 2 * 3.0 * math.sqrt(A), 1e-9)
    t_end = 10 * 1e-4
    out = frames(pipe + " | gh-transient --set solid.rho.1=2500 --set solid.cp.1=800 --set solid.rho.2=5000 "
                 "--set solid.cp.2=400 --hold 'x<-0.0001:393' --t0 293 --times %.17g --tol 1e-7 -o /dev/null" % t_end)
    T = out[0]["tables"]["particles"]["T"]
    C2 = cap(2e-4, 5000, 400)
    for q, h in ((1, gg.get((0, 1), 1)), (3, gg.get((2, 3), 1))):
        ex = 393 - 100 * math.exp(-h * t_end / C2)
        eu = 393 - 100 * (1 - h * 1e-4 / C2) ** 10
        ok("pair sphere %d: exact exponential (1e-7) and LIGGGHTS' 10 Euler steps %.17g" % (q + 1, eu),
           abs(T[q] - ex) <= 1e-7 and abs(pr[-1][1]["f_Temp"][q] - eu) < 1e-9,
           "T %.17g exact %.17g liggghts %.17g" % (T[q], ex, pr[-1][1]["f_Temp"][q]))


# ------------------------------------------------------------------ options

def options():
    # -H: the summary rows without their header line; FIRST:LAST:N and t = 0
    text = net_frame([0.0, 1e-3, 5e-3], [5e-4] * 3, [(0, 1, 2000.0)])
    out, _ = run("gh-read -f tsv | gh-transient %s --t0 293 --hold 'x<-0.0004:393' --times 0:1:3 "
                 "-H -o %s/rows.tsv | gh-cat" % (MAT, common.TMP), text)
    import ghtsv
    fr = ghtsv.read(out.decode().splitlines(True))
    with open(os.path.join(common.TMP, "rows.tsv")) as f:
        lines = f.read().splitlines()
    ok("-H: three rows and no header line", len(lines) == 3 and lines[0].split("\t")[:3] == ["0", "1", "0"],
       lines[:1])
    ok("rows: 12 columns, source last", all(len(ln.split("\t")) == 12 for ln in lines), lines[:1])
    ok("--times 0:1:3 is 0, 0.5, 1", [float(f["meta"]["time"]) for f in fr] == [0.0, 0.5, 1.0])
    ok("t = 0: the initial state", T_of(fr[0]) == [393.0, 293.0, 293.0], T_of(fr[0]))
    # CG and CHOLMOD on the real sample heated from below (5400 free particles)
    base = "gh-read %s | gh-neighbors | gh-resist" % REAL
    args = "%s --t0 293 --hold 'z<0.00216:393' --times 2,5 -o /dev/null" % MAT
    a = frames(base + " | gh-transient --solver cholmod " + args)
    b = frames(base + " | gh-transient --solver cg " + args)
    worst = max(abs(x - y) for fa, fb in zip(a, b) for x, y in zip(T_of(fa), T_of(fb)))
    ok("--solver cg equals --solver cholmod on the real sample (1e-6 K)", len(a) == len(b) == 2
       and worst < 1e-6, "max %.3g K" % worst)
    ok("the metadata names the solver", "solver=cg" in b[0]["meta"]["transient"], b[0]["meta"].get("transient"))


# ------------------------------------------------------------------ bad input

def errors():
    text = net_frame([0.0, 1e-3], [5e-4, 5e-4], [(0, 1, 2000.0)])

    def status(args, data=text):
        p = subprocess.run("gh-read -f tsv | gh-transient " + args, shell=True, input=data.encode(),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        return p.returncode, p.stdout, p.stderr.decode()

    rc, out, err = status("--times 1")
    ok("no hold and no plates: usage error (exit 2)", rc == 2, (rc, err))
    rc, out, err = status("--hold 'q<1:3' --times 1")
    ok("a malformed --hold: usage error (exit 2)", rc == 2, (rc, err))
    rc, out, err = status("--hold 'x<0:393' --times 2,1")
    ok("times not increasing: usage error (exit 2)", rc == 2, (rc, err))
    rc, out, err = status("--hold 'x<0:393' --scheme cn --tol 1e-3 --times 1")
    ok("--tol with --scheme cn: usage error (exit 2)", rc == 2, (rc, err))
    rc, out, err = status("--hold 'x<-1:393' --times 1")
    ok("a hold that selects no particle: exit 1, one line naming the hold, no frame",
       rc == 1 and out == b"" and err.startswith("gh-transient: ") and "x<-1" in err
       and err.count("\n") == 1, (rc, out[:40], err))
    bare = tsv_frame([("particles", [("id", "i64", [1, 2]), ("type", "i32", [1, 1]),
                                     ("x", "f64", [0.0, 1e-3]), ("y", "f64", [0.0, 0.0]),
                                     ("z", "f64", [0.0, 0.0]), ("r", "f64", [5e-4, 5e-4])])])
    rc, out, err = status("--hold 'x<0:393' --times 1", bare)
    ok("a frame without R: exit 1 and one line", rc == 1 and err.count("\n") == 1, (rc, err))
    rc, out, err = status("--set solid.rho=-1 --hold 'x<0:393' --times 1")
    ok("solid.rho <= 0: an error", rc in (1, 2) and err.startswith("gh-transient: "), (rc, err))
    # the element model has no transient (gh-transient(1)): refused, not
    # integrated with the edges' R; the paper's network of the same sample runs
    sc = "--set gas=vacuum --set effects=-radiation,-rarefaction --set network="
    for m in ("element", "paper"):
        p = subprocess.run("gh-read %s | gh-neighbors %s%s | gh-resist %s%s | gh-transient -z "
                           "--times 1e-3" % (REAL, sc, m, sc, m), shell=True,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        err = p.stderr.decode()
        if m == "element":
            ok("network=element: refused, exit 1, one line naming it, no frame",
               p.returncode == 1 and p.stdout == b"" and err.startswith("gh-transient: ")
               and "network=element" in err and err.count("\n") == 1, (p.returncode, err))
        else:
            ok("network=paper of the same sample: integrated", p.returncode == 0 and p.stdout,
               (p.returncode, err))


for name, fn in (("2 particles", two), ("3 particles", three), ("steady limit", steady),
                 ("LIGGGHTS", liggghts), ("options", options), ("bad input", errors)):
    section(name, fn)
finish()
