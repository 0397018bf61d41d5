# The binary stream: CRC, truncation, output failures.
. "$top/tests/lib.sh"
gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz" | gh-neighbors > "$T/a.gh"
size=$(wc -c < "$T/a.gh")
# a flipped bit in the particle data
python3 - "$T/a.gh" "$T/flip.gh" 20000 <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read()); b[int(sys.argv[3])] ^= 0x10
open(sys.argv[2], "wb").write(b)
PY
expect_error "flipped bit caught by CRC" 1 "<stdin>: frame 0, table 'particles': data CRC mismatch" gh-cat < "$T/flip.gh"
python3 - "$T/a.gh" "$T/flip2.gh" $((size - 100)) <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read()); b[int(sys.argv[3])] ^= 0x01
open(sys.argv[2], "wb").write(b)
PY
expect_error "flipped bit in the edge table" 1 "frame 0, table 'edges': data CRC mismatch" gh-solve -x < "$T/flip2.gh"
head -c $((size - 1000)) "$T/a.gh" > "$T/trunc.gh"
expect_error "truncated stream" 1 "frame 0, table 'edges': truncated" gh-cat < "$T/trunc.gh"
head -c 10 "$T/a.gh" > "$T/t10.gh"
expect_error "truncated signature" 1 "frame 0: truncated" gh-cat < "$T/t10.gh"
cat "$T/a.gh" "$T/trunc.gh" > "$T/two.gh"
gh-cat < "$T/two.gh" > "$T/two.tsv" 2>"$T/err"; rc=$?
[ $rc = 1 ] && grep -q "frame 1, table 'edges': truncated" "$T/err" && ok "second frame truncated: named frame 1" || fail "second frame truncated" "rc $rc $(cat $T/err)"
# absurd row count in a header: refused without allocating it
python3 - "$T/a.gh" "$T/huge.gh" <<'PY'
import sys, struct, zlib
b = bytearray(open(sys.argv[1], "rb").read())
# first table header follows the frame header: find the name 'particles'
k = b.index(b"particles") + len("particles")
b[k:k + 8] = struct.pack("<Q", 1 << 60)
# recompute the header CRC so that only the count is absurd
ncols = struct.unpack("<I", b[k + 8:k + 12])[0]
p = k + 12
for _ in range(ncols):
    n = struct.unpack("<H", b[p:p + 2])[0]; p += 2 + n + 1
start = b.index(b"particles") - 2
b[p:p + 4] = struct.pack("<I", zlib.crc32(bytes(b[start:p])))
open(sys.argv[2], "wb").write(bytes(b[:p + 4 + 1000]))
PY
expect_error "absurd row count" 1 "table 'particles': absurd row count\|table 'particles': truncated table data" gh-cat < "$T/huge.gh"
# output failures: a full disk
gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz" > /dev/full 2> "$T/err"; rc=$?
[ $rc = 1 ] && grep -q "write error" "$T/err" && ok "gh-read > /dev/full fails" || fail "gh-read > /dev/full fails" "rc $rc"
gh-cat "$T/a.gh" > /dev/full 2> "$T/err"; rc=$?
[ $rc = 1 ] && grep -q "write error" "$T/err" && ok "gh-cat > /dev/full fails" || fail "gh-cat > /dev/full fails" "rc $rc"
gh-solve -x < "$T/a.gh" > /dev/full 2> "$T/err"; rc=$?
[ $rc != 0 ] && ok "gh-solve > /dev/full fails" || fail "gh-solve > /dev/full fails" "rc $rc"
# a closed pipe: SIGPIPE or an error, never success
( gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz"; echo $? > "$T/rc" ) 2>/dev/null | head -c 100 > /dev/null
rc=$(cat "$T/rc")
[ "$rc" != 0 ] && ok "gh-read | head -c 100: non-zero ($rc)" || fail "gh-read | head" "rc 0"

# ---- malformed frames for the stages downstream
tsvf() { printf '# frame 0\n# table particles\n# types i64 i32 f64 f64 f64 f64\nid\ttype\tx\ty\tz\tr\n1\t1\t0\t0\t0\t1\n2\t1\t2\t0\t0\t1\n'; }
{ tsvf; printf '# table edges\n# types i32 i32 f64 f64 f64 f64 f64 f64 u8 f64\ni\tj\td\th\trc\tnx\tny\tnz\tkind\tR\n0\t9\t2\t0\t0\t1\t0\t0\t2\t1\n'; } | gh-read -f tsv > "$T/oob.gh"
expect_error "edge index out of range (gh-solve)" 1 "frame 0: edge 0: particle index out of range" gh-solve -x < "$T/oob.gh"
expect_error "edge index out of range (gh-resist)" 1 "frame 0: edge 0: particle index out of range" gh-resist < "$T/oob.gh"
expect_error "edge index out of range (gh-directed)" 1 "frame 0: edge 0: particle index out of range" gh-directed -x < "$T/oob.gh"
{ tsvf; printf '# table edges\n# types i32 i32 f64 f64 f64 f64 f64 f64 u8 f64\ni\tj\td\th\trc\tnx\tny\tnz\tkind\tR\n0\t1\t2\t0\t0\t1\t0\t0\t2\t-1\n'; } | gh-read -f tsv > "$T/negR.gh"
expect_error "negative resistance" 1 "edge 0: resistance must be positive" gh-solve -x < "$T/negR.gh"
tsvf | gh-read -f tsv | gh-neighbors | gh-cat | sed 's/^# types i32 i32 f64 f64 f64 f64 f64 f64 u8$/# types f64 i32 f64 f64 f64 f64 f64 f64 u8/' | gh-read -f tsv > "$T/ftype.gh"
expect_error "edge column of the wrong type" 1 "column 'i' is f64, expected i32" gh-resist < "$T/ftype.gh"
tsvf | gh-read -f tsv > "$T/noedges.gh"
# a missing stage: the message names the stage to run
for t in "gh-solve -x" "gh-directed -x" "gh-resist" "gh-stats --coord" "gh-transient --times 1 -z"; do
	expect_error "$t: a missing gh-neighbors is named" 1 "frame has no 'edges' table: run gh-neighbors" $t < "$T/noedges.gh"
done
tsvf | gh-read -f tsv | gh-neighbors > "$T/noR.gh"
for t in "gh-solve -x" "gh-directed -x" "gh-transient --times 1 -z"; do
	expect_error "$t: a missing gh-resist is named" 1 "table 'edges' has no column 'R': run gh-resist" $t < "$T/noR.gh"
done
# a dump fed to a stream tool: pipe it through gh-read
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n' > "$T/a.dump"
gzip -c "$T/a.dump" > "$T/a.dump.gz"
for t in gh-cat "gh-solve -x" gh-neighbors "gh-stats --coord"; do
	expect_error "$t < dump: pipe it through gh-read" 1 "not a granheat stream but a dump.*pipe it through gh-read" $t < "$T/a.dump"
	expect_error "$t < dump.gz: pipe it through gh-read" 1 "not a granheat stream but gzip.*pipe it through gh-read" $t < "$T/a.dump.gz"
done
expect_error "gh-solve FILE (a dump): pipe it through gh-read" 1 "a.dump: frame 0: not a granheat stream but a dump.*gh-read" gh-solve -x "$T/a.dump"
# every filter takes an optional FILE, like cat: the same bytes as stdin
tsvf | gh-read -f tsv | gh-neighbors | gh-resist > "$T/net1.gh"
for t in gh-neighbors gh-resist "gh-solve -x" "gh-directed -x" "gh-stats --coord" \
    "gh-transient --times 1 -x --tout 283" "gh-cat" "gh-vtk -o $T/vf"; do
	$t < "$T/net1.gh" > "$T/f.stdin" 2> "$T/e1"; r1=$?
	$t "$T/net1.gh" > "$T/f.file" 2> "$T/e2"; r2=$?
	$t - < "$T/net1.gh" > "$T/f.dash" 2> "$T/e3"; r3=$?
	for f in stdin file dash; do   # the wall time, by name
		awk -F'\t' -v OFS='\t' 'FNR == 1 { s = 0; for (i = 1; i <= NF; i++) if ($i == "seconds") s = i }
		    s { $s = "" } { print }' "$T/f.$f" > "$T/f.x" && mv "$T/f.x" "$T/f.$f"
	done
	if [ $r1$r2$r3 = 000 ] && [ -s "$T/f.stdin" ] && cmp -s "$T/f.stdin" "$T/f.file" && cmp -s "$T/f.stdin" "$T/f.dash"; then
		ok "$t FILE and $t - read what $t < FILE reads"
	else fail "$t FILE and $t - read what $t < FILE reads" "exits $r1 $r2 $r3, $(head -c 200 "$T/e2")"; fi
done
expect_error "gh-resist FILE FILE: one input at most" 2 "one input FILE at most" gh-resist "$T/net1.gh" "$T/net1.gh"
expect_error "gh-resist NOFILE: cannot open" 1 "nofile.gh: cannot open" gh-resist "$T/nofile.gh"
printf '# frame 0\n# table particles\nid\ttype\tx\ty\tz\tr\n' > "$T/zero.tsv"
expect_error "zero-particle frame (tsv)" 1 "zero.tsv:.*a frame with no particles" gh-read -f tsv "$T/zero.tsv"
# gh-cat's typed view carries it as the stream does; the stage refuses it
printf '# frame 0\n# table particles\n# types i64 i32 f64 f64 f64 f64\nid\ttype\tx\ty\tz\tr\n' > "$T/zero.tsv"
expect_error "zero-particle frame (typed tsv): the stage refuses it" 1 "no particles" sh -c "gh-read -f tsv '$T/zero.tsv' | gh-neighbors"
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n' > "$T/zero.dump"
expect_error "zero-particle frame (dump)" 1 "zero.dump:4: a frame with no particles" gh-read "$T/zero.dump"
# a column of an unknown type in the binary stream: header CRC made right
python3 - "$T/a.gh" "$T/utype.gh" <<'PY'
import sys, struct, zlib
b = bytearray(open(sys.argv[1], "rb").read())
k = b.index(b"particles") + len("particles")
ncols = struct.unpack("<I", b[k + 8:k + 12])[0]
p = k + 12
n = struct.unpack("<H", b[p:p + 2])[0]
b[p + 2 + n] = 77                      # the first column's type
for _ in range(ncols):
    n = struct.unpack("<H", b[p:p + 2])[0]; p += 2 + n + 1
start = b.index(b"particles") - 2
b[p:p + 4] = struct.pack("<I", zlib.crc32(bytes(b[start:p])))
open(sys.argv[2], "wb").write(bytes(b))
PY
expect_error "column of an unknown type" 1 "frame 0, table 'particles': column of unknown type" gh-cat < "$T/utype.gh"
: | gh-cat > "$T/out" 2>&1; rc=$?
[ $rc = 0 ] && [ ! -s "$T/out" ] && ok "empty stream: no frames, exit 0" || fail "empty stream" "rc $rc"
