# gnuplot -c bench/transient/plot.gp  (from the repo root): error against the
# number of steps per scheme on the LIGGGHTS block and the 50-particle chain
# (results/schemes.tsv), with the adaptive BDF2 (results/adaptive.tsv)
set terminal pngcairo size 1100,450 font ",10"
set output "bench/transient/results/schemes.png"
set datafile separator "\t"
set logscale xy
set format y "10^{%L}"
set xlabel "steps"
set ylabel "max error (K), 100 K step"
set key bottom left
set grid
set multiplot layout 1,2
do for [p in "block chain"] {
  set title p
  plot for [s in "be cn-plain cn bdf2"] "bench/transient/results/schemes.tsv" \
         using (strcol(1) eq p && strcol(2) eq s ? $5 : 1/0):7 with linespoints title s, \
       "bench/transient/results/adaptive.tsv" \
         using (strcol(1) eq p && strcol(2) eq "fixed-coef" ? $6 : 1/0):4 with linespoints lw 2 title "bdf2 adaptive"
}
unset multiplot
