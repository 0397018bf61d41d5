#!/bin/sh
# The transient reference results (bench/transient/results/), from the repo root:
#   sh bench/transient/run.sh [BUILD]     (BUILD: where gh-* are, default build)
# liggghts.tsv, schemes.tsv, adaptive.tsv need only python3 with numpy/scipy;
# diffusivity.tsv runs the steady pipeline (gh-read ... gh-solve --temps).
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-$top/build}
PATH=$B:$PATH
R=$top/bench/transient/results
mkdir -p "$R"
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
cd "$top"
nice -n 10 $py bench/transient/liggghts_check.py > "$R/liggghts.tsv"
nice -n 10 $py bench/transient/schemes.py > "$R/schemes.tsv"
nice -n 10 $py bench/transient/adaptive.py > "$R/adaptive.tsv"
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT INT TERM
S=tests/data/iso_N6000_s3_iso1500kPa.dump.gz
gh-read $S | gh-neighbors | gh-resist | gh-solve -z --temps -o "$w/solve.tsv" | gh-cat > "$w/net.tsv"
n=$(gh-read $S | gh-neighbors | gh-stats --sample | awk -F"\t" 'NR == 1 {for (k = 1; k <= NF; k++) if ($k == "porosity") c = k} NR == 2 {print $c}')
nice -n 10 $py bench/transient/diffusivity.py "$w/net.tsv" "$w/solve.tsv" "$n" > "$R/diffusivity.tsv"
nice -n 10 $py bench/transient/cg.py "$w/net.tsv" > "$R/cg.tsv"
# the C tool against the exact solutions, once it exists
if [ -x "$B/gh-transient" ]; then
	nice -n 10 $py bench/transient/tool_bench.py 5 > "$R/tool.tsv"
	nice -n 10 sh bench/transient/solver.sh "$B" 3 > "$R/solver.tsv"
	if command -v gnuplot > /dev/null 2>&1; then gnuplot -c bench/transient/tool_plot.gp; fi
fi
echo "bench/transient: results in $R"
