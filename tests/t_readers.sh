# Every reader builds the same particles table from the same particles
# (lib/particles.c): four spheres of two types, written by hand as a
# LIGGGHTS dump, the toolkit's tsv view (its type column i32 and i64),
# legacy VTK, XML VTK and CSV (and xyzr, which has no ids nor types), and
# the same refusals in every reader: a type beyond 32 bits, a type column
# given twice, an id given twice.  gh-transient takes the types of a tsv
# stream as gh-resist does (solid.cp.TYPE).
. "$top/tests/lib.sh"

# id type x y z r: the particles every file below holds
rows='5 1 0.001 0.002 0.003 0.0005
7 2 0.00195 0.002 0.003 0.00047
9 1 0.001 0.0029 0.003 0.0004
2 2 0.001 0.002 0.0039 0.0005'

dump() {        # dump [ATOMS header] [rows]: a LIGGGHTS dump of the rows
	printf 'ITEM: TIMESTEP\n208911\nITEM: NUMBER OF ATOMS\n%s\n' "$(printf '%s\n' "${2:-$rows}" | wc -l)"
	printf 'ITEM: BOX BOUNDS ff ff ff\n0 0.005\n0 0.005\n0 0.005\n'
	printf 'ITEM: ATOMS %s\n%s\n' "${1:-id type x y z radius}" "${2:-$rows}"
}
tsv() {         # tsv TYPE-OF-type [rows]: the tsv view, type declared TYPE
	printf '# frame 0\n# timestep = 208911\n# table particles\n'
	printf '# types i64 %s f64 f64 f64 f64\nid\ttype\tx\ty\tz\tr\n' "$1"
	printf '%s\n' "${2:-$rows}" | tr ' ' '\t'
}
htsv() {        # htsv [rows]: a hand-made tsv (no types line): checked as a dump
	printf '# frame 0\n# timestep = 208911\n# table particles\n'
	printf 'id\ttype\tx\ty\tz\tr\n'
	printf '%s\n' "${1:-$rows}" | tr ' ' '\t'
}
legacy() {      # legacy [TYPE-OF-type] [rows]
	r=${2:-$rows}
	printf '# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n'
	printf 'POINTS 4 double\n'; printf '%s\n' "$r" | awk '{print $3, $4, $5}'
	printf 'POINT_DATA 4\nFIELD FieldData 3\nid 1 4 int\n'; printf '%s\n' "$r" | awk '{print $1}'
	printf 'type 1 4 %s\n' "${1:-int}"; printf '%s\n' "$r" | awk '{print $2}'
	printf 'radius 1 4 double\n'; printf '%s\n' "$r" | awk '{print $6}'
}
xml() {         # xml [TYPE-OF-type] [rows]
	r=${2:-$rows}
	printf '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" header_type="UInt32">\n'
	printf '<PolyData><Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">\n<PointData>\n'
	printf '<DataArray type="Int32" Name="id" format="ascii">%s</DataArray>\n' "$(printf '%s\n' "$r" | awk '{printf " %s", $1}')"
	printf '<DataArray type="%s" Name="type" format="ascii">%s</DataArray>\n' "${1:-Int32}" "$(printf '%s\n' "$r" | awk '{printf " %s", $2}')"
	printf '<DataArray type="Float64" Name="radius" format="ascii">%s</DataArray>\n' "$(printf '%s\n' "$r" | awk '{printf " %s", $6}')"
	printf '</PointData>\n<Points><DataArray type="Float64" Name="Points" NumberOfComponents="3" format="ascii">%s</DataArray></Points>\n' \
	    "$(printf '%s\n' "$r" | awk '{printf " %s %s %s", $3, $4, $5}')"
	printf '</Piece></PolyData></VTKFile>\n'
}
csv() {         # csv [header] [rows]
	printf '%s\n' "${1:-id,type,x,y,z,radius}"
	printf '%s\n' "${2:-$rows}" | tr ' ' ','
}

# the same table from every reader, to the last bit
table() { gh-read "$@" | gh-cat -t particles; }
dump > "$T/p_208911.dump"
tsv i32 > "$T/p32.tsv"
tsv i64 > "$T/p64.tsv"
legacy > "$T/p_208911.vtk"
xml > "$T/p_208911.vtp"
csv > "$T/p_208911.csv"
table "$T/p_208911.dump" > "$T/ref"
grep -q '^0	7	2	0.0019499999999999999	0.002	0.0030000000000000001	0.00046999999999999999$' "$T/ref" \
	&& ok "readers: the dump's table holds the particles as written" \
	|| fail "readers: the dump's table" "$(cat "$T/ref")"
for f in p32.tsv p64.tsv p_208911.vtk p_208911.vtp p_208911.csv; do
	if table "$T/$f" > "$T/got" 2> "$T/err" && cmp -s "$T/ref" "$T/got"; then
		ok "readers: $f gives the dump's particles table, bit for bit"
	else
		fail "readers: $f gives the dump's particles table" "$(cat "$T/err") $(diff "$T/ref" "$T/got" | head -4)"
	fi
done
printf '%s\n' "$rows" | awk '{print $3, $4, $5, $6}' > "$T/p.xyzr"
table -f xyzr "$T/p.xyzr" | cut -f 4- > "$T/got"
cut -f 4- "$T/ref" | cmp -s - "$T/got" \
	&& ok "readers: xyzr gives the dump's coordinates and radii, bit for bit" \
	|| fail "readers: xyzr coordinates and radii" "$(diff "$T/ref" "$T/got" | head -4)"

# a type beyond 32 bits: refused by every reader, with one message
big=$(printf '%s\n' "$rows" | sed '3s/^9 1 /9 4294967298 /')
dump "" "$big" > "$T/b.dump"
htsv "$big" > "$T/b.tsv"
tsv i64 "$big" > "$T/bt.tsv"
legacy vtktypeint64 "$big" > "$T/b.vtk"
xml Int64 "$big" > "$T/b.vtp"
csv "" "$big" > "$T/b.csv"
for f in b.dump b.tsv b.vtk b.vtp b.csv; do
	expect_error "readers: $f: type 4294967298 refused" 1 \
	    ": type 4294967298 is not a 32-bit integer$" gh-read "$T/$f"
done
expect_error "readers: b.dump: the line of the bad type" 1 \
    "b.dump:12: type 4294967298" gh-read "$T/b.dump"
expect_error "readers: b.tsv: the line of the bad type" 1 \
    "b.tsv:7: type 4294967298" gh-read "$T/b.tsv"
# gh-cat's typed view holds what a stream holds (gh-format(5)): the type
# travels, and the first stage that uses types refuses it, in the same words
gh-read "$T/bt.tsv" | gh-neighbors > "$T/bt.gh" 2> /dev/null
gh-cat -t particles "$T/bt.gh" | grep -q '4294967298' \
	&& ok "readers: a typed tsv view carries the type as a stream does" \
	|| fail "readers: typed tsv view" "the type 4294967298 did not travel"
expect_error "readers: bt.tsv: gh-resist refuses the type" 1 \
    "type 4294967298 is not a 32-bit integer$" gh-resist "$T/bt.gh"

# a type column given twice: refused by every reader that can hold two
two=$(printf '%s\n' "$rows" | awk '{print $1, $2, $2, $3, $4, $5, $6}')
dump "id type type x y z radius" "$two" > "$T/t.dump"
csv "id,type,type,x,y,z,radius" "$two" > "$T/t.csv"
legacy > "$T/t.vtk"
sed -i 's/^FIELD FieldData 3$/FIELD FieldData 4/' "$T/t.vtk"
printf 'type 1 4 int\n2 1 2 1\n' >> "$T/t.vtk"
xml | sed 's|^</PointData>|<DataArray type="Int32" Name="type" format="ascii">2 1 2 1</DataArray>\n&|' > "$T/t.vtp"
for f in t.dump t.csv t.vtk t.vtp; do
	expect_error "readers: $f: type given twice refused" 1 \
	    "column 'type' given twice" gh-read "$T/$f"
done

# an id given twice: refused by every reader, naming the id
dup=$(printf '%s\n' "$rows" | sed '4s/^2 /7 /')
dump "" "$dup" > "$T/d.dump"
htsv "$dup" > "$T/d.tsv"
legacy "" "$dup" > "$T/d.vtk"
xml "" "$dup" > "$T/d.vtp"
csv "" "$dup" > "$T/d.csv"
for f in d.dump d.tsv d.vtk d.vtp d.csv; do
	expect_error "readers: $f: id given twice refused" 1 \
	    "duplicate particle id 7$" gh-read "$T/$f"
done

# a radius that is not positive, and a frame without particles: the same
# words (particles.c's) from every reader, with the line where there is one
neg=$(printf '%s\n' "$rows" | sed '3s/ 0.0004$/ -0.0004/')
dump "" "$neg" > "$T/n.dump"
htsv "$neg" > "$T/n.tsv"
csv "" "$neg" > "$T/n.csv"
printf '%s\n' "$neg" | awk '{print $3, $4, $5, $6}' > "$T/n.xyzr"
for f in n.dump:12 n.tsv:7 n.csv:4 n.xyzr:3; do
	expect_error "readers: ${f%:*}: a negative radius refused on its line" 1 \
	    "^gh-read: $T/$f: radius must be positive, got -0.0004\$" gh-read "$T/${f%:*}"
done
legacy "" "$neg" > "$T/n.vtk"
expect_error "readers: n.vtk: a negative radius refused, the point named" 1 \
    "^gh-read: $T/n.vtk: point 2: radius must be positive, got -0.0004\$" gh-read "$T/n.vtk"
printf '# only a comment\n' > "$T/e.xyzr"
printf 'x,y,z,r\n' > "$T/e.csv"
for f in e.xyzr e.csv; do
	expect_error "readers: $f: no particles, in particles.c's words" 1 \
	    "^gh-read: $T/$f: a frame with no particles" gh-read -f "${f#e.}" "$T/$f"
done

# gh-transient takes a tsv stream's types (i64 there) as gh-resist does:
# solid.cp.2 acts on the same particles whichever reader made the frame
tr() {
	gh-read "$1" | gh-neighbors --set gas=vacuum | gh-resist |
	    gh-transient --set solid.cp.2=100 --t0 293 --hold 'x<0.0006:393' \
	    --times 0.001 -o /dev/null 2> /dev/null | gh-cat -t particles
}
tr "$T/p_208911.dump" > "$T/tr.ref"
tr "$T/p64.tsv" > "$T/tr.got"
cmp -s "$T/tr.ref" "$T/tr.got" \
	&& ok "readers: gh-transient: solid.cp.2 acts on a tsv frame (type i64) as on the dump's" \
	|| fail "readers: gh-transient on a tsv frame" "$(diff "$T/tr.ref" "$T/tr.got" | head -4)"
gh-read "$T/p_208911.dump" | gh-neighbors --set gas=vacuum | gh-resist |
    gh-transient --t0 293 --hold 'x<0.0006:393' --times 0.001 -o /dev/null |
    gh-cat -t particles > "$T/tr.none"
cmp -s "$T/tr.ref" "$T/tr.none" \
	&& fail "readers: solid.cp.2 changes the temperatures" "the same temperatures with and without it" \
	|| ok "readers: solid.cp.2 changes the temperatures (the check above can fail)"
