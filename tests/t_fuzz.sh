# Every fuzz seed and every input that once crashed a reader: the tools end
# with 0 or 1 (an error message), never a signal or a sanitizer report.
. "$top/tests/lib.sh"
F=$top/tests/fuzz
for f in "$F"/dump/* "$F"/xyzr/* "$F"/tsv/* "$F"/stream/* "$F"/vtk/* "$F"/vtkz/* \
    "$F"/legacy/* "$F"/csv/* "$F"/crashes/*; do
	[ -f "$f" ] || continue
	for cmd in "gh-read" "gh-cat" "gh-neighbors" "gh-resist" "gh-solve -a" "gh-directed -a" "gh-stats --all" \
	    "gh-vtk -o $T/v" "gh-transient --times 0:1:3 -z"; do
		case $cmd in gh-read) $cmd "$f" > /dev/null 2> "$T/err" ;;
		*) $cmd < "$f" > /dev/null 2> "$T/err" ;; esac
		rc=$?
		if [ $rc -le 1 ] && ! grep -q "Sanitizer\|runtime error" "$T/err"; then :; else
			fail "fuzz input $(basename "$f") through $cmd" "exit $rc: $(head -c 200 "$T/err")"; continue 2; fi
	done
	ok "fuzz input $(basename "$f"): no crash"
done
