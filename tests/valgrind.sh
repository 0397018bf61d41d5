#!/bin/sh
# make valgrind: the demo's pipeline, every stage under valgrind memcheck;
# fails on any error or leak.
set -e
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=$top/$B:$PATH
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT INT TERM
V="valgrind -q --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect"
dump=$top/tests/data/iso_N6000_s3_iso1500kPa.dump.gz
$V gh-read "$dump" > "$T/p.gh"
$V gh-neighbors < "$T/p.gh" > "$T/n.gh"
$V gh-resist -v < "$T/n.gh" > "$T/e.gh" 2> "$T/err" || { cat "$T/err"; exit 1; }
$V gh-solve -a < "$T/e.gh" > /dev/null
$V gh-solve -z --solver cg --temps -o /dev/null < "$T/e.gh" > "$T/t.gh"
$V gh-directed -a < "$T/e.gh" > /dev/null
$V gh-directed -z --mode all --paths < "$T/e.gh" > /dev/null 2>&1
$V gh-stats --all --heat < "$T/t.gh" > /dev/null
$V gh-cat -m "$T/t.gh" > /dev/null
$V gh-vtk -o "$T/v" "$T/t.gh" > /dev/null
echo "valgrind: the demo pipeline is clean"
