# The layout of lib/ (#24): every lib/*.c and *.h opens with a comment that
# says its job; no lib/*.c over 600 lines; no function in lib/*.c over 100
# lines unless the line of its opening brace carries a comment that says
# why.  A function is what style(9) writes: its name at the
# start of a line, its body from a '{' to a '}' at the start of a line.
. "$top/tests/lib.sh"

# long_functions DIR: "FILE:LINE: N lines NAME" for each function over 100
# lines without a reason on its '{' line
long_functions() {
	for f in "$1"/*.c; do
		awk '/^[A-Za-z_][A-Za-z0-9_]*\(/ { name = $0; first = FNR }
		    /^\{/ { open = FNR; why = index($0, "/*") > 0 }
		    /^\}/ && open { n = FNR - first + 1
			if (n > 100 && !why) printf "%s:%d: %d lines %s\n", FILENAME, first, n, name
			open = 0 }' "$f"
	done
}
# long_files DIR: "FILE: N lines" for each .c over 600 lines
long_files() {
	for f in "$1"/*.c; do
		n=$(wc -l < "$f")
		[ "$n" -gt 600 ] && echo "${f##*/}: $n lines"
	done
}
# no_opening DIR: the files that do not open with a comment
no_opening() {
	for f in "$1"/*.c "$1"/*.h; do
		[ -e "$f" ] || continue
		head -c 2 "$f" | grep -q '^/\*' || echo "${f##*/}"
	done
}

# the checks can fail: a made-up lib/ with a function of 101 lines, one of
# 101 with a reason, a file of 601 lines and one without an opening comment
mkdir -p "$T/lib"
{ echo '/* a file */'; echo 'int'; echo 'long_one(void)'; echo '{'
  i=0; while [ $i -lt 98 ]; do echo '	;'; i=$((i + 1)); done; echo '}'
  echo 'int'; echo 'reasoned(void)'; echo '{	/* one loop: read together */'
  i=0; while [ $i -lt 98 ]; do echo '	;'; i=$((i + 1)); done; echo '}'
  i=0; while [ $i -lt 396 ]; do echo; i=$((i + 1)); done; } > "$T/lib/a.c"
printf 'int x;\n' > "$T/lib/b.c"
out=$(long_functions "$T/lib")
[ "$out" = "$T/lib/a.c:3: 101 lines long_one(void)" ] \
	&& ok "layout: a 101-line function is found, one with a reason is not" \
	|| fail "layout: a 101-line function is found, one with a reason is not" "'$out'"
out=$(long_files "$T/lib")
[ "$out" = "a.c: 601 lines" ] && ok "layout: a 601-line file is found" \
	|| fail "layout: a 601-line file is found" "'$out'"
out=$(no_opening "$T/lib")
[ "$out" = "b.c" ] && ok "layout: a file without an opening comment is found" \
	|| fail "layout: a file without an opening comment is found" "'$out'"

# and lib/ itself
n=$(awk '/^[A-Za-z_][A-Za-z0-9_]*\(/ { c++ } END { print c }' "$top"/lib/*.c)
[ "$n" -gt 300 ] && ok "layout: lib/ has its functions ($n)" \
	|| fail "layout: lib/ has its functions" "$n (the pattern finds none?)"
out=$(long_functions "$top/lib")
[ -z "$out" ] && ok "layout: no lib function over 100 lines without a reason" \
	|| fail "layout: no lib function over 100 lines without a reason" "$(echo "$out" | sed "s|$top/||" | tr '\n' ';')"
out=$(long_files "$top/lib")
[ -z "$out" ] && ok "layout: no lib file over 600 lines" \
	|| fail "layout: no lib file over 600 lines" "$(echo "$out" | tr '\n' ';')"
out=$(no_opening "$top/lib")
[ -z "$out" ] && ok "layout: every lib file opens with a comment" \
	|| fail "layout: every lib file opens with a comment" "$(echo "$out" | tr '\n' ' ')"

# README's Layout section names every file in lib/, and no file that is
# not there
sed -n '/^## Layout/,/^## /p' "$top/README.md" > "$T/layout"
missing=""
for f in "$top"/lib/*; do
	b=${f##*/}
	grep -Fqw -- "$b" "$T/layout" || missing="$missing $b"
done
[ -z "$missing" ] && ok "layout: README names every lib file" \
	|| fail "layout: README names every lib file" "not named:$missing"
gone=""
for b in $(sed -n 's/^                   \([a-z_]*\.[chpy]*\) .*/\1/p; s/^                   \([a-z_]*\.[chpy]*\)$/\1/p' "$T/layout"); do
	[ -e "$top/lib/$b" ] || gone="$gone $b"
done
n=$(sed -n 's/^                   \([a-z_]*\.[chpy]*\)\( .*\)\{0,1\}$/\1/p' "$T/layout" | wc -l)
[ -z "$gone" ] && [ "$n" -gt 30 ] && ok "layout: README names no lib file that is gone ($n named)" \
	|| fail "layout: README names no lib file that is gone" "gone:$gone ($n named)"
