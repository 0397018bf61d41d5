"""lib/granheat.py: the stream in Python, with the tools on both sides.

Byte-for-byte round trips (gh-read, gh-neighbors | gh-resist, several
frames), values against the dump text, a Python stage between tools
(scale by 2, checked against gh-cat of the original and against the
contact set, which scaling everything by 2 leaves alone), and corrupt
streams that must raise."""
import os
import subprocess
import sys

from common import REAL, TMP, ok, finish, need_numpy

np = need_numpy()
HERE = os.path.dirname(os.path.abspath(__file__))
LIB = os.path.join(HERE, "..", "lib")
sys.path.insert(0, LIB)
import granheat  # noqa: E402
import ghtsv  # noqa: E402

env = dict(os.environ, PYTHONPATH=LIB + os.pathsep + os.environ.get("PYTHONPATH", ""))


def tool(cmd, data=None):
    p = subprocess.run(cmd, shell=True, input=data, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, env=env)
    if p.returncode:
        raise RuntimeError("%s: exit %d: %s" % (cmd, p.returncode, p.stderr.decode()))
    return p.stdout


def roundtrip(name, data):
    path = os.path.join(TMP, "gh_rt.gh")
    with open(path, "wb") as f:
        f.write(data)
    out = os.path.join(TMP, "gh_rt2.gh")
    frames = list(granheat.read(path))
    granheat.write(frames, out)
    got = open(out, "rb").read()
    ok("round trip byte for byte: " + name, got == data,
       "%d bytes back for %d (first difference at %s)" % (
           len(got), len(data), next((i for i, (a, b) in enumerate(zip(got, data))
                                      if a != b), min(len(got), len(data)))))
    return frames


# ---- round trips ---------------------------------------------------------
real = tool("gh-read %s" % REAL)
fr = roundtrip("gh-read of the 6000-sphere dump", real)
ok("one frame", len(fr) == 1, "%d frames" % len(fr))
p = fr[0].tables["particles"]
ok("particles: 6000 rows, dtypes of the stream",
   p.nrows == 6000 and p["id"].dtype == np.int64 and p["type"].dtype == np.int32
   and p["x"].dtype == np.float64, "%d rows, %s %s %s" % (
       p.nrows, p["id"].dtype, p["type"].dtype, p["x"].dtype))
# the values are the dump's text (independent: Python's float() of the text)
import gzip  # noqa: E402
with gzip.open(REAL, "rt") as f:
    lines = f.read().split("\n")
first = lines[9].split()
ok("first row equals the dump text",
   p["id"][0] == int(first[0]) and p["x"][0] == float(first[2]) and
   p["r"][0] == float(first[5]) and p["vx"][0] == float(first[6]),
   "id %d x %r r %r" % (p["id"][0], p["x"][0], p["r"][0]))
ok("metadata: timestep and boundary", fr[0].meta.get("timestep") == lines[1].strip()
   and fr[0].meta.get("boundary") == "ff ff ff", repr(fr[0].meta))
ok("metadata in stream order", list(fr[0].meta)[:3] == ["timestep", "domain", "boundary"],
   repr(list(fr[0].meta)))

edges = tool("gh-neighbors | gh-resist", real)
fe = roundtrip("gh-neighbors | gh-resist", edges)
e = fe[0].tables["edges"]
ok("edges: u8 kind, i32 i j", e["kind"].dtype == np.uint8 and e["i"].dtype == np.int32,
   "%s %s" % (e["kind"].dtype, e["i"].dtype))

small = os.path.join(TMP, "gh_small.dump")
with open(small, "w") as f:
    for step, n in ((100, 5), (200, 7), (300, 3)):
        f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, n))
        f.write("\n".join(lines[4:9]) + "\n")
        f.write("\n".join(lines[9:9 + n]) + "\n")
multi = tool("gh-read %s" % small) + edges
fm = roundtrip("a multi-frame stream (3 dump frames + an edges frame)", multi)
ok("multi-frame: 4 frames, timesteps in order",
   [f.meta["timestep"] for f in fm] == ["100", "200", "300", lines[1].strip()],
   repr([f.meta.get("timestep") for f in fm]))
ok("multi-frame: rows per frame", [f.tables["particles"].nrows for f in fm] ==
   [5, 7, 3, 6000], repr([f.tables["particles"].nrows for f in fm]))

# a table with no columns keeps its row count; an empty table is fine
fz = granheat.Frame({"k": "v w"}, {"empty": granheat.Table(nrows=7),
                                  "none": {"a": np.zeros(0)}})
zpath = os.path.join(TMP, "gh_zero.gh")
granheat.write(fz, zpath)
back = next(granheat.read(zpath))
ok("a table without columns keeps nrows", back.tables["empty"].nrows == 7 and
   back.tables["none"].nrows == 0, repr(back))
cat = tool("gh-cat %s" % zpath).decode()
ok("gh-cat reads what Python wrote", "# k = v w" in cat and "# table empty" in cat, cat)

# ---- a Python stage between tools ----------------------------------------
stage = os.path.join(TMP, "gh_stage.py")
with open(stage, "w") as f:
    f.write("""import sys, granheat
for fr in granheat.read(sys.stdin.buffer):
    p = fr.tables["particles"]
    for c in ("x", "y", "z", "r"):
        p[c] = p[c] * 2
    p["twice"] = p["id"] * 2
    fr.add_history("stage.py scale 2")
    granheat.write(fr, sys.stdout.buffer)
""")
py = sys.executable
orig = ghtsv.read(tool("gh-cat", real).decode().splitlines(True))
scaled_bin = tool("%s %s" % (py, stage), real)
scaled = ghtsv.read(tool("gh-cat", scaled_bin).decode().splitlines(True))
po, ps = orig[0]["tables"]["particles"], scaled[0]["tables"]["particles"]


def col(t, name):
    return t[name]


okx = all(float(b) == 2 * float(a) for a, b in zip(col(po, "x"), col(ps, "x")))
okv = col(po, "vx") == col(ps, "vx") and col(po, "id") == col(ps, "id")
ok("stage: gh-read | python3 stage.py | gh-cat: x doubled, other columns kept",
   okx and okv and len(col(ps, "x")) == 6000, "x doubled %s, others kept %s" % (okx, okv))
ok("stage: new i64 column and history",
   col(ps, "twice")[:3] == [2 * v for v in col(po, "id")[:3]] and
   scaled[0]["meta"]["history"].endswith("; stage.py scale 2"),
   "%r %r" % (col(ps, "twice")[:3], scaled[0]["meta"].get("history")))
# scaling all lengths by 2 keeps the contact set: the same edges, d doubled
n1 = fe[0]
e2 = next(granheat.read(__import__("io").BytesIO(tool("gh-neighbors", scaled_bin))))
ea, eb = n1.tables["edges"], e2.tables["edges"]
same = (len(ea["i"]) == len(eb["i"]) and (ea["i"] == eb["i"]).all() and
        (ea["j"] == eb["j"]).all())
ok("stage then gh-neighbors: the same %d contacts at twice the scale" % len(ea["i"]),
   same and np.allclose(eb["d"], 2 * ea["d"], rtol=1e-12, atol=0),
   "%d edges vs %d" % (len(eb["i"]), len(ea["i"])))

# ---- hostile streams ------------------------------------------------------
def raises(name, data, want):
    import io
    try:
        list(granheat.read(io.BytesIO(data)))
    except granheat.FormatError as exc:
        ok(name, want in str(exc), "message %r lacks %r" % (str(exc), want))
        return
    ok(name, False, "no error")


bad = bytearray(real)
bad[len(bad) // 2] ^= 0x40
raises("a flipped data byte: data CRC error", bytes(bad), "data CRC mismatch")
bad = bytearray(real)
bad[20] ^= 1
raises("a flipped header byte: frame header CRC error", bytes(bad), "frame header CRC")
raises("truncated stream", real[:len(real) - 100], "truncated")
raises("not a stream", b"ITEM: TIMESTEP\n0\n", "bad signature")
raises("second frame corrupt names frame 1", real + real[:-3] + b"\0\0\0",
       "frame 1, table 'particles'")
try:
    granheat.write(granheat.Frame({"a b": "c"}), os.path.join(TMP, "gh_bad.gh"))
    ok("write refuses a key with a space", False, "no error")
except ValueError:
    ok("write refuses a key with a space", True)
try:
    granheat.write(granheat.Frame({}, {"t": {"a": np.zeros(2), "b": np.zeros(3)}}),
                   os.path.join(TMP, "gh_bad.gh"))
    ok("write refuses columns of different lengths", False, "no error")
except ValueError:
    ok("write refuses columns of different lengths", True)
finish()
