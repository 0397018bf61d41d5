# gh-read on CSV files (lib/csv.c): pandas, EDEM-like (semicolons, quoted
# headers, decimal commas, CRLF) and Yade-like exports of the particles of
# tests/data/vtk/hand/ref.dump, against that dump; -f csv; hostile files.
. "$top/tests/lib.sh"
C=$D/vtk/csv

# a CSV has no domain: compare without it (and without the file names)
view() { gh-cat | grep -v '^# source = \|^# history = \|^# domain = '; }
gh-read "$D/vtk/hand/ref.dump" | view > "$T/ref.tsv"
for f in "$C"/*.csv; do
	n=$(basename "$f")
	if gh-read "$f" 2> "$T/err" | view > "$T/got.tsv" && cmp -s "$T/ref.tsv" "$T/got.tsv"; then
		ok "csv $n: the frame of the text dump, bit for bit"
	else
		fail "csv $n: the frame of the text dump" "$(head -c 200 "$T/err") $(diff "$T/ref.tsv" "$T/got.tsv" | head -3)"
	fi
done
gh-read "$C/pandas_208911.csv" | gh-cat -m | grep -q '^# timestep = 208911$' \
	&& ok "csv: timestep from NAME_STEP.csv" || fail "csv: timestep from the name" "$(gh-read "$C/pandas_208911.csv" | gh-cat -m)"
cp "$C/yade_208911.csv" "$T/export.txt"
gh-read -f csv "$T/export.txt" | view > "$T/got.tsv"
sed 's/^# timestep = 208911$/# timestep = 0/' "$T/ref.tsv" | cmp -s - "$T/got.tsv" \
	&& ok "csv: -f csv on a .txt file" || fail "csv: -f csv" "$(diff "$T/ref.tsv" "$T/got.tsv" | head -3)"

# hostile files: exit 1, one line FILE:LINE: what, nothing on stdout
cd "$C" || exit 1
while IFS='	' read -r f want; do
	[ -n "$f" ] || continue
	expect_error "bad csv $f" 1 "$want" gh-read "bad/$f"
done < bad/EXPECT
