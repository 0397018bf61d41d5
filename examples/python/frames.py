#!/usr/bin/python3
"""k and R of every frame of the bundled paper-scale dumps, in process
(granheat(3)): a pandas table, a plot of k_z and R_z through each
experiment, and a histogram of the edge resistances.  Jupyter-style: the
cells below run one after another in a notebook as in a script.

    PYTHONPATH=python examples/python/frames.py [OUTDIR]     # from the tree
    python3 examples/python/frames.py OUTDIR                  # after pip install .

Needs numpy, pandas and matplotlib (Debian: python3-numpy python3-pandas
python3-matplotlib).  About 45 s for the 146 frames on one core.
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

import granheat as gh  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "data")
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "out", "python")
os.makedirs(out, exist_ok=True)

# %% the walls of every checkpoint: the sample box of k and R (examples/README.md)
walls = {}
for path in sorted(glob.glob(os.path.join(data, "paper_*_walls.tsv"))):
    ex = os.path.basename(path)[:-len("_walls.tsv")]
    walls[ex] = pd.read_csv(path, sep="\t").set_index("step")

# %% one row per frame and axis: k_eff, k_bulk, R, the porosity of the walls' box
rows = []
last_net = {}
for ex, w in walls.items():
    for f in gh.read(os.path.join(data, ex + ".dump.gz")):
        if f.timestep not in w.index:
            continue
        wall = w.loc[f.timestep]
        box = tuple(wall[c] for c in ("xlo", "xhi", "ylo", "yhi", "zlo", "zhi"))
        net = gh.resist(gh.neighbors(f))            # the default scene (air)
        k = pd.DataFrame(gh.solve(net, axes="xyz", box=box))
        R = pd.DataFrame(gh.directed(net, axes="xyz", box=box))
        k = k.merge(R[["axis", "R", "n_resistors"]], on="axis")
        k.insert(0, "experiment", ex)
        k.insert(1, "stage", wall["stage"])
        k["porosity"] = wall["porosity"]
        rows.append(k.drop(columns=["source"]))
        last_net[ex] = net
table = pd.concat(rows, ignore_index=True)
table.to_csv(os.path.join(out, "frames.tsv"), sep="\t", index=False,
             float_format="%.17g")
print(table.groupby("experiment").size().to_string())

# %% k_z and R_z through each experiment
z = table[table.axis == "z"]
fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
for ex, g in z.groupby("experiment"):
    a1.plot(g.porosity, g.k_eff, "o-", ms=3, label=ex[len("paper_"):])
    a2.plot(g.porosity, g.R, "o-", ms=3, label=ex[len("paper_"):])
a1.set_xlabel("porosity of the walls' box")
a1.set_ylabel("k_eff along z (W/(m K))")
a2.set_xlabel("porosity of the walls' box")
a2.set_ylabel("directed R along z (K/W)")
a1.legend(fontsize=7)
fig.suptitle("granheat in process: every frame of the paper_* dumps")
fig.tight_layout()
fig.savefig(os.path.join(out, "k_R_frames.png"), dpi=110)

# %% the edge resistances of the last frame of the isotropic path
net = last_net.get("paper_iso", next(iter(last_net.values())))
e = net.edges
fig, ax = plt.subplots(figsize=(6, 4))
bins = np.linspace(np.log10(e["R"].min()), np.log10(e["R"].max()), 60)
for kind, name in ((1, "contacts"), (2, "near-contacts")):
    sel = e["kind"] == kind
    if sel.any():
        ax.hist(np.log10(e["R"][sel]), bins=bins, alpha=0.7,
                label="%s (%d)" % (name, sel.sum()))
ax.set_xlabel("log10 R of an edge (K/W)")
ax.set_ylabel("edges")
ax.set_title("%s, timestep %d" % (net.meta.get("source", "").split("/")[-1], net.timestep))
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "R_hist.png"), dpi=110)
print("wrote", ", ".join(os.path.join(out, n) for n in
                        ("frames.tsv", "k_R_frames.png", "R_hist.png")))
