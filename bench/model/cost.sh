#!/bin/sh
# cost.sh [TILINGS]: the element model's cost against the paper's, stage by
# stage, in one command: bench/results/model_cost.tsv (+ model_cost_machine.txt).
#   TILINGS  mirror tilings of the bundled 6000-sphere LIGGGHTS sample about
#            its walls (bench/tile.c): "1x1x1 6x6x5" (default; 6000 and
#            1080000 spheres, bench/speed.sh's SPEED_N)
#   COST_GAS the tilings also run in air (default none: the element
#            model's gas bands make its solve about 70 s of CPU and 2.2 GB at
#            1000 spheres, several times that at 6000; "1x1x1" runs it)
#   COST_REPS  runs of each stage up to 1e5 spheres (default 3; one above):
#            the least wall and CPU of them are the row's
#   GH_BIN   the tools (default build/; copied first, so that a rebuild
#            during the run cannot touch them)
# Per tiling, scene (vacuum: gas=vacuum; air: the default gas at 293 K;
# both effects=-radiation,-rarefaction, which the element model refuses or
# leaves out) and model (network=paper, the default; network=element),
# each stage alone on the previous stage's file: gh-neighbors, gh-resist,
# gh-solve -z and gh-solve -a (solver auto), wall, user and system seconds and
# peak RSS (/usr/bin/time), the 1-minute load average before the stage, and
# the ratio element / paper of wall, CPU (user + system) and RSS in the
# same run (under load, CPU is the steadier measure).  k_z of
# both models is in the table (the solve rows); the row pipeline -a sums
# neighbors, resist and solve -a (the largest RSS of the three).  Run it alone, under nice:
# the 1e6 case takes minutes and a few GB.
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
B=${GH_BIN:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
R=$top/bench/results/model_cost.tsv
M=$top/bench/results/model_cost_machine.txt
work=gh_model_cost
. "$top/bench/setup.sh"
load() { cut -d' ' -f1 /proc/loadavg; }
col() { awk -F'\t' -v c="$2" -v a="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
	a == "" || $3 == a { print $k; exit }' "$1"; }
{
	echo "date	$(date -u +%Y-%m-%dT%H:%MZ)"
	echo "commit	$(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown)"
	echo "cpu	$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "cores	$(nproc)"
	echo "memory	$(awk '/MemTotal/{printf "%.1f GiB", $2/1048576}' /proc/meminfo)"
	echo "load_start	$(cat /proc/loadavg)"
} > "$M"

# stage TAG CMD: one stage, timed $reps times, its line into $W/rows.tsv:
# the least wall and the least CPU of the runs (the least disturbed by the
# machine's other work), the largest RSS
stage() {
	tag=$1; shift
	l=$(load)
	: > "$W/times"
	i=0
	while [ $i -lt $reps ]; do
		/usr/bin/time -f '%e %U %S %M' -o "$W/time" sh -c "$*"
		cat "$W/time" >> "$W/times"
		i=$((i + 1))
	done
	awk -v t="$tag" -v l="$l" 'NR == 1 || $1 < w { w = $1 } NR == 1 || $2 + $3 < c { c = $2 + $3; u = $2; s = $3 }
		$4 > m { m = $4 } END { printf "%s\t%s\t%s\t%s\t%s\t%s\n", t, w, u, s, m, l }' "$W/times" >> "$W/rows.tsv"
}
printf 'n\tscene\tmodel\tstage\twall_s\tuser_s\tsys_s\tmaxrss_kb\tload1\tk_z\tratio_wall\tratio_cpu\tratio_rss\n' > "$W/out.tsv"
for t in ${1:-1x1x1 6x6x5}; do
	nx=${t%%x*}; rest=${t#*x}; ny=${rest%%x*}; nz=${rest#*x}
	"$W/tile" "$nx" "$ny" "$nz" "$wbox" < "$W/s6000.gh" > "$W/p.gh"
	n=$((6000 * nx * ny * nz))
	reps=${COST_REPS:-3}; [ $n -gt 100000 ] && reps=1
	scenes=vacuum
	case " ${COST_GAS-} " in *" $t "*) scenes="vacuum air" ;; esac
	for sc in $scenes; do
		G="--set gas=vacuum"; [ $sc = air ] && G="--set gas=air"
		: > "$W/rows.tsv"
		for m in paper element; do
			S="$G --set effects=-radiation,-rarefaction --set network=$m"
			stage "$m neighbors" "gh-neighbors $S < $W/p.gh > $W/n.gh"
			stage "$m resist" "gh-resist $S < $W/n.gh > $W/e.gh"
			rm -f "$W/n.gh"
			stage "$m solve_z" "gh-solve -z < $W/e.gh > $W/kz_$m.tsv"
			stage "$m solve_a" "gh-solve -a < $W/e.gh > $W/ka_$m.tsv"
			rm -f "$W/e.gh"
			echo "cost.sh: $n $sc $m done (load $(load))" >&2
		done
		kzp=$(col "$W/kz_paper.tsv" k_eff z); kze=$(col "$W/kz_element.tsv" k_eff z)
		awk -F'\t' -v n="$n" -v sc="$sc" -v kp="$kzp" -v ke="$kze" '{
			split($1, a, " "); m = a[1]; s = a[2]
			w[m, s] = $2; u[m, s] = $3; y[m, s] = $4; r[m, s] = $5; l[m, s] = $6; if (!(s in seen)) { seen[s] = 1; o[++k] = s } }
			END {
				# the pipeline to k in three axes: neighbors + resist + solve -a
				# (wall and CPU summed, the largest RSS)
				for (m = 1; m <= 2; m++) { md = m == 1 ? "paper" : "element"; p = "pipeline_a"
					w[md, p] = w[md, "neighbors"] + w[md, "resist"] + w[md, "solve_a"]
					u[md, p] = u[md, "neighbors"] + u[md, "resist"] + u[md, "solve_a"]
					y[md, p] = y[md, "neighbors"] + y[md, "resist"] + y[md, "solve_a"]
					r[md, p] = r[md, "neighbors"]; if (r[md, "resist"] > r[md, p]) r[md, p] = r[md, "resist"]
					if (r[md, "solve_a"] > r[md, p]) r[md, p] = r[md, "solve_a"]; l[md, p] = l[md, "neighbors"] }
				o[++k] = "pipeline_a"
				for (m = 1; m <= 2; m++) for (i = 1; i <= k; i++) { md = m == 1 ? "paper" : "element"; s = o[i]
				kz = s ~ /^solve|^pipeline/ ? (md == "paper" ? kp : ke) : ""
				if (md == "paper") rw = ru = rr = 1
				else { rw = w["paper", s] > 0 ? sprintf("%.3g", w[md, s] / w["paper", s]) : "nan"
				       c0 = u["paper", s] + y["paper", s]
				       ru = c0 > 0 ? sprintf("%.3g", (u[md, s] + y[md, s]) / c0) : "nan"
				       rr = sprintf("%.3g", r[md, s] / r["paper", s]) }
				printf "%d\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", n, sc, md, s == "solve_z" ? "solve -z" : s == "solve_a" ? "solve -a" : s == "pipeline_a" ? "pipeline -a" : s,
					w[md, s], u[md, s], y[md, s], r[md, s], l[md, s], kz, rw, ru, rr } }' "$W/rows.tsv" >> "$W/out.tsv"
	done
	rm -f "$W/p.gh"
done
echo "load_end	$(cat /proc/loadavg)" >> "$M"
cp "$W/out.tsv" "$R"
cat "$R"
