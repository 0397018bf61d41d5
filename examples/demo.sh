#!/bin/sh
# make demo: the main job on a bundled real LIGGGHTS sample (6000 spheres,
# isotropic 1500 kPa): k_eff and R along x, y and z, and the sample's fabric.
set -e
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=$top/$B:$PATH
dump=$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

echo "sample: $dump"
echo "pipeline: gh-read | gh-neighbors | gh-resist -v | gh-solve -a ; gh-directed -a"
gh-read "$dump" | gh-neighbors | gh-resist -v > "$tmp/net.gh"
gh-solve -a < "$tmp/net.gh" > "$tmp/k.tsv"
gh-directed -a < "$tmp/net.gh" > "$tmp/R.tsv"
gh-stats --sample --coord --bounds -o "$tmp/st" < "$tmp/net.gh"
echo
awk -F'\t' 'NR == FNR { if (FNR > 1) R[$3] = $4; next }
	FNR == 1 { printf "%-4s  %-10s  %-10s  %-8s  %s\n", "axis", "k_eff", "R", "k_eff*R", "solve s"; next }
	{ printf "%-4s  %-10.5g  %-10.5g  %-8.4g  %.3f\n", $3, $4, R[$3], $4 * R[$3], $14 }' \
	"$tmp/R.tsv" "$tmp/k.tsv"
echo
awk -F'\t' 'FNR == 2 { printf "porosity %.4f (tight box), ", $NF }' "$tmp/st.sample.tsv"
awk -F'\t' 'FNR == 2 { printf "z_contact %.3f, z_mech %.3f, rattlers %d\n", $6, $8, $9 }' "$tmp/st.coord.tsv"
awk -F'\t' 'FNR == 2 { printf "bounds (W/(m K)): series %.4g  HS lower %.4g  geometric %.4g  self-consistent %.4g  HS upper %.4g  parallel %.4g\n", $6, $10, $8, $11, $9, $7 }' "$tmp/st.bounds.tsv"
