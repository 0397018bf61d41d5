#!/bin/sh
# The study over the bundled DEM samples (make -C examples): per frame the
# porosity, strains, wall stresses, k_x k_y k_z and R_x R_y R_z, with the
# walls as the sample box, the orientation histograms and the bounds; the
# inertial number of every loading interval from the wall tables; how R
# tracks 1/k; then the plots (plots.gp).  Output: examples/out/.
# Every tool output is read by its header names (columns may be added).
#
#   study.sh              everything, one experiment after another
#   study.sh list         the bundled experiments (one a line)
#   study.sh exp NAME     one experiment: out/exp/NAME.{summary,paths,bounds,orient}.tsv
#   study.sh periodic     out/wall_effect.tsv (the periodic cell)
#   study.sh temps        out/temps.tsv (a temperature field, for a picture)
#   study.sh vtk          out/k0_path.pvd and its .vtp files
#   study.sh combine      out/summary.tsv, paths, inertial, fit, findings, plots
#                         from out/exp/ (after every exp)
# The parts before combine are independent: the Makefile runs them under
# make -j, each in its own scratch directory (out/tmp.PART/), each writing
# its outputs under a temporary name and renaming it when complete.
# EXPS="paper_iso paper_k0": only these experiments.
set -e
LC_ALL=C
export LC_ALL
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
B=${B:-build}
case $B in /*) PATH=$B:$PATH ;; *) PATH=$top/$B:$PATH ;; esac
O=$here/out
# the mean sphere diameter (radii uniform in 0.30-0.35 mm) and density, for I
D50=0.00065 RHO=2600

# awk prologue: columns by header name, per file.  col("name") is the value
# of that column on the current line; a missing column is an error.
HDR='FNR == 1 { for (i = 1; i <= NF; i++) H[FILENAME, $i] = i; next }
function col(n) { if (!((FILENAME, n) in H)) { printf "study: %s: no column %s\n", FILENAME, n > "/dev/stderr"; exit 1 } return $(H[FILENAME, n]) }
function has(n) { return (FILENAME, n) in H }'

# the experiments: data/NAME_walls.tsv (header: stage step [time] xlo ... sx
# sy sz) or, for the older per-stage sets, data/NAME_walls_at_stages.txt
list() {
	for w in "$here"/data/*_walls.tsv "$here"/data/*_walls_at_stages.txt; do
		[ -f "$w" ] || continue
		b=$(basename "$w"); b=${b%_walls.tsv}; echo "${b%_walls_at_stages.txt}"
	done | sort -u
}

# exp NAME: every checkpoint of one experiment
exp() {
	ex=$1 T=$O/tmp.$1
	rm -rf "$T"; mkdir -p "$T" "$O/exp" "$O/walls"
	if [ -f "$here/data/${ex}_walls.tsv" ]; then
		cp "$here/data/${ex}_walls.tsv" "$T/walls.tsv"
	elif [ -f "$here/data/${ex}_walls_at_stages.txt" ]; then
		awk 'BEGIN { OFS = "\t"; print "stage", "step", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi", "sx", "sy", "sz" }
			{ print $1, $3, $5, $7, $9, $11, $13, $15, $19, $21, $23 }' "$here/data/${ex}_walls_at_stages.txt" > "$T/walls.tsv"
	else
		echo "study: no wall table for $ex in $here/data" >&2; exit 1
	fi
	: > "$T/summary.tsv"; : > "$T/paths.tsv"; : > "$T/bounds.tsv"; : > "$T/orient.tsv"
	first=1
	# one row per checkpoint: stage step box time (box as "xlo,xhi,...")
	awk -F'\t' "$HDR"'{ printf "%s %s %s,%s,%s,%s,%s,%s %s %s %s %s\n", col("stage"), col("step"),
		col("xlo"), col("xhi"), col("ylo"), col("yhi"), col("zlo"), col("zhi"),
		has("time") ? col("time") : "nan", col("sx"), col("sy"), col("sz") }' "$T/walls.tsv" > "$T/rows.txt"
	while read -r stage step box time sx sy sz; do
		# one dump per stage, or one multi-timestep dump: the frame of that step
		if [ -f "$here/data/${ex}_$stage.dump.gz" ]; then
			gh-read "$here/data/${ex}_$stage.dump.gz" > "$T/frame.gh"
		elif [ -f "$here/data/$ex.dump.gz" ]; then
			gh-read --from "$step" --to "$step" "$here/data/$ex.dump.gz" > "$T/frame.gh"
		else
			continue
		fi
		gh-neighbors < "$T/frame.gh" | gh-resist > "$T/net.gh"
		gh-solve -a --box "$box" < "$T/net.gh" > "$T/k.tsv"
		gh-directed -a --box "$box" < "$T/net.gh" > "$T/R.tsv"
		gh-directed -a --mode all --box "$box" < "$T/net.gh" > "$T/Ra.tsv"
		gh-stats --sample --coord --fabric --bounds --orient --box "$box" -o "$T/st" < "$T/net.gh"
		if [ $first = 1 ]; then
			L0=$(awk -F'\t' "$HDR"'FNR == 2 { print col("lx"), col("ly"), col("lz") }' "$T/st.sample.tsv"); first=0
		fi
		awk -F'\t' -v e="$ex" -v st="$stage" -v L0="$L0" -v sx="$sx" -v sy="$sy" -v sz="$sz" -v time="$time" "$HDR"'
			FILENAME ~ /k.tsv$/ { k[col("axis")] = col("k_eff"); kb[col("axis")] = col("k_bulk") }
			FILENAME ~ /R.tsv$/ { R[col("axis")] = col("R") }
			FILENAME ~ /Ra.tsv$/ { Ra[col("axis")] = col("R") }
			FILENAME ~ /sample.tsv$/ && FNR == 2 { ts = col("timestep"); n = col("porosity"); lx = col("lx"); ly = col("ly"); lz = col("lz"); np = col("n_particles") }
			FILENAME ~ /coord.tsv$/ && FNR == 2 { zm = col("z_mech") }
			FILENAME ~ /fabric.tsv$/ && FNR == 2 { an = col("anisotropy") }
			# R normalised by the box, R A / L: a resistivity, comparable across sizes
			END { split(L0, l0, " ")
			printf "%s\t%s\t%s\t%.6f\t%.6f\t%.6f\t%.6f\t%.6g\t%.6g\t%.6g\t%.6g\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.4f\t%.4f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%s\t%d\t%.6f\t%.6f\t%.6f\n",
			e, st, ts, n, (l0[1]-lx)/l0[1], (l0[2]-ly)/l0[2], (l0[3]-lz)/l0[3], sx, sy, sz,
			(sx+sy+sz)/3, k["x"], k["y"], k["z"], R["x"], R["y"], R["z"], Ra["x"], Ra["y"], Ra["z"], zm, an,
			R["x"]*ly*lz/lx, R["y"]*lx*lz/ly, R["z"]*lx*ly/lz, Ra["x"]*ly*lz/lx, Ra["y"]*lx*lz/ly, Ra["z"]*lx*ly/lz, time, np, kb["x"], kb["y"], kb["z"] }' \
			"$T/k.tsv" "$T/R.tsv" "$T/Ra.tsv" "$T/st.sample.tsv" "$T/st.coord.tsv" "$T/st.fabric.tsv" >> "$T/summary.tsv"
		# the directed paths: R = (mean hops x mean resistor resistance) / paths
		awk -F'\t' -v e="$ex" -v st="$stage" "$HDR"'{ h = col("mean_hops"); np = col("n_resistors")
			printf "%s\t%s\t%s\t%.6g\t%d\t%.4f\t%.6g\n", e, st, col("axis"), col("R"), np, h, (h > 0) ? col("R") * np / h : 0 }' "$T/R.tsv" >> "$T/paths.tsv"
		# gh-stats' rows with its header (plots.gp reads them by name)
		for f in bounds orient; do
			[ -s "$T/$f.tsv" ] || { printf 'experiment\tstage\t'; head -1 "$T/st.$f.tsv"; } > "$T/$f.tsv"
			awk -F'\t' -v e="$ex" -v st="$stage" 'FNR > 1 { print e "\t" st "\t" $0 }' "$T/st.$f.tsv" >> "$T/$f.tsv"
		done
	done < "$T/rows.txt"
	for f in summary paths bounds orient; do mv "$T/$f.tsv" "$O/exp/$ex.$f.tsv"; done
	mv "$T/walls.tsv" "$O/walls/${ex}_walls.tsv"
	rm -rf "$T"
}

# the wall effect: on the periodic cell, the periodic tensor (no plates,
# no walls) against plates on the same cell cut open at its faces
periodic() {
	T=$O/tmp.periodic; rm -rf "$T"; mkdir -p "$T"
	if [ -f "$here/data/quick_periodic.dump.gz" ]; then
		gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors | gh-resist | gh-solve --tensor > "$T/per_K.tsv"
		gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors --periodic none | gh-resist | gh-solve -a > "$T/per_k.tsv"
		awk -F'\t' "$HDR"'
			FILENAME ~ /per_K/ && FNR == 2 { K["x"] = col("k_xx"); K["y"] = col("k_yy"); K["z"] = col("k_zz") }
			FILENAME ~ /per_k/ { k[col("axis")] = col("k_eff") }
			END { print "axis\tK_periodic\tk_plates_cut_cell\tplates_over_periodic"
			for (a = 0; a < 3; a++) { ax = substr("xyz", a + 1, 1); printf "%s\t%.6f\t%.6f\t%.4f\n", ax, K[ax], k[ax], k[ax] / K[ax] } }' \
			"$T/per_K.tsv" "$T/per_k.tsv" > "$T/wall_effect.tsv"
		mv "$T/wall_effect.tsv" "$O/wall_effect.tsv"
	fi
	rm -rf "$T"
}
# the temperature field of one sample, for a 3D picture
temps() {
	mkdir -p "$O"
	gh-read "$here/data/iso_N6000_s3_iso1500kPa.dump.gz" | gh-neighbors | gh-resist |
		gh-solve -z --temps -o /dev/null | gh-cat -t particles > "$O/temps.tsv.tmp"
	mv "$O/temps.tsv.tmp" "$O/temps.tsv"
}
# ParaView files of the K0 path, one per stage, as an animation
vtk() {
	mkdir -p "$O"
	for d in "$here"/data/k0_N1000_*.dump.gz; do gh-read "$d"; done | gh-neighbors | gh-resist |
		gh-solve -z --temps -o /dev/null | gh-vtk -o "$O/k0_path" > /dev/null
}

# combine: the tables over all experiments (in the order of EXPS), the
# inertial numbers, the fits, the findings and the plots
combine() {
	mkdir -p "$O"
	for e in $EXPS; do
		[ -f "$O/exp/$e.summary.tsv" ] || { echo "study: $O/exp/$e.summary.tsv missing (run: sh study.sh exp $e)" >&2; exit 1; }
	done
	S=$O/summary.tsv
	{ printf 'experiment\tstage\ttimestep\tporosity\te_xx\te_yy\te_zz\tsx\tsy\tsz\tp_mean\tk_x\tk_y\tk_z\tR_x\tR_y\tR_z\tR_all_x\tR_all_y\tR_all_z\tz_mech\tanisotropy\tRn_x\tRn_y\tRn_z\tRn_all_x\tRn_all_y\tRn_all_z\ttime\tn_particles\tkb_x\tkb_y\tkb_z\n'
	  for e in $EXPS; do cat "$O/exp/$e.summary.tsv"; done; } > "$S"
	{ printf 'experiment\tstage\taxis\tR\tn_paths\tmean_hops\tr_per_resistor\n'
	  for e in $EXPS; do cat "$O/exp/$e.paths.tsv"; done; } > "$O/paths.tsv"
	for f in bounds orient; do
		{ head -1 "$O/exp/$(echo $EXPS | cut -d' ' -f1).$f.tsv"
		  for e in $EXPS; do tail -n +2 "$O/exp/$e.$f.tsv"; done; } > "$O/$f.tsv"
	done

	# the inertial number of every loading interval, from the wall tables with a
	# time column: I = strain rate x d x sqrt(rho / p), the strain rate the
	# largest |d ln l| / dt of the three box lengths, p the smaller mean wall
	# stress of the interval's two ends; the paper's limit 2.5e-3
	{
		printf 'experiment\tfrom\tto\tdt\tstrain_rate\tp_min\tI\tquasi_static\n'
		for e in $EXPS; do
			awk -F'\t' -v e="$e" -v d=$D50 -v rho=$RHO "$HDR"'
				!has("time") { exit }
				{ t = col("time"); lx = col("xhi") - col("xlo"); ly = col("yhi") - col("ylo"); lz = col("zhi") - col("zlo")
				  p = (col("sx") + col("sy") + col("sz")) / 3
				  if (NR > 2 && t > pt) { r = 0
				    q = log(lx / plx) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
				    q = log(ly / ply) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
				    q = log(lz / plz) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
				    pm = (p < pp) ? p : pp; I = r * d * sqrt(rho / pm)
				    printf "%s\t%s\t%s\t%.6g\t%.6g\t%.6g\t%.4g\t%s\n", e, ps, col("stage"), t - pt, r, pm, I, (I < 2.5e-3) ? "yes" : "no" }
				  ps = col("stage"); pt = t; plx = lx; ply = ly; plz = lz; pp = p }' "$O/walls/${e}_walls.tsv"
		done
	} > "$O/inertial.tsv"

	# R against 1/k: the Pearson r and slope, per experiment, over the
	# paper-scale set (all paper_* frames, and only the paper's six
	# experiments, without the quasi-static check's extra seeds and slow
	# test), over the 1000-sphere set (quick_*) and over all; for R (paired
	# and all modes) and R A / L (R normalised by the box, so that axes and
	# samples of unequal size compare), against 1/k_eff and against 1/k_bulk
	# (the interior slope, where the frame has one); three points (x y z) per frame
	awk -F'\t' "$HDR"'
		function add(g, q, x, y) { K = g SUBSEP q; n[K]++; sx[K] += x; sy[K] += y; sxx[K] += x*x; syy[K] += y*y; sxy[K] += x*y; G[g] = 1 }
		{ e = col("experiment"); set = (e ~ /^paper_/) ? "all paper_*" : (e ~ /^quick_/) ? "all quick_*" : ""
		  six = (e ~ /^paper_/ && e !~ /^paper_triax_dense./)
		  split("x y z", ax, " ")
		  for (a = 1; a <= 3; a++) { x[1] = 1 / col("k_" ax[a]); kb = col("kb_" ax[a]) + 0; x[2] = (kb > 0) ? 1 / kb : ""
		    split(col("R_" ax[a]) " " col("Rn_" ax[a]) " " col("R_all_" ax[a]) " " col("Rn_all_" ax[a]), v, " ")
		    for (w = 1; w <= 2; w++) { if (x[w] == "") continue
		      for (m = 1; m <= 4; m++) { q = (w - 1) * 4 + m; add(e, q, x[w], v[m]); add("all", q, x[w], v[m])
		        if (set != "") add(set, q, x[w], v[m]); if (six) add("paper_* six experiments", q, x[w], v[m]) } } } }
		END { split("R paired|R A/L paired|R all modes|R A/L all modes", qn, "|")
		print "fit\tquantity\tpoints\tpearson_r\tslope"
		for (g in G) for (q = 1; q <= 8; q++) { K = g SUBSEP q; N = n[K]; if (N == 0) continue
		  vx = N*sxx[K] - sx[K]*sx[K]; vy = N*syy[K] - sy[K]*sy[K]; c = N*sxy[K] - sx[K]*sy[K]
		  printf "%s\t%s against %s\t%d\t%.4f\t%.4g\n", g, qn[(q - 1) % 4 + 1], (q <= 4) ? "1/k" : "1/k_bulk", N, (vx > 0 && vy > 0) ? c / sqrt(vx*vy) : 0, (vx > 0) ? c / vx : 0 } }' "$S" |
		{ IFS= read -r h; echo "$h"; sort; } > "$O/fit.tsv"
	# the paper's claims beside the paper-scale results
	sh "$here/findings.sh" "$O"
	# the figures: gnuplot, or one line saying how to get it (make deps)
	sh "$here/../tests/deps.sh" gnuplot-nox || exit 1
	{
		# the Pearson r of the one-curve figure's panels
		F=$(awk -F'\t' 'function g(f, q) { return (f SUBSEP q in r) ? r[f, q] : "nan" }
			{ r[$1, $2] = $4 } END { printf "RPE=\"%s\"; RPB=\"%s\"; RQE=\"%s\"; RQB=\"%s\"",
			g("paper_* six experiments", "R A/L paired against 1/k"), g("paper_* six experiments", "R A/L paired against 1/k_bulk"),
			g("all quick_*", "R A/L paired against 1/k"), g("all quick_*", "R A/L paired against 1/k_bulk") }' "$O/fit.tsv")
		gnuplot -e "O='$O'; P='$(echo $EXPS)'; $F" "$here/plots.gp"
	}
	column -t -s "$(printf '\t')" "$S" | cut -c1-200
	cat "$O/fit.tsv"
	awk -F'\t' 'NR > 1 && $8 == "no"' "$O/inertial.tsv" | head -20
	[ -f "$O/wall_effect.tsv" ] && cat "$O/wall_effect.tsv"
	return 0
}

[ -n "$EXPS" ] || EXPS=$(list)
case $1 in
list) list ;;
exp) [ -n "$2" ] || { echo "usage: study.sh exp NAME" >&2; exit 2; }; exp "$2" ;;
periodic|temps|vtk|combine) $1 ;;
"") for e in $EXPS; do exp "$e"; done; periodic; temps; vtk; combine ;;
*) echo "usage: study.sh [list | exp NAME | periodic | temps | vtk | combine]" >&2; exit 2 ;;
esac
