"""Shared bits of the Python tests: run the tools, report ok/FAIL."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
import ghtsv  # noqa: E402

TMP = os.environ.get("T", "/tmp")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
REAL = os.path.join(DATA, "iso_N6000_s3_iso1500kPa.dump.gz")
failed = 0


def need_module(name, package):
    """import name (a dotted module), else this test again under
    /usr/bin/python3 (the runner's python3 may be another interpreter:
    Debian's modules are seen by the system one); where neither has it,
    one FAIL naming the package and exit: `make test` installs it first
    (make deps), so a missing module is a failure, never a skip."""
    import importlib
    try:
        return importlib.import_module(name)
    except ImportError:
        if os.path.exists("/usr/bin/python3") and sys.executable != "/usr/bin/python3" \
                and not os.environ.get("GH_REEXEC"):
            os.environ["GH_REEXEC"] = "1"
            os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
        print("FAIL %s: expected Python module %s, got none: run `make deps` (apt-get install %s)"
              % (os.path.basename(sys.argv[0]), name, package))
        sys.exit(1)


def need_numpy():
    return need_module("numpy", "python3-numpy")


def skip(name, why):
    """a check not run, counted as a skip by tests/run.sh: why names what
    is missing and how to get it"""
    print("skip %s: %s" % (name, why))


def ok(name, cond, why="", want=None):
    """one check; on failure the message says what was expected and what came:
    want (or the check's name) against why, the value got"""
    global failed
    if cond:
        print("ok " + name)
    else:
        failed += 1
        why = str(why)
        if want is not None:
            print("FAIL %s: expected %s, got %s" % (name, want, why))
        elif why.startswith("expected") or " want " in why or "want " in why[:5]:
            print("FAIL %s: %s" % (name, why))
        else:
            print("FAIL %s: expected %s, got %s" % (name, name, why or "false"))


def close(name, got, want, rel):
    ok(name, abs(got - want) <= rel * abs(want), "expected %.17g (to rel %.3g), got %.17g (rel %.3g)"
       % (want, rel, got, abs(got - want) / abs(want) if want else abs(got)))


def run(cmd, data=None, check=True):
    """shell pipeline; data (bytes or str) on stdin -> (stdout bytes, stderr str)"""
    if isinstance(data, str):
        data = data.encode()
    p = subprocess.run(cmd, shell=True, input=data, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE)
    if check and p.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (cmd, p.returncode, p.stderr.decode()))
    return p.stdout, p.stderr.decode()


def frames(cmd, data=None):
    out, _ = run(cmd + " | gh-cat", data)
    return ghtsv.read(out.decode().splitlines(True))


def tsv(cmd, data=None):
    out, err = run(cmd, data)
    return ghtsv.read_tsv(out.decode().splitlines(True)), err


def tsv_frame(tables, meta=None):
    import io
    s = io.StringIO()
    ghtsv.write_frame(s, tables, meta)
    return s.getvalue()


def finish():
    """the program's verdict: non-zero when a check failed"""
    sys.exit(1 if failed else 0)


def raises(name, fn, exc, want_in):
    """one check: fn() raises exc with want_in in its message (another
    exception, or none, fails)"""
    try:
        fn()
    except exc as e:
        ok(name, want_in in str(e), "message %r, want %r in it" % (str(e), want_in))
        return
    except Exception as e:  # noqa: BLE001
        ok(name, False, "%s: %s" % (type(e).__name__, e))
        return
    ok(name, False, "no exception")


def rss_kb():
    """this process' resident memory (kB)"""
    with open("/proc/self/status") as fp:
        for ln in fp:
            if ln.startswith("VmRSS:"):
                return int(ln.split()[1])


def rss_flat(name, rss):
    """one check: the RSS of a loop's frames (rss_kb() after each) flat over
    200 frames: the largest of frames 150.. within 4 MB of that of 50-100
    (a frame's edges are 0.7 MB: a leak of a tenth of that per frame adds
    7 MB over the last hundred frames; malloc's arenas move by about 1 MB)"""
    n = len(rss)
    grow = max(rss[150:]) - max(rss[50:100]) if n > 150 else 0
    ok("%s: RSS flat (%d frames; the largest of frames 50-100 %d kB, of 150-%d %d kB)"
       % (name, n, max(rss[50:100]) if n > 100 else 0, n, max(rss[150:]) if n > 150 else 0),
       n >= 200 and grow < 4096, "grew %d kB" % grow)
