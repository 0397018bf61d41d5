#!/bin/sh
# gh-transient --solver cholmod against --solver cg (the choice of --solver
# auto): the same adaptive run (plates along z, 61 output times to 600 s, the
# default tolerance) on three bundled samples; the median of REPEAT wall and
# CPU (user + system) times, as ratios to CHOLMOD's in the same command, and
# the largest difference between the two fields at 600 s.
#   sh bench/transient/solver.sh [BUILD [REPEAT]] > bench/transient/results/solver.tsv
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-$top/build}
N=${2:-3}
PATH=$B:$PATH
export LC_ALL=C
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT INT TERM
med() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
printf 'sample\tparticles\tsolver\twall_s\tcpu_s\twall_ratio_to_cholmod\tcpu_ratio_to_cholmod\tsteps\tfactorisations\tcg_iterations\tmax_dT_cg_cholmod\n'
for s in examples/data/k0_N1000_s2_iso100kPa.dump.gz tests/data/iso_N6000_s3_iso1500kPa.dump.gz \
    examples/data/paper_triax_dense.dump.gz; do
	name=$(basename "$s" .dump.gz)
	gh-read --first "$top/$s" | gh-neighbors | gh-resist --set solid.rho=2500 --set solid.cp=800 > "$w/net.gh"
	for solver in cholmod cg; do
		: > "$w/times"
		q=0
		while [ $q -lt "$N" ]; do
			/usr/bin/time -f '%e %U %S' -a -o "$w/times" gh-transient --solver $solver -z \
			    --times 600 -v -o "$w/rows.tsv" < "$w/net.gh" > "$w/out.gh" 2> "$w/v"
			q=$((q + 1))
		done
		awk '{print $1}' "$w/times" | med > "$w/wall.$solver"
		awk '{print $2 + $3}' "$w/times" | med > "$w/cpu.$solver"
		sed -n 's/.* \([0-9]*\) CG iterations.*/\1/p' "$w/v" > "$w/it.$solver"
		awk -F'\t' 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
		    NR == 2 { print $c["steps"] "\t" $c["factorisations"] }' "$w/rows.tsv" > "$w/st.$solver"
		gh-cat -t particles "$w/out.gh" | awk -F'\t' 'NR == 1 {for (k = 1; k <= NF; k++)
		    if ($k == "T") c = k; next} {print $c}' > "$w/T.$solver"
	done
	np=$(wc -l < "$w/T.cg")
	d=$(paste "$w/T.cholmod" "$w/T.cg" | awk '{x = $1 - $2; if (x < 0) x = -x; if (x > m) m = x}
	    END {printf "%.3g", m}')
	for solver in cholmod cg; do
		printf '%s\t%d\t%s\t%s\t%s\t%.3f\t%.3f\t%s\t%s\t%s\n' "$name" "$np" $solver \
		    "$(cat "$w/wall.$solver")" "$(cat "$w/cpu.$solver")" \
		    "$(echo "$(cat "$w/wall.$solver") $(cat "$w/wall.cholmod")" | awk '{print $1 / $2}')" \
		    "$(echo "$(cat "$w/cpu.$solver") $(cat "$w/cpu.cholmod")" | awk '{print ($2 > 0 ? $1 / $2 : 0)}')" \
		    "$(cat "$w/st.$solver")" "$(cat "$w/it.$solver")" "$d"
	done
done
