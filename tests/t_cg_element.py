"""The element model's CG (lib/element_op.c, element_cg.c: the product
element by element, the coarse level on cells of space) against the direct
solve of the same system (CHOLMOD on the assembled matrix: an independent
computation of the same k), on the bundled 6000-sphere sample in vacuum
(21641 unknowns: the coarse level is on); its answer is the same on 1 and
2 threads to the last digit (the product's parts and the sums in a fixed
order), and the heat in equals the heat out.
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, ".."))
from common import ok, close, run, tsv, REAL, finish  # noqa: E402

SCENE = "--set gas=vacuum --set effects=-radiation,-rarefaction --set network=element"
T = os.environ.get("T", "/tmp")
net = os.path.join(T, "cg_element.gh")
run("gh-read %s | gh-neighbors %s | gh-resist %s > %s" % (REAL, SCENE, SCENE, net))

direct, _ = tsv("gh-solve -a --solver cholmod < %s" % net)
cg1, _ = tsv("gh-solve -a --threads 1 < %s" % net)
cg2, _ = tsv("gh-solve -a --threads 2 < %s" % net)
for d, a, b in zip(direct, cg1, cg2):
    ax = d["axis"]
    ok("axis %s: auto solved the element model by CG" % ax, a["solver"] == "cg", a["solver"])
    # CG at auto's 1e-8 on the inlet's heat: k within it of the direct k
    close("axis %s: CG's k within 1e-8 of CHOLMOD's" % ax, a["k_eff"], d["k_eff"], 1e-8)
    close("axis %s: CG's heat in = heat out" % ax, a["q_in"], a["q_out"], 1e-8)
    ok("axis %s: the same k on 1 and 2 threads, to the last digit" % ax,
       repr(a["k_eff"]) == repr(b["k_eff"]) and a["iterations"] == b["iterations"],
       (a["k_eff"], b["k_eff"], a["iterations"], b["iterations"]))
os.remove(net)
finish()
