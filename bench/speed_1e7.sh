#!/bin/sh
# bench/speed_1e7.sh: the default job at 1.04e7 spheres (the bundled
# 6000-sphere sample mirror-tiled 12 x 12 x 12), stage by stage from files,
# once (issue 25): wall, CPU (user + sys) and peak RSS of each stage.
#   nice -n 5 sh bench/speed_1e7.sh [BUILD]   -> bench/results/speed_10368000*.tsv
# Needs about 10 GB of memory at a time (gh-solve -a 9.1 GB) and 16 GB of
# disk in $TMPDIR (default /var/tmp: not a tmpfs, the streams would count
# against memory); run it alone.  A user's pipeline gh-read | gh-neighbors |
# gh-resist holds those three stages at once: 12.5 GB by the peaks below.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
R=$top/bench/results
work=ghspeed1e7 BENCH_DISK=1
. "$top/bench/setup.sh"
N=10368000
label="$(basename "$(dirname "$B")")/$(basename "$B")@$(git -C "$B/.." log -1 --format=%h 2>/dev/null || echo ?)"
one() {   # STAGE CMD: appends the stage's row
	l0=$(cut -d' ' -f1 /proc/loadavg)
	/usr/bin/time -f "%e %U %S %M" -o "$W/t" sh -c "$2"
	printf '%s\t%s\t%s\n' "$1" "$(cat "$W/t")" "$l0-$(cut -d' ' -f1 /proc/loadavg)" >> "$W/times"
}
: > "$W/times"
P=$W/bin
one "read (tile 12 12 12)" "$W/tile 12 12 12 $wbox < $W/s6000.gh > $W/p.gh"
one neighbors "$P/gh-neighbors < $W/p.gh > $W/n.gh"
rm -f "$W/p.gh"
one resist "$P/gh-resist < $W/n.gh > $W/e.gh"
rm -f "$W/n.gh"
one solve "$P/gh-solve -a < $W/e.gh > $W/k"
one directed "$P/gh-directed -a < $W/e.gh > $W/R"
awk -F'\t' -v n=$N -v b="$label" 'BEGIN { OFS = "\t"
	print "n", "build", "stage", "wall_s", "cpu_s", "maxrss_kb", "cpu_share", "load" }
	{ split($2, a, " "); s[NR] = $1; w[NR] = a[1]; c[NR] = a[2] + a[3]; m[NR] = a[4]
	  l[NR] = $3; t += c[NR] }
	END { for (i = 1; i <= NR; i++)
		print n, b, s[i], w[i], sprintf("%.2f", c[i]), m[i], sprintf("%.2f", c[i] / t), l[i]
	  print n, b, "total (stage by stage)", "-", sprintf("%.2f", t), "-", "-", "-" }' \
	"$W/times" > "$R/speed_$N.tsv"
printf 'b1\tk\t%s\nb1\tR\t%s\n' "$(awk -F'\t' 'NR > 1 { printf "%s ", $4 }' "$W/k")" \
	"$(awk -F'\t' 'NR > 1 { printf "%s ", $4 }' "$W/R")" > "$R/speed_${N}_values.tsv"
printf '# %s %s, %s cores, 1 run, stage by stage from files\nb1\t%s\n' "$(date -u +%Y-%m-%dT%H:%MZ)" \
	"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')" "$(nproc)" "$label" \
	> "$R/speed_${N}_machine.txt"
cat "$R/speed_$N.tsv" "$R/speed_${N}_values.tsv"
