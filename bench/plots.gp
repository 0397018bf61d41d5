# gnuplot -e "R='bench/results'" bench/plots.gp
set terminal pngcairo size 900,600 noenhanced
set datafile separator "\t"
set key outside right
set grid

set output R."/stages.png"
set title "granheat: wall time per stage"
set logscale xy
set xlabel "particles"
set ylabel "wall time (s)"
stages = "read pipe neighbors resist solve_cholmod_z solve_cg_z directed_all directed_paired stats pipeline"
plot for [s in stages] R."/stages.tsv" using 1:(strcol(2) eq s ? $3 : 1/0) with linespoints title s

set output R."/memory.png"
set title "granheat: peak memory per stage"
set ylabel "peak RSS (MiB)"
plot for [s in stages] R."/stages.tsv" using 1:(strcol(2) eq s ? $6/1024 : 1/0) with linespoints title s

set output R."/accuracy.png"
set title "what accuracy costs: k_z error against time (per sample size and knob)"
set xlabel "seconds"
set ylabel "relative error in k_z"
set logscale xy
set yrange [1e-16:1]
plot for [n in "6000 96000 1080000"] for [k in "solver cutoff effects"] \
    R."/accuracy.tsv" using 4:(strcol(1) eq n && strcol(2) eq k ? ($6 > 1e-16 ? $6 : 1e-16) : 1/0) \
    with points pointsize 1.5 title k." N=".n, \
    for [n in "6000 96000"] R."/accuracy.tsv" using 4:(strcol(1) eq n && strcol(2) eq "solver" ? ($6 > 1e-16 ? $6 : 1e-16) : 1/0):3 \
    with labels offset 0,0.8 font ",7" notitle
