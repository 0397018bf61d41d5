# Helpers for the shell tests: each check prints "ok NAME" or "FAIL NAME: why".
D=$top/tests/data
ok() { echo "ok $1"; }
fail() { echo "FAIL $1: $2"; }

# check NAME CMD...: passes when CMD exits 0
check() {
	n=$1; shift
	if "$@" > "$T/out" 2> "$T/err"; then ok "$n"; else fail "$n" "exit $? $(head -c 300 "$T/err")"; fi
}

# expect_error NAME CODE PATTERN CMD...: CMD exits CODE, prints one line on
# stderr matching PATTERN, and writes nothing to stdout
expect_error() {
	n=$1 code=$2 pat=$3; shift 3
	"$@" > "$T/out" 2> "$T/err"
	rc=$?
	lines=$(wc -l < "$T/err")
	if [ "$rc" -ne "$code" ]; then fail "$n" "exit $rc, want $code: $(head -c 300 "$T/err")"
	elif [ "$lines" -ne 1 ]; then fail "$n" "$lines lines on stderr: $(head -c 300 "$T/err")"
	elif ! grep -q -- "$pat" "$T/err"; then fail "$n" "stderr '$(cat "$T/err")' lacks '$pat'"
	elif [ -s "$T/out" ]; then fail "$n" "wrote $(wc -c < "$T/out") bytes to stdout"
	else ok "$n"; fi
}
