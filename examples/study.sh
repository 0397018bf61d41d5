#!/bin/sh
# The study over the bundled DEM samples (make -C examples): per frame the
# porosity, strains, wall stresses, k_x k_y k_z and R_x R_y R_z, with the
# walls as the sample box, the orientation histograms and the bounds; then
# the plots (plots.gp).  Output: examples/out/.
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
B=${B:-build}
PATH=$top/$B:$PATH
O=$here/out
mkdir -p "$O"
S=$O/summary.tsv
printf 'experiment\tstage\ttimestep\tporosity\te_xx\te_yy\te_zz\tsx\tsy\tsz\tp_mean\tk_x\tk_y\tk_z\tR_x\tR_y\tR_z\tR_all_x\tR_all_y\tR_all_z\tz_mech\tanisotropy\tRn_x\tRn_y\tRn_z\n' > "$S"
: > "$O/bounds.tsv"
: > "$O/orient.tsv"
for walls in "$here"/data/*_walls_at_stages.txt; do
	exp=$(basename "$walls" _walls_at_stages.txt)
	first=1
	# the stages in the order of the run (the walls file), where a dump exists
	for stage in $(awk '{print $1}' "$walls"); do
		line=$(awk -v s="$stage" '$1 == s' "$walls")
		step=$(echo "$line" | awk '{print $3}')
		# one dump per stage, or one multi-timestep dump: the frame of that step
		if [ -f "$here/data/${exp}_$stage.dump.gz" ]; then
			read="gh-read $here/data/${exp}_$stage.dump.gz"
		elif [ -f "$here/data/$exp.dump.gz" ]; then
			read="gh-read --from $step --to $step $here/data/$exp.dump.gz"
		else
			continue
		fi
		box=$(echo "$line" | awk '{printf "%s,%s,%s,%s,%s,%s", $5, $7, $9, $11, $13, $15}')
		$read | gh-neighbors | gh-resist > "$O/net.gh"
		gh-solve -a --box "$box" < "$O/net.gh" > "$O/k.tsv"
		gh-directed -a --box "$box" < "$O/net.gh" > "$O/R.tsv"
		gh-directed -a --mode all --box "$box" < "$O/net.gh" > "$O/Ra.tsv"
		gh-stats --sample --coord --fabric --bounds --orient --box "$box" -o "$O/st" < "$O/net.gh"
		if [ $first = 1 ]; then L0=$(awk -F'\t' 'NR==2{print $10, $11, $12}' "$O/st.sample.tsv"); first=0; fi
		awk -F'\t' -v e="$exp" -v st="$stage" -v L0="$L0" -v ln="$line" '
			FILENAME ~ /k.tsv$/ && FNR > 1 { k[$3] = $4 }
			FILENAME ~ /R.tsv$/ && FNR > 1 { R[$3] = $4 }
			FILENAME ~ /Ra.tsv$/ && FNR > 1 { Ra[$3] = $4 }
			FILENAME ~ /sample.tsv$/ && FNR == 2 { ts = $2; n = $NF; lx = $10; ly = $11; lz = $12 }
			# R normalised by the box, R A / L: a resistivity, comparable across sizes
			FILENAME ~ /coord.tsv$/ && FNR == 2 { zm = $8 }
			FILENAME ~ /fabric.tsv$/ && FNR == 2 { an = $NF }
			END { split(L0, l0, " "); split(ln, w, " ");
			printf "%s\t%s\t%s\t%.6f\t%.6f\t%.6f\t%.6f\t%.6g\t%.6g\t%.6g\t%.6g\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.4f\t%.4f\t%.6f\t%.6f\t%.6f\n",
			e, st, ts, n, (l0[1]-lx)/l0[1], (l0[2]-ly)/l0[2], (l0[3]-lz)/l0[3], w[19], w[21], w[23],
			(w[19]+w[21]+w[23])/3, k["x"], k["y"], k["z"], R["x"], R["y"], R["z"], Ra["x"], Ra["y"], Ra["z"], zm, an,
			R["x"]*ly*lz/lx, R["y"]*lx*lz/ly, R["z"]*lx*ly/lz }' \
			"$O/k.tsv" "$O/R.tsv" "$O/Ra.tsv" "$O/st.sample.tsv" "$O/st.coord.tsv" "$O/st.fabric.tsv" >> "$S"
		awk -F'\t' -v e="$exp" -v st="$stage" 'FNR > 1 { print e "\t" st "\t" $0 }' "$O/st.bounds.tsv" >> "$O/bounds.tsv"
		awk -F'\t' -v e="$exp" -v st="$stage" 'FNR > 1 { print e "\t" st "\t" $0 }' "$O/st.orient.tsv" >> "$O/orient.tsv"
	done
done
# the wall effect: on the periodic cell, the periodic tensor (no plates,
# no walls) against plates on the same cell cut open at its faces
if [ -f "$here/data/quick_periodic.dump.gz" ]; then
	gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors | gh-resist | gh-solve --tensor > "$O/per_K.tsv"
	gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors --periodic none | gh-resist | gh-solve -a > "$O/per_k.tsv"
	awk -F'\t' 'FILENAME ~ /per_K/ && FNR == 2 { K["x"] = $4; K["y"] = $7; K["z"] = $9 }
		FILENAME ~ /per_k/ && FNR > 1 { k[$3] = $4 }
		END { print "axis\tK_periodic\tk_plates_cut_cell\tplates_over_periodic"
		for (a = 0; a < 3; a++) { ax = substr("xyz", a + 1, 1); printf "%s\t%.6f\t%.6f\t%.4f\n", ax, K[ax], k[ax], k[ax] / K[ax] } }' \
		"$O/per_K.tsv" "$O/per_k.tsv" > "$O/wall_effect.tsv"
	rm -f "$O/per_K.tsv" "$O/per_k.tsv"
fi
# the temperature field of one sample, for a 3D picture
gh-read "$here/data/iso_N6000_s3_iso1500kPa.dump.gz" | gh-neighbors | gh-resist |
	gh-solve -z --temps -o /dev/null | gh-cat -t particles > "$O/temps.tsv"
# ParaView files of the K0 path, one per stage, as an animation
for d in "$here"/data/k0_N1000_*.dump.gz; do gh-read "$d"; done | gh-neighbors | gh-resist |
	gh-solve -z --temps -o /dev/null | gh-vtk -o "$O/k0_path" > /dev/null
# R against 1/k_eff: the Pearson r of R normalised by the box (R A / L,
# so that axes of unequal length compare) with 1/k, per experiment and over all
awk -F'\t' 'NR > 1 { for (a = 0; a < 3; a++) { x = 1 / $(12 + a); y = $(23 + a); z = $(23 + a);
	e = $1; n[e]++; sx[e] += x; sy[e] += y; sxx[e] += x*x; syy[e] += y*y; sxy[e] += x*y;
	N++; X += x; Z += z; XX += x*x; ZZ += z*z; XZ += x*z } }
	END { print "fit\tpoints\tpearson_r\tslope"
	for (e in n) printf "%s: R A/L against 1/k\t%d\t%.4f\t%.4g\n", e, n[e],
		(n[e]*sxy[e] - sx[e]*sy[e]) / sqrt((n[e]*sxx[e] - sx[e]*sx[e]) * (n[e]*syy[e] - sy[e]*sy[e])),
		(n[e]*sxy[e] - sx[e]*sy[e]) / (n[e]*sxx[e] - sx[e]*sx[e])
	printf "all: R A/L against 1/k\t%d\t%.4f\t%.4g\n", N, (N*XZ - X*Z) / sqrt((N*XX - X*X) * (N*ZZ - Z*Z)),
		(N*XZ - X*Z) / (N*XX - X*X) }' "$S" > "$O/fit.tsv"
rm -f "$O/net.gh" "$O"/st.*.tsv "$O"/k.tsv "$O"/R.tsv "$O"/Ra.tsv
if command -v gnuplot >/dev/null 2>&1 || apt-get install -y -qq gnuplot-nox >/dev/null 2>&1; then
	gnuplot -e "O='$O'" "$here/plots.gp"
fi
column -t -s "$(printf '\t')" "$S" | cut -c1-200
cat "$O/fit.tsv"
[ -f "$O/wall_effect.tsv" ] && cat "$O/wall_effect.tsv"
