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

# ---- gh.transient: the rows, every output time's field, the last frame -----------


def stream_bytes(frame):
    o = io.BytesIO()
    gh.write(frame, o)
    return o.getvalue()


def same_transient(name, res, cmd, data):
    """the Result against gh-transient's TSV (but seconds), its .T against
    every output frame's T, its .frame against the last, byte for byte"""
    tsv = os.path.join(TMP, "tr.tsv")
    frames = list(gh.read(io.BytesIO(tool("%s -o %s" % (cmd, tsv), data))))
    with open(tsv, "rb") as fp:
        same_table(name + ": the rows", res, fp.read(), skipcols=("seconds",))
    ok(name + ": T at every output time", res.T.shape == (len(frames), frames[0].tables[
        "particles"].nrows) and all(np.array_equal(res.T[k], fr.tables["particles"]["T"])
                                    for k, fr in enumerate(frames)), res.T.shape)
    ok(name + ": the last frame, byte for byte", stream_bytes(res.frame) ==
       stream_bytes(frames[-1]))


HOLDS = ["z>0.009490:393", "z<0.005501:293"]
res = gh.transient(net, "0:0.5:3", t0=293, hold=HOLDS, fields=True)
same_transient("transient holds == gh-transient --hold --hold --times 0:0.5:3", res,
               "gh-transient --t0 293 --hold 'z>0.009490:393' --hold 'z<0.005501:293' "
               "--times 0:0.5:3", net0)
ok("transient: solver auto is CG with 6000 free particles",
   "solver=cg" in res.frame.meta["transient"], res.frame.meta["transient"])
res = gh.transient(net, [0.5, 1], axis="z", fields=True)
same_transient("transient plates == gh-transient -z --times 0.5,1", res,
               "gh-transient -z --times 0.5,1", net0)
res = gh.transient(net, "0:0.002:3", hold="x<0.0025:393", t0=300, scheme="cn", dt=5e-4,
                   solver="cholmod", scene={"solid.rho": 2500, "solid.cp": 800}, fields=True)
same_transient("transient cn dt cholmod, a scene == gh-transient", res,
               "gh-transient --t0 300 --hold 'x<0.0025:393' --scheme cn --dt 5e-4 "
               "--solver cholmod --set solid.rho=2500 --set solid.cp=800 --times 0:0.002:3",
               net0)
# below 1000 free particles auto takes CHOLMOD: the first 600 particles
small = gh.StreamFrame(dict(net.meta), {"particles": {c: np.array(v[:600]) for c, v in
                                                      net.tables["particles"].items()}})
snet = gh.resist(gh.neighbors(small))
sres = gh.transient(snet, [0.1, 0.2], hold="z<0.005501:393", fields=True)
same_transient("transient 600 particles == gh-transient (solver auto)", sres,
               "gh-transient --hold 'z<0.005501:393' --times 0.1,0.2", stream_bytes(snet))
ok("transient: solver auto is CHOLMOD below 1000 free particles",
   "solver=cholmod" in sres.frame.meta["transient"], sres.frame.meta["transient"])
raises("transient without times raises", lambda: gh.transient(net, None, hold=HOLDS),
       "times")
raises("transient a hold that selects nothing raises, in lib's words (no --hold)",
       lambda: gh.transient(net, [0.1], hold="z>1:400"),
       "the hold z>1:400 selects no particle")
raises("transient T_out below 0 K raises, in lib's words (no --tout, --gradient)",
       lambda: gh.transient(net, [0.1], axis="z", gradient=1e9),
       "give T_out or a smaller gradient")
raises("transient a missing t0 column raises, in lib's words (no --t0)",
       lambda: gh.transient(net, [0.1], hold=HOLDS, t0="column:Temp"),
       "the initial-temperature column Temp: the particles have no column 'Temp'")
raises("transient a conductance key raises", lambda: gh.transient(
    net, [0.1], hold=HOLDS, scene={"gas": "air"}), "gas")
raises("transient hold with the plates raises", lambda: gh.transient(
    net, [0.1], hold=HOLDS, axis="z"), "exclude")
raises("transient a temperature below 0 K raises", lambda: gh.transient(
    net, [0.1], hold="z>0.0094:-5"), "outside")
ok("the interpreter survives: a transient after the errors",
   gh.transient(snet, [0.1], hold="z<0.005501:393")["mean_T"][0] > 0)

# ---- memory: RSS flat over 200 frames of stats and transient -------------------------



rss, nframes = [], 0
for fr in gh.read([QUICK] * 23):
    w = gh.resist(gh.neighbors(fr))
    gh.stats(w, tables="all")
    gh.transient(w, [1e-3], hold="z<0.002:393", fields=True)
    nframes += 1
    rss.append(common.rss_kb())
common.rss_flat("200 frames of stats and transient", rss)
finish()
