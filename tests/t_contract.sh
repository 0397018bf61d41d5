# The contract every tool keeps: -h, -V, unknown options, garbage input.
. "$top/tests/lib.sh"
for t in $TOOLS; do
	"$t" -h > "$T/out" 2>&1; rc=$?
	if [ $rc -eq 0 ] && grep -q "^usage: $t" "$T/out"; then ok "$t -h"; else fail "$t -h" "exit $rc"; fi
	"$t" -V > "$T/out" 2>&1; rc=$?
	if [ $rc -eq 0 ] && grep -q "^$t (granheat) [0-9]" "$T/out"; then ok "$t -V"; else fail "$t -V" "exit $rc"; fi
	expect_error "$t unknown option exits 2" 2 "unknown option" "$t" --no-such-option
	[ -f "$top/man/$t.1" ] && ok "$t has a man page" || fail "$t has a man page" "man/$t.1 missing"
done
# garbage on stdin: every stream reader refuses it with a message
head -c 3000 /dev/urandom > "$T/garbage"
printf '\211granheat\r\n\032\nXXXXgarbage' > "$T/badsig"
for t in gh-cat gh-neighbors gh-resist "gh-solve -x" "gh-directed -x" "gh-stats --sample" "gh-vtk -o $T/v" \
    "gh-transient --times 1 -z"; do
	expect_error "$t rejects garbage" 1 "<stdin>: frame 0" $t < "$T/garbage"
	expect_error "$t rejects a bad header" 1 "<stdin>: frame 0" $t < "$T/badsig"
done
expect_error "gh-read rejects binary garbage" 1 "gh-read: " gh-read "$T/garbage"

# one option parser: an option's argument is the next word, whatever it is;
# a missing argument is one message in every tool
expect_error "gh-stats -o -h: -h is the prefix, not help" 2 "choose a table" gh-stats -o -h
for tc in "gh-solve -x --tol" "gh-read -f" "gh-cat -t" "gh-neighbors --cutoff" \
    "gh-stats --bin" "gh-directed -x --mode" "gh-resist --set" "gh-vtk -o"; do
	expect_error "$tc: missing argument" 2 "needs an argument" $tc
done
expect_error "gh-solve --tol=x: one message for a bad number" 2 "\-\-tol: not a number: 'x'" gh-solve -x --tol=x

# nothing in the tree defaults to a folder of the machine it was written on
# (the pattern is split so that this file does not match itself), and the
# man pages cite the physics by gh-physics(7), which ships, not physics.md
pat='/wor''k/'
if git -C "$top" rev-parse --git-dir > /dev/null 2>&1; then
	hits=$(cd "$top" && git ls-files -z | xargs -0 grep -lI -e "$pat" 2>/dev/null)
else
	hits=$(grep -rlI --exclude-dir='build*' -e "$pat" "$top" 2>/dev/null)
fi
[ -z "$hits" ] && ok "no path of the authors' machine in the tree" \
	|| fail "no path of the authors' machine in the tree" "$(echo $hits)"
hits=$(grep -l 'physics\.md' "$top"/man/* 2>/dev/null)
[ -z "$hits" ] && ok "man pages cite gh-physics(7), not physics.md" \
	|| fail "man pages cite gh-physics(7), not physics.md" "$(echo $hits)"
