#!/bin/sh
# Run every test: the C unit tests, then tests/t_*.sh and tests/t_*.py.
# Each prints "ok NAME" or "FAIL NAME: why"; the last line is the count.
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B:$PATH
export PATH top
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LC_ALL=C
command -v python3 >/dev/null 2>&1 || {
	echo "installing python3 for the tests"
	apt-get update -qq && apt-get install -y -qq python3 >/dev/null
}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT INT TERM
export T
log=$T/log
: > "$log"
"$B/unit" >> "$log" 2>&1 || echo "FAIL unit: exit $?" >> "$log"
for t in "$top"/tests/t_*.sh; do
	sh "$t" >> "$log" 2>&1 || echo "FAIL $(basename "$t"): exit $?" >> "$log"
done
for t in "$top"/tests/t_*.py; do
	python3 "$t" >> "$log" 2>&1 || echo "FAIL $(basename "$t"): exit $?" >> "$log"
done
grep -v '^ok ' "$log" | sed 's/^/  /'
pass=$(grep -c '^ok ' "$log")
failn=$(grep -c '^FAIL ' "$log")
echo "$pass passed, $failn failed"
[ "$failn" -eq 0 ]
