# gnuplot -c heating.gp (in examples/heat, after run.sh): heating.png
set terminal pngcairo size 900,560 font ",11"
set output "heating.png"
set datafile separator "\t"
set key autotitle columnhead right bottom
set title "6000 glass spheres (1500 kPa sample) heated from below at 393 K"
set xlabel "time (s)"
set ylabel "capacity-weighted mean temperature (K)"
set grid
plot for [k=2:6] "out/slabs.tsv" using 1:k with linespoints pt 7 ps 0.5 lw 2 \
    title sprintf("slab %d (z from %d/5 to %d/5)", k - 1, k - 2, k - 1)
