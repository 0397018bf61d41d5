# make install PREFIX DESTDIR: every tool and man page where it belongs.
. "$top/tests/lib.sh"
B=$(dirname "$(command -v gh-read)")
make -s -C "$top" install B="$B" PREFIX=/opt/gh DESTDIR="$T/inst" > "$T/out" 2>&1
missing=""
for t in gh-read gh-cat gh-neighbors gh-resist gh-solve gh-directed gh-stats gh-vtk; do
	[ -x "$T/inst/opt/gh/bin/$t" ] || missing="$missing bin/$t"
	[ -f "$T/inst/opt/gh/share/man/man1/$t.1" ] || missing="$missing man1/$t.1"
done
for m in gh-format.5 gh-scene.5; do
	[ -f "$T/inst/opt/gh/share/man/man5/$m" ] || missing="$missing man5/$m"
done
[ -z "$missing" ] && ok "make install PREFIX DESTDIR installs tools and man pages" || fail "make install" "missing$missing"
"$T/inst/opt/gh/bin/gh-cat" -V | grep -q "granheat" && ok "installed tool runs" || fail "installed tool runs" "no version"
