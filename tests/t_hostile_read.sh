# Issue 14, the families of the readers and the neighbour search (1 coordinates,
# 2 the O(N) search, the text readers of 6, 9 the smaller ones, the fuzzer's
# hangs; the others are in tests/t_hostile.sh).  Every check wants either a
# clear refusal (exit 1, or 2 for a usage error, one line on stderr, nothing
# on stdout) or a correct finite result computed independently (the same
# packing without the outlier, wrapped instead of unwrapped, scaled by an
# exact power of two, ...).  Every command runs under `timeout 20`: a check
# fails on a timeout, never on a measured time (speed belongs in bench/).
. "$top/tests/lib.sh"
. "$top/tests/hostile.sh"

# ============================================================================
# 1. coordinates that overflow the grid: refused, or the right contacts
#    (rows 2 and 3 touch, overlap 0.1; the two far spheres touch nothing)
one_edge_23() { why="the one edge 2-3"; [ "$(awk 'NR>1{print $2, $3, $10}' "$1")" = "2 3 1" ]; }
for v in 1.7e308 1e300 1e200; do
	for ax in x y z; do
		case $ax in
		x) printf '%s 0 0 1\n-%s 0 0 1\n0 0 0 1\n1.9 0 0 1\n' $v $v ;;
		y) printf '0 %s 0 1\n0 -%s 0 1\n0 0 0 1\n0 1.9 0 1\n' $v $v ;;
		z) printf '0 0 %s 1\n0 0 -%s 1\n0 0 0 1\n0 0 1.9 1\n' $v $v ;;
		esac > "$T/far.xyzr"
		either "1: spheres at +-$v along $ax: refused or the one contact" "$T/far.xyzr" one_edge_23 \
			"gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
	done
done
printf '1.7e308 1.7e308 1.7e308 1\n-1.7e308 -1.7e308 -1.7e308 1\n0 0 0 1\n1.9 0 0 1\n' > "$T/far.xyzr"
either "1: spheres at +-1.7e308 on the diagonal" "$T/far.xyzr" one_edge_23 "gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
one_edge_12() { why="the one edge 1-2"; [ "$(awk 'NR>1{print $2, $3, $10}' "$1")" = "1 2 1" ]; }
printf '1.7e308 0 0 1\n0 0 0 1\n1.9 0 0 1\n' > "$T/far.xyzr"
either "1: one sphere at 1.7e308 (extent finite, cell count not)" "$T/far.xyzr" one_edge_12 "gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
# non-finite values through the tsv view reach every tool: refused
tsvp() {  # x y z r of three particles -> the tsv view
	printf '# frame 0\n# table particles\n# types i64 i32 f64 f64 f64 f64\nid\ttype\tx\ty\tz\tr\n'
	printf '1\t1\t%s\t%s\t%s\t%s\n2\t1\t0\t0\t0\t1\n3\t1\t1.9\t0\t0\t1\n' "$@"
}
for bad in "inf 0 0 1" "0 -inf 0 1" "0 0 nan 1" "0 0 0 inf" "0 0 0 nan"; do
	tsvp $bad > "$T/bad.tsv"
	refused "1: gh-neighbors refuses particle ($bad) from the tsv view" "1 2" "" "$T/bad.tsv" "gh-read -f tsv" "gh-neighbors"
done
tsvp inf 0 0 1 > "$T/bad.tsv"
refused "1: gh-stats --sample refuses an infinite coordinate" "1 2" "" "$T/bad.tsv" "gh-read -f tsv" "gh-stats --sample"
# an infinite coordinate in a network (after gh-resist): gh-solve, gh-directed, gh-stats
gh-cat < "$T/r.gh" | awk -F'\t' 'BEGIN{OFS="\t"} /^# table particles/{p=1; h=0; print; next}
	/^# table/{p=0} p && /^#/{print; next} p && !h {h=1; print; next} p && !done {$3="inf"; done=1} {print}' > "$T/rinf.tsv"
for tool in "gh-solve -x" "gh-solve -a --solver cg" "gh-solve --tensor" "gh-directed -x" "gh-directed -a" \
	"gh-stats --sample --coord --fabric"; do
	refused "1: $tool refuses an infinite coordinate in a network" "1 2" "" "$T/rinf.tsv" "gh-read -f tsv" "$tool"
done
printf '1.7e308 0 0 1\n-1.7e308 0 0 1\n0 0 0 1\n1.9 0 0 1\n' > "$T/far.xyzr"
either "1: gh-stats --sample on a 3.4e308-wide sample: no inf" "$T/far.xyzr" finite "gh-read -f xyzr" "gh-stats --sample"

# ============================================================================
# 2. the search stays O(N) whatever the extent: 1e5 spheres plus far outliers
#    finish (timeout 20 s; 0.3 s without them) with the same edges as without
python3 -c "
import random
random.seed(14)
n = 100000; L = (8.0 * n) ** (1 / 3.0)
for i in range(n):
    print(repr(random.uniform(0, L)), repr(random.uniform(0, L)), repr(random.uniform(0, L)), 0.5)
" > "$T/u.xyzr"
$TO gh-read -f xyzr "$T/u.xyzr" | $TO gh-neighbors | $TO gh-cat -t edges > "$T/u.edges"
[ "$(wc -l < "$T/u.edges")" -gt 10000 ] && ok "2: 1e5 uniform spheres: reference edges" \
	|| fail "2: 1e5 uniform spheres: reference edges" "$(wc -l < "$T/u.edges") lines"
same_edges() { why="the edges without the outliers"; cmp -s "$1" "$T/u.edges"; }
for o in "1e9 0 0 1" "0 0 -1e12 1|1e12 1e12 1e12 1" "-1e9 5 5 0.5|5 1e9 5 0.5|5 5 1e9 0.5|1e15 1e15 -1e15 2"; do
	{ cat "$T/u.xyzr"; echo "$o" | tr '|' '\n'; } > "$T/o.xyzr"
	either "2: 1e5 spheres + outliers ($o): finishes, same edges" "$T/o.xyzr" same_edges \
		"gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
done
# the far sphere first: row numbers shift by one, edges otherwise equal
awk 'NR>1{printf "%d\t%d\n", $2 + 1, $3 + 1}' "$T/u.edges" > "$T/u.shift"
shifted() { why="the same pairs"; awk 'NR>1{printf "%d\t%d\n", $2, $3}' "$1" | cmp -s - "$T/u.shift"; }
{ echo "-1e10 -1e10 -1e10 1"; cat "$T/u.xyzr"; } > "$T/o.xyzr"
either "2: an outlier as the first row: finishes, same pairs" "$T/o.xyzr" shifted "gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
# three spheres, one 1e12 m away (3.5 GB before): the memory is O(N)
printf '0 0 0 1\n1.9 0 0 1\n1e12 0 0 1\n' > "$T/o3.xyzr"
one_edge_01() { why="the one edge 0-1"; [ "$(awk 'NR>1{print $2, $3, $10}' "$1")" = "0 1 1" ]; }
either "2: three spheres, one 1e12 m away" "$T/o3.xyzr" one_edge_01 "gh-read -f xyzr" \
	"($vlimit gh-neighbors)" "gh-cat -t edges"
# a periodic cell with one particle far outside it (unwrapped): wrapped, found
{ sed -n 1,9p "$T/per.dump"; sed -n '10,$p' "$T/per.dump" | awk -v L="$L" '{ if (NR == 1) $3 = sprintf("%.17g", $3 + 1e6 * L); print }'; } > "$T/perfar.dump"
nb_count() { awk '/^# neighbors/{for(i=1;i<=NF;i++) if($i ~ /^contacts=/) print $i}' "$1"; }
gh-cat -m < "$T/pr.gh" | nb_count /dev/stdin > "$T/pc.ref"
same_contacts() { why="$(cat "$T/pc.ref") (got $(nb_count "$1"))"; [ "$(nb_count "$1")" = "$(cat "$T/pc.ref")" ]; }
either "2: periodic cell, one particle 1e6 cells away: same contacts" "$T/perfar.dump" same_contacts \
	"gh-read" "gh-neighbors" "gh-cat -m"

# ============================================================================
# 6 (the readers' part).
# the text readers: long comment lines, right line numbers after them
python3 -c "print('# ' + 'c' * 5000); print('0 0 0 1'); print('1.9 0 0 1'); print('1 2 3')" > "$T/long.xyzr"
refused "6: xyzr: the short row after a 5000-char comment is line 4" 1 "long.xyzr:4:" "$T/long.xyzr" "gh-read -f xyzr $T/long.xyzr"
python3 -c "print('# ' + 'c' * 5000); print('0 0 0 1'); print('1.9 0 0 1')" > "$T/long2.xyzr"
one_edge_01b() { one_edge_01 "$1"; }
accepted "6: xyzr: a 5000-char comment is a comment" "$T/long2.xyzr" one_edge_01b "gh-read -f xyzr" "gh-neighbors" "gh-cat -t edges"
{ gh-cat < "$T/s.gh" | sed -n 1,10p; printf '1\t1\t0\t0\t0\t1e-3'; python3 -c "print('\t' + '7' * 3000)"; } > "$T/long.tsv"
refused "6: tsv: a 3000-char extra field is an error on its line" 1 "long.tsv:11:" "$T/long.tsv" "gh-read -f tsv $T/long.tsv"

# ============================================================================
# 9. the smaller ones
for t in $TOOLS; do
	for o in -h -V; do
		$TO $t $o > /dev/full 2> "$T/err"; rc=$?
		[ $rc -ne 0 ] && [ $rc -ne 124 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && ok "9: $t $o > /dev/full fails with a message" \
			|| fail "9: $t $o > /dev/full fails with a message" "exit $rc, $(wc -l < "$T/err") lines"
	done
done
# --set and -s win over the frame's scene metadata in gh-stats --bounds
ks10() { k=$(col "$1" k_s); why="k_s = 10 (got $k)"; [ "$k" = 10 ]; }
accepted "9: gh-stats --bounds --set solid.k=10 on a frame with a scene" "$T/r.gh" ks10 "gh-stats --bounds --set solid.k=10"
printf 'solid.k = 10\n' > "$T/k10.scene"
accepted "9: gh-stats --bounds -s (solid.k = 10) on a frame with a scene" "$T/r.gh" ks10 "gh-stats --bounds -s $T/k10.scene"
kf05() { k=$(col "$1" k_f); why="k_f = 0.05 (got $k)"; [ "$k" = 0.050000000000000003 ] || [ "$k" = 0.05 ]; }
accepted "9: gh-stats --bounds --set gas.k on a frame with a scene" "$T/r.gh" kf05 "gh-stats --bounds --set gas=custom --set gas.k=0.05"
gh-cat < "$T/r.gh" | sed 's/^# scene = solid.k=3 /# scene = solid.k=nan /' > "$T/snan.tsv"
either "9: gh-stats --bounds with solid.k=nan in the frame's scene: no nan" "$T/snan.tsv" finite "gh-read -f tsv" "gh-stats --bounds"
# a frame selection that selects nothing says so
for sel in "--from 99999999" "--to -5" "--from 5 --to 4" "--from 1 --to 2" "--last --from 99999999" "--first --to 3"; do
	refused "9: gh-read $sel selects nothing: says so" 1 "frame\|select" "$T/empty" "gh-read $sel $k0"
done
# a missing column names the frame (and the stage to run)
for tool in "gh-solve -x" "gh-directed -x" "gh-solve --tensor" "gh-solve -a --solver cg"; do
	refused "9: $tool without R names the frame" 1 "frame 0" "$T/n.gh" "$tool"
done
{ gh-cat < "$T/r.gh"; gh-cat < "$T/n.gh" | sed 's/^# frame 0/# frame 1/'; } | $TO gh-read -f tsv > "$T/mixed.gh"
$TO gh-solve -x < "$T/mixed.gh" > "$T/out" 2> "$T/err"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q "frame 1" "$T/err" && ok "9: the second frame lacks R: the message names frame 1" \
	|| fail "9: the second frame lacks R: the message names frame 1" "exit $rc: $(_why "$T/err")"
# NUMBER OF ATOMS far above the rows: FILE:LINE, not "out of memory"
for na in 1e9 1000000000 100000000000 1000000000000000 9223372036854775807 4294967297; do
	printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%s\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0 0 0 0.5\n2 1 1 0 0 0.5\n' $na > "$T/big.dump"
	refused "9: NUMBER OF ATOMS $na with 2 rows: FILE:LINE" 1 "big.dump:[0-9]" "$T/empty" "gh-read $T/big.dump"
	gzip -c "$T/big.dump" > "$T/bigz.dump.gz"
	refused "9: gzip, NUMBER OF ATOMS $na with 2 rows: FILE:LINE" 1 "bigz.dump.gz:[0-9]" "$T/empty" \
		"($vlimit gh-read $T/bigz.dump.gz)"
done
# domain metadata that is not a box
for dom in "0 nan 0 0.00605085 0 0.00605085" "0 inf 0 0.00605085 0 0.00605085" \
	"0.00605085 0 0 0.00605085 0 0.00605085" "0 0 0 0.00605085 0 0.00605085" "0 0.00605085 0 0.00605085" \
	"0 0.00605085 0 0.00605085 0 -inf"; do
	gh-cat < "$T/pr.gh" | sed "s/^# domain = .*/# domain = $dom/" > "$T/dom.tsv"
	for tool in "gh-solve -a" "gh-solve --tensor" "gh-directed -a"; do
		refused "9: $tool, domain '$dom': refused" "1 2" "domain" "$T/dom.tsv" "gh-read -f tsv" "$tool"
	done
	gh-cat < "$T/s.gh" | sed "s/^# domain = .*/# domain = $dom/" > "$T/dom.tsv"
	refused "9: gh-neighbors --periodic x, domain '$dom': refused" "1 2" "domain\|box" "$T/dom.tsv" "gh-read -f tsv" "gh-neighbors --periodic x"
done
# porosity of coincident and nested spheres: the union of the spheres
por() { col "$1" porosity; }
por_one() { p=$(por "$1"); why="porosity 1 - pi/6 = 0.47640, the big sphere alone in its box (got $p)"; close "$p" 0.47640122440170061 1e-9; }
for s in "0 0 0 1|0 0 0 1" "0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1|0 0 0 1" \
	"0 0 0 1|0.1 0 0 0.5" "0 0 0 1|0.1 0 0 0.5|0 -0.2 0.1 0.3|0 0 0 1e-3"; do
	echo "$s" | tr '|' '\n' > "$T/c.xyzr"
	either "9: porosity of ($s): the one big sphere's, 0.4764" "$T/c.xyzr" por_one \
		"gh-read -f xyzr" "gh-neighbors" "gh-stats --sample"
done
por_range() { p=$(por "$1"); finite "$1" && why="porosity in [0, 1] (got $p)" && awk -v p="$p" 'BEGIN{exit !(p >= 0 && p <= 1)}'; }
python3 -c "
for i in range(200): print(0.001 * (i % 7), 0.001 * (i % 3), 0, 1)" > "$T/c.xyzr"
either "9: porosity of 200 nearly coincident spheres is in [0, 1]" "$T/c.xyzr" por_range "gh-read -f xyzr" "gh-neighbors" "gh-stats --sample"

# ============================================================================
# the fuzzer's hangs (tests/fuzz/hangs/, minimised): every tool ends, in 20 s,
# with 0 or an error message; never a signal, a sanitizer report, a timeout or
# "out of memory" (they are small)
for f in "$top"/tests/fuzz/hangs/*; do
	[ -f "$f" ] || continue
	case $f in *.gh) cmds="gh-cat|gh-neighbors|gh-resist|gh-solve -a|gh-directed -a|gh-stats --all" ;;
	*) cmds="gh-read" ;; esac
	bad=
	echo "$cmds" | tr '|' '\n' > "$T/cmds"
	while read -r c; do
		if [ "$c" = gh-read ]; then $TO sh -c "$vlimit gh-read $f" > /dev/null 2> "$T/err" < /dev/null; rc=$?
		else $TO sh -c "$vlimit $c" < "$f" > /dev/null 2> "$T/err"; rc=$?; fi
		if [ $rc -gt 1 ] || grep -q "Sanitizer\|runtime error\|out of memory" "$T/err"; then bad="$c: exit $rc $(_why "$T/err")"; break; fi
	done < "$T/cmds"
	[ -z "$bad" ] && ok "fuzz hang $(basename "$f"): every tool ends" || fail "fuzz hang $(basename "$f")" "$bad"
done
