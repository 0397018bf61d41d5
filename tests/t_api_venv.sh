# The Python package installed the way Python users install it (#26): a
# fresh venv, `pip install .` (the in-tree backend: nothing from an index),
# the same k as gh-solve; `make install-python` into a venv's own
# site-packages; the stream module without the shared library.
. "$top/tests/lib.sh"
B=$(dirname "$(command -v gh-read)")
case $B in *build-san) skip "pip install ." "not under the sanitizers (make test runs it)"; exit 0 ;; esac
PY=/usr/bin/python3
if ! $PY -c 'import numpy, venv, ensurepip' 2>/dev/null; then
	skip "pip install ." "/usr/bin/python3 lacks numpy or venv (make deps, or apt-get install python3-numpy python3-venv)"
	exit 0
fi
want=$(gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz" | gh-neighbors | gh-resist | gh-solve -z |
	awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "k_eff") c = i; next } { print $c }')
probe='import granheat as gh, sys
f = next(gh.read(sys.argv[1]))
print("%.17g" % gh.solve(gh.resist(gh.neighbors(f)), axes="z")["k_eff"][0], gh.library()[0])'

# pip install . in a fresh venv, from another directory
$PY -m venv --system-site-packages "$T/venv" > "$T/out" 2>&1 || fail "venv" "$(cat "$T/out")"
(cd "$T" && env -u GRANHEAT_LIB PIP_NO_INDEX=1 "$T/venv/bin/pip" install -q "$top") > "$T/out" 2>&1
rc=$?
[ $rc -eq 0 ] && ok "pip install . in a fresh venv, offline" || fail "pip install . in a fresh venv, offline" "exit $rc: $(tail -5 "$T/out")"
got=$(cd "$T" && env -u GRANHEAT_LIB "$T/venv/bin/python" -c "$probe" "$D/iso_N6000_s3_iso1500kPa.dump.gz" 2>&1)
case $got in
"$want $T/venv/"*/site-packages/granheat/libgranheat.so) ok "the venv's granheat: its own libgranheat.so, k_eff of gh-solve -z bit for bit" ;;
*) fail "the venv's granheat: its own libgranheat.so, k_eff of gh-solve -z bit for bit" "expected $want from the venv's copy, got '$got'" ;;
esac
# stats and transient from the venv's copy: gh-stats' and gh-transient's numbers
want2=$(gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz" | gh-neighbors | gh-resist > "$T/net.gh" &&
	gh-stats --coord < "$T/net.gh" | awk -F'\t' 'NR == 2 { print $6 }' &&
	gh-transient -z --times 0.05 < "$T/net.gh" 2> /dev/null -o "$T/tr.tsv" > /dev/null &&
	awk -F'\t' 'NR == 2 { print $4 }' "$T/tr.tsv")
got2=$(cd "$T" && env -u GRANHEAT_LIB "$T/venv/bin/python" -c 'import granheat as gh, sys
net = gh.resist(gh.neighbors(next(gh.read(sys.argv[1]))))
print("%.17g" % gh.stats(net, tables="coord")["coord"]["z_contact"][0])
print("%.17g" % gh.transient(net, [0.05], axis="z")["mean_T"][0])' "$D/iso_N6000_s3_iso1500kPa.dump.gz" 2>&1)
[ -n "$want2" ] && [ "$got2" = "$want2" ] && ok "the venv's granheat: stats z_contact and transient mean_T of gh-stats, gh-transient bit for bit" ||
	fail "the venv's granheat: stats z_contact and transient mean_T of gh-stats, gh-transient bit for bit" "expected '$want2', got '$got2'"
"$T/venv/bin/pip" uninstall -y -q granheat > "$T/out" 2>&1
left=$(find "$T/venv" -path '*site-packages/granheat*' | head -3)
[ -z "$left" ] && ok "pip uninstall granheat removes it" || fail "pip uninstall granheat removes it" "left $left"

# make install-python into the venv's own site-packages
make -s -C "$top" install-python B="$B" PYTHON="$T/venv/bin/python" > "$T/out" 2>&1
got=$(cd "$T" && env -u GRANHEAT_LIB "$T/venv/bin/python" -c "$probe" "$D/iso_N6000_s3_iso1500kPa.dump.gz" 2>&1)
case $got in
"$want $T/venv/"*/site-packages/granheat/libgranheat.so) ok "make install-python PYTHON=venv: that interpreter imports it" ;;
*) fail "make install-python PYTHON=venv: that interpreter imports it" "expected $want, got '$got' $(cat "$T/out")" ;;
esac
make -s -C "$top" uninstall-python B="$B" PYTHON="$T/venv/bin/python" > "$T/out" 2>&1
left=$(find "$T/venv" -path '*site-packages/granheat*' | head -3)
[ -z "$left" ] && ok "make uninstall-python removes it" || fail "make uninstall-python removes it" "left $left"

# the stream module without the shared library
gh-read "$D/iso_N6000_s3_iso1500kPa.dump.gz" > "$T/r.gh"
got=$(cd "$T" && GRANHEAT_LIB=/nonexistent/libgranheat.so PYTHONPATH="$top/python" $PY -c '
import granheat as gh, sys
fs = list(gh.read(sys.argv[1]))
try:
    gh.neighbors(fs[0])
    print("no error")
except gh.GranheatError as e:
    print(gh.have_library, len(fs), fs[0].tables["particles"].nrows, "libgranheat.so not found" in str(e))
' "$T/r.gh" 2>&1)
[ "$got" = "False 1 6000 True" ] && ok "without libgranheat.so: the stream module reads, the stages raise GranheatError" \
	|| fail "without libgranheat.so: the stream module reads, the stages raise GranheatError" "'$got'"
