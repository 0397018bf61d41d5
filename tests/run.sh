#!/bin/sh
# Run every test: the C unit tests, then tests/t_*.sh and tests/t_*.py.
# Each check prints "ok NAME" or "FAIL NAME: expected ..., got ...", or
# "skip NAME: what is missing and how to get it" when it cannot run here; a
# test program fails as a whole when it exits non-zero or runs no check at
# all.  The last line is the count: "N passed, N failed, N skipped".
B=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B:$PATH
export PATH top
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LC_ALL=C
sh "$top/tests/deps.sh" python3 || exit 1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
trap 'exit 1' INT TERM   # a signal ends the run (the EXIT trap cleans up)
export T
log=$T/log
: > "$log"

# one_program NAME CMD...: its checks into the log, then its verdict
one_program() {
	name=$1; shift
	"$@" > "$T/prog.out" 2>&1
	rc=$?
	cat "$T/prog.out" >> "$log"
	n=$(grep -c -e '^ok ' -e '^FAIL ' -e '^skip ' "$T/prog.out")
	nf=$(grep -c '^FAIL ' "$T/prog.out")
	if [ "$rc" -ne 0 ] && [ "$nf" -eq 0 ]; then
		echo "FAIL $name: expected exit 0, got exit $rc (after $n checks)" >> "$log"
	elif [ "$n" -eq 0 ]; then
		echo "FAIL $name: expected at least one check, got none" >> "$log"
	fi
}
one_program unit "$B/unit"
for t in "$top"/tests/t_*.sh; do
	one_program "$(basename "$t")" sh "$t"
done
for t in "$top"/tests/t_*.py; do
	one_program "$(basename "$t")" python3 "$t"
done
grep -v '^ok ' "$log" | sed 's/^/  /'
pass=$(grep -c '^ok ' "$log")
failn=$(grep -c '^FAIL ' "$log")
skipn=$(grep -c '^skip ' "$log")
echo "$pass passed, $failn failed, $skipn skipped"
[ "$failn" -eq 0 ]
