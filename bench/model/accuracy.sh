#!/bin/sh
# accuracy.sh [SIZES]: the element model on the accuracy-cost knobs of
# bench/results/accuracy.tsv, beside the paper's rows (bench/run.sh), and
# accuracy.png redrawn (gnuplot, the accuracy part of bench/plots.gp).
#   SIZES   tilings of the bundled 6000-sphere sample (bench/tile.c), as
#           particle counts: "6000 96000" (default; 1080000 also works: CG
#           only, minutes a tolerance)
#   GH_BIN  the tools (default build/; copied first)
# Rows of knobs element_* are replaced, every other row kept.  Per size, in
# vacuum (gas=vacuum; the paper's rows of knob solver are in the default
# air scene), network=element:
#   knob element_solver, settings cholmod and cg_TOL (TOL 1e-2 to 1e-12):
#     gh-solve -z's wall seconds, k_z, the error against CHOLMOD (above 1e5
#     spheres against CG at 1e-12), as the paper's rows of knob solver;
#   knob element_model, setting paper_vacuum: the paper's model on the same
#     vacuum network and solver (CHOLMOD; CG 1e-12 above 1e5), its k_z and
#     its difference from the element model's (reference element): the
#     size of the model knob on a real sample, where no FEM value exists
#     (the FEM rows, knobs model and fem, give both models' error against
#     the FEM on the cells and pieces that have one).
# Not run, and why: the cutoff (in vacuum there are no near-contacts, the
# knob does nothing; in air the element model's gas bands take minutes and
# GB at 6000 spheres) and the effects (radiation is refused by the element
# model; gas and rarefaction: the same cost).
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
B=${GH_BIN:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
R=$top/bench/results
A=$R/accuracy.tsv
work=gh_acc
. "$top/bench/setup.sh"
head -1 "$A" | grep -qx 'n	knob	setting	seconds	k_z	rel_error	reference' ||
	{ echo "accuracy.sh: $A:1: not the header of bench/run.sh" >&2; exit 1; }
kz() { awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c["axis"] == "z" { print $c["k_eff"] }'; }
# acc N KNOB SETTING REFK REFNAME CMD: one row (as bench/run.sh's acc)
acc() {
	a_n=$1 a_knob=$2 a_set=$3 a_ref=$4 a_refname=$5; shift 5
	t0=$(date +%s.%N)
	k=$(sh -c "$*" | kz)
	t1=$(date +%s.%N)
	awk -v n=$a_n -v kn="$a_knob" -v s="$a_set" -v a=$t0 -v b=$t1 -v k=$k -v r=$a_ref -v rn="$a_refname" 'BEGIN {
		e = r != 0 ? (k - r) / r : 0; if (e < 0) e = -e;
		printf "%d\t%s\t%s\t%.4f\t%.12g\t%.3e\t%s\n", n, kn, s, b-a, k, e, rn }' >> "$W/rows.tsv"
	echo "accuracy.sh: $(tail -1 "$W/rows.tsv") (load $(cut -d' ' -f1 /proc/loadavg))" >&2
}
: > "$W/rows.tsv"
for n in ${1:-6000 96000}; do
	case $n in
	6000) t="1 1 1" ;; 96000) t="4 4 1" ;; 1080000) t="6 6 5" ;;
	*) echo "accuracy.sh: $n: not 6000, 96000 or 1080000" >&2; exit 2 ;;
	esac
	"$W/tile" $t "$wbox" < "$W/s6000.gh" > "$W/p.gh"
	V="--set gas=vacuum --set effects=-radiation,-rarefaction"
	gh-neighbors $V --set network=element < "$W/p.gh" | gh-resist $V --set network=element > "$W/e.gh"
	gh-neighbors $V < "$W/p.gh" | gh-resist $V > "$W/ep.gh"
	if [ "$n" -le 100000 ]; then
		ref=$(gh-solve -z --solver cholmod < "$W/e.gh" | kz); refname=cholmod
		acc $n element_solver cholmod "$ref" $refname "gh-solve -z --solver cholmod < $W/e.gh"
		acc $n element_model paper_vacuum "$ref" element "gh-solve -z --solver cholmod < $W/ep.gh"
	else
		ref=$(gh-solve -z --solver cg --tol 1e-12 < "$W/e.gh" | kz); refname=cg_1e-12
		acc $n element_model paper_vacuum "$ref" element "gh-solve -z --solver cg --tol 1e-12 < $W/ep.gh"
	fi
	for tol in 1e-2 1e-3 1e-4 1e-6 1e-8 1e-10 1e-12; do
		acc $n element_solver "cg_$tol" "$ref" $refname "gh-solve -z --solver cg --tol $tol < $W/e.gh"
	done
	rm -f "$W/p.gh" "$W/e.gh" "$W/ep.gh"
done
# merge: every row but the element_* ones, then these
awk -F'\t' 'NR == 1 || $2 !~ /^element_/' "$A" > "$W/acc.tsv"
cat "$W/rows.tsv" >> "$W/acc.tsv"
cp "$W/acc.tsv" "$A"
echo "accuracy.sh: $A: $(wc -l < "$W/rows.tsv") element rows" >&2
# accuracy.png: the preamble of plots.gp and its accuracy part (the last)
awk '/^set output/ && !done { skip = 1; done = 1 } /^# ---- accuracy.png/ { skip = 0 } !skip' \
	"$top/bench/plots.gp" | gnuplot -e "R='$R'" -
