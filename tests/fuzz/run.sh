#!/bin/sh
# make fuzz: AFL++ on every reader, each for FUZZ_SECONDS (default 60), on
# instrumented ASan builds of the real tools (the readers exit 1 on bad
# input, which AFL takes as a normal end; a crash is a signal).  Crashing
# inputs are copied to tests/fuzz/crashes/, where t_fuzz.sh replays them.
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
secs=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-2}
command -v afl-fuzz >/dev/null 2>&1 || {
	echo "fuzz: installing afl++"
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq afl++ >/dev/null
}
cd "$top"
AFL_USE_ASAN=1 make -s tools B=build-fuzz CC=afl-clang-fast OPT="-O1 -g" >/dev/null
out=${FUZZ_OUT:-$top/build-fuzz/out}
mkdir -p "$out"
export AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1 \
	AFL_NO_AFFINITY=1 ASAN_OPTIONS=abort_on_error=1:symbolize=0:detect_leaks=0
F=$top/build-fuzz
run() {  # NAME SEEDS CMD...
	name=$1 seeds=$2; shift 2
	afl-fuzz -V "$secs" -i "$top/tests/fuzz/$seeds" -o "$out/$name" -m none -t 2000 -- "$@" \
		> "$out/$name.log" 2>&1 || true
	s=$out/$name/default/fuzzer_stats
	printf '%s\t%s execs\t%s crashes\t%s hangs\n' "$name" \
		"$(awk '$1=="execs_done"{print $3}' "$s")" "$(awk '$1=="saved_crashes"{print $3}' "$s")" \
		"$(awk '$1=="saved_hangs"{print $3}' "$s")"
	for c in "$out/$name"/default/crashes/id:*; do
		[ -f "$c" ] && cp "$c" "$top/tests/fuzz/crashes/$name-$(basename "$c" | cut -c1-9 | tr : _)"
	done
	return 0
}
n=0
targets=${FUZZ_TARGETS:-dump xyzr tsv stream solve directed}
for name in $targets; do
	case $name in
	dump) t="dump dump $F/gh-read -f dump @@" ;;
	xyzr) t="xyzr xyzr $F/gh-read -f xyzr @@" ;;
	tsv) t="tsv tsv $F/gh-read -f tsv @@" ;;
	stream) t="stream stream $F/gh-cat @@" ;;
	solve) t="solve stream $F/gh-solve -a" ;;
	directed) t="directed stream $F/gh-directed -a" ;;
	*) echo "fuzz: unknown target $name" >&2; exit 2 ;;
	esac
	set -- $t
	run "$@" &
	n=$((n + 1))
	[ $((n % jobs)) -eq 0 ] && wait
done
wait
