#!/bin/sh
# The Python loop in process (granheat(3)) against the shell pipeline, over
# the bundled paper_* dumps (#26): per dump
#   shell:  gh-read F | gh-neighbors | gh-resist > net; gh-solve -a < net; gh-directed -a < net
#   python: for f in gh.read(F): net = gh.resist(gh.neighbors(f)); gh.solve(net); gh.directed(net)
# the two alternated REPS times (default 3); the k and R of both compared
# (they must be the same doubles).  Writes bench/results/python.tsv: wall and
# CPU seconds (user + sys of the processes) of each run, and the medians'
# ratio python / shell.  With STAGES=stats, the other two stages instead:
#   shell:  gh-read F | gh-neighbors | gh-resist > net; gh-stats --all -o st < net;
#           gh-transient -z --times 0.02,0.05 < net
#   python: net = ...; gh.stats(net, tables="all"); gh.transient(net, [0.02, 0.05], axis="z")
# their fabric anisotropy, porosity and mean_T compared, into
# bench/results/python_stages.tsv.  Usage: [STAGES=stats] sh bench/python.sh [BUILD_DIR]
B=${1:-build}
STAGES=${STAGES:-net}
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B:$PATH
export PATH LC_ALL=C GRANHEAT_LIB="$B/libgranheat.so"
REPS=${REPS:-3}
# one BLAS thread in both (CHOLMOD's supernodal kernels): OpenBLAS threads
# that spin on a shared machine make the CPU seconds of either a lottery
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
PY=/usr/bin/python3
out=$top/bench/results/python.tsv
[ "$STAGES" = stats ] && out=$top/bench/results/python_stages.tsv
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT INT TERM
[ -f "$B/libgranheat.so" ] || make -s -C "$top" lib B="$B" || exit 1
set -- "$top"/examples/data/paper_*.dump.gz
nframes=0
for f; do nframes=$((nframes + $(zcat "$f" | grep -c '^ITEM: TIMESTEP'))); done

# the loop's head, the same in both modes; then the stages' body
cat > "$T/loop.py" <<'EOF'
import sys
sys.path.insert(0, sys.argv[1])
import granheat as gh
out = open(sys.argv[2], "w")
for path in sys.argv[3:]:
    for f in gh.read(path):
        net = gh.resist(gh.neighbors(f))
EOF
[ "$STAGES" = stats ] || cat >> "$T/loop.py" <<'EOF'
        k = gh.solve(net, axes="xyz")
        R = gh.directed(net, axes="xyz")
        for a in range(len(k["axis"])):
            out.write("%d\t%s\t%.17g\t%.17g\n" % (k["frame"][a], k["axis"][a],
                                                 k["k_eff"][a], R["R"][a]))
EOF
cat > "$T/shell.sh" <<'EOF'
o=$1; shift; : > "$o"
for f; do
	gh-read "$f" | gh-neighbors | gh-resist > "$T/net.gh"
	gh-solve -a -H < "$T/net.gh" | cut -f1,3,4 > "$T/k.tsv"
	gh-directed -a -H < "$T/net.gh" | cut -f4 > "$T/R.tsv"
	paste "$T/k.tsv" "$T/R.tsv" >> "$o"
done
EOF
if [ "$STAGES" = stats ]; then
cat >> "$T/loop.py" <<'EOF'
        st = gh.stats(net, tables="all")
        tr = gh.transient(net, [0.02, 0.05], axis="z")
        for k in range(2):
            out.write("%d\t%.17g\t%.17g\t%.17g\n" % (st["fabric"]["frame"][0],
                      st["fabric"]["anisotropy"][0], st["sample"]["porosity"][0],
                      tr["mean_T"][k]))
EOF
cat > "$T/shell.sh" <<'EOF'
o=$1; shift; : > "$o"
for f; do
	gh-read "$f" | gh-neighbors | gh-resist > "$T/net.gh"
	gh-stats --all -H -o "$T/st" < "$T/net.gh"
	gh-transient -z --times 0.02,0.05 -H -o "$T/tr.tsv" < "$T/net.gh" > /dev/null
	cut -f1,19 "$T/st.fabric.tsv" > "$T/a.tsv"
	cut -f17 "$T/st.sample.tsv" > "$T/n.tsv"
	paste "$T/a.tsv" "$T/n.tsv" | awk '{ print; print }' > "$T/an.tsv"
	cut -f4 "$T/tr.tsv" | paste "$T/an.tsv" - >> "$o"
done
EOF
fi
export T
# wall and CPU seconds of a command: "wall cpu"
timed() {
	$PY - "$@" <<'EOF'
import os, subprocess, sys, time
t0, c0 = time.monotonic(), os.times()
subprocess.run(sys.argv[1:], check=True)
t1, c1 = time.monotonic(), os.times()
print("%.3f %.3f" % (t1 - t0, (c1.children_user - c0.children_user) +
                     (c1.children_system - c0.children_system)))
EOF
}
printf 'run\tmethod\tframes\twall_s\tcpu_s\n' > "$T/runs.tsv"
r=1
while [ $r -le "$REPS" ]; do
	set -- $(timed sh "$T/shell.sh" "$T/shell.out" "$top"/examples/data/paper_*.dump.gz) || exit 1
	printf '%d\tshell\t%d\t%s\t%s\n' $r $nframes "$1" "$2" >> "$T/runs.tsv"
	set -- $(timed $PY "$T/loop.py" "$top/python" "$T/python.out" "$top"/examples/data/paper_*.dump.gz) || exit 1
	printf '%d\tpython\t%d\t%s\t%s\n' $r $nframes "$1" "$2" >> "$T/runs.tsv"
	r=$((r + 1))
done
if ! cmp -s "$T/shell.out" "$T/python.out"; then
	echo "bench/python.sh: the Python loop's numbers differ from the pipeline's" >&2
	diff "$T/shell.out" "$T/python.out" | head -5 >&2
	exit 1
fi
rows=$(wc -l < "$T/python.out")
$PY - "$T/runs.tsv" "$rows" "$(nproc)" "$(uptime | sed 's/.*load average: //')" "$OPENBLAS_NUM_THREADS" > "$out" <<'EOF'
import statistics, sys
runs = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])][1:]
out = ["run\tmethod\tframes\twall_s\tcpu_s"] + ["\t".join(r) for r in runs]
med = {}
for m in ("shell", "python"):
    med[m] = [statistics.median(float(r[i]) for r in runs if r[1] == m) for i in (3, 4)]
    out.append("median\t%s\t%s\t%.3f\t%.3f" % (m, runs[0][2], med[m][0], med[m][1]))
out.append("ratio\tpython/shell\t%s\t%.3f\t%.3f" % (
    runs[0][2], med["python"][0] / med["shell"][0], med["python"][1] / med["shell"][1]))
print("\n".join(out))
print("# %s rows of numbers, identical in both; OPENBLAS_NUM_THREADS=%s; %s cores, "
      "load average at the end %s" % (sys.argv[2], sys.argv[5], sys.argv[3], sys.argv[4]))
EOF
cat "$out"
