# Helpers for the shell tests: each check prints "ok NAME" or "FAIL NAME: why".
D=$top/tests/data
ok() { echo "ok $1"; }
# skip NAME WHY: a check not run, counted as a skip; WHY names the fix
skip() { echo "skip $1: $2"; }
# fail NAME WHAT: WHAT says what came; unless it says both, the check's
# name stands for what was expected
fail() {
	case $2 in
	expected*) echo "FAIL $1: $2" ;;
	*) echo "FAIL $1: expected $1, got ${2:-nothing}" ;;
	esac
}

# check NAME CMD...: passes when CMD exits 0
check() {
	n=$1; shift
	if "$@" > "$T/out" 2> "$T/err"; then ok "$n"; else fail "$n" "expected exit 0, got exit $?: $(head -c 300 "$T/err")"; fi
}

# expect_error NAME CODE PATTERN CMD...: CMD exits CODE, prints one line on
# stderr matching PATTERN, and writes nothing to stdout
expect_error() {
	n=$1 code=$2 pat=$3; shift 3
	"$@" > "$T/out" 2> "$T/err"
	rc=$?
	lines=$(wc -l < "$T/err")
	if [ "$rc" -ne "$code" ]; then fail "$n" "expected exit $code, got exit $rc: $(head -c 300 "$T/err")"
	elif [ "$lines" -ne 1 ]; then fail "$n" "expected 1 line on stderr, got $lines: $(head -c 300 "$T/err")"
	elif ! grep -q -- "$pat" "$T/err"; then fail "$n" "expected stderr matching '$pat', got '$(cat "$T/err")'"
	elif [ -s "$T/out" ]; then fail "$n" "expected nothing on stdout, got $(wc -c < "$T/out") bytes"
	else ok "$n"; fi
}

# the tools, from the Makefile's TOOLS (so a new tool is checked by every
# test that loops over them)
TOOLS=$(sed -n 's/^TOOLS *= *//p' "$top/Makefile")
[ -n "$TOOLS" ] || { echo "FAIL lib.sh: expected TOOLS in $top/Makefile, got none"; exit 1; }
