#!/bin/sh
# lib/ speaks of quantities, the tools of their flags (issue 24): no
# message in lib/ names a tool's flag (a string with --flag, or a tool's
# name, in the library's own .c files), and every tool adds its flag or the
# stage to run to the lib message about that quantity (tools/tool.c,
# tool_error), with the message's place kept ("tool: file:line: ...").
. "$top/tests/lib.sh"

# the library's sources, every .c file: strings naming --flags or gh-TOOL
# commands
hits=$(cd "$top/lib" && grep -n '"[^"]*\(--[a-z]\|gh-[a-z][a-z]* \|gh-[a-z][a-z]*)\)[^"]*"' \
    *.c |
    grep -v '^[^:]*:[0-9]*:[[:space:]]*/\?\*')
[ -z "$hits" ] && ok "messages: lib's sources (readers, scene, plates, solver, frames, stages, element model, API) name no flag or tool" \
	|| fail "messages: lib's strings without flags" "$hits"

# a particle file without radii: the reader's words, gh-read's flag
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id x y z\n1 0.5 0.5 0.5\n' > "$T/nor.dump"
expect_error "messages: dump without radii: the ATOMS line, then gh-read's --radius" 1 \
	"^gh-read: $T/nor.dump:9: ITEM: ATOMS has no radius or diameter column (give gh-read --radius R)\$" \
	gh-read "$T/nor.dump"
printf 'id,x,y,z\n1,0.5,0.5,0.5\n' > "$T/nor.csv"
expect_error "messages: csv without radii: gh-read's --radius" 1 \
	"^gh-read: $T/nor.csv: no radius or diameter column (give gh-read --radius R)\$" \
	gh-read "$T/nor.csv"
expect_error "messages: csv with --periodic: the domain a periodic axis needs" 1 \
	"^gh-read: $T/nor.csv: a periodic axis needs the domain, which a CSV file does not give\$" \
	gh-read --radius 0.1 --periodic x "$T/nor.csv"

# the plates: --box and --boundary named by the tool, before the quantity
printf '0 0 0 1\n2 0 0 1\n4 0 0 1\n' > "$T/chain.xyzr"
gh-read "$T/chain.xyzr" | gh-neighbors | gh-resist > "$T/chain.gh"
for t in gh-solve gh-directed; do
	expect_error "messages: $t --box inside the sample: --box: particle ..." 1 \
		"^$t: frame 0: --box: particle 0's centre x = 0 is outside the box \[1, 4\]: the box is the sample's walls, around every particle\$" \
		$t -x --box 1,4,-1,1,-1,1 "$T/chain.gh"
	expect_error "messages: $t --boundary layer:10: --boundary layer:10 puts ..." 1 \
		"^$t: frame 0: axis x: --boundary layer:10 puts every particle on a plate (2 inlet, 1 outlet, 3 within both): nothing is left to conduct; use a thinner layer\$" \
		$t -x --boundary layer:10 "$T/chain.gh"
done

# the scene's key=value: --set named by the tool
expect_error "messages: --set without '=': --set: expected key=value" 2 \
	"^gh-resist: --set: expected key=value, got 'bogus' (gh-resist -h for usage)\$" \
	gh-resist --set bogus "$T/chain.gh"

# a stage missing from the pipe: the tool names the stage to run
gh-read "$T/chain.xyzr" > "$T/bare.gh"
expect_error "messages: no edges: run gh-neighbors" 1 \
	"^gh-resist: frame 0: frame has no 'edges' table: run gh-neighbors before this stage (gh-read FILE | gh-neighbors | ...)\$" \
	gh-resist "$T/bare.gh"
gh-read "$T/chain.xyzr" | gh-neighbors > "$T/nor.gh"
expect_error "messages: no R: run gh-resist" 1 \
	"^gh-solve: frame 0: table 'edges' has no column 'R': run gh-resist before this stage (... | gh-neighbors | gh-resist | ...)\$" \
	gh-solve -x "$T/nor.gh"
expect_error "messages: a dump to a stage: pipe it through gh-read" 1 \
	"^gh-solve: $T/nor.dump: frame 0: not a granheat stream but a dump or VTK file: pipe it through gh-read (gh-read FILE | ...)\$" \
	gh-solve -x "$T/nor.dump"
printf 'junkjunkjunkjunk' > "$T/junk"
expect_error "messages: junk to a stage: what goes through gh-read" 1 \
	"^gh-stats: $T/junk: frame 0: not a granheat stream (bad signature): dumps, VTK, CSV and tsv go through gh-read first (gh-read FILE | ...)\$" \
	gh-stats --sample "$T/junk"

# the stages' quantities: lib's words, the tool's flags in their place
printf '0 0 0 0.001\n0.002 0 0 0.001\n0.004 0 0 0.001\n' > "$T/c2.xyzr"
gh-read "$T/c2.xyzr" | gh-neighbors | gh-resist > "$T/c2.gh"
expect_error "messages: a hold that selects nothing: --hold named" 1 \
	"^gh-transient: frame 0: --hold x>1 selects no particle\$" \
	gh-transient --times 1 --hold 'x>1' "$T/c2.gh"
expect_error "messages: T_out below 0 K: give --tout or a smaller --gradient" 1 \
	"^gh-transient: frame 0: axis x: T_out = -2107 K is not above 0 K (T_in 293 K - 400 K/m x L 6 m): give --tout or a smaller --gradient\$" \
	gh-transient --times 1 -x "$T/chain.gh"
expect_error "messages: no such t0 column: --t0 column:NAME named" 1 \
	"^gh-transient: frame 0: --t0 column:Temp: the particles have no column 'Temp' (columns: id type x y z r)\$" \
	gh-transient --times 1 -x --tout 280 --t0 column:Temp "$T/c2.gh"
expect_error "messages: a t0 column out of range: particle N: --t0 column:NAME" 1 \
	"^gh-transient: frame 0: particle 0: --t0 column:x: temperature 0 K is outside (0, 1e9\] K (a temperature in K? LIGGGHTS' f_Temp is)\$" \
	gh-transient --times 1 -x --tout 280 --t0 column:x "$T/c2.gh"
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp pp pp\n0 40 1\n0 40 0\n0 40 0\nITEM: ATOMS id x y z radius\n1 1 1 1 1\n2 3 1 1 1\n' > "$T/tilt.dump"
gh-read "$T/tilt.dump" | gh-neighbors | gh-resist > "$T/tilt.gh"
expect_error "messages: gh-directed on a tilted cell: the tool named" 1 \
	"^gh-directed: frame 0: a tilted (triclinic) cell, tilt xy xz yz = 1 0 0: gh-directed on a periodic cell supports only orthogonal boxes (gh-format(5), TILTED CELLS)\$" \
	gh-directed -x "$T/tilt.gh"
