#!/usr/bin/python3
"""bench/results/fem.tsv from the FEM results ($FEMTMP/lattice.jsonl,
$FEMTMP/random.jsonl) and the network on the same cells (recomputed here:
seconds). Also fits the pchi variant's chi_p on the SC vacuum contact cells
(its training set; every other row is a test of it) and prints the fit.

  make_tsv.py [OUT.tsv]
"""
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import network as nw  # noqa: E402
from lattice import BASIS  # noqa: E402

FEMTMP = os.environ.get("FEMTMP") or os.path.join(os.environ.get("TMPDIR", "/tmp"), "granheat-fem")
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "results", "fem.tsv")
COLS = ("lattice case value k_s k_f model k_fem k_fem_err k_tnm ratio fem_s tnm_s "
        "elements k_fem_bulk k_tnm_bulk k_fem_bulk_err sample particles source").split()


def load(path):
    res = {}
    if not os.path.exists(path):
        return res
    for line in open(path):
        line = line.strip()
        if not line.startswith("{"):
            continue
        d = json.loads(line)
        if d.get("kind") == "result":
            key = d.get("id") or d.get("name")
            if key is None:
                key = "%s %s %g %g %g" % (d["lattice"], d["case"], d["value"], d["ks"], d["kf"])
            res[key] = d
    return res


def fit_chi_p(train):
    """chi_p minimising sum ln(k_tnm / k_fem)^2 over the training cells."""
    def cost(cp):
        s = 0.0
        for (lat, case, v, ks, kf, kfem) in train:
            r = nw.lattice_tnm(lat, case, v, ks, kf, {"x": dict(chi=0.5, chi_p=cp)},
                               check=False, tool=False)
            s += math.log(r["x"][0] / kfem) ** 2
        return s
    # golden section on log chi_p in [0.3, 10]
    a, b = math.log(0.3), math.log(10.0)
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    fc_, fd = cost(math.exp(c)), cost(math.exp(d))
    for _ in range(40):
        if fc_ < fd:
            b, d, fd = d, c, fc_
            c = b - g * (b - a)
            fc_ = cost(math.exp(c))
        else:
            a, c, fc_ = c, d, fd
            d = a + g * (b - a)
            fd = cost(math.exp(d))
    cp = math.exp((a + b) / 2)
    return cp, cost(cp)


def fmt(v):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    if isinstance(v, float):
        return repr(v)
    return str(v)


CHECK_COLS = ("check lattice case value k_s k_f k_check k_check_err k_ref k_ref_err "
              "rel_diff within k_p2_same_mesh elements seconds").split()


def write_checks(lat, chk, path):
    """fem_checks.tsv: the same cell through another element order or
    mesher against the P2 reference (Richardson over three levels).
    k_check_err blank: one mesh (no extrapolation). within: |k_check -
    k_ref| <= sqrt(k_ref_err^2 + k_check_err^2)."""
    rows = []

    def add(name, d, k, kerr, elements, secs, k_same=None):
        diff = k - d["k_fem"]
        tol = math.hypot(d["k_fem_err"], kerr or 0.0)
        rows.append(dict(check=name, lattice=d["lattice"], case=d["case"], value=d["value"],
                         k_s=d["ks"], k_f=d["kf"], k_check=k, k_check_err=kerr,
                         k_ref=d["k_fem"], k_ref_err=d["k_fem_err"],
                         rel_diff=diff / d["k_fem"], within="yes" if abs(diff) <= tol else "no",
                         k_p2_same_mesh=k_same, elements=elements, seconds=secs))
    for d in lat.values():
        if d.get("check_p3_k") is None:
            continue
        # P3 on one P2 mesh: the middle level (check_level), or the finest
        # (results before check_level was recorded)
        lv = d.get("check_level")
        idx = len(d["k_levels"]) - 1 if lv is None else len(d["k_levels"]) - 2
        add("p3_one_mesh_" + ("finest" if lv is None else "middle"), d, d["check_p3_k"], None,
            d.get("check_elements", d["elements"][idx]), d.get("check_s"), d["k_levels"][idx])
    for key, c in chk.items():
        name, ref = key.split(" ", 1)
        if ref not in lat:
            continue
        d = lat[ref]
        add(name + "_richardson", d, c["k_fem"], c["k_fem_err"], c["elements"][-1], c["fem_s"])
        if c.get("degree", 2) != 2 and c["elements"][1] == d["elements"][1]:
            # the other order on the reference's middle mesh (the same mesh:
            # same parameters, same mesher, the same element count)
            add(name + "_one_mesh_middle", d, c["k_levels"][1], None, c["elements"][1], None,
                d["k_levels"][1])
    with open(path, "w") as f:
        f.write("\t".join(CHECK_COLS) + "\n")
        for r in rows:
            f.write("\t".join(fmt(r.get(c)) for c in CHECK_COLS) + "\n")
    print("wrote %s (%d rows)" % (path, len(rows)), file=sys.stderr)


def main():
    lat = load(os.path.join(FEMTMP, "lattice.jsonl"))
    ran = load(os.path.join(FEMTMP, "random.jsonl"))
    # training set of pchi: SC vacuum contacts, k_s = 3
    train = [(d["lattice"], d["case"], d["value"], d["ks"], d["kf"], d["k_fem"])
             for d in lat.values()
             if d["lattice"] == "sc" and d["case"] == "contact" and d["kf"] == 0]
    models = dict(nw.MODELS)
    models["rp0"] = dict(chi=0.5, chi_p=math.inf)
    fit = None
    if len(train) >= 2:
        cp, c = fit_chi_p(train)
        models["pchi"] = dict(chi=0.5, chi_p=cp)
        models["pchi_log"] = dict(chi=0.5, chi_p=cp, blend="log")
        fit = dict(chi_p=cp, cost=c, train=[t[:5] for t in train])
        print("pchi: chi_p = %.6g fitted on %d SC vacuum contact cells (rms ln ratio %.3g)"
              % (cp, len(train), math.sqrt(c / len(train))), file=sys.stderr)
    rows = []
    order = {"sc": 0, "bcc": 1, "fcc": 2}
    for key in sorted(lat, key=lambda k: (order[lat[k]["lattice"]], lat[k]["case"],
                                          lat[k]["kf"] == 0 and 0 or 1, lat[k]["kf"],
                                          lat[k]["value"])):
        d = lat[key]
        if d["ks"] == d["kf"]:
            # the patch test: k_f = k_s must give k_s
            rows.append(dict(lattice=d["lattice"], case="patch", value=d["value"], k_s=d["ks"],
                             k_f=d["kf"], model="exact", k_fem=d["k_fem"],
                             k_fem_err=abs(d["k_fem"] - d["ks"]), k_tnm=d["ks"],
                             ratio=d["ks"] / d["k_fem"], fem_s=d["fem_s"], tnm_s=0.0,
                             elements=d["elements"][-1], source="exact"))
            continue
        net = nw.lattice_tnm(d["lattice"], d["case"], d["value"], d["ks"], d["kf"], models)
        for m in models:
            k, s, src = net[m]
            if m.startswith("pchi") and d["lattice"] == "sc" and d["case"] == "contact" \
                    and d["kf"] == 0:
                src += " (training cell of chi_p: a fit residual, not a test)"
            rows.append(dict(lattice=d["lattice"], case=d["case"], value=d["value"],
                             k_s=d["ks"], k_f=d["kf"], model=m, k_fem=d["k_fem"],
                             k_fem_err=d["k_fem_err"], k_tnm=k, ratio=k / d["k_fem"],
                             fem_s=d["fem_s"], tnm_s=s, elements=d["elements"][-1],
                             particles=27 * len(BASIS[d["lattice"]]), source=src))
    if ran:
        import random_pack as rp
        specs = {}
        for line in open(os.path.join(HERE, "cases_random.txt")):
            f = line.split()
            if f and not f[0].startswith("#"):
                specs[f[0]] = [float(x) for x in f[1:7]]
        for name in sorted(ran):
            d = ran[name]
            xc, yc, zc, wx, wyz, kf = specs[name]
            S, X0, X1, lo, hi = rp.sample(xc, yc, zc, wx, wyz, kf)
            net = rp.network_side(S, X0, X1, lo, hi, kf, d["ks"], models, "/tmp")
            for m in models:
                n = net[m]
                rows.append(dict(lattice="random", case="mixed", value=None, k_s=d["ks"],
                                 k_f=kf, model=m, k_fem=d["k_fem"], k_fem_err=d["k_fem_err"],
                                 k_tnm=n["k"], ratio=n["k"] / d["k_fem"], fem_s=d["fem_s"],
                                 tnm_s=n["s"], elements=d["elements"][-1],
                                 k_fem_bulk=d["k_fem_bulk"], k_tnm_bulk=n["k_bulk"],
                                 k_fem_bulk_err=d["k_fem_bulk_err"],
                                 sample=name, particles=len(S), source=n["src"]))
    with open(OUT, "w") as f:
        f.write("\t".join(COLS) + "\n")
        for r in rows:
            f.write("\t".join(fmt(r.get(c)) for c in COLS) + "\n")
    write_checks(lat, load(os.path.join(FEMTMP, "checks.jsonl")),
                 os.path.join(os.path.dirname(OUT), "fem_checks.tsv"))
    if fit:
        with open(os.path.join(FEMTMP, "pchi_fit.json"), "w") as f:
            json.dump(fit, f)
    print("wrote %s (%d rows)" % (OUT, len(rows)), file=sys.stderr)


if __name__ == "__main__":
    main()
