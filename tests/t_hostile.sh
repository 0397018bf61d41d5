# Families 1, 2, 9, the text readers of 6 and the fuzz hangs are in
# tests/t_hostile_read.sh; here the physics (3, 6 scene, 8) and solver
# (4, 5, 7, 8) families.
# Issue 14: hostile input, family by family.  Every check wants either a
# clear refusal (exit 1, or 2 for a usage error, one line on stderr, nothing
# on stdout) or a correct finite result computed independently (the same
# packing without the outlier, wrapped instead of unwrapped, scaled by an
# exact power of two, ...).  Every command runs under `timeout 20`: a check
# fails on a timeout, never on a measured time (speed belongs in bench/).
. "$top/tests/hostile.sh"

# ============================================================================
# 3. the models need k_s > k_f: refused with a message naming the range
K='k_s > k_f\|k_s.*k_f\|solid\.k.*gas'
for s in "--set solid.k=0.02" "--set solid.k=0.025" "--set gas=helium --set solid.k=0.1" \
	"--set gas=custom --set gas.k=5" "--set solid.k=0.03 --set temperature=500"; do
	refused "3: gh-resist $s: refused, names k_s > k_f" "1 2" "$K" "$T/n.gh" "gh-resist $s"
done
printf 'solid.k = 0.02\n' > "$T/lowk.scene"
refused "3: a scene file with solid.k below the gas" "1 2" "$K" "$T/n.gh" "gh-resist -s $T/lowk.scene"
positive_k() { k=$(col "$1" k_eff); finite "$1" && why="0 < k_x < 1e308 (got $k)" && close "$k" 1 1e300 && awk -v k="$k" 'BEGIN{exit !(k > 0)}'; }
accepted "3: vacuum has no k_f: solid.k = 0.02 is fine" "$T/n.gh" positive_k \
	"gh-resist --set gas=vacuum --set solid.k=0.02" "gh-solve -x"

# ============================================================================
# 4. no nan or inf with exit 0: k_eff does not depend on the temperatures
kx=$(col "$T/k.ref" k_eff 1)
same_kx() { k=$(col "$1" k_eff); finite "$1" && why="k_x = $kx (got $k)" && close "$k" "$kx" 1e-9; }
for opt in "--gradient 1e-15" "--tin 1e308 --tout -1e308" "--tin 1e300 --tout 0" \
	"--tin 1e-300 --tout 0" "--gradient 1e300" "--tin 293 --tout 292.99999999999" ; do
	either "4: gh-solve -x $opt: refused, or k_x unchanged" "$T/r.gh" same_kx "gh-solve -x $opt"
	either "4: gh-solve -x --solver cg $opt" "$T/r.gh" finite "gh-solve -x --solver cg $opt"
done
either "4: gh-solve -x --temps --gradient 1e-15: no nan in T or q" "$T/r.gh" finite \
	"gh-solve -x --temps --gradient 1e-15 -o /dev/null" "gh-cat"
# sizes: the packing scaled by 2^-70 (radii 2e-25 m) and 2^70 (1e21 m) has the
# same k (every R scales as 1/size) and R times 2^-+70 exactly
scale() {  # FACTOR: scale x y z r of the tsv view
	awk -F'\t' -v f="$1" 'BEGIN{OFS="\t"} /^# table/{p = ($0 ~ /^# table particles$/); h = 0; print; next}
	/^#/{print; next} p && !h {h = 1; for (i = 1; i <= NF; i++) if ($i ~ /^(x|y|z|r)$/) s[i] = 1; print; next}
	p {for (i in s) $i = sprintf("%.17g", $i * f); print; next} {print}'
}
gh-cat < "$T/s.gh" | grep -v '^# domain' | scale 8.4703294725430034e-22 > "$T/tiny.tsv"   # 2^-70
gh-cat < "$T/s.gh" | grep -v '^# domain' | scale 1180591620717411303424 > "$T/huge.tsv"   # 2^70
V="--set effects=-rarefaction,-radiation"
$TO gh-resist $V < "$T/n.gh" | $TO gh-solve -a > "$T/kv.ref"
$TO gh-resist $V < "$T/n.gh" | $TO gh-directed -a > "$T/Rv.ref"
same_k3() { same_col "$1" "$T/kv.ref" k_eff 1e-9; }
for sz in tiny huge; do
	either "4: the packing scaled ($sz): k_eff of x, y, z unchanged" "$T/$sz.tsv" same_k3 \
		"gh-read -f tsv" "gh-neighbors" "gh-resist $V" "gh-solve -a"
	either "4: the packing scaled ($sz): CG gives the same k" "$T/$sz.tsv" same_k3 \
		"gh-read -f tsv" "gh-neighbors" "gh-resist $V" "gh-solve -a --solver cg --tol 1e-12"
	either "4: the packing scaled ($sz): gh-stats without nan" "$T/$sz.tsv" finite \
		"gh-read -f tsv" "gh-neighbors" "gh-resist $V" "gh-stats --sample --coord --fabric --bounds"
	either "4: the packing scaled ($sz): gh-solve --tensor without nan" "$T/$sz.tsv" finite \
		"gh-read -f tsv" "gh-neighbors" "gh-resist $V" "gh-solve --tensor"
done
scaledR() { awk -F'\t' -v f="$2" 'NR==1{for(i=1;i<=NF;i++) if($i=="R") k=i; print "R"; next}{printf "%.17g\n", $k * f}' "$1"; }
scaledR "$T/Rv.ref" 1180591620717411303424 > "$T/Rtiny.ref"
R_tiny() { scaledR "$1" 1 > "$T/Rg"; same_col "$T/Rg" "$T/Rtiny.ref" R 1e-9; }
either "4: the packing scaled by 2^-70: R scaled by 2^70" "$T/tiny.tsv" R_tiny \
	"gh-read -f tsv" "gh-neighbors" "gh-resist $V" "gh-directed -a"
# degenerate samples: one sphere, two coincident spheres, a single row
printf '0 0 0 1\n' > "$T/one.xyzr"
printf '0 0 0 1\n0 0 0 1\n' > "$T/coinc.xyzr"
for f in one coinc; do
	for tool in "gh-solve -a" "gh-solve -a --solver cg" "gh-directed -a" "gh-solve --tensor" "gh-stats --sample --coord --fabric"; do
		chk=finite; case $tool in gh-directed*) chk=no_nan ;; esac
		either "4: $tool on the $f-sphere sample: refused or finite" "$T/$f.xyzr" $chk \
			"gh-read -f xyzr" "gh-neighbors" "gh-resist" "$tool"
	done
done

# ============================================================================
# 5. unwrapped periodic coordinates (xu yu zu) give what the wrapped ones give
python3 - "$T/per.dump" "$T/peru.dump" <<'EOF'
import sys
lines = open(sys.argv[1]).read().split("\n")
L = float(lines[5].split()[1]) - float(lines[5].split()[0])
out = lines[:8] + ["ITEM: ATOMS id type xu yu zu radius"]
for l in lines[9:]:
    if not l.strip():
        continue
    f = l.split()
    i = int(f[0])
    sx, sy, sz = (i % 3 == 0) * 1 - (i % 11 == 0) * 2, (i % 7 == 0) * 3, -(i % 5 == 0) * 2
    out.append("%s %s %r %r %r %s" % (f[0], f[1], float(f[2]) + sx * L, float(f[3]) + sy * L,
                                       float(f[4]) + sz * L, f[5]))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
EOF
sameR() { same_col "$1" "$T/pR.ref" R 1e-9; }
samepk() { same_col "$1" "$T/pk.ref" k_eff 1e-9; }
either "5: gh-directed -a on unwrapped xu yu zu: the wrapped R" "$T/peru.dump" sameR \
	"gh-read" "gh-neighbors" "gh-resist" "gh-directed -a"
sameRall() { same_col "$1" "$T/pRall.ref" R 1e-9; }
$TO gh-directed -a --mode all < "$T/pr.gh" > "$T/pRall.ref"
either "5: gh-directed -a --mode all on unwrapped: the wrapped R" "$T/peru.dump" sameRall \
	"gh-read" "gh-neighbors" "gh-resist" "gh-directed -a --mode all"
either "5: gh-solve -a on unwrapped: the wrapped k" "$T/peru.dump" samepk \
	"gh-read" "gh-neighbors" "gh-resist" "gh-solve -a"
$TO gh-solve --tensor < "$T/pr.gh" > "$T/pK.ref"
samepK() { same_col "$1" "$T/pK.ref" k_xx 1e-9 && same_col "$1" "$T/pK.ref" k_yz 1e-6; }
either "5: gh-solve --tensor on unwrapped: the wrapped K" "$T/peru.dump" samepK \
	"gh-read" "gh-neighbors" "gh-resist" "gh-solve --tensor"
# the same particles shifted by a whole cell along one axis only
for ax in 3 4 5; do
	awk -v c=$ax -v L="$L" 'NR==9{print "ITEM: ATOMS id type xu yu zu radius"; next}
		NR>9{$c = sprintf("%.17g", $c + L * ($1 % 2 ? 1 : -3))} {print}' "$T/per.dump" > "$T/peru1.dump"
	either "5: unwrapped along axis $((ax - 2)) only: gh-directed gives the wrapped R" "$T/peru1.dump" sameR \
		"gh-read" "gh-neighbors" "gh-resist" "gh-directed -a"
done
# the 27-sphere fuzz seed: every particle of it is unwrapped
awk 'NR==9{print "ITEM: ATOMS id type x y z radius"; next} NR>9{for(c=3;c<=5;c++){v=$c; while(v<0) v+=3; while(v>=3) v-=3; $c=sprintf("%.6f", v)}} {print}' \
	"$top/tests/fuzz/dump/unwrapped.dump" > "$T/w27.dump"
$TO gh-read "$T/w27.dump" | $TO gh-neighbors | $TO gh-resist | $TO gh-directed -a > "$T/w27.ref"
same27() { same_col "$1" "$T/w27.ref" R 1e-6; }
either "5: the 27-sphere unwrapped seed: R of the wrapped cell" "$top/tests/fuzz/dump/unwrapped.dump" same27 \
	"gh-read" "gh-neighbors" "gh-resist" "gh-directed -a"

# ============================================================================
# 6. scene lines of any length; line numbers right after a long line
gh-cat -m < "$T/r.gh" | grep '^# scene' > "$T/scene.ref"
same_scene() { why="the default scene"; grep '^# scene' "$1" | cmp -s - "$T/scene.ref"; }
for n in 1021 1022 1023 1024 5000 100000; do
	python3 -c "print('# ' + 'x' * $n + ' solid.k = 100')" > "$T/long.scene"
	accepted "6: a $n-char comment ending in 'solid.k = 100' is a comment" "$T/n.gh" same_scene \
		"gh-resist -s $T/long.scene" "gh-cat -m"
done
python3 -c "print('# ' + 'x' * 5000); print('solid.k = 3'); print('bogus.key = 1')" > "$T/long2.scene"
refused "6: after a 5000-char comment, the error is on line 3" 1 "long2.scene:3: .*bogus" "$T/n.gh" "gh-resist -s $T/long2.scene"
python3 -c "print('gas = air   # ' + 'y' * 3000); print(); print('# z'); print('chi = abc')" > "$T/long3.scene"
refused "6: after a 3000-char line, 'chi = abc' is on line 4" 1 "long3.scene:4:" "$T/n.gh" "gh-resist -s $T/long3.scene"
python3 -c "print('solid.k = ' + '0' * 5000 + '3')" > "$T/long4.scene"
accepted "6: a 5000-digit value is read whole" "$T/n.gh" same_scene "gh-resist -s $T/long4.scene" "gh-cat -m"
python3 -c "print('k' * 4000 + ' = 3')" > "$T/long5.scene"
refused "6: a 4000-char unknown key: one line, line 1" 1 "long5.scene:1:" "$T/n.gh" "gh-resist -s $T/long5.scene"
python3 -c "import sys; sys.stdout.write('# ' + 'w' * 2000)" > "$T/long6.scene"
accepted "6: a long last line without a newline" "$T/n.gh" same_scene "gh-resist -s $T/long6.scene" "gh-cat -m"
for tool in gh-neighbors gh-stats; do
	refused "6: $tool -s: the long-line error on line 3" 1 "long2.scene:3:" "$T/n.gh" "$tool -s $T/long2.scene"
done
# a NUL in a scene line is an error, not an empty line
printf '\0bogus\n' > "$T/nul1.scene"
printf 'solid.k = 3\n\0gas = vacuum\n' > "$T/nul2.scene"
printf 'solid.k = 3\0 junk\n' > "$T/nul3.scene"
refused "6: a scene line starting with NUL is refused (line 1)" 1 "nul1.scene:1" "$T/n.gh" "gh-resist -s $T/nul1.scene"
refused "6: a NUL at the start of line 2 is refused (line 2)" 1 "nul2.scene:2" "$T/n.gh" "gh-resist -s $T/nul2.scene"
refused "6: a NUL inside a value is refused" 1 "nul3.scene:1" "$T/n.gh" "gh-resist -s $T/nul3.scene"
# ============================================================================
# 7. a method that does not fit the frame is refused
refused "7: --tensor --periodic on a walled frame" "1 2" "periodic" "$T/r.gh" "gh-solve --tensor --periodic"
refused "7: --tensor --walls on a periodic frame" "1 2" "periodic\|walls" "$T/pr.gh" "gh-solve --tensor --walls"
refused "7: -a --periodic on a walled frame" "1 2" "periodic" "$T/r.gh" "gh-solve -a --periodic"
refused "7: -x --walls on a periodic frame (plates short-circuited)" "1 2" "periodic\|walls" "$T/pr.gh" "gh-solve -x --walls"
refused "7: --tensor --periodic on a periodic dump searched with --periodic none" "1 2" "periodic" \
	"$T/per.dump" "gh-read" "gh-neighbors --periodic none" "gh-resist" "gh-solve --tensor --periodic"
# a partially periodic frame is solved (gh-solve(1): plates along z, the
# macroscopic gradient along x and y; the values are tests/t_mixed.py's)
gh-read "$T/per.dump" | gh-neighbors --periodic xy | gh-resist | $TO gh-solve -a > "$T/mixed.tsv" 2> "$T/mixed.err"
rc=$?
if [ $rc -eq 0 ] && finite "$T/mixed.tsv" && [ "$(wc -l < "$T/mixed.tsv")" = 4 ] \
	&& [ "$(col "$T/mixed.tsv" status 3)" = ok ]; then ok "7: gh-solve on a partially periodic frame: three finite rows (a control)"
else fail "7: gh-solve on a partially periodic frame (a control)" "expected exit 0 and 3 finite rows, got exit $rc: $(head -c 300 "$T/mixed.err")"; fi

# ============================================================================
# 8. settings out of range
for s in "chi=2" "chi=1.0000001" "chi=0" "chi=-1" "chi=inf" "emissivity=1.5" "emissivity=-0.5" \
	"emissivity=nan" "cutoff=-1" "gas.accommodation=0" "gas.accommodation=1.5" "solid.k=0" "temperature=0"; do
	refused "8: gh-resist --set $s: usage error" 2 "$(echo "$s" | cut -d= -f1)" "$T/n.gh" "gh-resist --set $s"
done
printf 'chi = 1.5\n' > "$T/chi.scene"
refused "8: chi = 1.5 in a scene file: FILE:LINE" 1 "chi.scene:1:" "$T/n.gh" "gh-resist -s $T/chi.scene"
accepted "8: chi = 1 is in range" "$T/n.gh" positive_k "gh-resist --set chi=1" "gh-solve -x"
accepted "8: emissivity = 1 is in range" "$T/n.gh" positive_k "gh-resist --set emissivity=1 --set effects=radiation" "gh-solve -x"
either "8: chi = 1e-300: refused, or a finite positive k (never a silent empty network)" "$T/n.gh" positive_k \
	"gh-resist --set chi=1e-300" "gh-solve -x"
for s in "gas.pressure=1e-300" "temperature=1e300" "temperature=1e-300" "young.sim=1e-300 --set young.real=1e300"; do
	either "8: --set $s: refused, or a finite positive k" "$T/n.gh" positive_k "gh-resist --set $s" "gh-solve -x"
done
# plates that fix every particle
for b in "layer:1" "touch:1e6" "layer:0.02"; do
	refused "8: gh-solve -x --boundary $b (every particle on a plate)" "1 2" "" "$T/r.gh" "gh-solve -x --boundary $b"
	refused "8: gh-directed -x --boundary $b" "1 2" "" "$T/r.gh" "gh-directed -x --boundary $b"
	refused "8: gh-solve --tensor --boundary $b" "1 2" "" "$T/r.gh" "gh-solve --tensor --boundary $b"
done
lower_k() { k=$(col "$1" k_eff); finite "$1" && why="0 < k_x < k_s = 3 (got $k)" && awk -v k="$k" 'BEGIN{exit !(k > 0 && k < 3)}'; }
accepted "8: --boundary layer:0 is a plate of one particle" "$T/r.gh" lower_k "gh-solve -x --boundary layer:0"
for m in -5 nan -1e-300 abc; do
	refused "8: gh-solve --mem-limit $m" 2 "mem-limit" "$T/r.gh" "gh-solve -x --mem-limit $m"
done
refused "8: --mem-limit 1: stops and suggests --solver cg (a control)" 1 "solver cg" "$T/r.gh" "gh-solve -x --mem-limit 1"
for t in "--tol 1" "--tol 2" "--tol -1" "--tol nan" "--maxit 0" "--maxit -3"; do
	refused "8: gh-solve --solver cg $t" 2 "tol\|maxit" "$T/r.gh" "gh-solve -x --solver cg $t"
done
# CG stopped unconverged warns on stderr (the row is still printed)
$TO gh-solve -x --solver cg --maxit 3 < "$T/r.gh" > "$T/cg.out" 2> "$T/cg.err"; rc=$?
if [ $rc -eq 0 ] && grep -qi "converge\|maxit\|residual" "$T/cg.err" && [ "$(wc -l < "$T/cg.err")" -ge 1 ]; then
	ok "8: CG stopped by --maxit 3 warns on stderr"
else fail "8: CG stopped by --maxit 3 warns on stderr" "exit $rc, stderr '$(_why "$T/cg.err")'"; fi
for a in "-a" "--tensor"; do
	$TO gh-solve $a --solver cg --maxit 2 < "$T/r.gh" > "$T/cg.out" 2> "$T/cg.err"; rc=$?
	if [ $rc -eq 0 ] && grep -qi "converge\|maxit\|residual" "$T/cg.err"; then ok "8: gh-solve $a: CG stopped by --maxit 2 warns"
	else fail "8: gh-solve $a: CG stopped by --maxit 2 warns" "exit $rc, stderr '$(_why "$T/cg.err")'"; fi
done
$TO gh-solve -a --solver cg < "$T/r.gh" > "$T/cg.out" 2> "$T/cg.err"
[ ! -s "$T/cg.err" ] && ok "8: converged CG says nothing (a control)" || fail "8: converged CG says nothing" "$(_why "$T/cg.err")"

# ---- gh-transient's plates: T_out = T_in - G L must stay above 0 K (a 3 m
# cell at the default 400 K/m would put the outlet at -907 K)
refused "gh-transient: T_out below 0 K from the gradient is refused" 1 "T_out = .* is not above 0 K" \
	"$T/r.gh" "gh-transient --times 1 -x --gradient 1e9"
refused "gh-transient: --tout -5 is refused" "1 2" "T_out\|outside (0" "$T/r.gh" "gh-transient --times 1 -x --tout -5"
finite_T() {   # every particle temperature finite and above 0 K
	gh-cat -t particles < "$1" > "$T/tt.tsv" && finite "$T/tt.tsv" && why="T > 0 K in every row" &&
	    awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "T") c = i; next }
		{ n++; if (!($c > 0)) bad = 1 } END { exit bad || !c || !n }' "$T/tt.tsv"
}
accepted "gh-transient: T_out above 0 K runs (a control)" "$T/r.gh" finite_T "gh-transient --times 1 -x --gradient 1 -o /dev/null"
# temperatures are kelvin in (0, 1e9]; a run that cannot end is refused
for t in "--hold 'z<0.002:-5'" "--hold 'z<0.002:1e308' --t0 1" "--hold 'z<0.002:0'" "-x --t0 -3" "-x --tin 1e308" "-x --tin 0"; do
	refused "gh-transient $t: outside (0, 1e9] K, refused" 2 "outside (0, 1e9\] K" "$T/r.gh" "gh-transient --times 1 $t"
done
refused "gh-transient --dt 1e-300: 1e300 steps, refused" 1 "steps to reach" "$T/r.gh" "gh-transient --times 1 -x --dt 1e-300"
refused "gh-transient --dt: 1e8 steps, refused" 1 "more than 1e+07" "$T/r.gh" "gh-transient --times 100 -x --dt 1e-6"
refused "gh-transient --tol 1e-300: below double precision, refused" 1 "below 1e-12 of the temperature span" "$T/r.gh" "gh-transient --times 1 -x --tol 1e-300"
refused "gh-transient --times 1e300: the estimate overflows, refused" 1 "not finite" "$T/r.gh" "gh-transient --times 1e300 -x"
refused "gh-transient solid.cp=1e-300: the estimate overflows, refused" 1 "not finite\|underflows" "$T/r.gh" "gh-transient --times 1 -x --set solid.cp=1e-300 2>&1 >/dev/null | grep -v override >&2; exit 1"
accepted "gh-transient --times 1e30: ends (the steady state; a control)" "$T/r.gh" finite_T "gh-transient --times 1e30 -x -o /dev/null"
