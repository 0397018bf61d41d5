# gh-read on VTK files (lib/vtk.c and the files it calls): every flavour against the text dump it
# mirrors, real LIGGGHTS 3.8 output against LIGGGHTS' text dump of the same
# step, the bounding-box companion, timesteps from file names, --periodic,
# the single-precision warning, and hostile files.
. "$top/tests/lib.sh"
V=$D/vtk
H=$V/hand
L=$V/liggghts

# the tsv view without the lines that name the file
view() { gh-cat | grep -v '^# source = \|^# history = '; }

gh-read "$H/ref.dump" | view > "$T/ref.tsv"
for f in "$H"/*_208911.vt?; do
	case $f in *boundingBox*|*/float_*) continue ;; esac
	n=$(basename "$f")
	if gh-read "$f" 2> "$T/err" | view > "$T/got.tsv" && cmp -s "$T/ref.tsv" "$T/got.tsv"; then
		if [ -s "$T/err" ]; then fail "vtk $n: no warning for double points" "$(cat "$T/err")"
		else ok "vtk $n: the frame of the text dump, bit for bit"; fi
	else
		fail "vtk $n: the frame of the text dump" "$(head -c 200 "$T/err") $(diff "$T/ref.tsv" "$T/got.tsv" | head -3)"
	fi
done

# compare TEXT_DUMP VTK RELTOL_XYZ RELTOL_OTHER: ids, types, radii and the
# other columns (relative RELTOL_OTHER), coordinates (relative RELTOL_XYZ),
# row for row in id order, and the metadata but for source and history
cmp_rows() {
	gh-read "$1" 2>/dev/null | gh-cat > "$T/a.tsv"
	gh-read "$2" 2>/dev/null | gh-cat > "$T/b.tsv"
	python3 - "$T/a.tsv" "$T/b.tsv" "$3" "$4" <<'PY'
import sys
def load(p):
    meta, rows, head = {}, [], None
    for l in open(p):
        l = l.rstrip("\n")
        if l.startswith("# ") and " = " in l:
            k, v = l[2:].split(" = ", 1); meta[k] = v
        elif l.startswith("#"): continue
        elif head is None: head = l.split("\t")
        else: rows.append(l.split("\t"))
    return meta, head, sorted(rows, key=lambda r: int(r[head.index("id")]))
ma, ha, ra = load(sys.argv[1]); mb, hb, rb = load(sys.argv[2])
tx, to = float(sys.argv[3]), float(sys.argv[4])
for k in ("source", "history"): ma.pop(k, None); mb.pop(k, None)
if ma != mb: sys.exit("metadata %r vs %r" % (ma, mb))
if ha != hb: sys.exit("columns %r vs %r" % (ha, hb))
if len(ra) != len(rb): sys.exit("%d rows vs %d" % (len(ra), len(rb)))
worst = 0
for a, b in zip(ra, rb):
    for c, x, y in zip(ha, a, b):
        if c in ("frame", "id", "type"):
            if x != y: sys.exit("column %s: %s vs %s" % (c, x, y))
            continue
        x, y = float(x), float(y)
        tol = tx if c in ("x", "y", "z") else to
        if abs(x - y) > tol * abs(x): sys.exit("column %s: %r vs %r" % (c, x, y))
PY
}
f32=6e-8        # 2^-24: a double rounded to the nearest float
for f in pack_208911.vtp pack_208911.vtu packbin_208911.vtk packb64_208911.vtp; do
	if msg=$(cmp_rows "$L/pack.dump" "$L/$f" $f32 0); then
		ok "liggghts $f: the text dump's frame, coordinates to float precision"
	else fail "liggghts $f: the text dump's frame" "$msg"; fi
done
# legacy ASCII: LIGGGHTS prints points with 6 digits, doubles with 11
if msg=$(cmp_rows "$L/pack.dump" "$L/pack_208911.vtk" 5e-6 1e-10); then
	ok "liggghts pack_208911.vtk (legacy ASCII): coordinates to 6 digits"
else fail "liggghts pack_208911.vtk (legacy ASCII)" "$msg"; fi
for f in float_legacy_binary_208911.vtk float_vtp_appended_raw_208911.vtp; do
	if msg=$(cmp_rows "$H/ref.dump" "$H/$f" $f32 0); then ok "vtk $f: Float32 points to float precision"
	else fail "vtk $f: Float32 points" "$msg"; fi
done

# the warning: one line per file with single-precision points, exit 0
gh-read "$H/float_legacy_binary_208911.vtk" "$H/float_vtp_appended_raw_208911.vtp" \
	"$H/legacy_binary_208911.vtk" > "$T/o.gh" 2> "$T/err"
rc=$?
n=$(grep -c 'single precision' "$T/err")
[ $rc = 0 ] && [ "$n" = 2 ] && [ "$(wc -l < "$T/err")" = 2 ] \
	&& ok "single precision: one warning per float file" \
	|| fail "single precision: one warning per float file" "exit $rc: $(cat "$T/err")"
[ "$(gh-cat -m "$T/o.gh" | grep -c '^# frame')" = 3 ] && ok "three files, three frames" \
	|| fail "three files, three frames" "$(gh-cat -m "$T/o.gh" | grep -c '^# frame')"

# a glob takes the boundingBox companions too: they are skipped
n=$(gh-read "$H"/legacy_ascii_*.vtk | gh-cat -m | grep -c '^# frame')
[ "$n" = 1 ] && ok "boundingBox files in a glob are skipped" || fail "boundingBox files skipped" "$n frames"

# the domain is the companion's: the dump's BOX BOUNDS
d=$(gh-read "$L/packbin_208911.vtk" 2>/dev/null | gh-cat -m | grep '^# domain')
[ "$d" = "$(gh-read "$L/pack.dump" | gh-cat -m | grep '^# domain')" ] \
	&& ok "domain from NAME_boundingBox_STEP.vtk" || fail "domain from the companion" "$d"
d=$(gh-read "$L/pack_208911.vtu" 2>/dev/null | gh-cat -m | grep '^# domain')
[ "$d" = "$(gh-read "$L/pack.dump" | gh-cat -m | grep '^# domain')" ] \
	&& ok "domain from NAME_boundingBox_STEP.vtr" || fail "domain from the .vtr companion" "$d"

# LIGGGHTS's other names: step*.vtk -> stepboundingBox_STEP.vtk, and a name
# without * -> NAME_boundingBox.vtr
dd=$(gh-read "$L/pack.dump" | gh-cat -m | grep '^# domain')
m=$(gh-read "$L/step208911.vtk" 2>/dev/null | gh-cat -m | grep '^# domain\|^# timestep' | tr '\n' ' ')
[ "$m" = "# timestep = 208911 $dd " ] && ok "step*.vtk: stepboundingBox_STEP.vtk and the step" \
	|| fail "step*.vtk naming" "$m"
m=$(gh-read "$L/nostep.vtp" 2>/dev/null | gh-cat -m | grep '^# domain\|^# timestep' | tr '\n' ' ')
[ "$m" = "# timestep = 0 $dd " ] && ok "nostep.vtp: nostep_boundingBox.vtr, timestep 0" \
	|| fail "nostep.vtp naming" "$m"

# no companion: no domain; the timestep from the name
cp "$H/vtp_binary_zlib_208911.vtp" "$T/run_000420.vtp"
gh-read "$T/run_000420.vtp" | gh-cat -m > "$T/m"
grep -q '^# timestep = 420$' "$T/m" && ! grep -q '^# domain' "$T/m" \
	&& ok "timestep from NAME_STEP.vtp, no domain without a box" || fail "timestep from the name" "$(cat "$T/m")"
cp "$H/vtp_binary_zlib_208911.vtp" "$T/single.vtp"
gh-read "$T/single.vtp" | gh-cat -m | grep -q '^# timestep = 0$' \
	&& ok "no digits in the name: timestep 0" || fail "timestep 0" "$(gh-read "$T/single.vtp" | gh-cat -m)"

# frames in the order given (ls -v sorts NAME_STEP numerically)
for s in 2 10 1; do cp "$H/legacy_binary_208911.vtk" "$T/seq_$s.vtk"; done
ts=$(gh-read $(ls -v "$T"/seq_*.vtk) | gh-cat -m | awk '/^# timestep/{printf "%s ", $4}')
[ "$ts" = "1 2 10 " ] && ok "ls -v: frames in numeric order" || fail "ls -v order" "$ts"

# --periodic AXES marks the axes; it needs the domain
b=$(gh-read --periodic xy "$H/legacy_binary_208911.vtk" | gh-cat -m | grep '^# boundary')
[ "$b" = "# boundary = pp pp ff" ] && ok "--periodic xy: boundary pp pp ff" || fail "--periodic xy" "$b"
b=$(gh-read "$H/legacy_binary_208911.vtk" | gh-cat -m | grep '^# boundary')
[ "$b" = "# boundary = ff ff ff" ] && ok "VTK without --periodic: walled" || fail "walled by default" "$b"
expect_error "--periodic without a bounding box" 1 "needs the domain" gh-read --periodic z "$T/run_000420.vtp"

# hostile files: exit 1, one line naming the file, nothing on stdout
while IFS='	' read -r f want; do
	[ -n "$f" ] || continue
	expect_error "bad vtk $f" 1 "$want" gh-read "$V/bad/$f"
	grep -q "$f" "$T/err" || fail "bad vtk $f: the message names the file" "$(cat "$T/err")"
done < "$V/bad/EXPECT"
# a bad file among good ones: the good frames before it are written, then exit 1
gh-read "$H/legacy_binary_208911.vtk" "$V/bad/bad_zlib.vtp" > "$T/o.gh" 2> "$T/err"
rc=$?
[ $rc = 1 ] && [ "$(gh-cat -m "$T/o.gh" | grep -c '^# frame')" = 1 ] \
	&& ok "bad file after a good one: one frame, exit 1" || fail "bad after good" "exit $rc"
