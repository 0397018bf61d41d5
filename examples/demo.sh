#!/bin/sh
# make demo: the main job on a bundled real LIGGGHTS sample (6000 spheres,
# isotropic 1500 kPa): k_eff and R along x, y and z, and the sample's fabric.
set -e
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=$top/$B:$PATH
dump=$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM

echo "sample: $dump"
echo "pipeline: gh-read | gh-neighbors | gh-resist -v | gh-solve -a ; gh-directed -a"
gh-read "$dump" | gh-neighbors | gh-resist -v > "$tmp/net.gh"
gh-solve -a < "$tmp/net.gh" > "$tmp/k.tsv"
gh-directed -a < "$tmp/net.gh" > "$tmp/R.tsv"
gh-stats --sample --coord --bounds -o "$tmp/st" < "$tmp/net.gh"
echo
# columns by name (the header line), never by position: a column added to
# a tool's output must not change what is printed here
H='FNR == 1 { delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
function v(name) { if (!(name in c)) { print "demo: no column " name " in " FILENAME > "/dev/stderr"; exit 1 } return $c[name] }'
awk -F'\t' "$H"'
	NR == FNR { R[v("axis")] = v("R"); next }
	FNR == 2 { printf "%-4s  %-10s  %-10s  %s\n", "axis", "k_eff", "R", "k_eff*R" }
	{ printf "%-4s  %-10.5g  %-10.5g  %.4g\n", v("axis"), v("k_eff"), R[v("axis")], v("k_eff") * R[v("axis")] }' \
	"$tmp/R.tsv" "$tmp/k.tsv"
echo
awk -F'\t' "$H"'FNR == 2 { printf "porosity %.4f (tight box), ", v("porosity") }' "$tmp/st.sample.tsv"
awk -F'\t' "$H"'FNR == 2 { printf "z_contact %.3f, z_mech %.3f, rattlers %d\n", v("z_contact"), v("z_mech"), v("n_rattlers") }' "$tmp/st.coord.tsv"
awk -F'\t' "$H"'FNR == 2 { printf "bounds (W/(m K)): series %.4g  HS lower %.4g  geometric %.4g  self-consistent %.4g  HS upper %.4g  parallel %.4g\n", v("series"), v("hs_lower"), v("geometric"), v("self_consistent"), v("hs_upper"), v("parallel") }' "$tmp/st.bounds.tsv"
