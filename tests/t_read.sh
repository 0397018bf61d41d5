# gh-read and gh-cat: real dumps, round trips, frame selection, bad input.
. "$top/tests/lib.sh"
real=$D/iso_N6000_s3_iso1500kPa.dump.gz

# a small dump of N atoms taken from the real one, as text
small() {   # small N [ITEM:ATOMS columns]
	zcat "$real" | awk -v n="$1" 'NR==2{step=$1} NR==4{print "ITEM: TIMESTEP"; print step;
	  print "ITEM: NUMBER OF ATOMS"; print n} NR>=5 && NR<=8 {print} NR==9{print}
	  NR>9 && NR<=9+n {print}'
}
small 5 > "$T/s5.dump"

# multi-timestep gzip: three timesteps in one file, two files
{ small 5; small 7 | sed '2s/.*/300/'; small 4 | sed '2s/.*/500/'; } | gzip > "$T/multi.dump.gz"
gh-read "$T/multi.dump.gz" "$T/s5.dump" > "$T/m.gh" && gh-cat "$T/m.gh" > "$T/m.tsv"
[ "$(grep -c '^# frame' "$T/m.tsv")" = 4 ] && ok "multi-timestep gzip: 4 frames" || fail "multi-timestep gzip: 4 frames" "$(grep '^# frame' "$T/m.tsv")"
[ "$(grep '^# timestep' "$T/m.tsv" | tr '\n' ' ')" = "# timestep = 208911 # timestep = 300 # timestep = 500 # timestep = 208911 " ] \
	&& ok "timesteps in order" || fail "timesteps in order" "$(grep timestep "$T/m.tsv")"
n=$(gh-cat -t particles "$T/m.gh" | awk 'NR>1' | wc -l)
[ "$n" = 21 ] && ok "gh-cat -t rows of all frames" || fail "gh-cat -t rows of all frames" "$n"

# the values are the dump's, to the last digit
zcat "$real" | awk 'NR==10{print $3}' > "$T/x0"
x=$(gh-read "$real" | gh-cat -t particles | awk 'NR==2{print $4}')
python3 -c "import sys; sys.exit(float('$x') != float(open('$T/x0').read()))" \
	&& ok "coordinates parsed exactly" || fail "coordinates parsed exactly" "$x"

# the tsv round trip is bit for bit
gh-read "$real" > "$T/r.gh"
gh-cat "$T/r.gh" | gh-read -f tsv > "$T/r2.gh"
cmp -s "$T/r.gh" "$T/r2.gh" && ok "tsv round trip of a real dump is exact" || fail "tsv round trip" "differs"
gh-read "$real" | gh-neighbors | gh-resist > "$T/n.gh"
gh-cat "$T/n.gh" | gh-read -f tsv | cmp -s - "$T/n.gh" && ok "tsv round trip with edges" || fail "tsv round trip with edges" "differs"
gh-cat "$T/m.gh" | gh-read | cmp -s - "$T/m.gh" && ok "tsv round trip of 4 frames (auto format)" || fail "tsv round trip 4 frames" "differs"

# frame selection
sel() { gh-read "$@" "$T/multi.dump.gz" | gh-cat -m | grep '^# timestep' | awk '{printf "%s ", $4}'; }
[ "$(sel --first)" = "208911 " ] && ok "--first" || fail "--first" "$(sel --first)"
[ "$(sel --last)" = "500 " ] && ok "--last" || fail "--last" "$(sel --last)"
[ "$(sel --every 2)" = "208911 500 " ] && ok "--every 2" || fail "--every 2" "$(sel --every 2)"
[ "$(sel --from 300 --to 400)" = "300 " ] && ok "--from --to" || fail "--from --to" "$(sel --from 300 --to 400)"

# scaled and diameter columns, LAMMPS dump atom with --radius
small 3 | sed 's/ITEM: ATOMS id type x y z radius/ITEM: ATOMS id type xs ys zs diameter/' > "$T/sc.dump"
gh-read "$T/sc.dump" | gh-cat -t particles | awk 'NR==2{print $4, $7}' > "$T/sc.out"
python3 - "$T/sc.dump" "$T/sc.out" <<'PY' && ok "scaled coordinates and diameter" || fail "scaled coordinates and diameter" "$(cat $T/sc.out)"
import sys
lines = open(sys.argv[1]).read().split("\n")
lo, hi = map(float, lines[5].split())
xs, d = float(lines[9].split()[2]), float(lines[9].split()[5])
x, r = map(float, open(sys.argv[2]).read().split())
sys.exit(not (abs(x - (lo + xs * (hi - lo))) <= 1e-18 and r == d / 2))
PY
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type xs ys zs\n1 1 0.5 0.5 0.5\n' > "$T/atom.dump"
r=$(gh-read --radius 0.1 "$T/atom.dump" | gh-cat -t particles | awk 'NR==2{print $7}')
[ "$r" = 0.10000000000000001 ] && ok "dump atom with --radius" || fail "dump atom with --radius" "$r"
b=$(gh-read --radius 0.1 "$T/atom.dump" | gh-cat -m | grep boundary)
[ "$b" = "# boundary = pp pp pp" ] && ok "boundary flags kept" || fail "boundary flags kept" "$b"

# xyzr
printf '# x y z r\n0 0 0 1\n2 0 0 1 # touching\n\n' > "$T/a.xyzr"
n=$(gh-read -f xyzr "$T/a.xyzr" | gh-cat -t particles | awk 'NR>1' | wc -l)
[ "$n" = 2 ] && ok "xyzr with comments" || fail "xyzr with comments" "$n"

# ---- malformed input: one line FILE:LINE: what, exit 1, nothing written
bad() {  # bad NAME PATTERN < text
	cat > "$T/bad.dump"
	expect_error "bad dump: $1" 1 "gh-read: $T/bad.dump:$2" gh-read "$T/bad.dump"
}
small 5 | sed '10s/^\([0-9]*\) 1 /\1 1 0.1 /' | bad "extra column" "10: expected 12 columns, found more"
small 5 | awk 'NR==11{NF=NF-1}1' | bad "short line" "11: expected 12 columns"
small 5 | sed '12s/^\([0-9]*\) 1 [^ ]*/\1 1 abc/' | bad "non-number" "12: column 'x': not a finite number"
small 5 | awk 'NR==10{$6="nan"}1' | bad "NaN radius" "10: column 'radius': not a finite number"
small 5 | awk 'NR==11{$6="-3e-4"}1' | bad "negative radius" "11: radius must be positive"
small 5 | awk 'NR==12{$6="0"}1' | bad "zero radius" "12: radius must be positive"
small 5 | awk 'NR==13{$1="2977"}1' | bad "duplicate ids" "13: duplicate particle id 2977"
small 5 | sed '4s/5/6/' | bad "fewer rows than NUMBER OF ATOMS" "14: unexpected end of input"
small 5 | sed '4s/5/4/' | bad "more rows than NUMBER OF ATOMS" "14: more atom rows"
{ small 5 | sed '4s/5/6/'; small 2; } | bad "rows run into the next ITEM" "15: fewer atom rows"
small 5 | sed 's/ITEM: ATOMS id type x y z radius/ITEM: ATOMS id type x y radius z_other/' | bad "missing z column" "9: ITEM: ATOMS has no z coordinate"
small 5 | sed 's/ITEM: ATOMS id type x y z radius/ITEM: ATOMS id type x y z mass/' | bad "missing radius column" "9: ITEM: ATOMS has no radius"
small 5 | sed 's/BOX BOUNDS ff ff ff/BOX BOUNDS xy xz yz ff ff ff/' | bad "triclinic box, bounds without tilts" "6: triclinic box bounds: expected 'lo hi tilt'"
small 5 | sed '3s/.*/ITEM: NUMBER OF PARTICLES/' | bad "wrong ITEM" "3: expected 'ITEM: NUMBER OF ATOMS'"
small 5 | sed '2s/.*/12x/' | bad "non-integer timestep" "2: column 'TIMESTEP': not an integer"
small 5 | sed '6s/.*/1 0/' | bad "box hi below lo" "6: box bounds: hi must exceed lo"
small 5 | sed '4s/.*/-5/' | bad "negative atom count" "4: negative number of atoms"
printf 'ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n' | bad "truncated header" "3: unexpected end of input"
: | bad "empty file" "0: empty input"
printf '\n\n  \n' | bad "blank file" "3: empty input"
printf '0 0 0\n' > "$T/bad.xyzr"
expect_error "bad xyzr: 3 columns" 1 "gh-read: $T/bad.xyzr:1: expected 4 columns" gh-read -f xyzr "$T/bad.xyzr"
printf '0 0 0 -1\n' > "$T/bad.xyzr"
expect_error "bad xyzr: negative radius" 1 "bad.xyzr:1: radius must be positive" gh-read -f xyzr "$T/bad.xyzr"

# truncated gzip: the frame is not passed on
small 5 | gzip > "$T/t.gz"
head -c $(( $(wc -c < "$T/t.gz") - 12 )) "$T/t.gz" > "$T/trunc.gz"
expect_error "truncated gzip" 1 "trunc.gz:[0-9]*: .*truncated\|trunc.gz: truncated" gh-read "$T/trunc.gz"
# earlier good frames pass, the bad one does not
{ small 5; small 5 | sed '2s/.*/7/; 12s/ 1 [^ ]*/ 1 zz/'; } > "$T/half.dump"
gh-read "$T/half.dump" > "$T/half.gh" 2> "$T/err"; rc=$?
n=$(gh-cat "$T/half.gh" | grep -c '^# frame')
[ $rc = 1 ] && [ "$n" = 1 ] && ok "good frame passed, bad frame not" || fail "good frame passed, bad frame not" "rc $rc frames $n"

# tsv reader errors
printf '# frame 0\n# table particles\n# types f64 q64\nx\ty\n1\t2\n' > "$T/b.tsv"
expect_error "tsv: unknown column type" 1 "b.tsv:3: table 'particles': unknown column type 'q64'\|b.tsv:4: table 'particles': unknown column type" gh-read -f tsv "$T/b.tsv"
printf '# frame 0\n# table t\n# types f64 f64\nx\ty\n1\n' > "$T/b.tsv"
expect_error "tsv: short row" 1 "b.tsv:5: table 't': expected 2 columns" gh-read -f tsv "$T/b.tsv"
printf '# frame 0\n1\t2\n' > "$T/b.tsv"
expect_error "tsv: row outside a table" 1 "b.tsv:2: row outside a table" gh-read -f tsv "$T/b.tsv"
printf '# frame 0\n# table particles\n# types i64 i32 f64 f64 f64 f64\nid\ttype\tx\ty\tz\tr\n1\t1\t0\t0\t0\t1\n1\t1\t3\t0\t0\t1\n' > "$T/b.tsv"
# gh-cat's typed view carries what the binary stream carries (issue 23):
# duplicate ids pass as they pass gh-cat, the text back the same bytes
if gh-read -f tsv "$T/b.tsv" | gh-cat | cmp -s - "$T/b.tsv"; then ok "tsv: the typed view carries duplicate ids as the stream does"
else fail "tsv: the typed view carries duplicate ids as the stream does" "$(gh-read -f tsv "$T/b.tsv" 2>&1 | head -c 200)"; fi
printf '# frame 0\n# table particles\nid\ttype\tx\ty\tz\tr\n1\t1\t0\t0\t0\t1\n1\t1\t3\t0\t0\t1\n' > "$T/b.tsv"
expect_error "tsv without types: r = 0 refused as in a dump" 1 "radius must be positive" sh -c "sed 's/\t1\$/\t0/' '$T/b.tsv' | gh-read -f tsv"

# usage errors exit 2
expect_error "gh-read -f unknown" 2 "unknown format" gh-read -f pdb "$T/s5.dump"
expect_error "gh-read --every 0" 2 "not an integer >= 1" gh-read --every 0 "$T/s5.dump"
expect_error "gh-read missing file" 1 "nonexistent.dump: cannot open" gh-read "$T/nonexistent.dump"
