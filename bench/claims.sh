#!/bin/sh
# The paired R against mode all, builds side by side (issue 25):
#
#     sh bench/claims.sh BUILD [BUILD...]
#
# On the 6000-sphere sample tiled 6 x 6 x 5 (1 080 000 spheres; CLAIMS_N=20000:
# tiled 4 x 1 x 1, the first 20000 by x, as bench/speed.sh), resisted once,
# each build's gh-directed -a --mode all and --mode paired, CLAIMS_REPEAT
# runs (default 3) interleaved, nice 10: the process' CPU (user + sys), wall
# and peak RSS, and, where the build prints them (GH_DEBUG), the paired
# claims' CPU per axis.  Rows to bench/results/speed_claims_N.tsv and
# speed_claims_N_runs.tsv (appended: the earlier sessions' rows stay); a
# build's label is its directory's name, with the commit where it is a
# checkout's build directory.  --threads 1 where the build
# has it, so that CPU compares like with like; a last run per build with the
# default threads gives the wall time on both cores.
set -e
[ $# -ge 1 ] || { echo "usage: sh bench/claims.sh BUILD [BUILD...]" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
R=$top/bench/results
N=${CLAIMS_N:-1080000}
rep=${CLAIMS_REPEAT:-3}
B=$(cd "$1" && pwd)
work=ghclaims
. "$top/bench/setup.sh"
case $N in
1080000) "$W/tile" 6 6 5 "$wbox" < "$W/s6000.gh" | gh-neighbors | gh-resist > "$W/e.gh" ;;
20000)	"$W/tile" 4 1 1 "$wbox" < "$W/s6000.gh" | gh-cat -t particles |
	    awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ print $c["x"], $c["y"], $c["z"], $c["r"] }' | sort -g -k1,1 | head -20000 |
	    gh-read -f xyzr | gh-neighbors | gh-resist > "$W/e.gh" ;;
*) echo "claims: CLAIMS_N is 20000 or 1080000" >&2; exit 2 ;;
esac
T=$R/speed_claims_$N.tsv
[ -f "$T" ] || printf 'n\tbuild\trun\tclaims_cpu_x_s\tclaims_cpu_y_s\tclaims_cpu_z_s\tload\n' > "$T"
O=$R/speed_claims_${N}_runs.tsv
[ -f "$O" ] || printf 'n\tbuild\trun\tmode\tthreads\twall_s\tcpu_s\tmaxrss_kb\tload\n' > "$O"
label() {
	if c=$(git -C "$1/.." rev-parse --short HEAD 2>/dev/null); then
		echo "$(basename "$1")@$c"
	else
		basename "$1"
	fi
}
load() { cut -d' ' -f1 /proc/loadavg; }
one() {   # BUILD MODE THREADS RUN
	th=
	"$1/gh-directed" -h 2>&1 | grep -q -- --threads && th="--threads $3"
	[ "$3" = default ] && th=
	GH_DEBUG=1 /usr/bin/time -f "%e %U %S %M" -o "$W/t" nice -n 10 \
	    "$1/gh-directed" -a --mode $2 $th < "$W/e.gh" > "$W/rows" 2> "$W/err"
	awk -v n=$N -v b="$(label "$1")" -v r=$4 -v m=$2 -v t=$3 -v l="$(load)" \
	    '{ printf "%s\t%s\t%s\t%s\t%s\t%s\t%.2f\t%s\t%s\n", n, b, r, m, t, $1, $2 + $3, $4, l }' \
	    "$W/t" >> "$O"
	if [ "$2" = paired ] && grep -q 'claims [0-9]' "$W/err"; then
		grep 'claims [0-9]' "$W/err" | sed 's/.*claims \([0-9.]*\),.*/\1/' |
		    paste -s -d '\t' | awk -v n=$N -v b="$(label "$1")" -v r=$4 -v l="$(load)" \
		    '{ print n "\t" b "\t" r "\t" $0 "\t" l }' >> "$T"
	fi
	cut -f 1-9 "$W/rows" | md5sum | sed "s|-|$(label "$1") $2|" >> "$W/md5"
}
for k in $(seq "$rep"); do
	for b in "$@"; do
		b=$(cd "$b" && pwd)
		one "$b" all 1 "$k"
		one "$b" paired 1 "$k"
	done
done
for b in "$@"; do
	b=$(cd "$b" && pwd)
	one "$b" all default wall
	one "$b" paired default wall
done
echo "claims: R (md5 of columns 1-9) by build and mode:" >&2
sort -k2 "$W/md5" | uniq >&2
echo "claims: $T, $O" >&2
