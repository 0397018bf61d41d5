"""Issue 14, the families that need numbers: gh-neighbors against a brute
force on adversarial layouts (a line, a plane, far clusters, outliers up to
1e300, radii 1:1000, tiny and huge absolute sizes, unwrapped periodic
coordinates), its memory on far outliers, and the rule that no tool prints
nan (or inf) with exit 0, over a matrix of degenerate frames and tools.

Each case wants either a refusal (exit 1 or 2, one line on stderr, nothing
on stdout) or the right answer; every command runs with a 20 s timeout and
a timeout is a failure (speed itself belongs in bench/)."""
import math
import os
import random
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
for d in (here, os.path.dirname(here), os.path.join(os.environ.get("top", ""), "tests")):
    if os.path.exists(os.path.join(d, "common.py")):
        sys.path.insert(0, d)
        break
from common import ok, tsv_frame, finish  # noqa: E402
import ghtsv  # noqa: E402

TMP = os.environ.get("T", "/tmp")
TIMEOUT = 20


def _asan():
    import shutil
    exe = shutil.which("gh-read")
    try:
        return exe is not None and b"__asan_init" in open(exe, "rb").read()
    except OSError:
        return False


# a 4 GB address-space limit on every command (the shared machine's memory),
# except under ASan, which reserves terabytes of address space at start
VLIMIT = "" if _asan() else "ulimit -v 4000000 2>/dev/null; "


def sh(cmd, data=None):
    """-> (exit, stdout bytes, stderr str, peak RSS in MB); exit None on timeout"""
    cmd = VLIMIT + cmd
    if isinstance(data, str):
        data = data.encode()
    p = subprocess.Popen(cmd, shell=True, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    try:
        out, err = p.communicate(data, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        return None, b"", "timeout", 0
    return p.returncode, out, err.decode(errors="replace"), 0


def stages(data, cmds):
    """the commands one after the other through memory; stops at the first
    that fails -> (exit, stdout, stderr, index of the last stage run)"""
    for k, c in enumerate(cmds):
        rc, out, err, _ = sh(c, data)
        if rc != 0:
            return rc, out, err, k
        data = out
    return 0, data, err, len(cmds) - 1


def peak_rss(cmd, infile):
    """exit and peak RSS (MB) of one process reading infile (os.wait4)"""
    with open(infile, "rb") as f, open(os.devnull, "wb") as null:
        def limit():
            if VLIMIT:
                import resource
                resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
        p = subprocess.Popen(cmd, shell=False, stdin=f, stdout=null, stderr=subprocess.PIPE,
                             preexec_fn=limit)
        import threading
        timer = threading.Timer(TIMEOUT, p.kill)
        timer.start()
        _, status, ru = os.wait4(p.pid, 0)
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        err = p.stderr.read().decode(errors="replace")
    return p.returncode, ru.ru_maxrss / 1024.0, err


def refusal(rc, out, err):
    """a proper refusal: exit 1 or 2, one line on stderr, nothing on stdout"""
    # every input here is small: "out of memory" is a wrong count, not a refusal
    return (rc in (1, 2) and len(err.strip().split("\n")) == 1 and err.strip() and not out
            and "out of memory" not in err)


def read_tables(out):
    return ghtsv.read(out.decode().splitlines(True))


# ---- brute force ------------------------------------------------------------
def brute(xyz, r, cut, box=None, per=(0, 0, 0)):
    """{(i, j): (d, kind)} of every pair with h < cut r_ij, not nested.
    Independent of the cell list: all pairs for a periodic box, else a
    sort and sweep along x over the intervals x +- (1 + cut) r (a pair
    within h < cut r_ij has d < (1 + cut)(r_i + r_j))."""
    n = len(r)
    res = {}

    def test(i, j):
        dx = [xyz[j][a] - xyz[i][a] for a in range(3)]
        for a in range(3):
            if per[a]:
                L = box[2 * a + 1] - box[2 * a]
                dx[a] -= L * round(dx[a] / L)
        try:
            d = math.sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2])
        except OverflowError:
            return
        if math.isinf(d):
            return
        h = d - r[i] - r[j]
        rij = 2 * r[i] * r[j] / (r[i] + r[j])
        if (h < 0 or h < cut * rij) and d > abs(r[i] - r[j]) and d != 0:
            res[(min(i, j), max(i, j))] = (d, 1 if h < 0 else 2)

    if any(per):
        for i in range(n):
            for j in range(i + 1, n):
                test(i, j)
        return res
    w = [(1 + cut) * q * (1 + 1e-9) for q in r]
    order = sorted(range(n), key=lambda k: xyz[k][0] - w[k])
    for a in range(n):
        i = order[a]
        hi = xyz[i][0] + w[i]
        for b in range(a + 1, n):
            j = order[b]
            if xyz[j][0] - w[j] > hi:
                break
            test(i, j)
    return res


def edges_of(fr):
    e = fr["tables"].get("edges", {"i": [], "j": [], "d": [], "kind": []})
    return {(i, j): (d, k) for i, j, d, k in zip(e["i"], e["j"], e["d"], e["kind"])}


def compare(name, got, want):
    if set(got) != set(want):
        extra, miss = set(got) - set(want), set(want) - set(got)
        ok(name, False, "%d pairs, want %d: %d extra %s, %d missing %s" % (
            len(got), len(want), len(extra), sorted(extra)[:3], len(miss), sorted(miss)[:3]))
        return
    bad = [p for p in want if got[p][1] != want[p][1] or
           abs(got[p][0] - want[p][0]) > 1e-14 * abs(want[p][0])]
    ok(name, not bad, "%d of %d edges differ, e.g. %s: %s want %s" % (
        len(bad), len(want), bad[:1], got[bad[0]] if bad else "", want[bad[0]] if bad else ""))


def neighbors_case(name, xyz, r, cut=0.5, meta=None, per=(0, 0, 0), box=None, args=""):
    text = tsv_frame([ghtsv.particles(xyz, r)], meta or {"timestep": "0"})
    rc, out, err, k = stages(text, ["gh-read -f tsv", "gh-neighbors --cutoff %g %s" % (cut, args), "gh-cat"])
    if rc is None:
        ok(name, False, "timeout (%d s) in stage %d" % (TIMEOUT, k + 1))
    elif rc != 0:
        ok(name + " (or refused)", refusal(rc, out, err), "stage %d: exit %s: %s" % (k + 1, rc, err.strip()[:200]))
    else:
        compare(name, edges_of(read_tables(out)[0]), brute(xyz, r, cut, box, per))


rnd = random.Random(14)


def cube(n, L, r=0.5):
    return [(rnd.uniform(0, L), rnd.uniform(0, L), rnd.uniform(0, L)) for _ in range(n)], [r] * n


# ---- 1, 2: adversarial layouts against the brute force ------------------------
n = 1500
L = (1.5 * n) ** (1 / 3.0)
xyz, r = cube(n, L)
neighbors_case("layout: uniform (a control)", xyz, r)
for far in (1e6, 1e9, 1e12, 1e15, 1e100, 1e300, 1.7e308):
    for ax in range(3):
        p = [0.0, 0.0, 0.0]
        p[ax] = far
        neighbors_case("layout: one outlier at %g along %s" % (far, "xyz"[ax]),
                       xyz + [tuple(p)], r + [0.5])
neighbors_case("layout: outliers at -1e300 and 1e300 on every axis",
               xyz + [(-1e300, -1e300, -1e300), (1e300, 1e300, 1e300)], r + [0.5, 0.5])
neighbors_case("layout: two clusters 1e9 apart",
               xyz + [(x + 1e9, y, z) for x, y, z in xyz[:500]], r + r[:500])
neighbors_case("layout: two clusters 1e12 apart on a diagonal",
               xyz[:700] + [(x + 1e12, y + 1e12, z - 1e12) for x, y, z in xyz[:700]], r[:1400])
line = [(0.95 * i, rnd.uniform(-0.01, 0.01), rnd.uniform(-0.01, 0.01)) for i in range(n)]
neighbors_case("layout: a line of touching spheres along x", line, [0.5] * n)
neighbors_case("layout: a line along z", [(b, c, a) for a, b, c in line], [0.5] * n)
m = int(n ** 0.5) + 1
plane = [(0.95 * (i % m), 0.95 * (i // m), rnd.uniform(-0.01, 0.01)) for i in range(n)]
neighbors_case("layout: a plane z = 0", plane, [0.5] * n)
neighbors_case("layout: a plane x = 0", [(c, a, b) for a, b, c in plane], [0.5] * n)
# radii 1:1000, log-uniform, in a box that holds the big ones
rr = [math.exp(rnd.uniform(math.log(0.01), math.log(10.0))) for _ in range(n)]
bx = [(rnd.uniform(0, 60), rnd.uniform(0, 60), rnd.uniform(0, 60)) for _ in range(n)]
neighbors_case("layout: radii 1:1000 log-uniform", bx, rr)
# bimodal 1:1000: four spheres of 500 resting on a slab of small ones
big = [(L * (0.25 + 0.5 * (k % 2)), L * (0.25 + 0.5 * (k // 2)), L + 500 - 0.3) for k in range(4)]
neighbors_case("layout: radii 1:1000, four big spheres on a slab", xyz + big, r + [500.0] * 4)
# absolute sizes: the same packing scaled by 2^-600 and 2^600 has the same edges
for e in (-600, -300, 300, 600):
    f = 2.0 ** e
    neighbors_case("layout: the uniform packing scaled by 2^%d" % e,
                   [(x * f, y * f, z * f) for x, y, z in xyz[:600]], [q * f for q in r[:600]])
neighbors_case("layout: radii 1e-10 in a 1e10 extent",
               [(x * 1e-10, y * 1e-10, z * 1e-10) for x, y, z in xyz[:600]] + [(1e10, 0, 0)],
               [1e-10 * q for q in r[:600]] + [1e-10])
# periodic cells with unwrapped coordinates (up to 1e6 cells away)
Lp = 12.0
pxyz, pr = cube(600, Lp)
dom = {"timestep": "0", "boundary": "pp pp pp", "domain": "0 12 0 12 0 12"}
for shift in (1, 3, 1000, 10 ** 6):
    u = [(x + Lp * rnd.choice((0, shift, -shift)), y - Lp * rnd.choice((0, shift)), z + Lp * shift * (k % 2))
         for k, (x, y, z) in enumerate(pxyz)]
    # wrapped by the brute force's own minimum image: the reference is on the
    # wrapped cell (coordinates that lost bits far away are compared loosely)
    text = tsv_frame([ghtsv.particles(u, pr)], dom)
    rc, out, err, _ = stages(text, ["gh-read -f tsv", "gh-neighbors", "gh-cat"])
    want = brute(pxyz, pr, 0.5, (0, Lp, 0, Lp, 0, Lp), (1, 1, 1))
    name = "periodic: particles unwrapped by up to %g cells: the wrapped edges" % shift
    if rc != 0 or not out:
        ok(name, False, "exit %s: %s" % (rc, err.strip()[:200]))
    else:
        got = edges_of(read_tables(out)[0])
        tol = 1e-9 if shift < 1000 else 1e-5
        bad = set(got) ^ set(want)
        worst = max([abs(got[p][0] - want[p][0]) / want[p][0] for p in want if p in got] or [0])
        ok(name, not bad and worst < tol, "%d pairs differ, worst rel d %.3g" % (len(bad), worst))

# ---- 2: memory stays O(N) whatever the extent ----------------------------------
limit_mb = 400
for far in ("1e12", "1e15", "1e100", "1e300"):
    for ax in range(3):
        p = ["0", "0", "0"]
        p[ax] = far
        src = "0 0 0 1\n1.9 0 0 1\n%s 1\n" % " ".join(p)
        fn = os.path.join(TMP, "far.gh")
        rc, out, err, _ = sh("gh-read -f xyzr > %s" % fn, src)
        rc, mb, err = peak_rss(["gh-neighbors"], fn)
        name = "memory: three spheres, one at %s along %s: under %d MB" % (far, "xyz"[ax], limit_mb)
        if rc == 0:
            ok(name, mb < limit_mb, "peak RSS %.0f MB" % mb)
        else:
            ok(name + " (or refused)", refusal(rc, b"", err),
               "exit %s, %.0f MB: %s" % (rc, mb, err.strip()[:200]))

# ---- 4: no nan (or inf) with exit 0, whatever the frame -------------------------
def frame_text(xyz, r, meta=None):
    return tsv_frame([ghtsv.particles(xyz, r)], meta or {"timestep": "0"})


cases = {
    "one sphere": ([(0, 0, 0)], [1.0]),
    "two coincident": ([(0, 0, 0), (0, 0, 0)], [1.0, 1.0]),
    "two nested": ([(0, 0, 0), (0.1, 0, 0)], [1.0, 0.5]),
    "two touching exactly (h = 0)": ([(0, 0, 0), (2, 0, 0)], [1.0, 1.0]),
    "a chain along x": ([(1.9 * i, 0, 0) for i in range(6)], [1.0] * 6),
    "a flat layer (z = 0)": ([(1.9 * (i % 4), 1.9 * (i // 4), 0) for i in range(16)], [1.0] * 16),
    "radii 1e-21 m": ([(1.9e-21 * i, 0, 0) for i in range(4)], [1e-21] * 4),
    "radii 2^-600": ([(1.9 * 2.0 ** -600 * i, 0, 0) for i in range(4)], [2.0 ** -600] * 4),
    "radii 1e150 m": ([(1.9e150 * i, 0, 0) for i in range(4)], [1e150] * 4),
    "radii 1:1e6 touching": ([(0, 0, 0), (1 + 1e-6 * 0.9, 0, 0), (1 + 1e-6 * 2.7, 0, 0)], [1.0, 1e-6, 1e-6]),
    "near-contacts only": ([(2.2 * i, 0, 0) for i in range(5)], [1.0] * 5),
}
lat = [(1.9 * i, 1.9 * j, 1.9 * k) for i in range(3) for j in range(3) for k in range(3)]
cases["a 3x3x3 lattice"] = (lat, [1.0] * 27)
tools = ["gh-solve -a", "gh-solve -a --solver cg", "gh-solve --tensor", "gh-solve -z --temps -o /dev/null | gh-cat",
         "gh-directed -a", "gh-directed -a --mode all", "gh-stats --sample --coord --fabric --bounds",
         "gh-stats --sample --coord --fabric --bounds --set gas=vacuum"]
nonfinite = re.compile(r"(?<![A-Za-z_])(-?nan|-?inf|infinity)(?![A-Za-z_])", re.I)
for cname, (cx, cr) in cases.items():
    text = frame_text(cx, cr)
    rc, net, err, _ = stages(text, ["gh-read -f tsv", "gh-neighbors", "gh-resist"])
    if rc != 0:
        ok("no nan: %s: the network" % cname, refusal(rc, net, err), "exit %s: %s" % (rc, err[:200]))
        continue
    for tool in tools:
        rc, out, err, _ = sh(tool, net)
        name = "no nan: %s | %s" % (cname, tool)
        if rc is None:
            ok(name, False, "timeout")
        elif rc != 0:
            ok(name + " (refused)", refusal(rc, out, err), "exit %s: %s" % (rc, err.strip()[:200]))
        else:
            txt = out.decode(errors="replace")
            if tool.startswith("gh-directed"):
                # R = inf with a message is the answer for no path: the rest finite
                rows = [l.split("\t") for l in txt.strip().split("\n")]
                hdr = rows[0]
                kR = hdr.index("R") if "R" in hdr else -1
                bad = [c for row in rows[1:] for k, c in enumerate(row)
                       if nonfinite.fullmatch(c) and not (k == kR and c == "inf" and err.strip())]
            else:
                bad = nonfinite.findall(txt)
            ok(name, not bad, "exit 0 with %s: %s" % (bad[:3], txt[:200].replace("\n", "|")))

finish()
