# Issue 17: a multi-frame study spread over processes with gh-read --shard
# K/N (GNU parallel, or xargs -P when parallel is missing) gives, joined
# with cat and sort on the frame column, the serial run's rows byte for byte.
. "$top/tests/lib.sh"
E=$top/examples/data
# two multi-frame dumps of the bundled examples (9 + 9 frames, 1000 spheres),
# else the test sample repeated (one frame each)
set -- "$E/quick_iso.dump.gz" "$E/quick_k0.dump.gz"
[ -f "$1" ] && [ -f "$2" ] || set -- "$D/iso_N6000_s3_iso1500kPa.dump.gz" "$D/iso_N6000_s3_iso1500kPa.dump.gz"
FILES="$*"
N=4
nframes=$(for f in $FILES; do zcat "$f" | grep -c '^ITEM: TIMESTEP'; done | awk '{s += $1} END {print s}')

# run_shards RUNNER SEL CMD: CMD (a pipeline after gh-read, writing to
# $T/out.K) over the N shards of the selection SEL, by RUNNER
run_shards() {
	runner=$1 sel=$2 cmd=$3
	rm -f "$T"/out.*
	job="gh-read $sel --shard {}/$N $FILES 2>/dev/null | $cmd > $T/out.{}"
	case $runner in
	parallel) seq 0 $((N - 1)) | parallel --will-cite -j 2 "$job" ;;
	xargs) seq 0 $((N - 1)) | xargs -P 2 -I{} sh -c "$job" ;;
	esac
}
joined() { cat "$T"/out.* | sort -s -n -k1,1; }

runners=xargs
if parallel --version 2>/dev/null | grep -q 'GNU parallel'; then runners="parallel xargs"
else skip "GNU parallel runner" "no GNU parallel (make deps, or apt-get install parallel): xargs -P only"; fi

# gh-stats: --coord and --fabric, every frame; then every 2nd frame of the
# timesteps from 90001 on (the selection, then the shards of it)
for sel in "" "--every 2 --from 90001"; do
	gh-read $sel $FILES 2>/dev/null | gh-neighbors | gh-stats --coord -H > "$T/serial"
	n=$(wc -l < "$T/serial")
	for r in $runners; do
		run_shards $r "$sel" "gh-neighbors | gh-stats --coord -H"
		if joined | cmp -s - "$T/serial" && [ "$n" -gt "$N" ]; then
			ok "$r: $N shards ${sel:+($sel) }of $nframes frames, gh-stats --coord -H: sort -n of the rows = serial ($n rows)"
		else
			fail "$r: $N shards ${sel:+($sel) }gh-stats --coord -H = serial" "$(joined | diff - "$T/serial" | head -4)"
		fi
	done
done
# two tables to files (-o PREFIX), without headers; the header run is the
# header line plus the same rows.  (Not --sample: its strains are relative
# to the first frame a process sees, which a shard does not share.)
gh-read $FILES | gh-neighbors | gh-stats --fabric --coord -H -o "$T/ser"
gh-read $FILES | gh-neighbors | gh-stats --fabric > "$T/withhead"
tail -n +2 "$T/withhead" | cmp -s - "$T/ser.fabric.tsv" && [ "$(head -c 6 "$T/withhead")" = "frame	" ] \
	&& ok "gh-stats -H: the rows without the header line" || fail "gh-stats -H" "$(head -2 "$T/withhead")"
rm -f "$T"/out.*
for k in $(seq 0 $((N - 1))); do
	gh-read --shard $k/$N $FILES | gh-neighbors | gh-stats --fabric --coord -H -o "$T/out.$k"
done
for t in fabric coord; do
	cat "$T"/out.*.$t.tsv | sort -s -n -k1,1 | cmp -s - "$T/ser.$t.tsv" \
		&& ok "shards, gh-stats -o: the $t table = serial" || fail "shards: the $t table = serial" \
		"$(cat "$T"/out.*.$t.tsv | sort -s -n -k1,1 | diff - "$T/ser.$t.tsv" | head -3)"
done
# the rows carry the source file last and gh-read's frame number first
awk -F'\t' -v f="$(echo $FILES | cut -d' ' -f2)" -v n="$nframes" 'END{exit !($1 == n - 1 && $NF == f)}' "$T/ser.fabric.tsv" \
	&& ok "the last row: frame $((nframes - 1)) (counted across files), source the second file" \
	|| fail "frame and source columns" "$(tail -1 "$T/ser.fabric.tsv" | cut -f1,2)"

# gh-solve -H and gh-directed -H (their seconds column, a timing, left out)
for tool in "gh-solve -x" "gh-directed -x"; do
	gh-read $FILES | gh-neighbors | gh-resist | $tool > "$T/solve.head" 2>/dev/null
	sc=$(head -1 "$T/solve.head" | tr '\t' '\n' | grep -n '^seconds$' | cut -d: -f1)
	nosec() { if [ -n "$sc" ]; then cut -f "1-$((sc - 1)),$((sc + 1))-"; else cat; fi; }
	tail -n +2 "$T/solve.head" | nosec > "$T/serial"
	gh-read --shard 1/$N $FILES | gh-neighbors | gh-resist | $tool -H 2>/dev/null | head -1 | cut -f1 > "$T/f1"
	if [ "$(cat "$T/f1")" = 1 ]; then
		for r in $runners; do
			run_shards $r "" "gh-neighbors | gh-resist | $tool -H 2>/dev/null"
			joined | nosec | cmp -s - "$T/serial" && ok "$r: $N shards, $tool -H: sort -n = serial (without seconds)" \
				|| fail "$r: $N shards, $tool -H = serial" "$(joined | nosec | diff - "$T/serial" | head -3)"
		done
	else
		echo "# skip $tool: its frame column is the stream's position, not gh-read's index (tools/tool.h frame_index)"
	fi
done

# a shard with no frame: exit 0, a line on stderr, an empty stream
gh-read --shard 5/6 "$D/iso_N6000_s3_iso1500kPa.dump.gz" > "$T/o" 2> "$T/err"; rc=$?
[ $rc = 0 ] && [ ! -s "$T/o" ] && grep -q 'no frame' "$T/err" && ok "an empty shard: exit 0, says so, no frame" \
	|| fail "an empty shard" "exit $rc: $(cat "$T/err")"
gh-stats --coord < "$T/o" > "$T/s" 2>&1 && [ ! -s "$T/s" ] && ok "gh-stats on an empty shard prints nothing" \
	|| fail "gh-stats on an empty shard" "$(cat "$T/s")"
for bad in 3/3 -1/2 1/0 a/2 1/ 1; do
	expect_error "--shard $bad: usage error" 2 "shard" gh-read --shard "$bad" "$D/iso_N6000_s3_iso1500kPa.dump.gz"
done
