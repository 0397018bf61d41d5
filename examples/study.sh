#!/bin/sh
# The study over the bundled DEM samples (make -C examples): per frame the
# porosity, strains, wall stresses, k_x k_y k_z and R_x R_y R_z, with the
# walls as the sample box, the orientation histograms and the bounds; the
# inertial number of every loading interval from the wall tables; how R
# tracks 1/k; then the plots (plots.gp).  Output: examples/out/.
# Every tool output is read by its header names (columns may be added).
# EXPS="paper_iso paper_k0": only these experiments.
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
B=${B:-build}
PATH=$top/$B:$PATH
O=$here/out
mkdir -p "$O/walls"
S=$O/summary.tsv
# the mean sphere diameter (radii uniform in 0.30-0.35 mm) and density, for I
D50=0.00065 RHO=2600
printf 'experiment\tstage\ttimestep\tporosity\te_xx\te_yy\te_zz\tsx\tsy\tsz\tp_mean\tk_x\tk_y\tk_z\tR_x\tR_y\tR_z\tR_all_x\tR_all_y\tR_all_z\tz_mech\tanisotropy\tRn_x\tRn_y\tRn_z\tRn_all_x\tRn_all_y\tRn_all_z\ttime\tn_particles\tkb_x\tkb_y\tkb_z\n' > "$S"
: > "$O/bounds.tsv"
: > "$O/orient.tsv"
printf 'experiment\tstage\taxis\tR\tn_paths\tmean_hops\tr_per_resistor\n' > "$O/paths.tsv"

# awk prologue: columns by header name, per file.  col("name") is the value
# of that column on the current line; a missing column is an error.
HDR='FNR == 1 { for (i = 1; i <= NF; i++) H[FILENAME, $i] = i; next }
function col(n) { if (!((FILENAME, n) in H)) { printf "study: %s: no column %s\n", FILENAME, n > "/dev/stderr"; exit 1 } return $(H[FILENAME, n]) }
function has(n) { return (FILENAME, n) in H }'

# the wall tables: data/*_walls.tsv (header: stage step [time] xlo ... sx sy sz);
# the older per-stage sets (iso_N6000, k0_N1000) from their *_walls_at_stages.txt
for w in "$here"/data/*_walls_at_stages.txt; do
	e=$(basename "$w" _walls_at_stages.txt)
	[ -f "$here/data/${e}_walls.tsv" ] && continue
	awk 'BEGIN { OFS = "\t"; print "stage", "step", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi", "sx", "sy", "sz" }
		{ print $1, $3, $5, $7, $9, $11, $13, $15, $19, $21, $23 }' "$w" > "$O/walls/${e}_walls.tsv"
done
for w in "$here"/data/*_walls.tsv; do cp "$w" "$O/walls/"; done

for walls in "$O"/walls/*_walls.tsv; do
	exp=$(basename "$walls" _walls.tsv)
	[ -z "$EXPS" ] || case " $EXPS " in *" $exp "*) ;; *) continue ;; esac
	first=1
	# one row per checkpoint: stage step box time (box as "xlo,xhi,...")
	awk -F'\t' "$HDR"'{ printf "%s %s %s,%s,%s,%s,%s,%s %s %s %s %s\n", col("stage"), col("step"),
		col("xlo"), col("xhi"), col("ylo"), col("yhi"), col("zlo"), col("zhi"),
		has("time") ? col("time") : "nan", col("sx"), col("sy"), col("sz") }' "$walls" > "$O/rows.txt"
	while read -r stage step box time sx sy sz; do
		# one dump per stage, or one multi-timestep dump: the frame of that step
		if [ -f "$here/data/${exp}_$stage.dump.gz" ]; then
			gh-read "$here/data/${exp}_$stage.dump.gz" > "$O/frame.gh"
		elif [ -f "$here/data/$exp.dump.gz" ]; then
			gh-read --from "$step" --to "$step" "$here/data/$exp.dump.gz" > "$O/frame.gh"
		else
			continue
		fi
		gh-neighbors < "$O/frame.gh" | gh-resist > "$O/net.gh"
		gh-solve -a --box "$box" < "$O/net.gh" > "$O/k.tsv"
		gh-directed -a --box "$box" < "$O/net.gh" > "$O/R.tsv"
		gh-directed -a --mode all --box "$box" < "$O/net.gh" > "$O/Ra.tsv"
		gh-stats --sample --coord --fabric --bounds --orient --box "$box" -o "$O/st" < "$O/net.gh"
		if [ $first = 1 ]; then
			L0=$(awk -F'\t' "$HDR"'FNR == 2 { print col("lx"), col("ly"), col("lz") }' "$O/st.sample.tsv"); first=0
		fi
		awk -F'\t' -v e="$exp" -v st="$stage" -v L0="$L0" -v sx="$sx" -v sy="$sy" -v sz="$sz" -v time="$time" "$HDR"'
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
			"$O/k.tsv" "$O/R.tsv" "$O/Ra.tsv" "$O/st.sample.tsv" "$O/st.coord.tsv" "$O/st.fabric.tsv" >> "$S"
		# the directed paths: R = (mean hops x mean resistor resistance) / paths
		awk -F'\t' -v e="$exp" -v st="$stage" "$HDR"'{ h = col("mean_hops"); np = col("n_resistors")
			printf "%s\t%s\t%s\t%.6g\t%d\t%.4f\t%.6g\n", e, st, col("axis"), col("R"), np, h, (h > 0) ? col("R") * np / h : 0 }' "$O/R.tsv" >> "$O/paths.tsv"
		awk -F'\t' -v e="$exp" -v st="$stage" 'FNR > 1 { print e "\t" st "\t" $0 }' "$O/st.bounds.tsv" >> "$O/bounds.tsv"
		awk -F'\t' -v e="$exp" -v st="$stage" 'FNR > 1 { print e "\t" st "\t" $0 }' "$O/st.orient.tsv" >> "$O/orient.tsv"
	done < "$O/rows.txt"
done

# the inertial number of every loading interval, from the wall tables with a
# time column: I = strain rate x d x sqrt(rho / p), the strain rate the
# largest |d ln l| / dt of the three box lengths, p the smaller mean wall
# stress of the interval's two ends; the paper's limit 2.5e-3
{
	printf 'experiment\tfrom\tto\tdt\tstrain_rate\tp_min\tI\tquasi_static\n'
	for w in "$O"/walls/*_walls.tsv; do
		awk -F'\t' -v e="$(basename "$w" _walls.tsv)" -v d=$D50 -v rho=$RHO "$HDR"'
			!has("time") { exit }
			{ t = col("time"); lx = col("xhi") - col("xlo"); ly = col("yhi") - col("ylo"); lz = col("zhi") - col("zlo")
			  p = (col("sx") + col("sy") + col("sz")) / 3
			  if (NR > 2 && t > pt) { r = 0
			    q = log(lx / plx) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
			    q = log(ly / ply) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
			    q = log(lz / plz) / (t - pt); if (q < 0) q = -q; if (q > r) r = q
			    pm = (p < pp) ? p : pp; I = r * d * sqrt(rho / pm)
			    printf "%s\t%s\t%s\t%.6g\t%.6g\t%.6g\t%.4g\t%s\n", e, ps, col("stage"), t - pt, r, pm, I, (I < 2.5e-3) ? "yes" : "no" }
			  ps = col("stage"); pt = t; plx = lx; ply = ly; plz = lz; pp = p }' "$w"
	done
} > "$O/inertial.tsv"

# the wall effect: on the periodic cell, the periodic tensor (no plates,
# no walls) against plates on the same cell cut open at its faces
if [ -f "$here/data/quick_periodic.dump.gz" ]; then
	gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors | gh-resist | gh-solve --tensor > "$O/per_K.tsv"
	gh-read "$here/data/quick_periodic.dump.gz" | gh-neighbors --periodic none | gh-resist | gh-solve -a > "$O/per_k.tsv"
	awk -F'\t' "$HDR"'
		FILENAME ~ /per_K/ && FNR == 2 { K["x"] = col("k_xx"); K["y"] = col("k_yy"); K["z"] = col("k_zz") }
		FILENAME ~ /per_k/ { k[col("axis")] = col("k_eff") }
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
# R against 1/k_eff: the Pearson r and slope, per experiment, over the
# paper-scale set (paper_*), over the 1000-sphere set (quick_*) and over all;
# for R (paired and all modes) and R A / L (R normalised by the box, so that
# axes and samples of unequal size compare); three points (x y z) per frame
awk -F'\t' "$HDR"'
	function add(g, q, x, y) { K = g SUBSEP q; n[K]++; sx[K] += x; sy[K] += y; sxx[K] += x*x; syy[K] += y*y; sxy[K] += x*y; G[g] = 1 }
	{ e = col("experiment"); set = (e ~ /^paper_/) ? "all paper_*" : (e ~ /^quick_/) ? "all quick_*" : ""
	  split("x y z", ax, " ")
	  for (a = 1; a <= 3; a++) { x = 1 / col("k_" ax[a])
	    split(col("R_" ax[a]) " " col("Rn_" ax[a]) " " col("R_all_" ax[a]) " " col("Rn_all_" ax[a]), v, " ")
	    for (m = 1; m <= 4; m++) { add(e, m, x, v[m]); add("all", m, x, v[m]); if (set != "") add(set, m, x, v[m]) } } }
	END { split("R paired|R A/L paired|R all modes|R A/L all modes", qn, "|")
	print "fit\tquantity\tpoints\tpearson_r\tslope"
	for (g in G) for (m = 1; m <= 4; m++) { K = g SUBSEP m; N = n[K]
	  vx = N*sxx[K] - sx[K]*sx[K]; vy = N*syy[K] - sy[K]*sy[K]; c = N*sxy[K] - sx[K]*sy[K]
	  printf "%s\t%s against 1/k\t%d\t%.4f\t%.4g\n", g, qn[m], N, (vx > 0 && vy > 0) ? c / sqrt(vx*vy) : 0, (vx > 0) ? c / vx : 0 } }' "$S" |
	{ IFS= read -r h; echo "$h"; sort; } > "$O/fit.tsv"
# the paper's claims beside the paper-scale results
sh "$here/findings.sh" "$O"
rm -f "$O/net.gh" "$O/frame.gh" "$O/rows.txt" "$O"/st.*.tsv "$O"/k.tsv "$O"/R.tsv "$O"/Ra.tsv
if command -v gnuplot >/dev/null 2>&1 || apt-get install -y -qq gnuplot-nox >/dev/null 2>&1; then
	gnuplot -e "O='$O'; P='$(awk -F"\t" 'NR > 1 { print $1 }' "$S" | sort -u | tr "\n" " ")'" "$here/plots.gp"
fi
column -t -s "$(printf '\t')" "$S" | cut -c1-200
cat "$O/fit.tsv"
awk -F'\t' 'NR > 1 && $8 == "no"' "$O/inertial.tsv" | head -20
[ -f "$O/wall_effect.tsv" ] && cat "$O/wall_effect.tsv"
