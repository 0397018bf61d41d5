#!/bin/sh
# Regenerate the LIGGGHTS heat reference data of tests/data/heat (about 10 s).
# Needs liggghts (Debian's 3.8.0: apt-get install liggghts) and python3.
#   sh tests/data/heat/make.sh
# 1. block.py cuts 305 spheres out of the real sample and writes heat.data,
#    groups.in (the held layers) and params.txt;
# 2. heat.in runs at dt = 1e-3, 5e-4 and 2.5e-4 s (forward Euler in LIGGGHTS),
#    dumping every particle's f_Temp at t = 0 0.1 0.25 0.5 1 2 4 8 s;
# 3. pairs.in: two lone pairs checking the contact-area branches of
#    fix heat/gran/conduction (one sphere's centre inside the other, and a
#    normal overlap), 10 steps.
set -e
here=$(cd "$(dirname "$0")" && pwd)
command -v liggghts >/dev/null || { echo "make.sh: liggghts not found" >&2; exit 1; }
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT INT TERM
cd "$w"
cp "$here/heat.in" "$here/pairs.in" "$here/pairs.data" .
python3 "$here/block.py" "$here/../iso_N6000_s3_iso1500kPa.dump.gz"
for s in 1 2 4; do
	dt=$(python3 -c "print(1e-3/$s)")
	nice -n 15 liggghts -in heat.in -var dt "$dt" -var out heat_dt$s \
		-log log.dt$s -screen none
done
nice -n 15 liggghts -in pairs.in -log log.pairs -screen none
head -1 log.dt1 > liggghts.version
for f in heat_dt1.dump heat_dt2.dump heat_dt4.dump pairs.dump heat.data; do
	gzip -n -9 -c $f > "$here/$f.gz"
done
cp groups.in params.txt liggghts.version "$here/"
echo "make.sh: wrote $(cd "$here" && ls *.gz groups.in params.txt | tr '\n' ' ')"
