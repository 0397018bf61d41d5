#!/usr/bin/python3
"""A markdown summary of bench/results/fem.tsv: per case the FEM value with
its uncertainty and the ratio k_tnm / k_fem of every model (plate k; for
random packings also the interior-slope ratio k_tnm_bulk / k_fem_bulk).

  summary.py [fem.tsv]
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "results", "fem.tsv")
rows = list(csv.DictReader(open(path), delimiter="\t"))
models = []
for r in rows:
    if r["model"] not in models and r["model"] != "exact":
        models.append(r["model"])
cases = []
by = {}
for r in rows:
    key = (r["lattice"], r["case"], r["value"] or r.get("sample", ""), r["k_s"], r["k_f"])
    if key not in by:
        cases.append(key)
        by[key] = {}
    by[key][r["model"]] = r
print("| lattice | case | value | k_s/k_f | k_fem | +- | " + " | ".join(models) +
      " | elements | fem s |")
print("|" + " --- |" * (8 + len(models)))
for key in cases:
    d = by[key]
    r0 = next(iter(d.values()))
    kf = float(key[4])
    ratio = "vacuum" if kf == 0 else "%g" % (float(key[3]) / kf)
    if "exact" in d:
        r = d["exact"]
        print("| %s | patch (k_f = k_s) | %s | 1 | %.15g | %.1g | exact | %s | %.0f |" %
              (key[0], key[2], float(r["k_fem"]), float(r["k_fem_err"]), r["elements"],
               float(r["fem_s"])))
        continue
    cells = []
    for m in models:
        if m not in d:
            cells.append("")
            continue
        s = "%.3f" % float(d[m]["ratio"])
        if d[m]["k_fem_bulk"]:
            s += " (bulk %.3f)" % (float(d[m]["k_tnm_bulk"]) / float(d[m]["k_fem_bulk"]))
        cells.append(s)
    print("| %s | %s | %s | %s | %.5g | %.2g | %s | %s | %.0f |" %
          (key[0], key[1], key[2], ratio, float(r0["k_fem"]), float(r0["k_fem_err"]),
           " | ".join(cells), r0["elements"], float(r0["fem_s"])))
