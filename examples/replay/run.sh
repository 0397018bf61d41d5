#!/bin/sh
# Replay LIGGGHTS' own heat-transfer example (heatTransfer_1 of liggghts-doc)
# with gh-transient: the bed's temperature field the moment half of it is
# set to 800 K (--t0 column:f_Temp), nothing held, against LIGGGHTS' own
# f_Temp over the example's 0.75 s.
#   sh examples/replay/run.sh [BUILD]     (about 2 minutes: three LIGGGHTS runs)
# Needs liggghts (Debian: apt-get install liggghts; installed here when
# missing and root).  Writes examples/replay/out/compare.tsv (compare.py
# says what each column is), out/rows.tsv (gh-transient's rows) and the
# test data tests/data/replay/heatgran_dt1.dump.gz, heatgran_dt2.dump.gz
# (frames at t = 0, 0.1 and 0.75 s of the frozen runs).
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B:$PATH
export LC_ALL=C
if ! command -v liggghts >/dev/null; then
	if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
		echo "replay: installing liggghts" >&2
		DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts >/dev/null
	else
		echo "replay: needs liggghts (apt-get install liggghts)" >&2
		exit 1
	fi
fi
O=$here/out
mkdir -p "$O" "$top/tests/data/replay"
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT INT TERM
cd "$w"
cp "$here/in.heatGran" .
# the example as it is, and frozen after the set at its step and half of it
liggghts -in in.heatGran -var out moving -var frozen 0 -var sub 1 -log log.moving > /dev/null
liggghts -in in.heatGran -var out frozen_dt1 -var frozen 1 -var sub 1 -log log.dt1 > /dev/null
liggghts -in in.heatGran -var out frozen_dt2 -var frozen 1 -var sub 2 -log log.dt2 > /dev/null
head -1 log.moving > "$O/liggghts.version"

# the replay: k = 100 W/(m K) (the contacts of fix heat/gran, network
# liggghts), rho = 8000 kg/m^3, cp = 10 J/(kg K), from the first frame's f_Temp
NET="--set network=liggghts --set solid.k=100"
gh-read --first frozen_dt1.dump | gh-neighbors $NET | gh-resist $NET 2>/dev/null |
    gh-transient --set solid.rho=8000 --set solid.cp=10 --t0 column:f_Temp \
    --times 0:0.75:16 --tol 1e-5 -o "$O/rows.tsv" 2>/dev/null |
    gh-cat -t particles > replay.tsv
python3 "$here/compare.py" replay.tsv frozen_dt1.dump frozen_dt2.dump moving.dump \
    > "$O/compare.tsv"
cat "$O/compare.tsv"

# the test data: frames 0, 2 and 15 (t = 0, 0.1, 0.75 s) of the frozen runs
for s in 1 2; do
	awk 'BEGIN {keep["0"] = keep["2"] = keep["15"] = 1}
	    /^ITEM: TIMESTEP/ {f++} keep[f - 1 ""]' frozen_dt$s.dump |
	    gzip -n -9 > "$top/tests/data/replay/heatgran_dt$s.dump.gz"
done
cp in.heatGran "$top/tests/data/replay/"
cp "$O/liggghts.version" "$top/tests/data/replay/"
