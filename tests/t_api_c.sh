# The C API of libgranheat.so (granheat(3), #26) from a C program
# (tests/api_driver.c): the k_eff and R of the tools bit for bit, errors as
# statuses with the library's message, and under valgrind no leak on the
# way through nor on the error paths.
. "$top/tests/lib.sh"
B=$(dirname "$(command -v gh-read)")
case $B in *build-san) ok "SKIP the C API under the sanitizers (libgranheat.so is not built there)"; exit 0 ;; esac
[ -f "$B/libgranheat.so" ] || make -s -C "$top" lib B="$B" > /dev/null
if cc -std=c11 -Wall -Wextra -pedantic -Werror -I"$top/lib" "$top/tests/api_driver.c" \
	"$B/libgranheat.so" -Wl,-rpath,"$B" -o "$T/api_driver" 2> "$T/err"; then
	ok "a C program builds against granheat.h and libgranheat.so, warning-free"
else
	fail "a C program builds against granheat.h and libgranheat.so, warning-free" "$(head -5 "$T/err")"
	exit 0
fi
Q=$top/examples/data/quick_iso.dump.gz
"$T/api_driver" "$Q" -- gas=helium temperature=600 > "$T/api.txt" 2> "$T/err"
gh-read "$Q" 2> /dev/null | gh-neighbors --set gas=helium --set temperature=600 |
	gh-resist --set gas=helium --set temperature=600 > "$T/net.gh"
gh-solve -z -H < "$T/net.gh" | cut -f1,4 > "$T/k.tsv"
gh-directed -z -H < "$T/net.gh" | cut -f4 > "$T/R.tsv"
gh-stats --fabric -H < "$T/net.gh" | cut -f19 > "$T/a.tsv"
gh-transient -z --tout 283 --times 0.05 -H -o "$T/tr.tsv" < "$T/net.gh" > /dev/null
cut -f4 "$T/tr.tsv" | paste "$T/k.tsv" "$T/R.tsv" "$T/a.tsv" - | tr '\t' ' ' > "$T/tools.txt"
n=$(wc -l < "$T/api.txt")
if [ "$n" -eq 9 ] && cmp -s "$T/api.txt" "$T/tools.txt"; then
	ok "C API: k_eff, R, anisotropy, mean_T of 9 frames == gh-solve -z, gh-directed -z, gh-stats --fabric, gh-transient -z (%.17g)"
else
	fail "C API: k_eff, R, anisotropy, mean_T of 9 frames == gh-solve -z, gh-directed -z, gh-stats --fabric, gh-transient -z (%.17g)" "$n rows: $(diff "$T/api.txt" "$T/tools.txt" | head -3) $(cat "$T/err")"
fi
"$T/api_driver" "$Q" -- gas.nosuch=1 > "$T/out" 2> "$T/err"
rc=$?
[ $rc -eq 1 ] && grep -q "unknown scene key 'gas.nosuch'" "$T/err" && [ ! -s "$T/out" ] &&
	ok "C API: a bad scene key is -1 with the message" ||
	fail "C API: a bad scene key is -1 with the message" "exit $rc: $(cat "$T/err")"

# a small lattice (27 spheres, 2 frames) and a hostile file for valgrind
{ for s in 0 1; do
	printf 'ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n27\nITEM: BOX BOUNDS ff ff ff\n0 3\n0 3\n0 3\nITEM: ATOMS id type x y z radius\n' $s
	awk 'BEGIN { for (i = 0; i < 27; i++) printf "%d 1 %.3f %.3f %.3f 0.5\n", i + 1, 0.5 + i % 3 * 0.99, 0.5 + int(i / 3) % 3 * 0.99, 0.5 + int(i / 9) * 0.99 }'
done; } > "$T/lattice.dump"
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n' > "$T/short.dump"
"$T/api_driver" "$T/short.dump" > "$T/out" 2> "$T/err"
rc=$?
want=$(gh-read "$T/short.dump" 2>&1 > /dev/null | sed 's/^gh-read: //')
[ $rc -eq 1 ] && [ "$(cat "$T/err")" = "api_driver: $want" ] &&
	ok "C API: a truncated dump is -1 with gh-read's message" ||
	fail "C API: a truncated dump is -1 with gh-read's message" "exit $rc: '$(cat "$T/err")', gh-read: '$want'"
if ! command -v valgrind > /dev/null; then
	skip "C API under valgrind" "no valgrind (make deps, or apt-get install valgrind)"
	exit 0
fi
for run in "lattice:$T/lattice.dump --" "bad scene:$T/lattice.dump -- gas=plasma" "hostile:$T/short.dump"; do
	name=${run%%:*}
	valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect \
		--error-exitcode=9 "$T/api_driver" ${run#*:} > "$T/out" 2> "$T/err"
	rc=$?
	case $name in lattice) want=0 ;; *) want=1 ;; esac
	[ $rc -eq $want ] && ! grep -q "definitely lost\|Invalid" "$T/err" &&
		ok "C API under valgrind ($name): no leak, no invalid access" ||
		fail "C API under valgrind ($name): no leak, no invalid access" "exit $rc: $(head -c 600 "$T/err")"
done
