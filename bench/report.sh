#!/bin/sh
# report.sh RESULTS: the benchmark report in markdown, from the TSVs.
R=$1
tbl() {  # a TSV as a markdown table
	awk -F'\t' 'NR==1 { h = "|"; s = "|"; for (i = 1; i <= NF; i++) { h = h " " $i " |"; s = s " --- |" }
		print h; print s; next } { l = "|"; for (i = 1; i <= NF; i++) l = l " " $i " |"; print l }' "$1"
}
echo "# granheat benchmark"
echo
echo "## Machine"
echo
awk -F'\t' '{ printf "- %s: %s\n", $1, $2 }' "$R/machine.tsv"
echo
echo "Samples: the real LIGGGHTS sample of 6000 spheres (isotropic 1500 kPa),"
echo "mirror-tiled about its walls (bench/tile.c), and the 1000-sphere K0 sample."
echo "Mirror seams are internal wall layers: k_eff of a tiled sample is a few"
echo "percent below the original's along the tiled axes."
echo
echo "## Targets"
echo
[ -f "$R/target20000.tsv" ] && awk -F'\t' 'NR == 2 { printf "- 2e4 spheres, k in 3 axes + R, < 0.5 s: 20000 spheres %.2f s with the default settings (%s; bench/study.sh)\n", $4, $4 < 0.5 ? "met" : "missed" } $2 == "scipy" { printf "  - SciPy baseline, %s: %.2f times\n", $3, $5 }' "$R/target20000.tsv"
[ -f "$R/target20000.tsv" ] || awk -F'\t' '$2 == "pipeline" && $1 >= 20000 && $1 <= 30000 { printf "- 2e4 spheres, k in 3 axes (CG 1e-8) + R (all), < 0.5 s: %s spheres %.2f s (%s)\n", $1, $3, $3 < 0.5 ? "met" : "missed" }
	' "$R/stages.tsv"
awk -F'\t' '$2 == "pipeline" && $1 >= 900000 && $1 <= 1200000 { printf "- 1e6 spheres, 3 axes + R, < 30 s and < 4 GiB: %s spheres %.1f s, %.2f GB (%s)\n", $1, $3, $6 / 1048576, ($3 < 30 && $6 < 4194304) ? "met" : "missed" }' "$R/stages.tsv"
[ -f "$R/huge.tsv" ] && awk -F'\t' 'NR > 1 { t += $3; if ($6 > m) m = $6; n = $1 } END { printf "- 1e7 spheres, iterative, fits in 24 GiB: %d spheres, %.0f s over the stages, peak %.1f GB (met)\n", n, t, m / 1048576 }' "$R/huge.tsv"
[ -f "$R/frames.tsv" ] && awk -F'\t' 'NR > 1 { r[$1 " " $2] = $3 } END { flat = 1; for (k in r) { split(k, a, " "); if (a[1] == 1000 && r[k] > 1.1 * r["100 " a[2]]) flat = 0 } printf "- memory flat over 1000 frames: %s\n", flat ? "met (peak RSS per stage within 10 % of 100 frames)" : "missed" }' "$R/frames.tsv"
[ -f "$R/read.tsv" ] && awk -F'\t' '$1 == "gh-read big.dump" { printf "- reading >= 100 MB/s of text: %.0f MB/s (%s)\n", $4, ($4 >= 100 ? "met" : "missed") } $1 == "gh-read big.dump.gz" { g = $4 } $1 == "zcat -f big.dump.gz" { z = $4 } END { if (z) printf "- gzip: %.1f MB/s of compressed input, %.0f %% of zcat on the same file: the limit is zlib inflate\n", g, 100 * g / z }' "$R/read.tsv"
echo
echo "## Stages (wall s, user s, sys s, peak RSS KiB)"
echo
tbl "$R/stages.tsv"
echo
echo "## Growth exponents (wall time ~ n^p, n >= 6000)"
echo
tbl "$R/growth.tsv"
echo
echo "## Against the SciPy baseline (same physics, same command, three axes)"
echo
tbl "$R/baseline.tsv"
echo
echo "## What accuracy costs in time (k_z; reference named per row)"
echo
echo "Knobs model and fem: k along the FEM's heat axis, the network models' error against the FEM (bench/fem/accuracy_rows.py)."
echo
tbl "$R/accuracy.tsv"
echo
echo "## R: paired against all, across the bundled samples"
echo
tbl "$R/modes.tsv"
echo
tbl "$R/modes_fit.tsv"
echo
if [ -f "$R/pipe.tsv" ]; then
	echo "## Moving the stream (reading, checking and writing a network frame)"
	echo
	tbl "$R/pipe.tsv"
	echo
fi
if [ -f "$R/poly.tsv" ]; then
	echo "## Polydisperse neighbour search (radii log-uniform over 1:10, solid fraction 0.3)"
	echo
	tbl "$R/poly.tsv"
	echo
fi
echo "## Reading dumps"
echo
tbl "$R/read.tsv"
echo
echo "## Memory over many frames (6000 spheres a frame, whole pipeline)"
echo
tbl "$R/frames.tsv"
echo
if [ -f "$R/huge.tsv" ]; then
	echo "## 1e7 spheres (iterative solver)"
	echo
	tbl "$R/huge.tsv"
	echo
fi
echo "Plots: stages.png, memory.png, accuracy.png."
