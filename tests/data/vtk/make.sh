#!/bin/sh
# Re-create the real LIGGGHTS 3.8 VTK files of tests/data/vtk/ from the
# 6000-sphere sample: a frozen packing (read_data, no integration, `run 0`)
# written by `dump custom/vtk` in all four flavours, and by a text dump of
# the same step.
#   sh tests/data/vtk/make.sh [OUT] [N|all]
# OUT defaults to tests/data/vtk/liggghts, the subset is the spheres whose
# centres lie in [2 mm, 5.6 mm]^3 (about 300); "all" takes all 6000 (for the
# float-vs-double measurement; not kept in git).
set -e
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/liggghts}
which=${2:-sub}
src=$here/../iso_N6000_s3_iso1500kPa.dump.gz
mkdir -p "$out"
out=$(cd "$out" && pwd)
# the data file: atom-ID atom-type diameter density x y z (atom_style granular)
# coordinates copied as text, so LIGGGHTS holds exactly the dump's doubles
zcat "$src" | awk -v which="$which" '
NR == 2 { step = $1 }
NR >= 6 && NR <= 8 { lo[NR-5] = $1; hi[NR-5] = $2 }
NR > 9 {
	if (which == "sub" && !($3 >= 0.002 && $3 <= 0.0056 && $4 >= 0.002 &&
	    $4 <= 0.0056 && $5 >= 0.002 && $5 <= 0.0056)) next
	n++; line[n] = $1 " " $2 " " (2 * $6) " 2600 " $3 " " $4 " " $5
}
END {
	print "LIGGGHTS data file from iso_N6000_s3_iso1500kPa, step " step
	print ""
	print n " atoms"
	print "1 atom types"
	print lo[1] " " hi[1] " xlo xhi"
	print lo[2] " " hi[2] " ylo yhi"
	print lo[3] " " hi[3] " zlo zhi"
	print ""
	print "Atoms"
	print ""
	for (i = 1; i <= n; i++) print line[i]
}' > "$out/packing.data"
cat > "$out/vtk.in" <<'IN'
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
read_data       packing.data
neighbor        0.00005 bin
neigh_modify    delay 0
fix             m1 all property/global youngsModulus peratomtype 1e9
fix             m2 all property/global poissonsRatio peratomtype 0.2
fix             m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix             m4 all property/global coefficientFriction peratomtypepair 1 0.0
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        2.5e-7
reset_timestep  208911
dump            d1 all custom 1 pack.dump id type x y z radius mass
dump_modify     d1 sort id format "%d %d %.17g %.17g %.17g %.17g %.17g"
dump            d2 all custom/vtk 1 pack_*.vtk id type x y z radius mass
dump_modify     d2 sort id
dump            d3 all custom/vtk 1 packbin_*.vtk id type x y z radius mass
dump_modify     d3 sort id binary yes
dump            d4 all custom/vtk 1 pack_*.vtp id type x y z radius mass
dump_modify     d4 sort id
dump            d5 all custom/vtk 1 pack_*.vtu id type x y z radius mass
dump_modify     d5 sort id
dump            d6 all custom/vtk 1 packb64_*.vtp id type x y z radius mass
dump_modify     d6 sort id binary yes
dump            d7 all custom/vtk 1 step*.vtk id type x y z radius mass
dump_modify     d7 sort id binary yes
dump            d8 all custom/vtk 1 nostep.vtp id type x y z radius mass
dump_modify     d8 sort id binary yes
run             0
IN
cd "$out"
nice -n 15 liggghts -in vtk.in -log none -screen none
rm -f vtk.in packing.data
ls -l "$out"
