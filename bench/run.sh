#!/bin/sh
# make bench: speed, memory and scale of every stage, the SciPy baseline,
# and what accuracy costs in time.  Writes bench/results/ (TSV, PNG, report).
#   BENCH_MAX   largest tiling to run (default 1100000 particles)
#   BENCH_QUICK=1  only the small sizes (a smoke run)
#   BENCH_HUGE=1   also 1e7 spheres with the iterative solver (about 5 minutes)
set -e
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
R=$top/bench/results
case $B in /*) ;; *) B=$top/$B ;; esac
# work files in memory where there is a tmpfs (stage times then measure the
# tools, not the disk), a private copy of the tools, the tiler, the sample
work=ghbench
. "$top/bench/setup.sh"
mkdir -p "$R"
MAX=${BENCH_MAX:-1100000}
[ -n "$BENCH_QUICK" ] && MAX=30000
cc $CFLAGS "$top/bench/passthru.c" $LIBS -o "$W/passthru"
PY=/usr/bin/python3
sh "$top/tests/deps.sh" python3-scipy gnuplot-nox || exit 1   # the baseline, the plots

# ---- the machine --------------------------------------------------------
{
	echo "date	$(date -u +%Y-%m-%dT%H:%MZ)"
	echo "cpu	$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "cores	$(nproc)"
	echo "memory	$(awk '/MemTotal/{printf "%.1f GiB", $2/1048576}' /proc/meminfo)"
	echo "compiler	$(cc --version | head -1)"
	echo "cflags	-std=c11 -O2 -g"
	echo "blas	$(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3 2>/dev/null)"
	echo "suitesparse	$(dpkg-query -W -f '${Version}' libsuitesparse-dev 2>/dev/null)"
	echo "scipy	$($PY -c 'import scipy; print(scipy.__version__)')"
} > "$R/machine.tsv"

# ---- samples: a real LIGGGHTS sample, mirror-tiled about its walls -------
# (wbox and $W/s6000.gh from bench/setup.sh)
gh-read "$top/examples/data/k0_N1000_s2_iso100kPa.dump.gz" > "$W/p1000.gh"
sizes=""
make_size() {   # NAME NX NY NZ
	n=$(( 6000 * $2 * $3 * $4 ))
	[ "$n" -le "$MAX" ] || return 0
	"$W/tile" "$2" "$3" "$4" "$wbox" < "$W/s6000.gh" > "$W/p$n.gh"
	sizes="$sizes $n"
}
sizes=1000
make_size a 1 1 1
make_size b 2 1 1
make_size c 2 2 1
make_size d 4 2 2
make_size e 4 4 4
make_size f 6 6 5

timed() {   # timed OUT STAGE N CMD... : wall, user, sys, peak RSS
	out=$1 stage=$2 n=$3; shift 3
	/usr/bin/time -f "%e	%U	%S	%M" -o "$W/time" sh -c "$*"
	printf '%s\t%s\t%s\n' "$n" "$stage" "$(cat "$W/time")" >> "$out"
}

# awk prologue: a tool's columns by header name, never by position
HDR='FNR == 1 { delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
function col(n) { if (!(n in c)) { printf "bench: %s: no column %s\n", FILENAME, n > "/dev/stderr"; exit 1 } return $c[n] }'

# ---- per stage, at every size --------------------------------------------
S=$R/stages.tsv
printf 'n\tstage\twall_s\tuser_s\tsys_s\tmaxrss_kb\n' > "$S"
for n in $sizes; do
	f=$W/p$n.gh
	gh-cat -t particles "$f" | awk -F'\t' "$HDR"'{ print col("x"), col("y"), col("z"), col("r") }' > "$W/p$n.xyzr"
	timed "$S" read "$n" "gh-read -f xyzr $W/p$n.xyzr > $W/r.gh"
	timed "$S" neighbors "$n" "gh-neighbors < $f > $W/n.gh"
	timed "$S" resist "$n" "gh-resist < $W/n.gh > $W/e$n.gh"
	# what one stage pays to read and write the whole network frame
	timed "$S" pipe "$n" "$W/passthru < $W/e$n.gh > /dev/null"
	for ax in x y z; do
		if [ "$n" -le 100000 ]; then
			timed "$S" "solve_cholmod_$ax" "$n" "gh-solve -$ax --solver cholmod < $W/e$n.gh > $W/k_$ax.tsv"
		fi
		timed "$S" "solve_cg_$ax" "$n" "gh-solve -$ax --solver cg --tol 1e-8 < $W/e$n.gh > /dev/null"
	done
	timed "$S" directed_all "$n" "gh-directed -a --mode all < $W/e$n.gh > /dev/null"
	timed "$S" directed_paired "$n" "gh-directed -a --mode paired < $W/e$n.gh > /dev/null"
	timed "$S" stats "$n" "gh-stats --all < $W/e$n.gh > /dev/null"
	# the whole pipeline, three axes of k_eff (CG) plus R (mode all)
	timed "$S" pipeline "$n" "gh-read -f xyzr $W/p$n.xyzr | gh-neighbors | gh-resist > $W/pp.gh && gh-solve -a --solver cg --tol 1e-8 < $W/pp.gh > /dev/null && gh-directed -a --mode all < $W/pp.gh > /dev/null"
	[ "$n" -ge 1000000 ] || rm -f "$W/n.gh"
done

# growth exponent per stage: least squares of log(wall) on log(n), n >= 6000
awk -F'\t' 'NR > 1 && $1 >= 6000 && $3 > 0 { x = log($1); y = log($3);
	s[$2] += 1; sx[$2] += x; sy[$2] += y; sxx[$2] += x*x; sxy[$2] += x*y }
	END { print "stage\tpoints\texponent"; for (k in s) if (s[k] > 2)
	printf "%s\t%d\t%.3f\n", k, s[k], (s[k]*sxy[k] - sx[k]*sy[k]) / (s[k]*sxx[k] - sx[k]*sx[k]) }' \
	"$S" | sort > "$R/growth.tsv"

# ---- the SciPy baseline, same physics, same command ----------------------
BL=$R/baseline.tsv
printf 'n\tsolver\tgranheat_s\tscipy_s\tratio\tk_granheat_x\tk_scipy_x\trel_diff_x\n' > "$BL"
for n in $sizes; do
	[ "$n" -le 100000 ] || continue
	for solver in direct cg; do
		# SciPy's direct solver (SuperLU) takes minutes past 3e4 spheres
		[ $solver = direct ] && [ "$n" -gt 30000 ] && continue
		gs=cholmod; [ $solver = cg ] && gs="cg --tol 1e-10"
		t0=$(date +%s.%N)
		gh-read -f xyzr "$W/p$n.xyzr" | gh-neighbors | gh-resist | gh-solve -a --solver $gs > "$W/g.tsv"
		t1=$(date +%s.%N)
		$PY "$top/bench/baseline.py" "$W/p$n.xyzr" --solver $solver > "$W/b.tsv"
		t2=$(date +%s.%N)
		kg=$(awk -F'\t' "$HDR"'col("axis") == "x" { print col("k_eff") }' "$W/g.tsv")
		kb=$(awk -F'\t' "$HDR"'col("axis") == "x" { print col("k_eff") }' "$W/b.tsv")
		awk -v n=$n -v s=$solver -v a=$t0 -v b=$t1 -v c=$t2 -v kg=$kg -v kb=$kb 'BEGIN {
			printf "%d\t%s\t%.3f\t%.3f\t%.2f\t%.12g\t%.12g\t%.2e\n", n, s, b-a, c-b, (c-b)/(b-a), kg, kb,
			(kg-kb)/kb < 0 ? (kb-kg)/kb : (kg-kb)/kb }' >> "$BL"
	done
done

# ---- what accuracy costs in time ------------------------------------------
A=$R/accuracy.tsv
printf 'n\tknob\tsetting\tseconds\tk_z\trel_error\treference\n' > "$A"
acc() {   # N KNOB SETTING REFK REFNAME CMD
	n=$1 knob=$2 set=$3 ref=$4 refname=$5; shift 5
	t0=$(date +%s.%N)
	k=$(sh -c "$*" | awk -F'\t' "$HDR"'col("axis") == "z" { print col("k_eff") }')
	t1=$(date +%s.%N)
	awk -v n=$n -v kn="$knob" -v s="$set" -v a=$t0 -v b=$t1 -v k=$k -v r=$ref -v rn="$refname" 'BEGIN {
		e = r != 0 ? (k - r) / r : 0; if (e < 0) e = -e;
		printf "%d\t%s\t%s\t%.4f\t%.12g\t%.3e\t%s\n", n, kn, s, b-a, k, e, rn }' >> "$A"
}
for n in $sizes; do
	[ "$n" -ge 6000 ] || continue
	case $n in 6000|96000|1080000) ;; *) continue ;; esac
	e=$W/e$n.gh
	# the solver: reference = CHOLMOD where it fits, else CG at 1e-12
	if [ "$n" -le 100000 ]; then
		ref=$(gh-solve -z --solver cholmod < "$e" | awk -F'\t' "$HDR"'col("axis") == "z" { print col("k_eff") }'); refname=cholmod
		acc $n solver cholmod "$ref" $refname "gh-solve -z --solver cholmod < $e"
	else
		ref=$(gh-solve -z --solver cg --tol 1e-12 < "$e" | awk -F'\t' "$HDR"'col("axis") == "z" { print col("k_eff") }'); refname=cg_1e-12
	fi
	for tol in 1e-2 1e-3 1e-4 1e-6 1e-8 1e-10 1e-12; do
		acc $n solver "cg_$tol" "$ref" $refname "gh-solve -z --solver cg --tol $tol < $e"
	done
	# the near-contact cutoff: reference = the widest, 1.0 r_ij
	cref=$(gh-neighbors --cutoff 1.0 < "$W/p$n.gh" | gh-resist | gh-solve -z --solver cg --tol 1e-12 | awk -F'\t' "$HDR"'col("axis") == "z" { print col("k_eff") }')
	for c in 0 0.25 0.5 1.0; do
		acc $n cutoff "$c" "$cref" cutoff_1.0 "gh-neighbors --cutoff $c < $W/p$n.gh | gh-resist | gh-solve -z --solver cg --tol 1e-12"
	done
	# effects, each on a scene where it matters: reference = included
	for spec in "gas|" "rarefaction|--set gas=helium --set gas.pressure=1000" "radiation|--set temperature=1000"; do
		eff=${spec%%|*} sc=${spec#*|}
		r1=$(gh-neighbors $sc < "$W/p$n.gh" | gh-resist $sc --set effects=+$eff | gh-solve -z --solver cg --tol 1e-12 | awk -F'\t' "$HDR"'col("axis") == "z" { print col("k_eff") }')
		acc $n effects "with_$eff" "$r1" "with_$eff" "gh-neighbors $sc < $W/p$n.gh | gh-resist $sc --set effects=+$eff | gh-solve -z --solver cg --tol 1e-12"
		acc $n effects "without_$eff" "$r1" "with_$eff" "gh-neighbors $sc --set effects=-$eff < $W/p$n.gh | gh-resist $sc --set effects=-$eff | gh-solve -z --solver cg --tol 1e-12"
	done
done
# the network models against the FEM (bench/results/fem.tsv, `make fem`):
# the rows of knobs model and fem, kept when this section is rerun
[ -f "$R/fem.tsv" ] && /usr/bin/python3 "$top/bench/fem/accuracy_rows.py" "$R"
# the element model on the solver knob, beside the paper's (knob element_*)
[ -n "$BENCH_QUICK" ] || GH_BIN=$B sh "$top/bench/model/accuracy.sh"

# ---- R: paired against all, and how each predicts 1 / k_eff --------------
M=$R/modes.tsv
printf 'sample\tk_x\tk_z\tR_all_x\tR_all_z\tR_paired_x\tR_paired_z\tt_all_s\tt_paired_s\n' > "$M"
for d in "$top"/examples/data/*.dump.gz; do
	gh-read "$d" | gh-neighbors | gh-resist > "$W/m.gh"
	k=$(gh-solve -xz < "$W/m.gh" | awk -F'\t' "$HDR"'{ printf "%s\t", col("k_eff") }')
	t0=$(date +%s.%N)
	ra=$(gh-directed -xz --mode all < "$W/m.gh" | awk -F'\t' "$HDR"'{ printf "%s\t", col("R") }')
	t1=$(date +%s.%N)
	rp=$(gh-directed -xz --mode paired < "$W/m.gh" | awk -F'\t' "$HDR"'{ printf "%s\t", col("R") }')
	t2=$(date +%s.%N)
	printf '%s\t%s%s%s%.4f\t%.4f\n' "$(basename "$d" .dump.gz)" "$k" "$ra" "$rp" \
		"$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)" >> "$M"
done
# Pearson correlation of R with 1/k, both axes, per experiment (R is a
# sample-scale resistance: it compares only within one sample size)
modes_fit() {
	awk -F'\t' 'NR>1 { e = $1; sub(/_s.*/, "", e); for (a = 0; a < 2; a++) { y = 1 / $(2+a);
		xa = $(4+a); xp = $(6+a); n[e]++; sy[e] += y; syy[e] += y*y; sa[e] += xa; saa[e] += xa*xa;
		sp[e] += xp; spp[e] += xp*xp; say[e] += xa*y; spy[e] += xp*y } }
		END { print "experiment\tpoints\tr_all\tr_paired"; for (e in n) printf "%s\t%d\t%.4f\t%.4f\n", e, n[e],
		(n[e]*say[e] - sa[e]*sy[e]) / sqrt((n[e]*saa[e] - sa[e]*sa[e]) * (n[e]*syy[e] - sy[e]*sy[e])),
		(n[e]*spy[e] - sp[e]*sy[e]) / sqrt((n[e]*spp[e] - sp[e]*sp[e]) * (n[e]*syy[e] - sy[e]*sy[e])) }' "$1"
}
modes_fit "$M" > "$R/modes_fit.tsv"

# ---- the 2e4 target exactly (20000 spheres, the default pipeline against
# the SciPy baseline) and the frames per second of the examples study:
# bench/study.sh, target20000.tsv and study.tsv

# ---- the share of the time spent moving the stream (largest sample) --------
big=$(echo $sizes | awk '{print $NF}')
PS=$R/pipe.tsv
printf 'n\tframe_MB\tpassthru_s\tpipeline_s\tframes_moved\tshare\n' > "$PS"
t0=$(date +%s.%N); "$W/passthru" < "$W/e$big.gh" > /dev/null; t1=$(date +%s.%N)
gh-neighbors < "$W/p$big.gh" | gh-resist | gh-solve -a --solver cg --tol 1e-8 > /dev/null; t2=$(date +%s.%N)
# neighbors -> resist -> solve moves about two network frames
awk -v n=$big -v mb=$(du -m "$W/e$big.gh" | cut -f1) -v a=$t0 -v b=$t1 -v c=$t2 'BEGIN {
	printf "%d\t%d\t%.2f\t%.2f\t2\t%.2f\n", n, mb, b-a, c-b, 2*(b-a)/(c-b) }' >> "$PS"

# ---- polydisperse neighbour search: radius ratio 1:10 stays linear ------
P=$R/poly.tsv
printf 'n\tseconds\tmaxrss_kb\tedges\n' > "$P"
for n in 10000 100000 400000; do
	$PY - "$n" "$W/poly.xyzr" <<'PY'
import math, random, sys
n = int(sys.argv[1]); rnd = random.Random(n)
r = [math.exp(rnd.uniform(math.log(0.01), math.log(0.1))) for _ in range(n)]
L = (sum(4 / 3 * math.pi * x ** 3 for x in r) / 0.3) ** (1 / 3)
with open(sys.argv[2], "w") as f:
    for x in r:
        f.write("%.9g %.9g %.9g %.9g\n" % (rnd.uniform(0, L), rnd.uniform(0, L), rnd.uniform(0, L), x))
PY
	gh-read -f xyzr "$W/poly.xyzr" > "$W/poly.gh"
	/usr/bin/time -f "%e %M" -o "$W/time" gh-neighbors < "$W/poly.gh" 2>/dev/null > "$W/polyn.gh"
	printf '%s\t%s\t%s\t%s\n' "$n" "$(cut -d' ' -f1 "$W/time")" "$(cut -d' ' -f2 "$W/time")" \
		"$(gh-cat -m "$W/polyn.gh" | sed -n 's/.*contacts=\([0-9]*\) near=\([0-9]*\).*/\1 \2/p' | awk '{print $1 + $2}')" >> "$P"
done

# ---- reading text: MB/s, plain and gzip (the 1e6 sample as a 12-column dump)
T=$R/read.tsv
printf 'input\tmegabytes\tseconds\tMB_per_s\n' > "$T"
big=$(echo $sizes | awk '{print $NF}')
awk -v n="$(wc -l < "$W/p$big.xyzr")" 'BEGIN { print "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" n
	print "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id type x y z radius vx vy vz fx fy fz" }
	{ printf "%d 1 %.10e %.10e %.10e %.10e 1.2345e-02 -2.3456e-02 3.4567e-02 -1.234567e-03 2.345678e-03 -3.456789e-03\n", NR, $1, $2, $3, $4 }' \
	"$W/p$big.xyzr" > "$W/big.dump"
gzip -c "$W/big.dump" > "$W/big.dump.gz"
for f in big.dump big.dump.gz; do
	mb=$(du -m "$W/$f" | cut -f1)
	t0=$(date +%s.%N); gh-read "$W/$f" > /dev/null; t1=$(date +%s.%N)
	t2=$(date +%s.%N); zcat -f "$W/$f" > /dev/null; t3=$(date +%s.%N)
	awk -v f=$f -v mb=$mb -v a=$t0 -v b=$t1 'BEGIN { printf "gh-read %s\t%d\t%.3f\t%.1f\n", f, mb, b-a, mb/(b-a) }' >> "$T"
	awk -v f=$f -v mb=$mb -v a=$t2 -v b=$t3 'BEGIN { printf "zcat -f %s\t%d\t%.3f\t%.1f\n", f, mb, b-a, mb/(b-a) }' >> "$T"
done
rm -f "$W/big.dump" "$W/big.dump.gz"

# ---- memory over many frames: 100 and 1000 frames of 6000 spheres ------------
F=$R/frames.tsv
printf 'frames\tstage\tmaxrss_kb\twall_s\n' > "$F"
for nf in 100 1000; do
	set --; i=0; while [ $i -lt $nf ]; do set -- "$@" "$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz"; i=$((i+1)); done
	t0=$(date +%s.%N)
	/usr/bin/time -f "%M" -o "$W/m1" gh-read "$@" | /usr/bin/time -f "%M" -o "$W/m2" gh-neighbors |
	    /usr/bin/time -f "%M" -o "$W/m3" gh-resist | /usr/bin/time -f "%M" -o "$W/m4" gh-solve -a --solver cg --tol 1e-8 > "$W/fr.tsv"
	t1=$(date +%s.%N)
	for k in 1:gh-read 2:gh-neighbors 3:gh-resist 4:gh-solve; do
		printf '%s\t%s\t%s\t%.2f\n' $nf ${k#*:} "$(cat "$W/m${k%%:*}")" "$(echo "$t1 - $t0" | bc)" >> "$F"
	done
done

# ---- 1e7 spheres, iterative solver (BENCH_HUGE=1) -------------------------
if [ -n "$BENCH_HUGE" ]; then
	H=$R/huge.tsv
	printf 'n\tstage\twall_s\tuser_s\tsys_s\tmaxrss_kb\n' > "$H"
	hd=/tmp; "$W/tile" 12 12 12 "$wbox" < "$W/s6000.gh" > "$hd/gh_huge_p.gh"
	n=$((6000 * 1728))
	timed "$H" neighbors $n "gh-neighbors < $hd/gh_huge_p.gh > $hd/gh_huge_n.gh"
	rm -f "$hd/gh_huge_p.gh"
	timed "$H" resist $n "gh-resist < $hd/gh_huge_n.gh > $hd/gh_huge_e.gh"
	rm -f "$hd/gh_huge_n.gh"
	timed "$H" solve_cg_z $n "gh-solve -z --solver cg --tol 1e-8 < $hd/gh_huge_e.gh > $R/huge_k.tsv"
	timed "$H" directed_all_z $n "gh-directed -z --mode all < $hd/gh_huge_e.gh > $R/huge_R.tsv"
	rm -f "$hd/gh_huge_e.gh"
fi

# ---- plots ----------------------------------------------------------------
gnuplot -e "R='$R'" "$top/bench/plots.gp"
sh "$top/bench/report.sh" "$R" > "$R/report.md"
cat "$R/report.md"
