#!/bin/sh
# Outputs identical: every tool on the bundled samples with its main
# options, run from two builds, compared byte for byte (stdout, stderr
# with the build's directory blanked, the exit status, and every file a
# tool writes).  For refactors: build the tree before the change into one
# directory and after it into another, then
#
#     sh tests/same_outputs.sh BUILD_A BUILD_B [PATTERN]
#
# e.g. `git worktree add /tmp/before HEAD~1 && make -C /tmp/before` and
# `sh tests/same_outputs.sh /tmp/before/build build`.  Prints "ok CASE" or
# "FAIL CASE: outputs differ" (with the first lines of the difference) for
# each case (PATTERN: only the cases whose name grep -E finds it in), then
# "N passed, N failed"; exits 1 when any differ, 2 on a
# usage error.  Not part of `make test` (it needs a second build); the
# cases are in cases() below: add one there for a new tool or option.
usage() {
	echo "usage: sh tests/same_outputs.sh BUILD_A BUILD_B [PATTERN]" >&2
	exit 2
}
[ $# -eq 2 ] || [ $# -eq 3 ] || usage
pat=${3:-.}
top=$(cd "$(dirname "$0")/.." && pwd)
A=$(cd "$1" 2>/dev/null && pwd) || usage
B=$(cd "$2" 2>/dev/null && pwd) || usage
tools=$(sed -n 's/^TOOLS = //p' "$top/Makefile")
[ -n "$tools" ] || { echo "same_outputs: no TOOLS in $top/Makefile" >&2; exit 2; }
for b in "$A" "$B"; do
	for t in $tools; do
		[ -x "$b/$t" ] || { echo "same_outputs: $b/$t: no such tool" >&2; exit 2; }
	done
done
export LC_ALL=C
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
trap 'exit 1' INT TERM
D=$top/tests/data
V=$D/vtk
dump=$D/iso_N6000_s3_iso1500kPa.dump.gz
heat=$D/heat/heat_dt1.dump.gz
pairs=$D/heat/pairs.dump.gz

# The cases: "NAME<TAB>shell command", run in an empty directory with the
# build first on PATH; $D, $V, $dump, $heat, $pairs are the samples.
cases() {
	# every reader: each sample file into the stream, and its tsv view
	for f in "$dump" "$heat" "$pairs" "$top"/tests/fuzz/dump/*.dump \
	    "$V"/liggghts/pack.dump "$V"/hand/ref.dump; do
		printf 'read dump %s\tgh-read %s | gh-cat\n' "${f#$top/}" "$f"
	done
	printf 'read dump stream\tgh-read %s\n' "$dump"
	printf 'read dump --radius\tgh-read --radius 0.001 %s/fuzz/xyzr/a.xyzr | gh-cat\n' "$top/tests"
	printf 'read dump --every/--last\tgh-read --every 2 --last %s | gh-cat -m\n' "$heat"
	printf 'read dump --periodic\tgh-read --periodic xy %s | gh-cat -m\n' "$dump"
	for f in "$V"/hand/*.vtk "$V"/hand/*.vtp "$V"/hand/*.vtu "$V"/hand/*.vtr \
	    "$V"/liggghts/*.vtk "$V"/liggghts/*.vtp "$V"/liggghts/*.vtu \
	    "$V"/liggghts/*.vtr "$V"/bad/*.vt?; do
		printf 'read vtk %s\tgh-read %s | gh-cat\n' "${f#$top/}" "$f"
	done
	printf 'read vtk --radius\tgh-read --radius 0.002 -f vtk %s | gh-cat\n' "$V/hand/legacy_ascii_208911.vtk"
	printf 'read vtk --periodic\tgh-read --periodic xyz %s | gh-cat -m\n' "$V/liggghts/pack_208911.vtp"
	printf 'read vtk stdin\tgh-read -f vtk < %s | gh-cat\n' "$V/hand/vtu_binary_zlib_208911.vtu"
	for f in "$V"/csv/*.csv "$V"/csv/bad/*.csv "$top"/tests/fuzz/csv/*.csv; do
		printf 'read csv %s\tgh-read %s | gh-cat\n' "${f#$top/}" "$f"
	done
	for f in "$top"/tests/fuzz/xyzr/*.xyzr; do
		printf 'read xyzr %s\tgh-read -f xyzr %s | gh-cat\n' "${f#$top/}" "$f"
	done
	for f in "$top"/tests/fuzz/tsv/*.tsv; do
		printf 'read tsv %s\tgh-read -f tsv %s | gh-cat\n' "${f#$top/}" "$f"
		printf 'read tsv %s auto\tgh-read %s\n' "${f#$top/}" "$f"
	done
	for f in "$top"/tests/fuzz/stream/*.gh "$top"/tests/fuzz/crashes/*.gh \
	    "$top"/tests/fuzz/hangs/*.gh; do
		printf 'cat %s\tgh-cat %s\n' "${f#$top/}" "$f"
		printf 'cat -m %s\tgh-cat -m %s\n' "${f#$top/}" "$f"
		# a stream tool's output through gh-cat; a table or a file
		# tool's as it is (a table piped into gh-cat would be refused at
		# its first line, and what the tool still writes to stderr
		# before its SIGPIPE would depend on the timing)
		for t in "gh-neighbors" "gh-resist"; do
			printf 'stream %s %s\t%s < %s | gh-cat\n' \
			    "${f#$top/}" "$t" "$t" "$f"
		done
		for t in "gh-solve -a" "gh-directed -a" "gh-stats --all" \
		    "gh-vtk -o v"; do
			printf 'stream %s %s\t%s < %s; ls; cat v* 2>/dev/null\n' \
			    "${f#$top/}" "$t" "$t" "$f"
		done
	done
	printf 'read tsv round trip\tgh-read %s | gh-cat | gh-read -f tsv | gh-cat\n' "$dump"

	# the pipeline on the main sample under several scenes
	net="gh-read $dump | gh-neighbors"
	for s in "" "--set gas=vacuum" "--set temperature=1200" \
	    "--set network=liggghts" "--set gas=helium --set gas.pressure=100" \
	    "--set contact.radius=hertz --set young.sim=1e7 --set young.real=8e9" \
	    "--set particle.model=none" "--set effects=-radiation,-rarefaction" \
	    "--set solid.k.2=5 --set solid.k=10" "--set gas=custom --set gas.k=5"; do
		res="$net $s | gh-resist -v $s"
		printf 'neighbors %s\tgh-read %s | gh-neighbors %s | gh-cat -m\n' "$s" "$dump" "$s"
		printf 'resist %s\t%s | gh-cat -t edges | md5sum\n' "$s" "$res"
		printf 'solve -a %s\t%s | gh-solve -a\n' "$s" "$res"
		printf 'directed -a %s\t%s | gh-directed -a\n' "$s" "$res"
		printf 'stats --all %s\t%s | gh-stats --all %s -o st; cat st*\n' "$s" "$res" "$s"
	done
	res="$net | gh-resist"
	printf 'neighbors --cutoff\tgh-read %s | gh-neighbors --cutoff 0.2 | gh-cat -m\n' "$dump"
	printf 'neighbors --contacts-only\tgh-read %s | gh-neighbors --contacts-only | gh-resist | gh-solve -z\n' "$dump"
	printf 'neighbors --periodic\tgh-read %s | gh-neighbors --periodic xyz | gh-resist | gh-solve --tensor\n' "$dump"
	printf 'solve -z -H\t%s | gh-solve -z -H | cut -f 1-13,15-\n' "$res"
	for o in "-x" "-y" "-a --solver cg" "-a --solver cholmod" \
	    "-z --boundary layer:0.0005" "-z --boundary touch:0.0001" \
	    "-a --length centres" "-z --tin 400 --tout 300" "-z --gradient 1000" \
	    "-z --warm" "-a --ordering amd" "--tensor" "--tensor --walls" \
	    "-z --temps -o t.gh; gh-cat -m t.gh"; do
		printf 'solve %s\t%s | gh-solve %s\n' "$o" "$res" "$o"
	done
	printf 'directed -z -H\t%s | gh-directed -z -H | cut -f 1-9,11-\n' "$res"
	for o in "-x" "-a --mode all" "-z --paths" \
	    "-z --boundary layer:0.0005"; do
		printf 'directed %s\t%s | gh-directed %s\n' "$o" "$res" "$o"
	done
	for o in "--sample" "--coord" "--orient" "--fabric" "--bounds" "--heat" \
	    "--orient --bin 10" "--sample --box 0.003,0.012,0.003,0.012,0.003,0.012" \
	    "--all -H"; do
		printf 'stats %s\t%s | gh-stats %s\n' "$o" "$res" "$o"
		printf 'stats %s, no neighbors\tgh-read %s | gh-stats %s\n' "$o" "$dump" "$o"
	done
	printf 'vtk\t%s | gh-vtk -o v; ls; cat v*\n' "$res"
	printf 'vtk particles\tgh-read %s | gh-vtk -o v; ls; cat v*\n' "$dump"
	printf 'cat -t\t%s | gh-cat -t edges -H | head -50\n' "$res"

	# the transient solver on the LIGGGHTS reference and its pairs
	tr="--set solid.k=3 --set solid.rho=2500 --set solid.cp=800 --set gas=vacuum"
	hr="gh-read --first $heat | gh-neighbors $tr | gh-resist $tr"
	for o in "--scheme bdf2" "--scheme cn" "--scheme be" "--solver cg" \
	    "--tol 1e-3" "--dt 0.05 -v"; do
		printf 'transient %s\t%s | gh-transient %s %s --t0 293 --hold "z>0.009490:393" --hold "z<0.005501:293" --times 0:0.5:2 -o tr.tsv > tr.gh\n' \
		    "$o" "$hr" "$tr" "$o"
	done
	printf 'transient -z\t%s | gh-transient %s -z --times 0.5,1 | gh-cat -m\n' "$hr" "$tr"
	printf 'transient pairs\tgh-read --first %s | gh-neighbors | gh-resist --set solid.k.2=6 | gh-transient --set solid.rho.1=2500 --set solid.cp.1=800 --set solid.rho.2=5000 --set solid.cp.2=400 --t0 293 --hold "x<0.0005:393" --times 0:0.0005:0.001 | gh-cat\n' "$pairs"

	# every scene key: its record in the stream, its refusals, scene files
	small=$top/tests/fuzz/dump/three.dump
	for s in "--set gas.accommodation=0.5 --set effects=-gas,+radiation --set effects.tol=0.02" \
	    "--set network=liggghts --set particle.model=none --set particle.chi=2" \
	    "--set solid.rho=3000 --set solid.cp=700 --set solid.k.2=5 --set solid.rho.1=2000 --set solid.cp.3=100" \
	    "--set young.sim=1e7 --set young.real=1e9 --set contact.radius=hertz" \
	    "--set gas=custom --set gas.k=5" "--set gas=argon --set temperature=900 --set emissivity=0.3" \
	    "--set effects=auto --set chi=1 --set cutoff=0" "--set effects=+gas,-rarefaction" \
	    "--set chi=0" "--set chi=1.5" "--set emissivity=2" "--set gas.accommodation=2" \
	    "--set gas.accommodation=0" "--set solid.k.x=3" "--set solid.k.=1" "--set solid.k.99999999999=1" \
	    "--set network=foo" "--set particle.model=x" "--set contact.radius=y" \
	    "--set solid.rho=0" "--set solid.k.2=-1" "--set nosuch=1" "--set gas=xenon" \
	    "--set effects=+foo" "--set particle.chi=200" "--set cutoff=-1" "--set solid.k=abc" \
	    "--set temperature=0" "--set gas.pressure=-1" "--set young.sim=0"; do
		printf 'scene %s\tgh-read %s | gh-neighbors %s | gh-resist --set temperature=500 | gh-cat -m\n' "$s" "$small" "$s"
		printf 'scene changed %s\tgh-read %s | gh-neighbors --set gas=helium | gh-resist -v %s | gh-cat -m\n' "$s" "$small" "$s"
	done
	printf 'scene file\tprintf "gas = helium # a comment\\n\\nsolid.k=7\\nsolid.k.2 = 9\\n" > a.scene; gh-read %s | gh-neighbors -s a.scene | gh-resist -s a.scene --set solid.k=8 | gh-cat -m\n' "$small"
	printf 'scene file bad\tprintf "gas helium\\n" > a.scene; gh-read %s | gh-neighbors -s a.scene\n' "$small"
	printf 'scene file bad value\tprintf "solid.k = 1\\nchi = 7\\n" > a.scene; gh-read %s | gh-resist -s a.scene\n' "$small"
	printf 'scene file missing\tgh-read %s | gh-resist -s nosuch.scene\n' "$small"

	# usage and refusals
	for t in $tools; do
		printf 'usage %s -h\t%s -h\n' "$t" "$t"
		printf 'usage %s --bogus\t%s --bogus\n' "$t" "$t"
	done
	printf 'refuse bad --set\tgh-read %s | gh-neighbors --set solid.k=-1\n' "$dump"
	printf 'refuse unknown key\tgh-read %s | gh-resist --set nosuch=1\n' "$dump"
	printf 'refuse a dump to a stream tool\tgh-neighbors < %s\n' "$dump"
}

pass=0 failn=0
# a text file with the values of every TSV column named "seconds" (the
# wall-clock times) blanked, so that only what is computed is compared;
# without a header line (-H) the case cuts the column itself
untime() {
	grep -Iq . "$1" 2>/dev/null || return 0
	awk -F '\t' -v OFS='\t' '{
		h = 0
		for (k = 1; k <= NF; k++) if ($k == "seconds") { t[NF] = k; h = 1 }
		if (!h && (NF in t)) $t[NF] = "-"
		print }' "$1" > "$1.u" && mv "$1.u" "$1"
}
# run BUILD DIR CMD: CMD's stdout, stderr, status and files into DIR.  The
# lines of stderr are sorted (the stages of a pipe write to it in either
# order), the time at the end of a -v summary blanked.
run() {
	mkdir -p "$2/cwd"
	(cd "$2/cwd" && PATH=$1:$PATH sh -c "$3" < /dev/null > ../out 2> ../err; echo $? > ../rc)
	for f in "$2/out" "$2/err" "$2"/cwd/*; do
		[ -f "$f" ] && untime "$f"
	done
	sed -e "s|$1|BUILD|g" -e 's/, [0-9.]* s$/, - s/' "$2/err" | sort > "$2/err.b" &&
	    mv "$2/err.b" "$2/err"
}
cases > "$W/cases"
n=0
while IFS='	' read -r name cmd; do
	printf '%s\n' "$name" | grep -Eq -- "$pat" || continue
	n=$((n + 1))
	rm -rf "$W/a" "$W/b"
	run "$A" "$W/a" "$cmd"
	run "$B" "$W/b" "$cmd"
	if diff -r "$W/a" "$W/b" > "$W/diff" 2>&1; then
		pass=$((pass + 1))
		echo "ok $name"
	else
		failn=$((failn + 1))
		echo "FAIL $name: outputs differ ($cmd)"
		head -8 "$W/diff" | sed 's/^/    /'
	fi
done < "$W/cases"
echo "$pass passed, $failn failed"
[ "$n" -gt 0 ] || { echo "same_outputs: no case matches '$pat'" >&2; exit 2; }
[ "$failn" -eq 0 ]
