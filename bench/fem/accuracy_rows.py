#!/usr/bin/python3
"""Merge the network models' error against the FEM into the accuracy-cost
table of bench/ (bench/results/accuracy.tsv, columns n knob setting seconds
k_z rel_error reference), from bench/results/fem.tsv, and redraw
accuracy.png with the accuracy part of bench/plots.gp.

  accuracy_rows.py [RESULTS_DIR]      (default bench/results)

Rows whose knob is `model` or `fem` are replaced, every other row is kept
as bench/run.sh wrote it. Per case of fem.tsv (the patch test aside):
  knob fem    setting p2:CASE   seconds = the FEM's wall time (three mesh
              levels), k_z = k_fem (Richardson), rel_error = its uncertainty
              k_fem_err / k_fem, reference `richardson`;
  knob model  setting MODEL:CASE   seconds = the network's wall time (the
              whole gh-read | gh-neighbors | gh-resist | gh-solve pipeline),
              k_z = k_tnm, rel_error = |k_tnm / k_fem - 1|, reference `fem`.
MODEL is paper (the default), chi0.71 (scene key chi=0.71), rp0
(particle.model=none), pchi (particle.chi = the fitted chi_p) and element
(network=element; element_proto: its gas rows, by the Python prototype of
bench/model, seconds the prototype's). pchi was
fitted on the SC vacuum contact cells: those rows are left out (its error
there is a fit residual, not an error), every row it has is a case it was
not fitted to. Random packings give two rows per model: the plate k (CASE
random_NAME) and the interior-slope k_bulk (CASE random_NAME_bulk; the FEM
row of k_bulk carries the uncertainty of k_fem_bulk). n is the number of
spheres the network solved (a lattice: its 3 x 3 x 3 periodic cell). The
column k_z holds k along the FEM's heat axis (x).
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
R = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "results")
MODELS = ("paper", "chi0.71", "rp0", "pchi", "element")
COLS = "n knob setting seconds k_z rel_error reference".split()


def case_label(r):
    if r["lattice"] == "random":
        return "random_" + r["sample"]
    kf = float(r["k_f"])
    med = "vac" if kf == 0 else "kr%g" % (float(r["k_s"]) / kf)
    return "%s_%s_%s_%s" % (r["lattice"], r["case"], r["value"], med)


def training(r):
    return (r["lattice"] == "sc" and r["case"] == "contact" and float(r["k_f"]) == 0)


def main():
    fem = list(csv.DictReader(open(os.path.join(R, "fem.tsv")), delimiter="\t"))
    acc_path = os.path.join(R, "accuracy.tsv")
    lines = open(acc_path).read().split("\n")
    if lines[0].split("\t") != COLS:
        sys.exit("accuracy_rows.py: %s:1: header is not %s" % (acc_path, " ".join(COLS)))
    keep = [l for l in lines[1:] if l and l.split("\t")[1] not in ("model", "fem")]
    new = []
    seen = set()
    for r in fem:
        if r["model"] == "exact":
            continue
        lab = case_label(r)
        n = int(r["particles"])
        kfem = float(r["k_fem"])
        parts = [(lab, kfem, float(r["k_fem_err"]), float(r["k_tnm"]))]
        if r["lattice"] == "random":
            parts.append((lab + "_bulk", float(r["k_fem_bulk"]),
                          float(r["k_fem_bulk_err"]), float(r["k_tnm_bulk"])))
        for (lab_, kf_, kerr, kt) in parts:
            if lab_ not in seen:
                seen.add(lab_)
                new.append((n, "fem", "p2:" + lab_, float(r["fem_s"]), kf_, kerr / kf_,
                            "richardson"))
            if r["model"] not in MODELS or (r["model"] == "pchi" and training(r)):
                continue
            # the element model's gas rows are its Python prototype's
            mname = "element_proto" if r["model"] == "element" and \
                r["source"].startswith("element.py") else r["model"]
            new.append((n, "model", mname + ":" + lab_, float(r["tnm_s"]), kt,
                        abs(kt / kf_ - 1), "fem"))
    with open(acc_path, "w") as f:
        f.write("\t".join(COLS) + "\n")
        for l in keep:
            f.write(l + "\n")
        for (n, knob, s, t, k, e, ref) in new:
            f.write("%d\t%s\t%s\t%.4f\t%.12g\t%.3e\t%s\n" % (n, knob, s, t, k, e, ref))
    print("accuracy_rows.py: %s: %d rows kept, %d model/fem rows" % (acc_path, len(keep), len(new)),
          file=sys.stderr)
    # accuracy.png: the preamble of plots.gp and its accuracy part (the last)
    gp = open(os.path.join(HERE, "..", "plots.gp")).read().split("\n")
    first = next(i for i, l in enumerate(gp) if l.startswith("set output"))
    acc = next(i for i, l in enumerate(gp) if l.startswith("# ---- accuracy.png"))
    script = "\n".join(gp[:first] + gp[acc:]) + "\n"
    subprocess.run(["gnuplot", "-e", "R='%s'" % R, "-"], input=script.encode(), check=True)


if __name__ == "__main__":
    main()
