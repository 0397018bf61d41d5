#!/bin/sh
# make fuzz: AFL++ on every reader and every tool that reads edges, each for
# FUZZ_SECONDS (default 60; issues 14 and 23 ask 600), on instrumented ASan+UBSan
# builds of the real tools.  The readers exit 1 on bad input, which AFL takes
# as a normal end; a crash is a signal (ASan aborts, UBSan traps).
#
# Mutation is structured (tests/fuzz/ghmut.py, an AFL++ Python custom
# mutator): field values, counts, metadata, table sizes and column types of
# valid streams and dumps, with the CRCs recomputed (also after AFL's own byte
# mutations, by its post_process) so that the mutation reaches the parser.
# Each target starts from its seed folder plus FUZZ_GEN mutants of it written
# by ghmut.py gen; mutants that already crash are reported (gen-crashes) and
# kept out of AFL's start corpus.
#
# Crashing inputs are listed; FUZZ_SAVE=1 copies them to tests/fuzz/crashes/,
# which t_fuzz.sh replays (keep only minimised, small ones: afl-tmin).
#
#   FUZZ_SECONDS=600 FUZZ_JOBS=2 make fuzz          # the full campaign
#   FUZZ_TARGETS="stream solve" FUZZ_SRC=../fuzzref sh tests/fuzz/run.sh
# Environment: FUZZ_SECONDS, FUZZ_JOBS (parallel targets, default 2),
# FUZZ_TARGETS, FUZZ_SRC (source tree to build, default this one), FUZZ_OUT,
# FUZZ_GEN (generated mutants per target, default 300), FUZZ_NICE (default 10).
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
secs=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-2}
src=${FUZZ_SRC:-$top}
ngen=${FUZZ_GEN:-300}
nice=${FUZZ_NICE:-10}
sh "$(dirname "$0")/../deps.sh" afl++ || exit 1
(cd "$src" && AFL_USE_ASAN=1 AFL_USE_UBSAN=1 nice -n "$nice" make -s tools B=build-fuzz \
	CC=afl-clang-fast OPT="-O1 -g" >/dev/null)
F=$src/build-fuzz
out=${FUZZ_OUT:-$src/build-fuzz/out}
mkdir -p "$out"
export AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1 \
	AFL_NO_AFFINITY=1 AFL_SKIP_CRASHES=1 \
	ASAN_OPTIONS=abort_on_error=1:symbolize=0:detect_leaks=0:allocator_may_return_null=1 \
	UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1 \
	PYTHONPATH=$top/tests/fuzz AFL_PYTHON_MODULE=ghmut
S=$top/tests/fuzz
run() {  # NAME SEEDS STDIN(0|1) CMD...
	name=$1 seeds=$2 stdin=$3; shift 3
	gen=$out/$name.in
	rm -rf "$gen" "$out/$name"
	mkdir -p "$gen" "$out/$name.gen-crashes"
	cp "$S/$seeds"/* "$gen"/
	/usr/bin/python3 "$S/ghmut.py" gen "$S/$seeds"/* -o "$gen" -n "$ngen" --seed 14
	# the generation pass: every mutant through the tool once
	ng=0 nc=0
	for f in "$gen"/*; do
		ng=$((ng + 1))
		if [ "$stdin" = 1 ]; then timeout 10 "$@" < "$f" > /dev/null 2> "$out/$name.err" && rc=0 || rc=$?
		else timeout 10 "$@" "$f" > /dev/null 2> "$out/$name.err" && rc=0 || rc=$?; fi
		if [ "$rc" -gt 1 ] && [ "$rc" -ne 2 ] || grep -q "Sanitizer\|runtime error" "$out/$name.err"; then
			nc=$((nc + 1))
			mv "$f" "$out/$name.gen-crashes/"
			printf '%s\texit %s\t%s\n' "$(basename "$f")" "$rc" \
			    "$(grep -m1 "ERROR\|runtime error\|SUMMARY" "$out/$name.err" | head -c 200)" \
			    >> "$out/$name.gen-crashes/list"
		fi
	done
	if [ "$stdin" = 1 ]; then set -- "$@"; else set -- "$@" @@; fi
	nice -n "$nice" afl-fuzz -V "$secs" -i "$gen" -o "$out/$name" -m none -t 2000 -- "$@" \
		> "$out/$name.log" 2>&1 || true
	s=$out/$name/default/fuzzer_stats
	printf '%s\t%s execs\t%s crashes\t%s hangs\t%s/%s generated mutants crash\n' "$name" \
		"$(awk '$1=="execs_done"{print $3}' "$s" 2>/dev/null)" \
		"$(awk '$1=="saved_crashes"{print $3}' "$s" 2>/dev/null)" \
		"$(awk '$1=="saved_hangs"{print $3}' "$s" 2>/dev/null)" "$nc" "$ng"
	if [ "${FUZZ_SAVE:-0}" = 1 ]; then
		mkdir -p "$S/crashes"
		for c in "$out/$name"/default/crashes/id:*; do
			[ -f "$c" ] && cp "$c" "$S/crashes/$name-$(basename "$c" | cut -c1-9 | tr : _)"
		done
	fi
	return 0
}
n=0
targets=${FUZZ_TARGETS:-dump xyzr tsv vtk vtkz legacy csv stream neighbors resist solve directed stats tensor ghvtk transient}
for name in $targets; do
	case $name in
	dump) t="dump dump 0 $F/gh-read -f dump" ;;
	xyzr) t="xyzr xyzr 0 $F/gh-read -f xyzr" ;;
	tsv) t="tsv tsv 0 $F/gh-read -f tsv" ;;
	stream) t="stream stream 0 $F/gh-cat" ;;
	neighbors) t="neighbors stream 1 $F/gh-neighbors" ;;
	resist) t="resist stream 1 $F/gh-resist" ;;
	solve) t="solve stream 1 $F/gh-solve -a" ;;
	directed) t="directed stream 1 $F/gh-directed -a" ;;
	stats) t="stats stream 1 $F/gh-stats --all" ;;
	tensor) t="tensor stream 1 $F/gh-solve --tensor" ;;
	vtk) t="vtk vtk 0 $F/gh-read -f vtk" ;;
	vtkz) t="vtkz vtkz 0 $F/gh-read -f vtk" ;;     # zlib blocks, UInt64 headers (#23)
	legacy) t="legacy legacy 0 $F/gh-read -f vtk" ;; # legacy VTK, boxes (#23)
	csv) t="csv csv 0 $F/gh-read -f csv" ;;
	ghvtk) mkdir -p "$out/ghvtk.files"; t="ghvtk stream 1 $F/gh-vtk -o $out/ghvtk.files/f" ;;
	transient) t="transient stream 1 $F/gh-transient --times 0:1:3 -z" ;;
	*) echo "fuzz: unknown target $name" >&2; exit 2 ;;
	esac
	set -- $t
	run "$@" &
	n=$((n + 1))
	[ $((n % jobs)) -eq 0 ] && wait
done
wait
