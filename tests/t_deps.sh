# make deps (tests/deps.sh): after it ran (make test runs it first) it has
# nothing left to do; what it cannot install stops it with one line that
# names the package and the command that gets it.
. "$top/tests/lib.sh"
sh "$top/tests/deps.sh" > "$T/out" 2>&1; rc=$?
[ $rc = 0 ] && [ ! -s "$T/out" ] && ok "make deps: everything there, silent" \
	|| fail "make deps: everything there, silent" "exit $rc: $(head -c 300 "$T/out")"
# a bin folder with a shell and id but no apt-get and no liggghts
mkdir -p "$T/bin"
for c in sh id; do ln -sf "$(command -v $c)" "$T/bin/$c"; done
PATH=$T/bin "$T/bin/sh" "$top/tests/deps.sh" liggghts > "$T/out" 2> "$T/err"; rc=$?
[ $rc = 1 ] && [ "$(wc -l < "$T/err")" = 1 ] && grep -q 'needs liggghts.*no apt-get.*apt-get install liggghts' "$T/err" \
	&& ok "no apt-get: one line naming the package" \
	|| fail "no apt-get: one line naming the package" "exit $rc: $(cat "$T/err")"
# not root: one line with the sudo command
printf '#!/bin/sh\nexit 0\n' > "$T/bin/apt-get"; chmod +x "$T/bin/apt-get"
if [ "$(id -u)" = 0 ] && command -v setpriv > /dev/null 2>&1; then
	# a copy the user can read (the tree may be in a folder only root reads)
	chmod 755 "$T" "$T/bin"
	cp "$top/tests/deps.sh" "$T/deps.sh"; chmod 644 "$T/deps.sh"
	PATH=$T/bin "$(command -v setpriv)" --reuid=65534 --regid=65534 --clear-groups "$T/bin/sh" "$T/deps.sh" liggghts \
		> "$T/out" 2> "$T/err"; rc=$?
	[ $rc = 1 ] && [ "$(wc -l < "$T/err")" = 1 ] && grep -q 'needs liggghts: run `sudo apt-get install liggghts`' "$T/err" \
		&& ok "not root: one line with the sudo command" \
		|| fail "not root: one line with the sudo command" "exit $rc: $(cat "$T/err")"
else
	PATH=$T/bin "$T/bin/sh" "$top/tests/deps.sh" liggghts > "$T/out" 2> "$T/err"; rc=$?
	[ $rc = 1 ] && grep -q 'sudo apt-get install liggghts' "$T/err" \
		&& ok "not root: one line with the sudo command" \
		|| fail "not root: one line with the sudo command" "exit $rc: $(cat "$T/err")"
fi
# apt-get that installs nothing: one line naming what is still missing
if [ "$(id -u)" = 0 ]; then
	PATH=$T/bin TMPDIR=$T "$T/bin/sh" "$top/tests/deps.sh" liggghts > "$T/out" 2> "$T/err"; rc=$?
	[ $rc = 1 ] && [ "$(wc -l < "$T/err")" = 1 ] && grep -q 'could not install liggghts' "$T/err" \
		&& ok "apt-get fails: one line naming the package" \
		|| fail "apt-get fails: one line naming the package" "exit $rc: $(cat "$T/err")"
fi
expect_error "an unknown package is an error of deps.sh" 2 "unknown package" sh "$top/tests/deps.sh" no-such-package
