# make install PREFIX DESTDIR: every tool and man page where it belongs.
. "$top/tests/lib.sh"
B=$(dirname "$(command -v gh-read)")
make -s -C "$top" install B="$B" PREFIX=/opt/gh DESTDIR="$T/inst" > "$T/out" 2>&1
missing=""
for t in $TOOLS; do
	[ -x "$T/inst/opt/gh/bin/$t" ] || missing="$missing bin/$t"
	[ -f "$T/inst/opt/gh/share/man/man1/$t.1" ] || missing="$missing man1/$t.1"
done
for m in gh-format.5 gh-scene.5 gh-physics.7; do
	s=${m##*.}; [ -f "$T/inst/opt/gh/share/man/man$s/$m" ] || missing="$missing man$s/$m"
done
[ -z "$missing" ] && ok "make install PREFIX DESTDIR installs tools and man pages" || fail "make install" "missing$missing"
"$T/inst/opt/gh/bin/gh-cat" -V | grep -q "granheat" && ok "installed tool runs" || fail "installed tool runs" "no version"
make -s -C "$top" uninstall B="$B" PREFIX=/opt/gh DESTDIR="$T/inst" > "$T/out" 2>&1
left=$(find "$T/inst" -type f | sed "s|$T/inst||")
[ -z "$left" ] && ok "make uninstall removes tools and man pages" || fail "make uninstall removes tools and man pages" "left:$left"
# real prerequisites: nothing changed, nothing rebuilt or relinked
make -s -C "$top" tools B="$B" > /dev/null 2>&1
before=$(ls -l --time-style=full-iso "$B"/gh-* "$B"/libgh.a | md5sum)
out=$(make -C "$top" tools B="$B" 2>&1 | grep -v "^make")
after=$(ls -l --time-style=full-iso "$B"/gh-* "$B"/libgh.a | md5sum)
[ -z "$out" ] && [ "$before" = "$after" ] && ok "make with nothing changed: no rebuild, no relink" \
	|| fail "make with nothing changed: no rebuild, no relink" "output '$out'"
