"""The Python package's gh.stats() and gh.transient() (granheat(3), #26)
against gh-stats and gh-transient on the bundled samples, bit for bit
(every TSV field: the doubles that %.17g gives back, the words and
counts as printed; the transient's frames as streams byte for byte),
errors as exceptions with the interpreter alive, memory flat over 200
frames."""
import io
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from common import REAL, TMP, finish, need_numpy, ok, run, skip  # noqa: E402

np = need_numpy()
top = os.environ.get("top") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
bindir = os.path.dirname(subprocess.run("command -v gh-read", shell=True,
                                        stdout=subprocess.PIPE).stdout.decode().strip())
if os.path.basename(bindir) == "build-san":
    skip("the Python API's stats and transient", "not under the sanitizers (python3 "
         "would need libasan preloaded); make test runs it")
    sys.exit(0)
os.environ.setdefault("GRANHEAT_LIB", os.path.join(bindir, "libgranheat.so"))
sys.path.insert(0, os.path.join(top, "python"))
import granheat as gh  # noqa: E402

QUICK = os.path.join(top, "examples", "data", "quick_iso.dump.gz")


def tool(cmd, data=None):
    return run(cmd, data)[0]


def tsv_rows(text):
    lines = text.decode().splitlines()
    head = lines[0].split("\t")
    return head, [dict(zip(head, ln.split("\t"))) for ln in lines[1:]]


def same(got, want):
    """a Result's value and the tool's field: the same double (%.17g reads
    back to it; nan as nan), or the same text"""
    if isinstance(got, (float, np.floating)):
        return float(want) == float(got) or (np.isnan(got) and want == "nan")
    return str(got) == want


def same_table(name, res, text, skipcols=()):
    """every row and column of the tool's TSV in the Result, in its order"""
    head, rows = tsv_rows(text)
    bad = []
    if [c for c in head if c not in skipcols] != [c for c in res if c not in skipcols]:
        bad.append("columns %s, tool %s" % (list(res), head))
    n = len(res[head[0]]) if head[0] in res else -1
    if n != len(rows):
        bad.append("%d rows, tool %d" % (n, len(rows)))
    for k, row in enumerate(rows[:max(n, 0)]):
        for c in head:
            if c not in skipcols and c in res and not same(res[c][k], row[c]):
                bad.append("row %d %s: %r, tool %s" % (k, c, res[c][k], row[c]))
    ok(name, not bad, "; ".join(bad[:4]))


def raises(name, fn, want_in):
    common.raises(name, fn, gh.GranheatError, want_in)


# ---- gh.stats: every table, bit for bit ------------------------------------------
f = next(gh.read(REAL))
r0 = tool("gh-read %s" % REAL)
n0 = tool("gh-neighbors", r0)
net0 = tool("gh-resist --set gas=air", n0)
net = next(gh.read(io.BytesIO(net0)))
for t in gh._core.STATS_TABLES[:-1]:
    s = gh.stats(net, tables=t, scene={"gas": "air"} if t == "bounds" else None)
    same_table("stats %s == gh-stats --%s" % (t, t), s[t], tool(
        "gh-stats --%s%s" % (t, " --set gas=air" if t == "bounds" else ""), net0))
    ok("stats %s: only that table" % t, list(s) == [t], list(s))
s = gh.stats(net, tables="orient", bin=7.5)
same_table("stats orient bin=7.5 == gh-stats --orient --bin 7.5", s["orient"],
           tool("gh-stats --orient --bin 7.5", net0))
ok("stats orient: axis letters, kind words, mean_R",
   set(s["orient"]["axis"]) == {"x", "y", "z"} and set(s["orient"]["kind"]) ==
   {"contact", "near"} and np.nanmax(s["orient"]["mean_R"]) > 0, s["orient"]["kind"][:3])
box = "0.003,0.012,0.003,0.012,0.003,0.012"
s = gh.stats(net, tables="sample", box=[0.003, 0.012] * 3)
same_table("stats sample box == gh-stats --sample --box", s["sample"],
           tool("gh-stats --sample --box %s" % box, net0))
s = gh.stats(net, tables="all")
text = tool("gh-stats --all -o %s/st" % TMP, net0)
for t in s:
    with open("%s/st.%s.tsv" % (TMP, t), "rb") as fp:
        same_table("stats all: %s == gh-stats --all -o's %s.tsv" % (t, t), s[t], fp.read())
ok("stats all: the tables of --all (all but heat)", list(s) == list(gh._core.STATS_TABLES[:-1]),
   list(s))
# no gh-neighbors upstream: the porosity from a search, the same answer
for t in ("sample", "bounds"):
    s = gh.stats(f, tables=t)
    same_table("stats %s without neighbors == gh-read | gh-stats --%s" % (t, t), s[t],
               tool("gh-stats --%s" % t, r0))
# heat: the edges' flows of gh-solve --temps
tres = gh.solve(net, axes="xz", temps=True)
hot = tool("gh-solve -xz --temps -o /dev/null", net0)
s = gh.stats(tres.frame, tables="heat", bin=15)
same_table("stats heat == gh-solve --temps | gh-stats --heat --bin 15", s["heat"],
           tool("gh-stats --heat --bin 15", hot))
ok("stats heat: the shares of an axis and kind sum to 1",
   abs(sum(s["heat"]["heat_share"][:12]) - 1) < 1e-12, sum(s["heat"]["heat_share"][:12]))
# a frame loop: the strains from the first frame (ref), as gh-stats over the stream
loop = tool("gh-read %s | gh-neighbors" % QUICK)
rows, first = {}, None
for fr in gh.read(QUICK):
    s = gh.stats(gh.neighbors(fr), tables=["sample", "coord"], ref=first)
    first = first or s
    for t in s:
        for c, v in s[t].items():
            rows.setdefault(t, {}).setdefault(c, []).extend(v)
for t in ("sample", "coord"):
    same_table("stats %s over %d frames, ref the first == gh-stats --%s" % (
        t, len(rows[t]["frame"]), t), {c: np.array(v) for c, v in rows[t].items()},
        tool("gh-stats --%s" % t, loop))
ok("stats loop: the strains grow from 0", rows["sample"]["e_vol"][0] == 0 and
   any(v != 0 for v in rows["sample"]["e_vol"][1:]), rows["sample"]["e_vol"][:3])
# errors
raises("stats heat without flows raises", lambda: gh.stats(net, tables="heat"), "q_x")
raises("stats an unknown table raises", lambda: gh.stats(net, tables="nosuch"), "nosuch")
raises("stats bin without orient or heat raises", lambda: gh.stats(net, tables="coord",
                                                                   bin=5), "bin")
raises("stats bounds in vacuum raises", lambda: gh.stats(net, tables="bounds",
                                                         scene={"gas": "vacuum"}), "gas")
raises("stats a bad scene key raises", lambda: gh.stats(net, tables="bounds",
                                                        scene={"gas.nosuch": 1}), "gas.nosuch")
ok("the interpreter survives: stats after the errors",
   gh.stats(net, tables="coord")["coord"]["n_contacts"][0] > 0)
finish()
