#!/bin/sh
# The element model's cost against the paper's (bench/results/model_cost.tsv):
# the bundled 6000-sphere LIGGGHTS sample and its mirror tiling to about
# 1e6 spheres (bench/tile.c), vacuum, k along z.  Both models solve the same
# network (gh-neighbors | gh-resist once per scene); the stage timed is
# gh-solve -z (solver auto), wall and user seconds and peak RSS, and the
# ratio element / paper in the same run.  Machine: bench/results/machine.tsv.
#   cost.sh [SIZES]   SIZES: tilings "1x1x1 5x6x6" (default)
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
B=${B:-build}
PATH=$top/$B:$PATH
W=${TMPDIR:-/tmp}/gh_model_cost.$$
mkdir -p "$W"
trap 'rm -rf "$W"' EXIT
R=$top/bench/results/model_cost.tsv
CFLAGS="-std=c11 -O2 -I$top/lib -I$top/tools `pkg-config --cflags cholmod 2>/dev/null || echo -I/usr/include/suitesparse`"
LIBS="$top/$B/tool.o $top/$B/libgh.a `pkg-config --libs cholmod 2>/dev/null || echo -lcholmod -lsuitesparseconfig` -lz -lm"
cc $CFLAGS "$top/bench/tile.c" $LIBS -o "$W/tile"
wbox=$(awk '$1=="s3_iso1500kPa"{printf "%s,%s,%s,%s,%s,%s",$5,$7,$9,$11,$13,$15}' \
	"$top/examples/data/iso_N6000_walls_at_stages.txt")
gh-read "$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz" > "$W/s6000.gh"
S="--set gas=vacuum --set effects=-radiation,-rarefaction"
printf 'n\tmodel\tstage\twall_s\tuser_s\tmaxrss_kb\tk_z\tk_bulk\tratio_wall\tratio_rss\n' > "$R"
for t in ${1:-1x1x1 5x6x6}; do
	nx=${t%%x*}; rest=${t#*x}; ny=${rest%%x*}; nz=${rest#*x}
	"$W/tile" "$nx" "$ny" "$nz" "$wbox" < "$W/s6000.gh" > "$W/p.gh"
	n=$((6000 * nx * ny * nz))
	gh-neighbors $S < "$W/p.gh" > "$W/n.gh"
	for m in paper element; do
		gh-resist $S --set network=$m < "$W/n.gh" > "$W/e_$m.gh"
		/usr/bin/time -f '%e %U %M' -o "$W/t_$m" gh-solve -z < "$W/e_$m.gh" > "$W/k_$m.tsv"
		rm -f "$W/e_$m.gh"
	done
	col() { awk -F'\t' -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i } NR == 2 { print $k }' "$1"; }
	read wp up mp < "$W/t_paper"
	read we ue me < "$W/t_element"
	printf '%d\tpaper\tgh-solve -z\t%s\t%s\t%s\t%s\t%s\t1\t1\n' "$n" "$wp" "$up" "$mp" \
	    "$(col "$W/k_paper.tsv" k_eff)" "$(col "$W/k_paper.tsv" k_bulk)" >> "$R"
	printf '%d\telement\tgh-solve -z\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "$we" "$ue" "$me" \
	    "$(col "$W/k_element.tsv" k_eff)" "$(col "$W/k_element.tsv" k_bulk)" \
	    "$(echo "$we $wp" | awk '{ printf "%.3g", $1 / $2 }')" \
	    "$(echo "$me $mp" | awk '{ printf "%.3g", $1 / $2 }')" >> "$R"
	rm -f "$W/p.gh" "$W/n.gh"
done
cat "$R"
