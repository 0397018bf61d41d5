#!/bin/sh
# gh-neighbors under adversarial layouts (issue 14): time and peak RSS per
# layout and size, as ratios against the uniform random layout of the same N
# measured in the same command.  A case that runs past ADV_TIMEOUT seconds
# (default 60) is recorded as "timeout" (seconds = the limit, a lower bound;
# its peak RSS is the peak until it was stopped).
#
#   sh bench/adversarial.sh [BUILD]     # BUILD: the tools' directory (default build)
#   ADV_SIZES="10000 100000" ADV_TIMEOUT=60 sh bench/adversarial.sh ../ref/build
#
# Layouts (spheres of radius 0.5 unless said; random ones overlap freely):
#   uniform    N random centres in a cube of side (1.5 N)^(1/3)
#   outlier    uniform + one sphere at x = 1e9
#   outliers3  uniform + three spheres at (1e12, 1e12, 1e12), (-1e12, 0, 0), (0, 0, 1e15)
#   line       N spheres along x, spacing 0.95 (a chain of contacts), jitter 0.01 in y, z
#   plane      N spheres in a square grid in z = 0, spacing 0.95, jitter 0.01
#   radii1000  N - 4 spheres in the cube, and 4 spheres of radius 500 resting on it
#              (radius ratio 1:1000)
# Writes bench/results/adversarial.tsv: N layout seconds peak_rss_mb
# time_ratio rss_ratio edges status cpu_seconds cpu_ratio (user + system;
# the wall time of a loaded machine measures its load).  The table of the
# tools before the issue-14 fix (hashed grid) is adversarial_prefix.tsv.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
sizes=${ADV_SIZES:-10000 100000 300000}
limit=${ADV_TIMEOUT:-60}
layouts=${ADV_LAYOUTS:-uniform outlier outliers3 line plane radii1000}
out=${ADV_OUT:-$top/bench/results/adversarial.tsv}
export LC_ALL=C
sh "$(dirname "$0")/../tests/deps.sh" time || exit 1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT INT TERM
mkdir -p "$(dirname "$out")"
printf 'N\tlayout\tseconds\tpeak_rss_mb\ttime_ratio\trss_ratio\tedges\tstatus\tcpu_seconds\tcpu_ratio\n' > "$out.tmp"
gen() {  # LAYOUT N -> xyzr on stdout
	/usr/bin/python3 - "$1" "$2" <<'EOF'
import random, sys
lay, n = sys.argv[1], int(sys.argv[2])
random.seed(14)
w = sys.stdout.write
L = (1.5 * n) ** (1 / 3.0)
def cube(m):
    for _ in range(m):
        w("%r %r %r 0.5\n" % (random.uniform(0, L), random.uniform(0, L), random.uniform(0, L)))
if lay == "uniform":
    cube(n)
elif lay == "outlier":
    cube(n); w("1e9 0 0 0.5\n")
elif lay == "outliers3":
    cube(n); w("1e12 1e12 1e12 0.5\n-1e12 0 0 0.5\n0 0 1e15 0.5\n")
elif lay == "line":
    for i in range(n):
        w("%r %r %r 0.5\n" % (0.95 * i, random.uniform(-0.01, 0.01), random.uniform(-0.01, 0.01)))
elif lay == "plane":
    m = int(n ** 0.5) + 1
    for i in range(n):
        w("%r %r %r 0.5\n" % (0.95 * (i % m), 0.95 * (i // m), random.uniform(-0.01, 0.01)))
elif lay == "radii1000":
    cube(n - 4)
    for k in range(4):   # big spheres resting on the top face, sinking 0.3 into it
        w("%r %r %r 500\n" % (L * (0.25 + 0.5 * (k % 2)), L * (0.25 + 0.5 * (k // 2)), L + 500 - 0.3))
EOF
}
for n in $sizes; do
	ut= ur= uc=
	for lay in $layouts; do
		gen "$lay" "$n" | "$B/gh-read" -f xyzr > "$W/in.gh" || { echo "adversarial: gh-read failed" >&2; exit 1; }
		# time outside timeout: the peak RSS of a case killed at the limit is kept
		/usr/bin/time -v -o "$W/time" timeout "$limit" "$B/gh-neighbors" < "$W/in.gh" > "$W/out.gh" 2> "$W/err"
		rc=$?
		s=$(awk -F': ' '/Elapsed \(wall clock\)/{n = split($2, t, ":"); v = 0; for (i = 1; i <= n; i++) v = v * 60 + t[i]; print v}' "$W/time" 2>/dev/null)
		m=$(awk -F': ' '/Maximum resident set size/{printf "%.1f", $2 / 1024}' "$W/time" 2>/dev/null)
		# user + system CPU: on a loaded machine the wall time measures the load
		cs=$(awk -F': ' '/User time/{u = $2} /System time/{y = $2} END{printf "%.2f", u + y}' "$W/time" 2>/dev/null)
		edges=NA
		if [ $rc -eq 0 ]; then
			status=ok
			edges=$("$B/gh-cat" -m < "$W/out.gh" | awk '/^# neighbors/{for (i = 1; i <= NF; i++) {split($i, kv, "="); if (kv[1] == "contacts") c = kv[2]; if (kv[1] == "near") e = kv[2]}; print c + e}')
		elif [ $rc -eq 124 ]; then status=timeout; s=$limit
		else status="exit$rc"; fi
		[ -n "$s" ] || s=NA
		[ -n "$m" ] || m=NA
		if [ "$lay" = uniform ]; then ut=$s ur=$m uc=$cs; fi
		cr=$(awk -v a="$cs" -v b="$uc" 'BEGIN{ if (a == "" || b == "") print "NA"; else printf "%.3g", a / (b < 0.01 ? 0.01 : b) }')
		tr=$(awk -v a="$s" -v b="$ut" 'BEGIN{ if (a == "NA" || b == "" || b == "NA" || b + 0 == 0) print "NA"; else printf "%.3g", a / (b < 0.01 ? 0.01 : b) }')
		rr=$(awk -v a="$m" -v b="$ur" 'BEGIN{ if (a == "NA" || b == "" || b == "NA" || b + 0 == 0) print "NA"; else printf "%.3g", a / b }')
		[ "$status" = timeout ] && tr=">$tr"
		printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "$lay" "$s" "$m" "$tr" "$rr" "$edges" "$status" "$cs" "$cr" | tee -a "$out.tmp"
	done
done
mv "$out.tmp" "$out"
echo "adversarial: wrote $out"
