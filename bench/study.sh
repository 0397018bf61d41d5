#!/bin/sh
# bench/study.sh: many frames, many runs (issue 17), in one command.
#   sh bench/study.sh [build]  -> bench/results/study.tsv, target20000.tsv
#
# 1. Frames per second of the examples study: every frame of the bundled
#    paper_* dumps through the default pipeline (gh-read | gh-neighbors |
#    gh-resist, then gh-solve -a and gh-directed -a), run three ways in a row:
#    serial (one file after the other), GNU parallel -j2 over (file, shard)
#    jobs (gh-read --shard K/2, rows joined with sort -s -n -k1,1, checked
#    equal to the serial rows byte for byte but for the wall-time column),
#    and serial with gh-solve --warm (k_equal: its largest relative change of
#    k; R does not depend on the solver and must be equal).
#    Ratios are against the serial run of the same command.
# 2. The 20000-sphere target: the real 6000-sphere LIGGGHTS sample tiled to
#    24000 and cut to its 20000 lowest-x spheres; the default pipeline (k in
#    three axes with --solver auto, R with the default --mode paired), R in
#    --mode all, against the SciPy baseline (bench/baseline.py: cKDTree,
#    scipy.sparse, Jacobi CG at rtol 1e-8 and SuperLU, Dijkstra for R in
#    mode all, timed by its own clock after loading the file) on the same
#    spheres; median of STUDY_REPEAT (default 3) runs each, ratios against
#    the default pipeline, and the numbers compared.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
R=$top/bench/results
PY=/usr/bin/python3
export LC_ALL=C
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT INT TERM
mkdir -p "$W/bin"
cp "$B"/gh-* "$W/bin/"                # a rebuild during the run cannot touch them
PATH=$W/bin:$PATH
sh "$top/tests/deps.sh" parallel || exit 1
now() { date +%s.%N; }
load() { cut -d' ' -f1 /proc/loadavg; }

# STUDY_PART=target runs part 2 only (study.tsv is kept)
# ---- 1. the examples study ---------------------------------------------------
if [ "${STUDY_PART:-all}" != target ]; then
dumps=${STUDY_DUMPS:-$(ls "$top"/examples/data/paper_*.dump.gz)}
nf=$(gh-read $dumps | gh-cat -m | grep -c '^# timestep')
study() {   # MODE: serial | j2 | warm; prints seconds
	rm -rf "$W/$1"; mkdir -p "$W/$1"
	t0=$(now)
	case $1 in
	serial|warm)
		i=0
		for f in $dumps; do
			i=$((i + 1))
			sh "$W/one.sh" "$f" "" "$W/$1/$i" "$([ $1 = warm ] && echo --warm)"
		done ;;
	j2)
		i=0
		for f in $dumps; do i=$((i + 1)); echo "$i $f"; done > "$W/jobs"
		# two shards of every file, two processes at a time
		awk '{ print $1, $2, 0; print $1, $2, 1 }' "$W/jobs" |
		    parallel -j 2 --colsep ' ' "sh $W/one.sh {2} {3}/2 $W/j2/{1}.{3}" ;;
	esac
	t1=$(now)
	echo "$t1 - $t0" | bc
}
cat > "$W/one.sh" <<'EOF'
gh-read ${2:+--shard $2} "$1" | gh-neighbors | gh-resist > "$3.gh"
gh-solve -a -H $4 < "$3.gh" > "$3.k"
gh-directed -a -H < "$3.gh" > "$3.R"
rm -f "$3.gh"
EOF
joined() {   # MODE KIND: the rows of every file in file order
	i=0
	for f in $dumps; do
		i=$((i + 1))
		if [ "$1" = j2 ]; then cat "$W/j2/$i.0.$2" "$W/j2/$i.1.$2" | sort -s -n -k1,1
		else cat "$W/$1/$i.$2"; fi
	done
}
S=$R/study.tsv
printf 'mode\tframes\tseconds\tframes_per_s\tspeedup\tk_equal\tR_equal\tload\n' > "$S"
ts=$(study serial); l=$(load)
awk -v f=$nf -v s=$ts -v l=$l 'BEGIN { printf "serial\t%d\t%.2f\t%.3f\t1.00\tyes\tyes\t%s\n", f, s, f / s, l }' >> "$S"
for m in j2 warm; do
	tm=$(study $m); l=$(load)
	# R (no solver in it) must equal the serial rows byte for byte but for
	# the wall-time column, k too for j2; warm's k within the solver tolerance
	same_but() {   # KIND COLUMN: the serial and this mode's rows, the column blanked
		for w in serial $m; do joined $w $1 | awk -F'\t' -v OFS='\t' -v c=$2 '{ $c = ""; print }' > "$W/$w.cmp"; done
		cmp -s "$W/serial.cmp" "$W/$m.cmp" && echo yes || echo no
	}
	eR=$(same_but R 10)
	if [ $m = j2 ]; then
		ek=$(same_but k 14)
	else
		joined serial k > "$W/a"; joined warm k > "$W/b"
		ek=$(paste "$W/a" "$W/b" | awk -F'\t' '{ n = NF / 2; d = $4 - $(n + 4); if (d < 0) d = -d; d /= $4; if (d > m) m = d } END { printf "%.1e", m }')
	fi
	awk -v m=$m -v f=$nf -v s=$tm -v s0=$ts -v ek=$ek -v eR=$eR -v l=$l 'BEGIN {
		printf "%s\t%d\t%.2f\t%.3f\t%.2f\t%s\t%s\t%s\n", m, f, s, f / s, s0 / s, ek, eR, l }' >> "$S"
done

fi

# ---- 2. 20000 spheres: the default pipeline against the SciPy baseline ------
CFLAGS="-std=c11 -O2 -I$top/lib -I$top/tools `pkg-config --cflags cholmod 2>/dev/null || echo -I/usr/include/suitesparse`"
LIBS="$B/tool.o $B/libgh.a `pkg-config --libs cholmod 2>/dev/null || echo -lcholmod -lsuitesparseconfig` -lz -lm"
cc $CFLAGS "$top/bench/tile.c" $LIBS -o "$W/tile"
wbox=$(awk '$1=="s3_iso1500kPa"{printf "%s,%s,%s,%s,%s,%s",$5,$7,$9,$11,$13,$15}' \
	"$top/examples/data/iso_N6000_walls_at_stages.txt")
gh-read "$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz" | "$W/tile" 4 1 1 "$wbox" |
    gh-cat -t particles | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ print $c["x"], $c["y"], $c["z"], $c["r"] }' | sort -g -k1,1 | head -20000 > "$W/p.xyzr"
rep=${STUDY_REPEAT:-3}
med() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
timed() {   # CMD: median seconds of rep runs, the last run's output in $W/out
	for k in $(seq "$rep"); do
		t0=$(now); sh -c "$1" > "$W/out"; t1=$(now); echo "$t1 - $t0" | bc
	done | med
}
vals() {   # k_x k_y k_z R_x R_y R_z of a granheat run ($W/k, $W/R) or the baseline ($W/out)
	if [ "$1" = gh ]; then
		awk -F'\t' 'NR > 1 { printf "%s\t", $4 }' "$W/k"; awk -F'\t' 'NR > 1 { printf "%s\t", $4 }' "$W/R"
	else
		awk -F'\t' '$1 ~ /^[xyz]$/ { printf "%s\t", $2 }' "$W/out"
		if grep -q '^R_' "$W/out"; then awk -F'\t' '$1 ~ /^R_/ { printf "%s\t", $2 }' "$W/out"; else printf '\t\t\t'; fi
	fi
}
T2=$R/target20000.tsv
printf 'n\tcode\tsettings\tseconds\tratio\tk_x\tk_y\tk_z\tR_x\tR_y\tR_z\tload\n' > "$T2"
row() {   # CODE SETTINGS SECONDS VALUES
	awk -F'\t' -v OFS='\t' -v c="$1" -v st="$2" -v s="$3" -v s0="${base:-$3}" -v l="$(load)" -v v="$4" \
	    'BEGIN { printf "20000\t%s\t%s\t%.3f\t%.2f\t%s%s\n", c, st, s, s / s0, v, l }' >> "$T2"
}
gh="gh-read -f xyzr $W/p.xyzr | gh-neighbors | gh-resist > $W/p.gh && gh-solve -a < $W/p.gh > $W/k"
base=$(timed "$gh && gh-directed -a < $W/p.gh > $W/R")
row granheat "default (solve auto = cg 1e-8 at 20000, directed paired)" "$base" "$(vals gh)"
s=$(timed "$gh && gh-directed -a --mode all < $W/p.gh > $W/R")
row granheat "solve auto, directed --mode all" "$s" "$(vals gh)"
s=$(timed "gh-read -f xyzr $W/p.xyzr | gh-neighbors | gh-resist > $W/p.gh && gh-solve -a --solver cholmod < $W/p.gh > $W/k && gh-directed -a --mode all < $W/p.gh > $W/R")
row granheat "solve cholmod, directed --mode all" "$s" "$(vals gh)"
timed_py() {   # ARGS: median of the baseline's own clock after loading (#total)
	for k in $(seq "$rep"); do
		$PY "$top/bench/baseline.py" "$W/p.xyzr" "$@" > "$W/out"
		awk -F'\t' '$1 == "#total" { print $2 }' "$W/out"
	done | med
}
s=$(timed_py --solver cg --directed)
row scipy "cg rtol 1e-8 (Jacobi), dijkstra (mode all), after loading" "$s" "$(vals py)"
s=$(timed_py --solver direct --directed)
row scipy "direct (SuperLU), dijkstra (mode all), after loading" "$s" "$(vals py)"
{
	echo "# machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; load column: 1-minute load average after the run"
} > "$R/study_machine.txt"
cat "$R/study.tsv" "$T2"
