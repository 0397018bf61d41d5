#!/bin/sh
# make fem: the finite-element reference of bench/fem (README.md there).
# Installs python3-gmsh, python3-dolfinx-real and python3-meshio with
# apt-get when /usr/bin/python3 cannot import gmsh and dolfinx, runs every
# case of cases.txt (one FEM process at a time, nice 10, OMP_NUM_THREADS=1),
# appending JSON lines to $FEMTMP/lattice.jsonl and $FEMTMP/random.jsonl
# (meshes and logs stay in $FEMTMP, default $TMPDIR/granheat-fem or /tmp/granheat-fem),
# and rewrites bench/results/fem.tsv and fem_checks.tsv, the model rows of
# accuracy.tsv (accuracy_rows.py) and fem_findings.tsv (findings.sh). A case whose result is in the JSON
# files already is not run again: delete them (or FEM_REDO=1) to redo all.
# FEM_ONLY=lattice, random or check runs one kind only.
set -e
here=$(cd "$(dirname "$0")" && pwd)
PY=/usr/bin/python3
if ! $PY -c 'import gmsh, dolfinx' 2>/dev/null; then
	echo "fem: installing python3-gmsh python3-dolfinx-real python3-meshio" >&2
	SUDO=; [ "$(id -u)" -ne 0 ] && SUDO=sudo
	$SUDO apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
		python3-gmsh python3-dolfinx-real python3-meshio python3-scipy >/dev/null
	$PY -c 'import gmsh, dolfinx' || { echo "fem: gmsh/dolfinx still missing" >&2; exit 1; }
fi
FEMTMP=${FEMTMP:-${TMPDIR:-/tmp}/granheat-fem}
export FEMTMP OMP_NUM_THREADS=1
mkdir -p "$FEMTMP"
[ "${FEM_REDO:-0}" = 1 ] && rm -f "$FEMTMP/lattice.jsonl" "$FEMTMP/random.jsonl" "$FEMTMP/checks.jsonl"
touch "$FEMTMP/lattice.jsonl" "$FEMTMP/random.jsonl"
cd "$FEMTMP"
grep -v '^#' "$here/cases.txt" | while read -r kind a1 a2 a3 a4 a5 a6; do
	[ -n "$kind" ] || continue
	if [ "$kind" = check ]; then
		# check NAME LATTICE CASE VALUE K_S K_F OPTIONS: lattice.py with
		# OPTIONS (another element order or mesher), to checks.jsonl
		[ -n "$FEM_ONLY" ] && [ "$FEM_ONLY" != check ] && continue
		set -- $a2 $a3 $a4 $a5 $a6
		id="$a1 $1 $2 $3 $4 $5"
		touch checks.jsonl
		grep -qF "\"id\": \"$id\"" checks.jsonl && continue
		echo "fem: check $id" >&2
		err="$FEMTMP/check_${a1}_$1_$2_$3_$4_$5.err"
		nice -n 10 $PY "$here/lattice.py" "$@" --id "$id" 2>"$err" >>checks.jsonl || true
		grep -qF "\"id\": \"$id\"" checks.jsonl || echo "fem: check $id failed, see $err" >&2
	elif [ "$kind" = lattice ]; then
		[ -n "$FEM_ONLY" ] && [ "$FEM_ONLY" != lattice ] && continue
		id="$a1 $a2 $a3 $a4 $a5"
		grep -qF "\"id\": \"$id\"" lattice.jsonl && continue
		opt=""
		[ "$a6" = check ] && opt="--check"
		[ "$a6" = patch ] && opt="--levels 1"
		echo "fem: lattice $id $opt" >&2
		err="$FEMTMP/lattice_${a1}_${a2}_${a3}_${a4}_${a5}.err"
		nice -n 10 $PY "$here/lattice.py" $a1 $a2 $a3 $a4 $a5 $opt 2>"$err" >>lattice.jsonl || true
		if grep -qF "\"id\": \"$id\"" lattice.jsonl; then
			grep -F "\"id\": \"$id\"" lattice.jsonl | cut -c1-300 >&2
		else
			echo "fem: lattice $id failed, see $err" >&2
		fi
	else
		[ -n "$FEM_ONLY" ] && [ "$FEM_ONLY" != random ] && continue
		grep -qF "\"id\": \"$a1\"" random.jsonl && continue
		spec=$(awk -v n="$a1" '$1 == n { print $2, $3, $4, $5, $6, $7, (NF > 7 ? "--first " $8 : "") }' "$here/cases_random.txt")
		echo "fem: random $a1 $spec" >&2
		err="$FEMTMP/random_$a1.err"
		nice -n 10 $PY "$here/random_pack.py" $a1 $spec 2>"$err" >>random.jsonl || true
		if grep -qF "\"id\": \"$a1\"" random.jsonl; then
			grep -F "\"id\": \"$a1\"" random.jsonl | cut -c1-300 >&2
		else
			echo "fem: random $a1 failed, see $err" >&2
		fi
	fi
done
$PY "$here/make_tsv.py" "$here/../results/fem.tsv"
# the models' rows of bench's accuracy-cost table (and accuracy.png), and
# what the model error does to the paper's findings (network only, seconds)
$PY "$here/accuracy_rows.py" "$here/../results"
sh "$here/findings.sh" "$here/../results/fem_findings.tsv"
