# --keep and --drop (gh-read, gh-neighbors, gh-resist): the named columns
# really absent or alone, every other column's values those of the full
# stream, the solve's and the paired R's numbers unchanged (#25).
. "$top/tests/lib.sh"
dump=$D/iso_N6000_s3_iso1500kPa.dump.gz
unread=vx,vy,vz,fx,fy,fz,rc,rc_eff,R_pi,R_m,R_pj
gh-read "$dump" | gh-neighbors > "$T/n.gh"
gh-resist < "$T/n.gh" > "$T/e.gh"
gh-resist --drop $unread < "$T/n.gh" > "$T/d.gh"
hdr() { gh-cat -t "$2" < "$1" | head -1; }
h=$(hdr "$T/d.gh" particles)
[ "$h" = "$(printf 'frame\tid\ttype\tx\ty\tz\tr')" ] && ok "--drop: particles without vx..fz" || fail "--drop: particles without vx..fz" "$h"
h=$(hdr "$T/d.gh" edges)
[ "$h" = "$(printf 'frame\ti\tj\td\th\tnx\tny\tnz\tkind\tR')" ] && ok "--drop: edges without rc, rc_eff, R_pi, R_m, R_pj" || fail "--drop: edges without rc, rc_eff, R_pi, R_m, R_pj" "$h"
# the columns left: the same values (%.17g round-trips) as in the full stream
for t in particles edges; do
	gh-cat -t $t < "$T/e.gh" | awk -F'\t' -v h="$(hdr "$T/d.gh" $t)" '
	    BEGIN { n = split(h, want, "\t") } NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
	    { s = ""; for (k = 1; k <= n; k++) s = s (k > 1 ? "\t" : "") $c[want[k]]; print s }' > "$T/full.$t"
	gh-cat -t $t < "$T/d.gh" > "$T/drop.$t"
	if cmp -s "$T/full.$t" "$T/drop.$t" && [ "$(wc -l < "$T/drop.$t")" -gt 1000 ]; then
		ok "--drop: the $t columns left equal the full stream's"
	else
		fail "--drop: the $t columns left equal the full stream's" "$(diff "$T/full.$t" "$T/drop.$t" | head -3)"
	fi
done
[ "$(wc -c < "$T/d.gh")" -lt $(( $(wc -c < "$T/e.gh") * 6 / 10 )) ] && ok "--drop: the stream under 0.6 of its size" || fail "--drop: the stream under 0.6 of its size" "$(wc -c < "$T/d.gh") of $(wc -c < "$T/e.gh") bytes"
# every column but the time taken
noseconds() { awk -F'\t' -v OFS='\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "seconds") s = i } { $s = ""; print }'; }
gh-solve -a < "$T/e.gh" | noseconds > "$T/k.full"; gh-solve -a < "$T/d.gh" | noseconds > "$T/k.drop"
cmp -s "$T/k.full" "$T/k.drop" && ok "--drop: gh-solve -a prints the same" || fail "--drop: gh-solve -a prints the same" "$(diff "$T/k.full" "$T/k.drop" | head -3)"
gh-directed -a < "$T/e.gh" | noseconds > "$T/R.full"; gh-directed -a < "$T/d.gh" | noseconds > "$T/R.drop"
cmp -s "$T/R.full" "$T/R.drop" && ok "--drop: gh-directed -a prints the same" || fail "--drop: gh-directed -a prints the same" "$(diff "$T/R.full" "$T/R.drop" | head -3)"
gh-cat -m < "$T/d.gh" | grep -q "^# history = .*; gh-resist drop=$unread\$" && ok "--drop in the history" || fail "--drop in the history" "$(gh-cat -m < "$T/d.gh" | grep history)"
# --keep, split over two options, on gh-read; the edges the same from it
gh-read --keep x,y,z --keep r,type "$dump" > "$T/k.gh"
h=$(hdr "$T/k.gh" particles)
[ "$h" = "$(printf 'frame\ttype\tx\ty\tz\tr')" ] && ok "gh-read --keep: only type, x, y, z, r" || fail "gh-read --keep: only type, x, y, z, r" "$h"
gh-neighbors --drop x < "$T/k.gh" > "$T/kn.gh"
h=$(hdr "$T/kn.gh" particles)
[ "$h" = "$(printf 'frame\ttype\ty\tz\tr')" ] && ok "gh-neighbors --drop x: x absent" || fail "gh-neighbors --drop x: x absent" "$h"
gh-neighbors < "$T/k.gh" | gh-cat -t edges > "$T/edges.k"
gh-cat -t edges < "$T/n.gh" > "$T/edges.n"
cmp -s "$T/edges.k" "$T/edges.n" && ok "gh-read --keep: gh-neighbors' edges the same" || fail "gh-read --keep: gh-neighbors' edges the same" "differ"
# a table none of whose columns is kept leaves the frame
gh-resist --keep i,j,R < "$T/n.gh" > "$T/e3.gh"
gh-cat -m < "$T/e3.gh" > /dev/null
if gh-cat -t particles < "$T/e3.gh" > /dev/null 2>&1; then
	fail "--keep i,j,R: no particles table" "a particles table"
else
	h=$(hdr "$T/e3.gh" edges)
	[ "$h" = "$(printf 'frame\ti\tj\tR')" ] && ok "--keep i,j,R: no particles table, edges i, j, R" || fail "--keep i,j,R: edges i, j, R" "$h"
fi
expect_error "--drop: a name no column has" 1 "gh-resist: frame 0: --drop: no column 'vq' in the frame's tables" gh-resist --drop vx,vq "$T/n.gh"
expect_error "--keep and --drop together" 2 "exclude each other" gh-resist --keep x --drop y "$T/n.gh"
expect_error "--drop: an empty name" 2 "column names separated by commas" gh-neighbors --drop vx,,vy "$T/k.gh"
expect_error "gh-read --keep: a name no column has" 1 "gh-read: frame 0: --keep: no column 'R' in the frame's tables" gh-read --keep x,R "$dump"
# gh-solve and gh-directed hold no column they never read (R_pi, vx, ...)
# but still check it: a flipped bit in R_pi's data is caught by the CRC
python3 - "$T/e.gh" "$T/flip.gh" <<'PY'
import struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
def name(p):
    n = struct.unpack_from("<H", b, p)[0]
    return b[p + 2:p + 2 + n].decode(), p + 2 + n
nmeta, ntab, mlen = struct.unpack_from("<III", b, 16)
p = 28 + mlen + 4
for _ in range(ntab):
    t, p = name(p)
    nrows, ncols = struct.unpack_from("<QI", b, p); p += 12
    cols = []
    for _ in range(ncols):
        c, p = name(p); cols.append((c, b[p])); p += 1
    p += 4
    for c, ty in cols:
        size = {1: 8, 2: 4, 3: 8, 4: 4, 5: 1}[ty] * nrows
        if t == "edges" and c == "R_pi":
            b[p + size // 2] ^= 0x04
        p += size
    p += 4
open(sys.argv[2], "wb").write(bytes(b))
PY
expect_error "gh-solve: a flipped bit in a column it does not hold" 1 "frame 0, table 'edges': data CRC mismatch" gh-solve -a "$T/flip.gh"
expect_error "gh-directed: a flipped bit in a column it does not hold" 1 "frame 0, table 'edges': data CRC mismatch" gh-directed -a "$T/flip.gh"
# the stream they pass on (--temps, --paths) is whole
for c in "gh-solve -x --temps" "gh-directed -x --paths"; do
	h=$($c < "$T/e.gh" 2>/dev/null | gh-cat -t edges | head -1)
	case $h in *R_pi*R_m*R_pj*) ok "$c: R_pi, R_m, R_pj passed on" ;; *) fail "$c: R_pi, R_m, R_pj passed on" "$h" ;; esac
	h=$($c < "$T/e.gh" 2>/dev/null | gh-cat -t particles | head -1)
	case $h in *vx*fz*) ok "$c: vx..fz passed on" ;; *) fail "$c: vx..fz passed on" "$h" ;; esac
done
