#!/usr/bin/python3
"""The element model's rows of bench/results/fem.tsv (model = element),
and the FEM cases the model was not designed on (bench/model/fem_new.jsonl,
the JSON lines of bench/fem/lattice.py and random_pack.py), each with the
paper's model beside it.

  fem_rows.py [--only ID[,ID..]] [bench/results/fem.tsv]

--only: the paper and element rows of just these cases of fem_new.jsonl
(their `id`), appended (or replaced); every other row kept as it is.

Every element row comes from the tools (gh-read | gh-neighbors | gh-resist
| gh-solve with network=element, $GH_BIN as bench/fem/network.py);
FEM_ROWS_PROTOTYPE=1 takes the lattice cells in a gas from the Python
prototype instead (element.py, the source column says so; minutes).  Rows
of model element are replaced on every run, the others kept;
FEM_ROWS_ONLY=REGEX re-runs only the element rows whose "lattice case
value k_f sample" it finds (re.search), the other element rows kept as
they are (e.g. FEM_ROWS_ONLY='^random .* 0.025 ' for the random pieces in
air: seconds, where every row takes tens of minutes).
"""
import csv
import json
import math
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "fem"))
import element as el  # noqa: E402
import network as nw  # noqa: E402
import lattice  # noqa: E402

COLS = ("lattice case value k_s k_f model k_fem k_fem_err k_tnm ratio fem_s tnm_s elements "
        "k_fem_bulk k_tnm_bulk k_fem_bulk_err sample particles source").split()
KEY = ["network=element"]
RINGS = 6


def tensor_k(lat, case, value, ks, kf, keys):
    _, _, A, d = lattice.cell(lat, case, value)
    path = "/tmp/fem_rows_%d.dump" % os.getpid()
    n = nw.lattice_dump(lat, A, 3, path)
    t0 = time.time()
    net = nw.tool_network(path, kf, ks, keys=keys)
    k, _ = nw.tool_tensor(net)
    dt = time.time() - t0
    os.unlink(path)
    return k, dt, n


def proto_gas_k(lat, case, value, ks, kf):
    m = el.Model(ks, kf=kf, c=-0.5, series=True, gas=el.gas_rings(nring=RINGS, tout=math.pi / 2))
    t0 = time.time()
    k = el.lattice_k(m, lat, case, value, n=3)
    return k, time.time() - t0


def random_k(spec, kf, ks, keys, dump=None):
    if dump:
        os.environ["GH_FEM_DUMP"] = dump
    else:                     # the bundled sample
        os.environ.pop("GH_FEM_DUMP", None)
    import importlib
    import random_pack as rp
    importlib.reload(rp)
    xc, yc, zc, wx, wyz = spec
    S, X0, X1, lo, hi = rp.sample(xc, yc, zc, wx, wyz, kf)
    path = "/tmp/fem_rows_%d.xyzr" % os.getpid()
    with open(path, "w") as f:
        for x, y, z, r in S:
            f.write("%.17g %.17g %.17g %.17g\n" % (x, y, z, r))
    box = "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g" % (X0, X1, lo[1], hi[1], lo[2], hi[2])
    t0 = time.time()
    net = nw.tool_network(path, kf, ks, fmt="xyzr", keys=keys)
    out = nw.run([nw.GH + "/gh-solve", "-x", "--box", box, "--boundary", "touch:1e-9"], net)
    dt = time.time() - t0
    os.unlink(path)
    rows = out.decode().split("\n")
    h, r = rows[0].split("\t"), rows[1].split("\t")
    return float(r[h.index("k_eff")]), float(r[h.index("k_bulk")]), dt, len(S)


def fmt(v):
    return "" if v is None else v if isinstance(v, str) else repr(float(v)) if isinstance(v, float) else str(v)


def main():
    args = sys.argv[1:]
    only = None
    if args[:1] == ["--only"]:
        only = set(x.strip() for x in args[1].split(","))
        args = args[2:]
    path = args[0] if args else os.path.join(HERE, "..", "results", "fem.tsv")
    with open(path) as f:
        allrows = list(csv.DictReader(f, delimiter="\t"))
    keep = []
    if only is not None:
        # the rows of the other cases as they are, these cases' redone
        def key(r):
            return (r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"], r["sample"])
        redo = set()
        for ln in open(os.path.join(HERE, "fem_new.jsonl")):
            d = json.loads(ln)
            if d.get("kind") == "result" and d["id"] in only:
                redo.add(("random", "mixed", "", fmt(d["ks"]), fmt(d["kf"]), d["name"]) if "name" in d
                         else (d["lattice"], d["case"], fmt(float(d["value"])), fmt(d["ks"]), fmt(d["kf"]), ""))
        missing = only - set(json.loads(ln)["id"] for ln in open(os.path.join(HERE, "fem_new.jsonl")))
        if missing:
            sys.exit("fem_rows.py: --only %s: not in fem_new.jsonl" % ",".join(sorted(missing)))
        keep = [r for r in allrows if not ("fem_new" in r.get("source", "") and key(r) in redo)]
        allrows = []
    rows = [r for r in allrows if r["model"] != "element" and r.get("source", "").find("fem_new") < 0]
    # FEM_ROWS_KEEP_GAS=1: the prototype's gas rows as they are (minutes to redo)
    kept = {}
    if os.environ.get("FEM_ROWS_KEEP_GAS"):
        for r in allrows:
            if r["model"] == "element" and r["source"].startswith("element.py"):
                kept[(r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"])] = r
    spec = {}
    for ln in open(os.path.join(HERE, "..", "fem", "cases_random.txt")):
        if ln.strip() and not ln.startswith("#"):
            p = ln.split()
            spec[p[0]] = [float(x) for x in p[1:6]]
    only_re = os.environ.get("FEM_ROWS_ONLY")
    old = {}
    for r in allrows:
        if r["model"] == "element":
            old[(r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"], r["sample"])] = r
    # the new FEM cases: rows of the paper's model and the element's
    new = []
    for ln in open(os.path.join(HERE, "fem_new.jsonl")):
        d = json.loads(ln)
        if d.get("kind") != "result" or (only is not None and d["id"] not in only):
            continue
        new.append(d)
    for d in new:
        if "lattice" in d:
            base = dict(lattice=d["lattice"], case=d["case"], value=d["value"], k_s=d["ks"],
                        k_f=d["kf"], k_fem=d["k_fem"], k_fem_err=d["k_fem_err"],
                        fem_s=d["fem_s"], elements=d["elements"][-1],
                        sample="", k_fem_bulk="", k_tnm_bulk="", k_fem_bulk_err="")
            kp, tp, n = tensor_k(d["lattice"], d["case"], d["value"], d["ks"], d["kf"], [])
            rows.append(dict(base, model="paper", k_tnm=kp, ratio=kp / d["k_fem"], tnm_s=tp,
                             particles=n, source="gh-solve (fem_new)"))
        else:
            base = dict(lattice="random", case="mixed", value="", k_s=d["ks"], k_f=d["kf"],
                        k_fem=d["k_fem"], k_fem_err=d["k_fem_err"], fem_s=d["fem_s"],
                        elements=d["elements"][-1], sample=d["name"],
                        k_fem_bulk=d["k_fem_bulk"], k_fem_bulk_err=d["k_fem_bulk_err"])
            kp, kbp, tp, n = random_k(d["spec"], d["kf"], d["ks"], [], os.path.join(HERE, "..", "..", d["dump"]))
            rows.append(dict(base, model="paper", k_tnm=kp, ratio=kp / d["k_fem"], tnm_s=tp,
                             k_tnm_bulk=kbp, particles=n, source="gh-solve (fem_new)"))
    # every case, the element model
    out = keep
    seen = set()
    for r in rows:
        out.append(r)
        key = (r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"], r["sample"])
        if key in seen or r["model"] == "exact":
            continue
        seen.add(key)
        ks, kf = float(r["k_s"]), float(r["k_f"])
        e = dict(r, model="element")
        if only_re and key in old and not re.search(only_re, " ".join(
                (r["lattice"], r["case"], r["value"], r["k_f"], r["sample"]))):
            out.append(old[key])
            continue
        if r["lattice"] != "random":
            if kf == 0 or not os.environ.get("FEM_ROWS_PROTOTYPE"):
                k, dt, n = tensor_k(r["lattice"], r["case"], float(r["value"]), ks, kf, KEY)
                src = "gh-solve network=element"
            elif (r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"]) in kept:
                o = kept[(r["lattice"], r["case"], r["value"], r["k_s"], r["k_f"])]
                k, dt, n, src = float(o["k_tnm"]), float(o["tnm_s"]), o["particles"], o["source"]
            else:
                k, dt = proto_gas_k(r["lattice"], r["case"], float(r["value"]), ks, kf)
                n = r["particles"]
                src = "element.py rings=%d (prototype: the C model has no gas)" % RINGS
            e.update(k_tnm=k, ratio=k / float(r["k_fem"]), tnm_s=dt, particles=n, source=src)
        else:
            d = next((x for x in new if x.get("name") == r["sample"]), None)
            sp = d["spec"] if d else spec[r["sample"]]
            k, kb, dt, n = random_k(sp, kf, ks, KEY, os.path.join(HERE, "..", "..", d["dump"]) if d else None)
            e.update(k_tnm=k, ratio=k / float(r["k_fem"]), tnm_s=dt, k_tnm_bulk=kb,
                     particles=n, source="gh-solve network=element")
        if "fem_new" in r.get("source", ""):
            e["source"] += " (fem_new)"
        out.append(e)
        print("%s %s %s k_f %s: element %.4f (paper row %s)" % (
            r["lattice"], r["case"], r["value"] or r["sample"], kf, e["ratio"],
            "%.4f" % float(r["ratio"]) if r["model"] == "paper" else "-"), file=sys.stderr)
    with open(path, "w") as f:
        f.write("\t".join(COLS) + "\n")
        for r in out:
            f.write("\t".join(fmt(r.get(c, "")) for c in COLS) + "\n")


if __name__ == "__main__":
    main()
