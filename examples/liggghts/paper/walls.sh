#!/bin/sh
# walls.sh DIR W XLO XHI YLO YHI ZLO ZHI [NAMES]: square STL walls W metres
# wide (centred on the box), at the box faces, named xm xp ym yp zm zp (or
# only those in NAMES).
D=$1 W=$2; shift 2
mkdir -p "$D"
awk -v D="$D" -v W="$W" -v b="$1 $2 $3 $4 $5 $6" -v only="${7:-xm xp ym yp zm zp}" 'BEGIN {
	split(b, q, " "); split("xm xp ym yp zm zp", nm, " ")
	for (w = 1; w <= 6; w++) {
		if (index(" " only " ", " " nm[w] " ") == 0) continue
		a = int((w + 1) / 2); p = q[w]
		c1 = (a == 1) ? 2 : 1; c2 = (a == 3) ? 2 : 3     # the two other axes
		m1 = (q[2*c1-1] + q[2*c1]) / 2; m2 = (q[2*c2-1] + q[2*c2]) / 2
		f = D "/" nm[w] ".stl"
		printf "solid %s\n", nm[w] > f
		split("-1 -1 1 -1 -1 1 -1 1 1 -1 1 1", t, " ")
		for (k = 0; k < 2; k++) {
			printf "facet normal 0 0 0\nouter loop\n" > f
			for (v = 0; v < 3; v++) {
				u = m1 + t[6*k + 2*v + 1] * W / 2; s = m2 + t[6*k + 2*v + 2] * W / 2
				if (a == 1) printf "vertex %.12g %.12g %.12g\n", p, u, s > f
				if (a == 2) printf "vertex %.12g %.12g %.12g\n", u, p, s > f
				if (a == 3) printf "vertex %.12g %.12g %.12g\n", u, s, p > f
			}
			printf "endloop\nendfacet\n" > f
		}
		printf "endsolid %s\n", nm[w] > f
		close(f)
	}
}'
