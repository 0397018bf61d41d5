# Scenes (gh-scene(5)), issue 14 families 3, 6, 8 and 9: the models' range
# k_s > k_f, scene files of any line length with exact line numbers, NUL
# bytes, ranges; every refusal one line, FILE:LINE where there is a file.
. "$top/tests/lib.sh"

# a small network: 3 spheres in a row (two contacts) and one 0.05 r away
printf '0 0 0 1e-3\n1.99e-3 0 0 1e-3\n3.98e-3 0 0 1e-3\n6.02e-3 0 0 1e-3\n' > "$T/row.xyzr"
gh-read -f xyzr "$T/row.xyzr" | gh-neighbors > "$T/n.gh" || fail "setup" "gh-neighbors failed"
gh-resist < "$T/n.gh" | gh-cat -m | grep '^# scene' > "$T/scene.ref"
same_scene() {   # same_scene NAME SCENEFILE: read, and the stream's scene is the default's
	if ! gh-resist -s "$2" < "$T/n.gh" > "$T/o.gh" 2> "$T/err"; then
		fail "$1" "expected exit 0, got $(head -c 200 "$T/err")"
	elif ! gh-cat -m < "$T/o.gh" | grep '^# scene' | cmp -s - "$T/scene.ref"; then
		fail "$1" "expected the default scene, got $(gh-cat -m < "$T/o.gh" | grep '^# scene' | head -c 200)"
	else ok "$1"; fi
}

# ---- 3. k_s > k_f with a gas: refused, naming the range
K="need k_s > k_f"
for s in "solid.k=0.02" "solid.k=0.025" "solid.k=0.024999999"; do
	expect_error "3: --set $s in air: refused, names k_s > k_f" 1 "$K" gh-resist --set "$s" < "$T/n.gh"
done
expect_error "3: helium (k_f 0.15 at 293 K) with solid.k = 0.1" 1 "solid.k = 0.1 is not above .*$K" \
	gh-resist --set gas=helium --set solid.k=0.1 < "$T/n.gh"
expect_error "3: a custom gas above the solid" 1 "k_f = 5 .*$K" gh-resist --set gas=custom --set gas.k=5 < "$T/n.gh"
# air at 500 K conducts 0.0385: solid.k = 0.03 is below it although above 0.025
expect_error "3: solid.k = 0.03 at 500 K (k_f from the table at the temperature)" 1 "$K" \
	gh-resist --set solid.k=0.03 --set temperature=500 < "$T/n.gh"
expect_error "3: a type's conductivity below the gas" 1 "solid.k.2 = 0.01 is not above .*$K" \
	gh-resist --set solid.k.2=0.01 < "$T/n.gh"
expect_error "3: gh-neighbors refuses the same scene" 1 "$K" gh-neighbors --set solid.k=0.02 < "$T/n.gh"
printf '# low\nsolid.k = 0.02\n' > "$T/lowk.scene"
expect_error "3: in a scene file" 1 "$K" gh-resist -s "$T/lowk.scene" < "$T/n.gh"
# no gas, no range: vacuum and effects=-gas compute the contacts (and
# radiation off: with k_s = 0.02 it would carry the gap at 293 K)
for s in "gas=vacuum" "effects=-gas"; do
	if gh-resist --set solid.k=0.02 --set "$s" --set effects=-gas,-radiation < "$T/n.gh" | gh-cat -t edges > "$T/e.tsv" 2> "$T/err" &&
	    [ "$(awk 'NR > 1' "$T/e.tsv" | wc -l)" = 2 ]; then ok "3: solid.k = 0.02 with $s: the 2 contacts"
	else fail "3: solid.k = 0.02 with $s: the 2 contacts" "$(cat "$T/err") $(wc -l < "$T/e.tsv") lines"; fi
done
# vacuum R_m of a contact by hand: 1 / (2 k_s r_c), r_c^2 = r^2 - (d/2)^2
python3 - "$T/e.tsv" <<'EOF' && ok "3: vacuum, solid.k = 0.02: R_m = 1/(2 k_s r_c) by hand" || fail "3: vacuum R_m by hand" "differs"
import sys
rows = [l.split("\t") for l in open(sys.argv[1])]
h = rows[0]
Rm = float(rows[1][h.index("R_m")])
rc = (1e-3 ** 2 - (1.99e-3 / 2) ** 2) ** 0.5
sys.exit(abs(Rm - 1 / (2 * 0.02 * rc)) > 1e-12 * Rm)
EOF

# ---- gh-resist: a non-finite R is an error naming the frame and the edge
# (radii of 1e-9 m and k_s = 1e-300: R_p = r / (pi k (chi r)^2) overflows)
printf '0 0 0 1e-9\n1.9e-9 0 0 1e-9\n' > "$T/tiny.xyzr"
gh-read -f xyzr "$T/tiny.xyzr" | gh-neighbors --contacts-only > "$T/tiny.gh"
expect_error "gh-resist: R = inf is an error naming frame and edge" 1 \
	"frame 0: edge 0 (particles 0 and 1, gap -1.0000000000000007e-10 m): R = inf K/W .*is not a finite positive resistance" \
	gh-resist --set gas=vacuum --set solid.k=1e-300 --set effects=-radiation < "$T/tiny.gh"

# ---- 6. lines of any length, exact line numbers, NUL bytes
for n in 1021 1022 1023 1024 5000 100000; do
	python3 -c "print('# ' + 'x' * $n + ' solid.k = 100')" > "$T/long.scene"
	same_scene "6: a $n-char comment ending in 'solid.k = 100' stays a comment" "$T/long.scene"
done
python3 -c "print('# ' + 'x' * 5000); print('solid.k = 3'); print('bogus.key = 1')" > "$T/l2.scene"
expect_error "6: after a 5000-char comment the error is on line 3" 1 "l2.scene:3: unknown scene key 'bogus.key'" \
	gh-resist -s "$T/l2.scene" < "$T/n.gh"
python3 -c "print('gas = air   # ' + 'y' * 3000); print(); print('# z'); print('chi = abc')" > "$T/l3.scene"
expect_error "6: after a 3000-char line 'chi = abc' is on line 4" 1 "l3.scene:4: chi: expected a number in (0, 1], got 'abc'" \
	gh-resist -s "$T/l3.scene" < "$T/n.gh"
python3 -c "print('solid.k = ' + '0' * 5000 + '3')" > "$T/l4.scene"
same_scene "6: a 5000-digit value is read whole (3)" "$T/l4.scene"
python3 -c "print('solid.k = ' + '0' * 5000 + '4')" > "$T/l4b.scene"
if gh-resist -s "$T/l4b.scene" < "$T/n.gh" | gh-cat -m | grep -q '^# scene = solid.k=4 '; then ok "6: a 5000-digit value 0...04 is 4"
else fail "6: a 5000-digit value 0...04 is 4" "$(gh-resist -s "$T/l4b.scene" < "$T/n.gh" 2>&1 | gh-cat -m 2>&1 | grep scene)"; fi
python3 -c "print('k' * 4000 + ' = 3')" > "$T/l5.scene"
expect_error "6: a 4000-char unknown key: one message, line 1" 1 "l5.scene:1: unknown scene key 'kkk" \
	gh-resist -s "$T/l5.scene" < "$T/n.gh"
python3 -c "import sys; sys.stdout.write('# ' + 'w' * 2000)" > "$T/l6.scene"
same_scene "6: a long last line without a newline" "$T/l6.scene"
printf 'solid.k = 3\r\nchi = 0.5\r\n' > "$T/crlf.scene"
same_scene "6: CRLF line ends" "$T/crlf.scene"
printf 'solid.k = 3\n\0gas = vacuum\n' > "$T/nul2.scene"
expect_error "6: a NUL at the start of line 2: FILE:2" 1 "nul2.scene:2: a NUL byte in the line" gh-resist -s "$T/nul2.scene" < "$T/n.gh"
printf 'solid.k = 3\0 junk\n' > "$T/nul3.scene"
expect_error "6: a NUL inside a value: FILE:1" 1 "nul3.scene:1: a NUL byte in the line" gh-resist -s "$T/nul3.scene" < "$T/n.gh"
printf '# comment \0 hidden\n' > "$T/nul4.scene"
expect_error "6: a NUL inside a comment is refused too" 1 "nul4.scene:1: a NUL byte" gh-resist -s "$T/nul4.scene" < "$T/n.gh"
python3 -c "import sys; sys.stdout.write('#' * 3000 + '\n' + 'chi = 0.5\n' + '\0\n')" > "$T/nul5.scene"
expect_error "6: a NUL line after a 3000-char line: FILE:3" 1 "nul5.scene:3: a NUL byte" gh-resist -s "$T/nul5.scene" < "$T/n.gh"
for tool in gh-neighbors gh-stats; do
	expect_error "6: $tool -s reads scenes the same way (line 3)" 1 "l2.scene:3:" $tool -s "$T/l2.scene" < "$T/n.gh"
done

# ---- 9. a scene line starting with NUL is refused, not skipped
printf '\0bogus\n' > "$T/nul1.scene"
expect_error "9: a scene line starting with NUL: FILE:1" 1 "nul1.scene:1: a NUL byte in the line" \
	gh-resist -s "$T/nul1.scene" < "$T/n.gh"
printf '\0' > "$T/nul0.scene"
expect_error "9: a scene file of one NUL byte" 1 "nul0.scene:1: a NUL byte" gh-resist -s "$T/nul0.scene" < "$T/n.gh"

# ---- 8. ranges: --set is a usage error (2), a file's value FILE:LINE (1)
for s in "chi=2:(0, 1]" "chi=1.0000001:(0, 1]" "chi=0:(0, 1]" "chi=-1:(0, 1]" "chi=inf:(0, 1]" \
	"emissivity=1.5:\[0, 1]" "emissivity=-0.5:\[0, 1]" "emissivity=nan:\[0, 1]" "cutoff=-1:\[0, 1]" "cutoff=8:\[0, 1]" \
	"gas.accommodation=0:>= 1e-06" "gas.accommodation=1.5:at most 1" "solid.k=0:>= 1e-300" \
	"temperature=0:>= 1e-300" "solid.rho=0:> 0" "solid.cp=-800:> 0" "solid.k.2=0:> 0" \
	"solid.rho.1=nan:> 0" "solid.cp.3=abc:> 0" "network=lammps:paper, liggghts or element" \
	"gas.pressure=0:>= 1e-300"; do
	kv=${s%%:*} why=${s#*:} key=${kv%%=*}
	expect_error "8: --set $kv: usage error naming $key and '$why'" 2 "gh-resist: --set: $key: .*$why" \
		gh-resist --set "$kv" < "$T/n.gh"
done
expect_error "8: solid.k.x: the type must be an integer" 2 "solid.k.x: the type after 'solid.k.' must be an integer" \
	gh-resist --set solid.k.x=3 < "$T/n.gh"
expect_error "8: solid.k.1.5: the type must be an integer" 2 "must be an integer" gh-resist --set solid.k.1.5=3 < "$T/n.gh"
printf 'solid.k = 3\nchi = 1.5\n' > "$T/chi.scene"
expect_error "8: chi = 1.5 in a scene file: FILE:2 and the range" 1 "chi.scene:2: chi: expected a number in (0, 1], got '1.5'" \
	gh-resist -s "$T/chi.scene" < "$T/n.gh"
for s in "chi=1" "emissivity=0" "emissivity=1" "solid.k.7=0.5" "solid.rho=1e-3" "network=paper"; do
	check "8: --set $s is in range" sh -c "gh-resist --set $s < '$T/n.gh' > /dev/null"
done
# a type of the 65th distinct kind is refused
args=""; for t in $(seq 1 65); do args="$args --set solid.k.$t=2"; done
expect_error "8: at most 64 particle types in a scene" 1 "frame 0: solid.k.65: at most 64 particle types" sh -c "gh-resist $args < '$T/n.gh'"

# ---- the new keys travel in the stream, and a scene without them does not change
gh-resist --set solid.k.2=5 --set solid.rho=3000 --set solid.cp.2=450 --set network=liggghts < "$T/n.gh" \
	| gh-cat -m | grep '^# scene' > "$T/s.txt"
grep -q ' network=liggghts solid.rho=3000 solid.k.2=5 solid.cp.2=450$' "$T/s.txt" \
	&& ok "the new keys are recorded in the scene (by type, after the others)" \
	|| fail "the new keys are recorded in the scene" "$(cat "$T/s.txt")"
gh-resist --set solid.k.2=5 --set solid.rho=3000 < "$T/n.gh" | gh-resist | gh-cat -m | grep '^# scene' > "$T/s2.txt"
grep -q ' solid.rho=3000 solid.k.2=5$' "$T/s2.txt" && ok "a later stage reads them back" \
	|| fail "a later stage reads them back" "$(cat "$T/s2.txt")"
[ "$(cat "$T/scene.ref")" = "# scene = solid.k=3 gas=air gas.k=0.025000000000000001 gas.pressure=101325 temperature=293 emissivity=0.90000000000000002 chi=0.5 cutoff=0.5 contact.radius=geometric young.sim=0 young.real=0" ] \
	&& ok "the default scene is recorded as before the new keys" || fail "the default scene as before" "$(cat "$T/scene.ref")"
gh-resist --set solid.k.2=5 < "$T/n.gh" | gh-resist --set solid.k.2=6 2> "$T/err" > /dev/null
grep -q 'override the scene the stream carries: solid.k.2 5 -> 6' "$T/err" \
	&& ok "overriding a type's k is said on stderr" || fail "overriding a type's k is said" "$(cat "$T/err")"
# the bounds of gh-stats take the volume-weighted solid: two spheres of
# radii 1 and 2, types 1 (k 3) and 2 (k 6): (3 * 1 + 6 * 8) / 9 = 17/3
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 6\n0 4\n0 4\nITEM: ATOMS id type x y z radius\n1 1 1 2 2 1\n2 2 4 2 2 2\n' > "$T/two.dump"
gh-read "$T/two.dump" | gh-neighbors | gh-stats --bounds --set solid.k.2=6 -o "$T/tb" 2> "$T/err"
ks=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "k_s") c = i } NR == 2 { print $c }' "$T"/tb*bounds*)
awk -v k="$ks" 'BEGIN { d = k - 17 / 3; exit !(d < 1e-14 && d > -1e-14) }' \
	&& ok "gh-stats --bounds: two materials give the volume-weighted k_s 17/3" \
	|| fail "gh-stats --bounds, two materials" "expected k_s 5.666666666666667, got '$ks' $(cat "$T/err")"

# ---- the note on missing near-contacts judges the frame's own radii: the
# radiation criterion (gh-physics(7)) keeps radiation out for 1 mm spheres in
# vacuum at 293 K (no note), in for them at 1500 K and for 1 m spheres at 293 K
awk '{ print $1 * 1000, $2 * 1000, $3 * 1000, $4 * 1000 }' "$T/row.xyzr" > "$T/row1.xyzr"
note() {   # note NAME FILE WANT(0|1) SET...
	n=$1 f=$2 want=$3; shift 3
	gh-read -f xyzr "$f" | gh-neighbors --contacts-only --set gas=air | gh-resist "$@" 2> "$T/err" > /dev/null
	if ! grep -q 'override the scene the stream carries: gas air -> vacuum' "$T/err"; then
		fail "$n" "expected the override on stderr, got $(cat "$T/err")"
	elif [ "$(grep -c 'near-contacts this scene needs are missing' "$T/err")" != "$want" ]; then
		fail "$n" "expected the near-contact note $want times, got $(cat "$T/err")"
	else ok "$n"; fi
}
note "vacuum, 1 mm spheres, 293 K: no radiation, no near-contact note" "$T/row.xyzr" 0 --set gas=vacuum
note "vacuum, 1 mm spheres, 1500 K: radiation, the note" "$T/row.xyzr" 1 --set gas=vacuum --set temperature=1500
note "vacuum, 1 m spheres, 293 K: radiation, the note" "$T/row1.xyzr" 1 --set gas=vacuum
