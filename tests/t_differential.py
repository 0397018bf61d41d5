"""Issue 23: the binary reader (lib/stream.c, through gh-cat), the text
view (gh-cat, then gh-read -f tsv) and granheat.py agree on every stream:
mutants of the fuzz seeds (tests/fuzz/stream, the structured mutator
tests/fuzz/ghmut.py with its issue 23 families: keys given twice, keys with
control bytes, thousands of keys, tables given twice, edges i > j, normals
off, values nan and inf), generated here from a fixed seed.

For each stream: the C reader and granheat.py both accept it or both refuse
it, with the same message; accepted, granheat.py writes back the bytes it
read and the text view restores them bit for bit (gh-format(5), TEXT VIEW).
A difference is a failure, listed with the mutant's number."""
import glob
import io
import os
import random
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "fuzz"))
sys.path.insert(0, os.path.join(os.path.dirname(here), "lib"))
from common import ok, finish, need_numpy  # noqa: E402

need_numpy()
import ghmut  # noqa: E402
import granheat  # noqa: E402

N = int(os.environ.get("GH_DIFF_N", "400"))
TIMEOUT = 20


def c_read(data):
    """gh-cat's exit and message, and the text view read back"""
    try:
        p = subprocess.run("gh-cat", input=data, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return 124, "timeout", None
    err = p.stderr.decode("utf-8", "replace").strip()
    if p.returncode:
        return p.returncode, err, None
    try:
        q = subprocess.run(["gh-read", "-f", "tsv", "-"], input=p.stdout,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return 0, err, "timeout"
    return 0, err, q.stdout if q.returncode == 0 else q.stderr.decode("utf-8", "replace").strip()


def py_read(data):
    try:
        frames = granheat.read_all(io.BytesIO(data))
    except granheat.FormatError as e:
        return 1, str(e), None
    out = io.BytesIO()
    try:
        granheat.write(frames, out)
    except ValueError as e:
        return 0, "", "write refused: %s" % e
    return 0, "", out.getvalue()


def strip_prog(msg):
    """'gh-cat: <stdin>: frame 0: ...' -> 'frame 0: ...' (the programs'
    names and the stream's name differ)"""
    k = msg.find("frame ")
    return msg[k:] if k >= 0 else msg


seeds = sorted(glob.glob(os.path.join(here, "fuzz", "stream", "*.gh")))
ok("differential: seed streams found", len(seeds) >= 3, len(seeds))
data = [open(s, "rb").read() for s in seeds]
rng = random.Random(23)
nacc = nref = 0
bad = []
for k in range(N):
    b = rng.choice(data)
    for _ in range(rng.choice([1, 1, 2, 3])):
        b = ghmut.mutate(b, rng)
    crc, cmsg, twin = c_read(b)
    prc, pmsg, pout = py_read(b)
    if crc not in (0, 1):
        bad.append("%d: gh-cat exit %d: %s" % (k, crc, cmsg[:120]))
    elif (crc == 0) != (prc == 0):
        bad.append("%d: C %s, granheat.py %s" % (k, "accepts" if crc == 0 else "refuses (%s)" % cmsg[:100],
                                                  "accepts" if prc == 0 else "refuses (%s)" % pmsg[:100]))
    elif crc:
        nref += 1
        # the same message (the C tools may add a hint after it: a dump fed
        # to a stream tool says how to read it)
        if not strip_prog(cmsg).startswith(strip_prog(pmsg)):
            bad.append("%d: messages differ: C '%s', granheat.py '%s'" % (k, cmsg[:100], pmsg[:100]))
    else:
        nacc += 1
        if pout != b:
            bad.append("%d: granheat.py does not write back what it read: %s" % (
                k, pout if isinstance(pout, str) else "%d bytes of %d" % (len(pout), len(b))))
        if twin != b:
            bad.append("%d: the text view does not restore the stream: %s" % (
                k, twin[:160] if isinstance(twin, str) else "%d bytes of %d" % (len(twin or b""), len(b))))
ok("differential: %d mutants, C reader, text view and granheat.py agree" % N, not bad,
   "%d disagreements (%d accepted, %d refused): %s" % (len(bad), nacc, nref, "; ".join(bad[:6])))
# the test must see both sides, or it tests nothing
ok("differential: some mutants accepted, some refused (%d, %d)" % (nacc, nref),
   nacc >= N // 20 and nref >= N // 20, (nacc, nref))
finish()
