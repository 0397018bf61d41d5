# gnuplot -c bench/transient/tool_plot.gp  (from the repo root): what accuracy
# costs in time, gh-transient itself (results/tool.tsv, tool_bench.py): the
# largest error against the exact solution over the output times and free
# particles, against the run time as a ratio to one gh-solve on the same
# frame (top) and against the number of steps (bottom), per scheme and step,
# and the adaptive BDF2 (the default step ringed).  On these small frames the
# time is mostly the pipeline's start (gh-solve itself takes 0.1 s): the
# steps are the cost that grows with the frame.
set terminal pngcairo size 1400,850 font ",10"
set output "bench/transient/results/tool.png"
set datafile separator "\t"
set logscale y
set format y "10^{%L}"
set xlabel "time / one gh-solve on the same frame"
set ylabel "max error (K), 100 K step"
set key top right
set grid
set multiplot layout 2,3

do for [p in "chain chain200 block"] {
  set title p
  plot for [s in "be cn bdf2"] "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(2) eq s && strcol(3)[1:3] eq "dt=" ? $6 : 1/0):4 \
         with linespoints title s." --dt tau/16..1024", \
       "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(3)[1:4] eq "tol=" ? $6 : 1/0):4 \
         with linespoints lw 2 title "bdf2 --tol 1, 0.1, 0.01, 0.001 K", \
       "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(3) eq "default" ? $6 : 1/0):4 \
         with points pt 6 ps 3 lw 2 title "default (--tol 0.1 K)"
}
set logscale x
set format x "10^{%L}"
set xlabel "steps"

do for [p in "chain chain200 block"] {
  set title p
  plot for [s in "be cn bdf2"] "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(2) eq s && strcol(3)[1:3] eq "dt=" ? $7 : 1/0):4 \
         with linespoints title s." --dt tau/16..1024", \
       "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(3)[1:4] eq "tol=" ? $7 : 1/0):4 \
         with linespoints lw 2 title "bdf2 --tol 1, 0.1, 0.01, 0.001 K", \
       "bench/transient/results/tool.tsv" \
         using (strcol(1) eq p && strcol(3) eq "default" ? $7 : 1/0):4 \
         with points pt 6 ps 3 lw 2 title "default (--tol 0.1 K)"
}
unset multiplot
