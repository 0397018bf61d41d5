#!/bin/sh
# make deps: install, on Debian, what the build, the tests, the demo, the
# README's commands and the examples use, once, with apt-get; print nothing
# when everything is there.  What cannot be installed (not root, no
# apt-get, a package apt cannot get) stops here with one line that names
# it and how to get it.  `sh tests/deps.sh PKG...` checks only those.
#
# package       probe (exit 0 when present)
PY=/usr/bin/python3
probe() {
	case $1 in
	libsuitesparse-dev) [ -f /usr/include/suitesparse/cholmod.h ] || [ -f /usr/include/cholmod.h ] ;;
	zlib1g-dev) [ -f /usr/include/zlib.h ] ;;
	libopenblas0-pthread) ls /usr/lib/*/libopenblas.so.0 > /dev/null 2>&1 ;;
	python3) [ -x $PY ] ;;
	python3-numpy) $PY -c 'import numpy' 2> /dev/null ;;
	python3-scipy) $PY -c 'import scipy.sparse' 2> /dev/null ;;
	python3-pandas) $PY -c 'import pandas' 2> /dev/null ;;
	python3-vtk9) $PY -c 'import vtkmodules.vtkIOXML' 2> /dev/null ;;
	gnuplot-nox) command -v gnuplot > /dev/null 2>&1 ;;
	parallel) parallel --version 2> /dev/null | grep -q 'GNU parallel' ;;
	python3-venv) $PY -c 'import venv, ensurepip' 2> /dev/null ;;
	# only for the targets that name them (make valgrind, fuzz, dem, bench)
	valgrind) command -v valgrind > /dev/null 2>&1 ;;   # also the C API test
	afl++) command -v afl-fuzz > /dev/null 2>&1 ;;
	liggghts) command -v liggghts > /dev/null 2>&1 ;;
	time) [ -x /usr/bin/time ] ;;
	*) echo "deps: unknown package $1 (tests/deps.sh)" >&2; exit 2 ;;
	esac
}
# the build; the tests (numpy: the Python tests, vtk9: VTK read back by
# VTK, parallel: the shards, venv: pip install of the Python package,
# valgrind: the C API); the README's commands (pandas, parallel); the
# figures of bench/ and examples/ (gnuplot); the SciPy baseline
ALL="libsuitesparse-dev zlib1g-dev libopenblas0-pthread python3 python3-numpy
python3-scipy python3-pandas python3-vtk9 python3-venv valgrind gnuplot-nox
parallel"
# what only speeds things up: a note, not a stop, when it cannot be had
OPTIONAL="libopenblas0-pthread"
optional() { case " $OPTIONAL " in *" $1 "*) return 0 ;; esac; return 1; }
want=${*:-$ALL}
missing=
for p in $want; do probe "$p" || missing="$missing $p"; done
[ -z "$missing" ] && exit 0
if ! command -v apt-get > /dev/null 2>&1 || [ "$(id -u)" != 0 ]; then
	m=
	for p in $missing; do
		if optional "$p"; then
			echo "granheat: no $p (CHOLMOD runs on the reference BLAS; Debian: apt-get install $p)" >&2
		else m="$m $p"; fi
	done
	missing=${m# }
	[ -z "$missing" ] && exit 0
fi
missing=${missing# }
how="apt-get install$(printf ' %s' $missing)"
if ! command -v apt-get > /dev/null 2>&1; then
	echo "granheat: needs $missing, and this machine has no apt-get: install them (Debian: $how)" >&2
	exit 1
fi
if [ "$(id -u)" != 0 ]; then
	echo "granheat: needs $missing: run \`sudo $how\` (or \`sudo make deps\`)" >&2
	exit 1
fi
echo "granheat: installing $missing"
lock="-o DPkg::Lock::Timeout=600"
export DEBIAN_FRONTEND=noninteractive
apt-get $lock update -qq > /dev/null 2>&1
apt-get $lock install -y -qq --no-install-recommends $missing > "${TMPDIR:-/tmp}/granheat-deps.log" 2>&1
left=
for p in $missing; do
	if probe "$p"; then :
	elif optional "$p"; then echo "granheat: no $p (CHOLMOD runs on the reference BLAS)" >&2
	else left="$left $p"; fi
done
if [ -n "$left" ]; then
	echo "granheat: apt-get could not install$left (see ${TMPDIR:-/tmp}/granheat-deps.log): install them by hand, \`apt-get install$left\`" >&2
	exit 1
fi
exit 0
