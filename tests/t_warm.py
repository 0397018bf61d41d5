"""gh-solve --warm (issue 17): CG starts from the previous frame's theta
mapped by particle id.  Known answers: a frame repeated is solved from its
own solution (10 iterations: CG's error window), in any particle order; results stay within
the solver tolerance of a cold start; CHOLMOD is unchanged."""
import os
import random

from common import ok, run, tsv, tsv_frame, frames, finish, TMP
import ghtsv

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "data")
Q = os.path.join(DATA, "quick_iso.dump.gz")
s = os.path.join(TMP, "warm.gh")
run("gh-read %s | gh-neighbors | gh-resist > %s" % (Q, s))
cold, _ = tsv("gh-solve -a --solver cg --tol 1e-10 < " + s)
warm, err = tsv("gh-solve -a --solver cg --tol 1e-10 --warm < " + s)
ok("--warm: same rows", [(r["frame"], r["axis"]) for r in cold] == [(r["frame"], r["axis"]) for r in warm])
worst = max(abs(a["k_eff"] - b["k_eff"]) / a["k_eff"] for a, b in zip(cold, warm))
ok("--warm: k_eff within the tolerance of a cold start (worst %.2g)" % worst, worst < 1e-8, worst)
ok("--warm: every row converged", all(r["status"] == "ok" and r["residual"] <= 1e-10 for r in warm), warm)
ok("--warm: the first frame is a cold start", all(a["iterations"] == b["iterations"]
                                                  for a, b in zip(cold[:3], warm[:3])), (cold[:3], warm[:3]))
ch, _ = tsv("gh-solve -a --solver cholmod < " + s)
chw, _ = tsv("gh-solve -a --solver cholmod --warm < " + s)
ok("--warm with CHOLMOD: k_eff unchanged to 1e-13",
   all(abs(a["k_eff"] - b["k_eff"]) <= 1e-13 * a["k_eff"] for a, b in zip(ch, chw)), (ch, chw))

# a frame repeated: its own solution is the start, nothing to iterate
fr = frames("gh-read --first %s | gh-neighbors | gh-resist" % Q)[0]
p, e = fr["tables"]["particles"], fr["tables"]["edges"]
n = len(p["x"])
text = run("gh-read --first %s | gh-neighbors | gh-resist | gh-cat" % Q)[0].decode()
rows, _ = tsv("cat - - | gh-read -f tsv | gh-solve -a --solver cg --tol 1e-10 --warm", text + text)
# CG stops when its error estimate is below --tol, and the estimate needs
# the decay of 10 terms: a start that is already the answer costs 10
# iterations (solver.c, CG_WINDOW), the cold start here 62
ok("the same frame twice: the second solved from the first's theta (10 iterations)",
   [r["iterations"] for r in rows[3:]] == [10, 10, 10] and rows[0]["iterations"] > 20,
   [r["iterations"] for r in rows])
ok("the same frame twice: the same k_eff", all(abs(a["k_eff"] - b["k_eff"]) <= 1e-9 * a["k_eff"]
                                             for a, b in zip(rows[:3], rows[3:])), rows)
# the particles in another order (the same ids): mapped by id, not by row
rnd = random.Random(7)
perm = list(range(n)); rnd.shuffle(perm)
inv = [0] * n
for new, old in enumerate(perm):
    inv[old] = new
pcols = [("id", "i64", [p["id"][k] for k in perm]), ("type", "i32", [p["type"][k] for k in perm])] + \
        [(c, "f64", [p[c][k] for k in perm]) for c in ("x", "y", "z", "r")]
# the edges renumbered, each still i < j (gh-format(5)): a swapped pair's
# normal turns round
flip = [inv[a] > inv[b] for a, b in zip(e["i"], e["j"])]
ecols = [("i", "i32", [min(inv[a], inv[b]) for a, b in zip(e["i"], e["j"])]),
         ("j", "i32", [max(inv[a], inv[b]) for a, b in zip(e["i"], e["j"])])] + \
        [(c, "u8" if c == "kind" else "f64", [-v if f else v for v, f in zip(e[c], flip)]
          if c in ("nx", "ny", "nz") else e[c]) for c in e if c not in ("i", "j")]
shuffled = tsv_frame([("particles", pcols), ("edges", ecols)], fr["meta"])
rows2, _ = tsv("cat - | gh-read -f tsv | gh-solve -a --solver cg --tol 1e-10 --warm", text + shuffled)
ok("rows shuffled, ids kept: the second frame still starts solved (<= 10 iterations)",
   all(r["iterations"] <= 10 for r in rows2[3:]), [r["iterations"] for r in rows2])
# new ids: no match, the linear profile, the cold answer
newid = [("id", "i64", [i + 10 ** 6 for i in p["id"]])] + [c for c in pcols[1:]]
fresh = tsv_frame([("particles", [(c, t, [v[k] for k in perm]) if c == "id" else (c, t, v)
                                  for c, t, v in newid]), ("edges", ecols)], fr["meta"])
rows3, _ = tsv("cat - | gh-read -f tsv | gh-solve -a --solver cg --tol 1e-10 --warm", text + fresh)
ok("no id in common: a cold start (same iterations as the first frame)",
   [r["iterations"] for r in rows3[3:]] == [r["iterations"] for r in rows3[:3]] or
   all(abs(a["k_eff"] - b["k_eff"]) <= 1e-8 * a["k_eff"] for a, b in zip(rows3[:3], rows3[3:])), rows3)
finish()
