#!/bin/sh
# make -C examples quick-dem: the reduced (1000-sphere, fast-loading) versions
# of the six experiments, the quick_* set in ../../data (see ../../README.md),
# each one multi-timestep gzip dump at the checkpoints plus its wall table.  N particles (default 1000),
# JOBS experiments at a time (default 2), one MPI rank each; ONLY a list of
# experiment names to run only those.
set -e
here=$(cd "$(dirname "$0")" && pwd)
N=${N:-1000}
JOBS=${JOBS:-2}
sh "$here/../../../tests/deps.sh" liggghts || exit 1
W=$(mktemp -d "${TMPDIR:-/tmp}/ghdem.XXXXXX")
trap 'rm -rf "$W"' EXIT INT TERM
cp "$here"/*.in "$here"/../paper/walls.sh "$W"/   # one STL writer for both sets
cd "$W"
exp() {  # NAME INPUT VARS...
	name=$1 in=$2; shift 2
	mkdir -p "$W/$name"
	liggghts -in "$in" -var N "$N" -var out "$W/$name" -var name "$name" "$@" \
		-echo none -log "$W/$name/log.lammps" > "$W/$name/screen.txt" 2>&1 ||
		{ echo "dem: $name failed, see $W/$name/screen.txt" >&2; tail -5 "$W/$name/screen.txt" >&2; return 1; }
	gzip -9 -c "$W/$name/$name.dump" > "$here/../../data/$name.dump.gz"
	[ -f "$W/$name/${name}_walls_at_stages.txt" ] || { echo "dem: $name done (periodic)"; return 0; }
	cp "$W/$name/${name}_walls_at_stages.txt" "$here/../../data/"
	# the same as a TSV with a header line, for gnuplot and awk
	awk 'BEGIN { OFS = "\t"; print "stage", "step", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi", "sx", "sy", "sz" }
		{ print $1, $3, $5, $7, $9, $11, $13, $15, $19, $21, $23 }' \
		"$W/$name/${name}_walls_at_stages.txt" > "$here/../../data/${name}_walls.tsv"
	echo "dem: $name done ($(grep -c 'ITEM: TIMESTEP' "$W/$name/$name.dump") checkpoints)"
}
set -- \
	"quick_iso iso.in -var ratio 1" \
	"quick_k0 iso.in -var ratio 1.2" \
	"quick_triax_dense axial.in -var mu_prep 0 -var mu_shear 0.5" \
	"quick_triax_loose axial.in -var mu_prep 0.95 -var mu_shear 0.5" \
	"quick_latext lateral.in -var mu_prep 0 -var mu_shear 0.5 -var sgn -1" \
	"quick_latcomp lateral.in -var mu_prep 0 -var mu_shear 0.5 -var sgn 1" \
	"quick_periodic periodic.in"
n=0
for e in "$@"; do
	# ONLY="quick_iso paper_k0": run only those
	[ -z "$ONLY" ] || case " $ONLY " in *" ${e%% *} "*) ;; *) continue ;; esac
	exp $e &
	n=$((n + 1))
	[ $((n % JOBS)) -eq 0 ] && wait
done
wait
