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
