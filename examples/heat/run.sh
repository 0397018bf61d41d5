#!/bin/sh
# How the bundled 6000-sphere sample heats up from below (gh-transient).
#   sh examples/heat/run.sh [BUILD]      (from anywhere; BUILD default build/)
# Writes examples/heat/out/:
#   rows.tsv        gh-transient's summary rows (mean temperatures, heat, q_held)
#   slabs.tsv       time and the capacity-weighted mean T of 5 slabs along z
#   heat_*.vtp/.pvd the ParaView series (gh-vtk), 61 frames over 600 s
#   diffusivity.tsv D fitted from two heating runs against k_eff/((1-n) rho cp)
# and examples/heat/heating.png (gnuplot -c examples/heat/heating.gp).
# Glass: rho = 2500 kg/m^3, cp = 800 J/(kg K), solid.k = 3 W/(m K), air.
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
B=${1:-$top/build}
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B:$PATH
export LC_ALL=C
O=$here/out
mkdir -p "$O"
# the sample by its path in the tree, so that the rows' source column is
# the same on every machine
cd "$top"
S=tests/data/iso_N6000_s3_iso1500kPa.dump.gz
MAT="--set solid.rho=2500 --set solid.cp=800"
RHOCP=2000000

# the network once, and the sample's box and porosity
gh-read "$S" | gh-neighbors | gh-resist $MAT > "$O/net.gh"
gh-read "$S" | gh-neighbors | gh-stats --sample > "$O/sample.tsv"
col() { awk -F'\t' -v c="$2" 'NR == 1 {for (k = 1; k <= NF; k++) if ($k == c) n = k}
    NR == 2 {print $n}' "$1"; }
zlo=$(col "$O/sample.tsv" zlo)
zhi=$(col "$O/sample.tsv" zhi)
poro=$(col "$O/sample.tsv" porosity)

# 1. heated from below: the spheres whose lower surface lies within 0.15 mm
#    of the bottom held at 393 K, the rest from 293 K, the top insulated
hold=$(awk -v z="$zlo" 'BEGIN {printf "z<%.6f:393", z + 0.00015}')
gh-transient --hold "$hold" --t0 293 --times 0:600:61 -o "$O/rows.tsv" -v \
    < "$O/net.gh" > "$O/heat.gh"
gh-vtk -o "$O/heat" < "$O/heat.gh"
# slab means: output frame q is time q of rows.tsv
gh-cat -t particles "$O/heat.gh" | awk -F'\t' -v zlo="$zlo" -v zhi="$zhi" '
    FNR == NR { if (FNR == 1) for (k = 1; k <= NF; k++) h[$k] = k; else t[FNR - 2] = $h["time"]; next }
    FNR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    { f = $c["frame"]; s = int(5 * ($c["z"] - zlo) / (zhi - zlo)); if (s > 4) s = 4
      w = $c["r"] ^ 3; W[f, s] += w; WT[f, s] += w * $c["T"]; if (f > nf) nf = f }
    END { print "time\tslab1\tslab2\tslab3\tslab4\tslab5"
          for (f = 0; f <= nf; f++) { printf "%.17g", t[f]
              for (s = 0; s < 5; s++) printf "\t%.17g", WT[f, s] / W[f, s]
              printf "\n" } }' "$O/rows.tsv" - > "$O/slabs.tsv"

# 2. the effective diffusivity.  (a) gh-solve's plates along z: inlet at
#    T_in, outlet at T_out, the rest from T_out; the mean temperature of the
#    free spheres approaches its steady value as sum over odd n of
#    4/(n pi)^2 exp(-n^2 lambda_1 t), lambda_1 = pi^2 D / L^2 (L the box).
#    (b) the heating from below (one face held, the other insulated):
#    lambda_1 = pi^2 D / (4 H^2), H from the held spheres' surface to the top.
#    The fit: a line through log(theta_inf - theta) where it lies between 25 %
#    and 0.5 % of its value at t = 0 (theta_inf: the last, steady, time).
gh-solve -z -o "$O/solve.tsv" < "$O/net.gh"
keff=$(col "$O/solve.tsv" k_eff)
L=$(col "$O/solve.tsv" length)
gh-transient -z --tol 1e-4 --times 0:300:121,3000 -o "$O/plates.tsv" < "$O/net.gh" > /dev/null
gh-transient --hold "$hold" --t0 293 --tol 1e-3 --times 0:1200:121,20000 -o "$O/below.tsv" \
    < "$O/net.gh" > /dev/null
fit() {   # rows.tsv
    awk -F'\t' '
    NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    { n++; t[n] = $c["time"]; m[n] = $c["mean_T_free"] }
    END { inf = m[n]; u0 = inf - m[1]
          for (q = 1; q < n; q++) { u = inf - m[q]
              if (u < 0.25 * u0 && u > 0.005 * u0) {
                  y = log(u); np++; st += t[q]; sy += y; stt += t[q] * t[q]; sty += t[q] * y } }
          printf "%.6g\t%d\n", -(np * sty - st * sy) / (np * stt - st * st), np }' "$1"
}
set -- $(fit "$O/plates.tsv")
lam_a=$1 n_a=$2
set -- $(fit "$O/below.tsv")
lam_b=$1 n_b=$2
H=$(awk -v a="$zlo" -v b="$zhi" 'BEGIN {printf "%.6g", b - a - 0.00015}')
awk -v k="$keff" -v n="$poro" -v rc="$RHOCP" -v L="$L" -v H="$H" -v la="$lam_a" \
    -v lb="$lam_b" -v na="$n_a" -v nb="$n_b" 'BEGIN {
    pi = atan2(0, -1); D = k / ((1 - n) * rc)
    print "run\tk_eff\tporosity\tlength\tlambda1_fit\tpoints\tD_fit\tD_pred\tD_fit_over_pred"
    Da = la * L * L / (pi * pi); Db = lb * 4 * H * H / (pi * pi)
    printf "plates_z\t%.6g\t%.6g\t%.6g\t%.6g\t%d\t%.6g\t%.6g\t%.4f\n", k, n, L, la, na, Da, D, Da / D
    printf "from_below\t%.6g\t%.6g\t%.6g\t%.6g\t%d\t%.6g\t%.6g\t%.4f\n", k, n, H, lb, nb, Db, D, Db / D
}' > "$O/diffusivity.tsv"
rm -f "$O/net.gh" "$O/heat.gh"
cat "$O/diffusivity.tsv"
sh "$top/tests/deps.sh" gnuplot-nox || exit 1   # or one line: how to get it
(cd "$here" && gnuplot -c heating.gp)
echo "examples/heat: results in $O, figure $here/heating.png"
