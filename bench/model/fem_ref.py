"""The stored FEM values of bench/results/fem.tsv (no FEM re-run)."""
import csv
import os

TSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results", "fem.tsv")


def cases(path=TSV):
    out = []
    seen = set()
    with open(path) as f:
        for row in csv.DictReader(f, delimiter="\t"):
            key = (row["lattice"], row["case"], row["value"], row["k_s"], row["k_f"], row["sample"])
            if key in seen or row["model"] == "exact":
                continue
            seen.add(key)
            out.append(row)
    return out
