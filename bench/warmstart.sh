#!/bin/sh
# bench/warmstart.sh: gh-solve --warm against a cold start, in the same
# command, on the bundled multi-frame dumps, at frame spacings 1, 2, 4, 8.
#   sh bench/warmstart.sh [build]   -> bench/results/warmstart.tsv, warmstart.png
# CG (--solver cg --tol 1e-8, -a): iterations summed over the frames after
# the first (the first frame has nothing to start from) and solve seconds
# (the rows' seconds column); CHOLMOD (--solver cholmod -a): the wall time
# of the command, the ordering reused while the particles are the same and
# at most a tenth of the edges changed.  Ratios are warm / cold.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
out=$top/bench/results/warmstart.tsv
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export LC_ALL=C
wall() { s=$(date +%s.%N); "$@" > "$T/rows" 2>/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
sums() {  # iterations and seconds of the frames after the first
	awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}
	NR==2 {first=$(c["frame"]) ""}
	($(c["frame"]) "") != first {it += $(c["iterations"]); s += $(c["seconds"])}
	END{printf "%d\t%.4f\n", it, s}' "$T/rows"
}
printf 'dump\tparticles\tevery\tframes\tcg_iter_cold\tcg_iter_warm\titer_ratio\tcg_s_cold\tcg_s_warm\tcg_s_ratio\tmax_rel_dk_cg\tchol_wall_cold\tchol_wall_warm\tchol_wall_ratio\tmax_rel_dk_chol\n' > "$out"
for d in paper_triax_dense paper_iso quick_triax_dense quick_iso; do
	f=$top/examples/data/$d.dump.gz
	[ -f "$f" ] || continue
	for every in 1 2 4 8; do
		nice -n 10 "$B/gh-read" --every $every "$f" 2>/dev/null | nice -n 10 "$B/gh-neighbors" | nice -n 10 "$B/gh-resist" > "$T/s.gh"
		np=$("$B/gh-cat" < "$T/s.gh" | awk '/^# table particles/{t=1; next} t && /^# types/{next} t && /^#/{exit} t{n++} END{print n-1}')
		nice -n 10 "$B/gh-solve" -a --solver cg --tol 1e-8 < "$T/s.gh" > "$T/rows" 2>/dev/null; cp "$T/rows" "$T/cold"
		c=$(sums); nfr=$(awk -F'\t' 'NR>1{print $1}' "$T/rows" | sort -u | wc -l)
		nice -n 10 "$B/gh-solve" -a --solver cg --tol 1e-8 --warm < "$T/s.gh" > "$T/rows" 2>/dev/null; cp "$T/rows" "$T/warm"
		w=$(sums)
		dk=$(paste "$T/cold" "$T/warm" | awk -F'\t' -v n=$(head -1 "$T/cold" | awk -F'\t' '{print NF}') \
		    'NR==1{for(i=1;i<=n;i++) if($i=="k_eff") k=i; next} {d=$k-$(n+k); if(d<0)d=-d; d/=$k; if(d>m)m=d} END{printf "%.2g", m}')
		# wall times, cold and warm alternated twice, the lesser of each (the
		# machine is shared: a single pair is noisy)
		cw=1e9; ww=1e9
		for rep in 1 2; do
			t=$(wall nice -n 10 "$B/gh-solve" -a --solver cholmod < "$T/s.gh"); cp "$T/rows" "$T/cold"
			cw=$(echo "$t $cw" | awk '{print ($1 < $2) ? $1 : $2}')
			t=$(wall nice -n 10 "$B/gh-solve" -a --solver cholmod --warm < "$T/s.gh"); cp "$T/rows" "$T/warm"
			ww=$(echo "$t $ww" | awk '{print ($1 < $2) ? $1 : $2}')
		done
		dkc=$(paste "$T/cold" "$T/warm" | awk -F'\t' -v n=$(head -1 "$T/cold" | awk -F'\t' '{print NF}') \
		    'NR==1{for(i=1;i<=n;i++) if($i=="k_eff") k=i; next} {d=$k-$(n+k); if(d<0)d=-d; d/=$k; if(d>m)m=d} END{printf "%.2g", m}')
		echo "$c $w $cw $ww" | awk -v d=$d -v np=$np -v e=$every -v nf=$nfr -v dk=$dk -v dkc=$dkc \
		    '{printf "%s\t%s\t%d\t%d\t%d\t%d\t%.3f\t%.3f\t%.3f\t%.3f\t%s\t%.3f\t%.3f\t%.3f\t%s\n", d, np, e, nf,
		      $1, $3, ($1 ? $3 / $1 : 1), $2, $4, ($2 > 0 ? $4 / $2 : 1), dk, $5, $6, ($5 > 0 ? $6 / $5 : 1), dkc}' >> "$out"
		tail -1 "$out"
	done
done
sh "$top/tests/deps.sh" gnuplot-nox || exit 1
gnuplot <<GP
set terminal pngcairo size 800,500 noenhanced
set output "$top/bench/results/warmstart.png"
set title "gh-solve --warm: CG iterations, warm / cold (frames after the first)"
set xlabel "frame spacing (every N-th dump frame)"
set ylabel "ratio warm / cold"
set logscale x 2
set key bottom right
set yrange [0:1.2]
plot for [d in "paper_triax_dense paper_iso quick_triax_dense quick_iso"] \
  "< awk -F'\t' '\$1==\"".d."\"' $out" using 3:7 with linespoints title d." (iterations)", \
  "< awk -F'\t' '\$1==\"paper_triax_dense\"' $out" using 3:14 with linespoints dt 2 title "paper_triax_dense CHOLMOD wall (noisy: shared machine)"
GP
echo "wrote $out"
