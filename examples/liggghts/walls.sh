#!/bin/sh
# walls.sh L DIR: six square STL walls of a cube of side L (m), 1.6 L wide,
# at 0 and L on each axis, named xm xp ym yp zm zp.
L=$1 D=$2
mkdir -p "$D"
awk -v L="$L" -v D="$D" 'BEGIN {
	lo = -0.3 * L; hi = 1.3 * L
	split("xm xp ym yp zm zp", nm, " ")
	for (w = 1; w <= 6; w++) {
		a = int((w + 1) / 2); p = (w % 2) ? 0 : L
		f = D "/" nm[w] ".stl"
		printf "solid %s\n", nm[w] > f
		for (t = 0; t < 2; t++) {
			printf "facet normal 0 0 0\nouter loop\n" > f
			for (v = 0; v < 3; v++) {
				# two triangles of the square (u, v) in [lo, hi]^2
				if (t == 0) { u = (v == 1) ? hi : lo; s = (v == 2) ? hi : lo }
				else { u = (v == 0) ? lo : hi; s = (v == 0 || v == 2) ? hi : lo; if (v == 1) s = lo }
				if (a == 1) printf "vertex %.9g %.9g %.9g\n", p, u, s > f
				if (a == 2) printf "vertex %.9g %.9g %.9g\n", u, p, s > f
				if (a == 3) printf "vertex %.9g %.9g %.9g\n", u, s, p > f
			}
			printf "endloop\nendfacet\n" > f
		}
		printf "endsolid %s\n", nm[w] > f
		close(f)
	}
}'
