"""The Python package over libgranheat.so (granheat(3), #26): every call
against its tool on the bundled samples, bit for bit (the frames as
streams byte for byte, the TSV rows as %.17g), errors as exceptions with
the interpreter alive, memory flat over 200 frames, Ctrl-C in a solve."""
import io
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from common import DATA, REAL, TMP, finish, need_numpy, ok, run, skip  # noqa: E402

np = need_numpy()
top = os.environ.get("top") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
bindir = os.path.dirname(subprocess.run("command -v gh-read", shell=True,
                                        stdout=subprocess.PIPE).stdout.decode().strip())
so = os.path.join(bindir, "libgranheat.so")
if os.path.basename(bindir) == "build-san":
    # an ASan libgranheat.so cannot load into an uninstrumented python3
    # (the ASan runtime must come first); make test runs these checks
    skip("the Python API", "not under the sanitizers (python3 would need libasan preloaded); make test runs it")
    sys.exit(0)
os.environ.setdefault("GRANHEAT_LIB", so)
sys.path.insert(0, os.path.join(top, "python"))
import granheat as gh  # noqa: E402

ok("the package finds libgranheat.so", gh.have_library, gh.library_error)
QUICK = os.path.join(top, "examples", "data", "quick_iso.dump.gz")


def stream_bytes(frame):
    o = io.BytesIO()
    gh.write(frame, o)
    return o.getvalue()


def tool(cmd, data=None):
    return run(cmd, data)[0]


def tsv_rows(text):
    lines = text.decode().splitlines()
    head = lines[0].split("\t")
    return [dict(zip(head, ln.split("\t"))) for ln in lines[1:]]


def same_rows(name, res, text, cols):
    """every row of the tool's TSV and the Result: the columns cols equal,
    the numbers as the doubles %.17g gives back"""
    rows = tsv_rows(text)
    n = len(res[cols[0]])
    bad = []
    if len(rows) != n:
        bad.append("%d rows, tool %d" % (n, len(rows)))
    for k, row in enumerate(rows[:n]):
        for c in cols:
            got, want = res[c][k], row[c]
            if isinstance(got, (float, np.floating)):
                same = float(want) == float(got) or (np.isinf(got) and want == "inf")
            else:
                same = str(got) == want
            if not same:
                bad.append("row %d %s: %r, tool %s" % (k, c, got, want))
    ok(name, not bad, "; ".join(bad[:4]))


# ---- bit for bit: the frames as streams ----------------------------------------
f = next(gh.read(REAL))
r0 = tool("gh-read %s" % REAL)
ok("read == gh-read, the stream byte for byte", stream_bytes(f) == r0)
ok("frame: particle columns as numpy arrays without copies",
   isinstance(f.particles["x"], np.ndarray) and not f.particles["x"].flags.owndata
   and not f.particles["x"].flags.writeable)
ok("frame: domain parsed", np.array_equal(f.domain, [-0.0012, 0.0162] * 3), f.domain)
ok("frame: boundary flags parsed", f.boundary == ("ff", "ff", "ff")
   and f.periodic == (False, False, False), (f.boundary, f.periodic))
ok("frame: timestep parsed", f.timestep == 208911, f.timestep)

n = gh.neighbors(f)
n0 = tool("gh-neighbors", r0)
ok("neighbors == gh-neighbors, byte for byte", stream_bytes(n) == n0)
ids = n.edge_ids()
pid = n.particles["id"]
ok("edge_ids: the particle ids of the rows i, j",
   np.array_equal(ids[0], pid[n.edges["i"]]) and np.array_equal(ids[1], pid[n.edges["j"]])
   and not np.array_equal(ids[0], n.edges["i"]))
nc = gh.neighbors(f, contacts_only=True)
ok("neighbors contacts_only == gh-neighbors --contacts-only",
   stream_bytes(nc) == tool("gh-neighbors --contacts-only", r0))
ncut = gh.neighbors(f, cutoff=0.2)
ok("neighbors cutoff == gh-neighbors --cutoff", stream_bytes(ncut) ==
   tool("gh-neighbors --cutoff 0.2", r0))

scenes = [({"gas": "air"}, "--set gas=air"),
          ({"gas": "helium", "gas.pressure": 1000.0, "temperature": 800},
           "--set gas=helium --set gas.pressure=1000.0 --set temperature=800"),
          (None, "")]
for sc, opt in scenes:
    r = gh.resist(n, scene=sc)
    rt = tool("gh-resist %s" % opt, n0)
    ok("resist %s == gh-resist %s, byte for byte" % (sc, opt), stream_bytes(r) == rt)
net = gh.resist(n, scene={"gas": "air"})
net0 = tool("gh-resist --set gas=air", n0)
ok("scene parsed into a dict", net.scene["gas"] == "air" and net.scene["solid.k"] == 3,
   net.scene)
scene_file = os.path.join(TMP, "api.scene")
with open(scene_file, "w") as fp:
    fp.write("gas = argon\ntemperature = 500\n")
ok("resist scene FILE == gh-resist -s FILE",
   stream_bytes(gh.resist(n, scene=scene_file)) == tool("gh-resist -s %s" % scene_file, n0))

# ---- bit for bit: the tables --------------------------------------------------
KCOLS = ["frame", "timestep", "axis", "k_eff", "q_in", "q_out", "n_inlet", "n_outlet",
         "n_removed", "length", "area", "solver", "iterations", "status", "k_bulk"]
for opts, kw in [("-a", {}), ("-z --solver cg --tol 1e-9", dict(axes="z", solver="cg",
                                                               tol=1e-9)),
                 ("-x --boundary layer:0.0015 --tin 300 --tout 290",
                  dict(axes="x", boundary="layer:0.0015", tin=300, tout=290)),
                 ("-y --length centres", dict(axes="y", length="centres"))]:
    res = gh.solve(net, **kw)
    same_rows("solve %s == gh-solve %s" % (kw, opts), res, tool("gh-solve " + opts, net0),
              KCOLS)
res = gh.solve(net, axes="z", area=2.5e-4)
same_rows("solve area == gh-solve -z --area", res, tool("gh-solve -z --area 2.5e-4 2>/dev/null",
                                                         net0), KCOLS)
res = gh.solve(net, tensor=True)
same_rows("solve tensor == gh-solve --tensor", res, tool("gh-solve --tensor", net0),
          ["method", "k_xx", "k_xy", "k_xz", "k_yy", "k_yz", "k_zz", "k_1", "k_2", "k_3",
           "v1_x", "v3_z", "anisotropy", "n_removed", "solver", "status"])
tres = gh.solve(net, axes="xz", temps=True)
t0 = tool("gh-solve -xz --temps -o /dev/null", net0)
ok("solve temps: .frame == gh-solve --temps, byte for byte",
   tres.frame is not None and stream_bytes(tres.frame) == t0)
RCOLS = ["frame", "timestep", "axis", "R", "n_resistors", "n_inlet", "n_outlet",
         "n_unreached", "mean_hops", "mode"]
for opts, kw in [("-a", {}), ("-z --mode all", dict(axes="z", mode="all")),
                 ("-y --boundary touch:1", dict(axes="y", boundary="touch:1"))]:
    res = gh.directed(net, **kw)
    same_rows("directed %s == gh-directed %s" % (kw, opts), res,
              tool("gh-directed " + opts, net0), RCOLS)
pres = gh.directed(net, axes="z", paths=True)
ok("directed paths: .frame == gh-directed --paths, byte for byte",
   pres.frame is not None and stream_bytes(pres.frame) == tool(
       "gh-directed -z --paths -o /dev/null", net0))

# a stream frame (granheat.stream) goes through the same stages
sf = next(gh.read(io.BytesIO(net0)))
ok("a stream frame is read by the stream module", type(sf) is gh.StreamFrame)
res = gh.solve(sf, axes="z")
same_rows("solve of a stream frame == gh-solve -z", res, tool("gh-solve -z", net0), KCOLS)
# a frame changed in Python is the changed frame, not the library's copy
ch = gh.read(REAL)
cf = next(ch)
cf.tables["particles"]["x"] = cf.particles["x"] * 2
ok("a frame changed in Python: the stage sees the change",
   stream_bytes(gh.neighbors(cf)) == tool("gh-neighbors", stream_bytes(cf)))

# the reader's selection and several files: gh-read's
pair = [QUICK, REAL]
got = b"".join(stream_bytes(x) for x in gh.read(pair, every=3))
ok("read [a, b] every=3 == gh-read --every 3 a b, byte for byte",
   got == tool("gh-read --every 3 %s %s" % tuple(pair)))
got = b"".join(stream_bytes(x) for x in gh.read(QUICK, last=True))
ok("read last == gh-read --last", got == tool("gh-read --last %s" % QUICK))
got = [x.index for x in gh.read(QUICK, from_=300000)]
want = [int(r["frame"]) for r in tsv_rows(tool("gh-read --from 300000 %s | gh-neighbors | "
                                               "gh-resist | gh-solve -z" % QUICK))]
ok("read from_: frame numbers as the tools' frame column", got == want, (got, want))
ok("read a glob pattern, sorted", [x.meta["source"] for x in gh.read(
    os.path.join(top, "examples", "data", "k0_N1000_s*.dump.gz"), last=True)] ==
   [os.path.join(top, "examples", "data", "k0_N1000_sB_K0_half.dump.gz")])

# VTK (legacy, XML, the bounding box beside), CSV: gh-read's frames
V = os.path.join(DATA, "vtk")
for name in ("liggghts/pack_208911.vtk", "liggghts/pack_208911.vtp",
             "liggghts/packbin_208911.vtk", "csv/yade_208911.csv"):
    path = os.path.join(V, name)
    ok("read %s == gh-read, byte for byte" % name, b"".join(
        stream_bytes(x) for x in gh.read(path)) == tool("gh-read %s 2>/dev/null" % path))
pattern = os.path.join(V, "liggghts", "pack*")
got = b"".join(stream_bytes(x) for x in gh.read(pattern))
ok("read a glob of VTK files with their bounding boxes == gh-read of those files",
   got == tool("gh-read %s 2>/dev/null" % " ".join(gh._core._paths(pattern))))
ok("glob order: the numbers in names by value",
   gh._core._paths(os.path.join(V, "nosuch", "x")) == [os.path.join(V, "nosuch", "x")]
   and sorted(["d_1000.vtk", "d_200.vtk", "d_30.vtk"], key=gh._core._natural) ==
   ["d_30.vtk", "d_200.vtk", "d_1000.vtk"])

# ---- errors: exceptions with the library's message, the interpreter alive -------
hostile = os.path.join(TMP, "api_hostile.dump")
with open(hostile, "w") as fp:
    fp.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n"
             "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n"
             "2 1 nan 0.5 0.5 0.1\n")
_, want = run("gh-read %s" % hostile, check=False)


def raises(name, fn, want_in):
    common.raises(name, fn, gh.GranheatError, want_in)


raises("a hostile dump raises GranheatError with gh-read's message",
       lambda: list(gh.read(hostile)), want.strip().split(": ", 1)[1])
raises("a missing file raises", lambda: list(gh.read(os.path.join(TMP, "nope.dump"))),
       "nope.dump")
raises("a bad scene key raises", lambda: gh.resist(n, scene={"gas.nosuch": 1}),
       "gas.nosuch")
raises("a bad scene value raises", lambda: gh.resist(n, scene={"gas": "plasma"}), "plasma")
raises("a bad option raises", lambda: gh.solve(net, axes="q"), "axes")
tilted = gh.StreamFrame(dict(f.meta, tilt="0.001 0 0", boundary="pp pp pp"),
                        {"particles": dict(f.particles)})
ok("a tilted periodic cell: neighbors == gh-neighbors (its images), byte for byte",
   stream_bytes(gh.neighbors(tilted)) == tool("gh-neighbors", stream_bytes(tilted)))
raises("a malformed tilt raises", lambda: gh.neighbors(gh.StreamFrame(
    dict(f.meta, tilt="0.001 x", boundary="pp pp pp"), {"particles": dict(f.particles)})),
    "metadata tilt")
raises("an unknown solver raises", lambda: gh.solve(net, solver="lu"), "solver")
raises("solve without resistances raises", lambda: gh.solve(n), "R")
ok("the interpreter survives: a solve after the errors",
   gh.solve(net, axes="z")["k_eff"][0] > 0)

# ---- warm starts: a frame loop as gh-solve --warm --------------------------------
loop = tool("gh-read %s | gh-neighbors | gh-resist" % QUICK)
wcols = ["axis", "k_eff", "q_in", "iterations", "status", "k_bulk"]
for opts, kw in [("-z --solver cg --tol 1e-9", dict(axes="z", solver="cg", tol=1e-9)),
                 ("-xz --solver cholmod", dict(axes="xz", solver="cholmod"))]:
    warm, cold = gh.Warm(), []
    rows = {c: [] for c in wcols}
    for fr in gh.read(io.BytesIO(loop)):
        res = gh.solve(fr, warm=warm, **kw)
        cold.append(gh.solve(fr, **kw)["iterations"])
        for c in wcols:
            rows[c].extend(res[c])
    rows = {c: np.array(v) for c, v in rows.items()}
    same_rows("solve warm=Warm() over %d frames == gh-solve %s --warm" % (len(cold), opts),
              rows, tool("gh-solve %s --warm" % opts, loop), wcols)
    if "cg" in opts:
        ok("warm: CG needs fewer iterations than cold after the first frame",
           len(cold) > 2 and sum(rows["iterations"][1:]) < sum(np.concatenate(cold[1:])),
           (rows["iterations"], cold))
raises("warm with the tensor raises", lambda: gh.solve(net, tensor=True, warm=gh.Warm()),
       "warm")

# ---- warnings: the library's, as warnings.warn, the tool's words ------------------
import warnings  # noqa: E402


def warned(fn):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        fn()
    return [str(x.message) for x in w if issubclass(x.category, gh.GranheatWarning)]


def tool_warnings(cmd, data):
    _, err = run(cmd, data)
    return [ln.split(": frame 0: ", 1)[1] for ln in err.splitlines()
            if ": frame 0: " in ln]


got = warned(lambda: gh.resist(n, scene={"solid.k.7": 5}))
want = tool_warnings("gh-resist --set solid.k.7=5", n0)
ok("a scene key for no particle: GranheatWarning with gh-resist's words",
   got == want and len(got) == 1 and "solid.k.7" in got[0], (got, want))
far = gh.StreamFrame(dict(f.meta), {"particles": {"x": np.array([0.0, 1.0]),
                                                  "y": np.zeros(2), "z": np.zeros(2),
                                                  "r": np.full(2, 0.1)}})
fnet = gh.resist(gh.neighbors(far))
got = warned(lambda: gh.directed(fnet, axes="x"))
want = tool_warnings("gh-directed -x", stream_bytes(fnet))
ok("no directed path: GranheatWarning with gh-directed's words",
   got == want and len(got) == 1 and "R = inf" in got[0], (got, want))
ok("no warning where the tool says none", warned(lambda: gh.directed(net, axes="z")) == [])
child = r"""
import sys, warnings
sys.path.insert(0, %r)
import granheat as gh
warnings.simplefilter("ignore")
f = gh.read(sys.argv[1])
n = gh.neighbors(next(f))
gh.resist(n, scene={"solid.k.7": 5})
""" % os.path.join(top, "python")
p = subprocess.run([sys.executable, "-c", child, REAL], stdout=subprocess.PIPE,
                   stderr=subprocess.PIPE, env=os.environ)
ok("the library prints nothing on stderr (its warnings go to Python)",
   p.returncode == 0 and p.stderr == b"", p.stderr.decode()[-300:])

# ---- threads: the GIL released, the errors per thread ------------------------------
import threading  # noqa: E402

want_k = gh.solve(net, axes="xyz")["k_eff"]
got, errs = {}, {}


def worker(i):
    try:
        if i % 2:
            gh.resist(n, scene={"gas.nosuch%d" % i: 1})
        else:
            got[i] = gh.solve(net, axes="xyz")["k_eff"]
    except gh.GranheatError as e:
        errs[i] = str(e)


ths = [threading.Thread(target=worker, args=(i,)) for i in range(6)]
for t in ths:
    t.start()
for t in ths:
    t.join()
ok("threads: solves in three threads at once give the same k_eff",
   len(got) == 3 and all(np.array_equal(v, want_k) for v in got.values()), got)
ok("threads: each failing thread gets its own message",
   len(errs) == 3 and all("gas.nosuch%d" % i in m for i, m in errs.items()), errs)

# ---- memory: RSS flat over 200 frames ------------------------------------------------



rss = []
nframes = 0
for fr in gh.read([QUICK] * 23):
    w = gh.resist(gh.neighbors(fr), scene={"gas": "air"})
    gh.solve(w, axes="z")
    gh.directed(w, axes="z")
    nframes += 1
    rss.append(common.rss_kb())
common.rss_flat("200 frames", rss)

# ---- Ctrl-C: a long CG solve stops, the interpreter goes on ------------------------
child = r"""
import sys, time, os, signal
# Ctrl-C as in a terminal: a shell starts a background job (make test &,
# nohup, CI) with SIGINT ignored, and Python then installs no handler
signal.signal(signal.SIGINT, signal.default_int_handler)
sys.path.insert(0, %r)
import granheat as gh
import numpy as np
m = 50                       # a simple cubic lattice of m^3 overlapping spheres
g = np.arange(m, dtype=float) * 1.98e-3
x, y, z = [a.ravel().copy() for a in np.meshgrid(g, g, g, indexing="ij")]
f = gh.StreamFrame({"timestep": "0"}, {"particles": {
    "id": np.arange(1, m ** 3 + 1), "x": x, "y": y, "z": z, "r": np.full(m ** 3, 1e-3)}})
net = gh.resist(gh.neighbors(f, contacts_only=True))
print("ready", flush=True)
t = time.time()
try:
    gh.solve(net, axes="z", solver="cg", tol=1e-300, maxit=10**9)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted %%.3f" %% (time.time() - t), flush=True)
small = gh.resist(gh.neighbors(gh.StreamFrame({}, {"particles": {
    "x": x[:1000], "y": y[:1000], "z": z[:1000], "r": np.full(1000, 1e-3)}})))
print("after", gh.solve(small, axes="z")["status"][0], flush=True)
""" % os.path.join(top, "python")
p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, env=os.environ)
line = p.stdout.readline().decode()
# the solve starts right after "ready"; at tol 1e-300 the CG runs until its
# recurrence's residual underflows (2062 iterations, 4.5 s here at load 15,
# since the coarse level of 043913f): an interrupt 0.3 s in is inside it
time.sleep(0.3)
t0 = time.time()
p.send_signal(signal.SIGINT)
line2 = p.stdout.readline().decode()       # "interrupted" (or "finished")
lat = time.time() - t0
out, err = p.communicate(timeout=300)
out = line + line2 + out.decode()
# the flag is read once per CG iteration (milliseconds here); the bound is
# for a loaded machine
ok("Ctrl-C stops a long CG solve with KeyboardInterrupt (after %.3f s)" % lat,
   line2.startswith("interrupted") and lat < 10, out + err.decode())
ok("after Ctrl-C the interpreter solves again", "after ok" in out, out)

# the same SIGINT delivered to another thread than the main one (a terminal's
# Ctrl-C goes to any thread that does not block it: the solve's worker, a
# BLAS thread): the main thread must still see it while the solve runs.
# The child's own helper thread signals itself (pthread_kill) 0.3 s into
# the solve: portable, and the signal lands on a thread that is not main.
kick = """
import threading
def _kick():
    time.sleep(0.3)
    signal.pthread_kill(threading.get_ident(), signal.SIGINT)
threading.Thread(target=_kick, daemon=True).start()
t = time.time()
"""
child2 = child.replace('\nt = time.time()\n', kick, 1)
p = subprocess.Popen([sys.executable, "-c", child2], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, env=os.environ)
out, err = p.communicate(timeout=300)
out = out.decode()
m = re.search(r"interrupted ([0-9.]+)", out)
ok("Ctrl-C reaching a thread other than the main one stops the solve "
   "(%s s into it, the signal at 0.3 s)" % (m.group(1) if m else "-"),
   child2 != child and m is not None and float(m.group(1)) < 1.8,
   out + err.decode())
finish()
