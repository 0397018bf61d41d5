# gnuplot -e "O='examples/out'" examples/plots.gp: the paper's figures
set terminal pngcairo size 900,650 noenhanced
set datafile separator "\t"
set key outside right
set grid
S = O."/summary.tsv"
Bd = O."/bounds.tsv"

set output O."/fig8_keff_porosity_bounds.png"
set title "k_eff (network, mean of x y z) against porosity, with the theoretical models"
set xlabel "porosity"
set ylabel "k (W/(m K))"
set logscale y
plot Bd using 5:8 with linespoints title "series", \
     Bd using 5:9 with linespoints title "parallel", \
     Bd using 5:10 with linespoints title "geometric", \
     Bd using 5:11 with linespoints title "HS upper", \
     Bd using 5:12 with linespoints title "HS lower", \
     Bd using 5:13 with linespoints title "self-consistent", \
     S using 4:(($12+$13+$14)/3) with points pt 7 ps 1.5 title "network (TNM)"
unset logscale y

set output O."/fig9_keff_porosity_R.png"
set multiplot layout 1,2 title "all experiments: k_eff against porosity and against R"
set title "k against porosity"
set xlabel "porosity"
set ylabel "k (W/(m K))"
plot S using 4:12 with points pt 7 title "k_x", S using 4:13 with points pt 5 title "k_y", S using 4:14 with points pt 9 title "k_z"
set title "1/k against R A / L (paired)"
set xlabel "R A / L (m K / W)"
set ylabel "1 / k (m K / W)"
plot S using 23:(1/$12) with points pt 7 title "x", S using 24:(1/$13) with points pt 5 title "y", S using 25:(1/$14) with points pt 9 title "z"
unset multiplot

set output O."/fig10_k_stress.png"
set title "k_x, k_y, k_z against the vertical wall stress (stress paths)"
set xlabel "sigma_z (kPa)"
set ylabel "k (W/(m K))"
SP = "iso_N6000 k0_N1000 paper_iso paper_k0"
plot for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):12 with linespoints pt 7 title e." k_x", \
     for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):13 with linespoints pt 5 title e." k_y", \
     for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):14 with linespoints pt 9 title e." k_z"

set output O."/fig14_k_strain.png"
set multiplot layout 2,2 title "triaxial tests: k_x, k_y, k_z against the strain of the moving walls (%)"
set key inside top left font ",8"
set xlabel "strain (%)"
do for [e in "paper_triax_dense paper_triax_loose paper_latext paper_latcomp"] {
	set title e
	col = (e eq "paper_latext" || e eq "paper_latcomp") ? 5 : 7
	plot S using (strcol(1) eq e ? 100*column(col) : 1/0):12 with linespoints pt 7 title "k_x", \
	     S using (strcol(1) eq e ? 100*column(col) : 1/0):13 with linespoints pt 5 title "k_y", \
	     S using (strcol(1) eq e ? 100*column(col) : 1/0):14 with linespoints pt 9 title "k_z"
}
unset multiplot
set key outside right font ""

set output O."/fig13_anisotropy.png"
set title "k_z / k_x against (R A/L)_z / (R A/L)_x (paired; R normalised by the box)"
set xlabel "(R A/L)_z / (R A/L)_x"
set ylabel "k_z / k_x"
set xrange [0.5:2]
set yrange [0.5:2]
plot for [e in "iso_N6000 k0_N1000 paper_iso paper_k0 paper_triax_dense paper_triax_loose paper_latext paper_latcomp"] \
     S using (strcol(1) eq e ? $25/$23 : 1/0):($14/$12) with points pt 7 ps 1.2 title e, \
     1/x with lines dt 2 lc rgb "gray" title "k_z/k_x = R_x/R_z"
set autoscale

set output O."/rose_contacts.png"
set multiplot layout 2,2 title "contact normals: density per solid angle (1 = isotropic); x axis horizontal, z vertical"
set polar
set angles degrees
set size square
unset xlabel
unset ylabel
set key bottom right font ",8"
set xrange [-1.6:1.6]
set yrange [-1.6:1.6]
set rrange [0:1.6]
Or = O."/orient.tsv"
dens(f, lo, hi) = f / (cos(lo) - cos(hi))
pick(e, s, ax) = strcol(1) eq e && strcol(2) eq s && strcol(8) eq "contact" && strcol(5) eq ax
do for [st in "iso_N6000:s1_compacted iso_N6000:s3_iso1500kPa k0_N1000:s2_iso100kPa k0_N1000:sB_K0_end"] {
	e = st[1:strstrt(st, ":")-1]; s = st[strstrt(st, ":")+1:]
	set title e." ".s
	plot for [q in "0 180"] Or using (pick(e, s, "x") ? q + ($6+$7)/2 : 1/0):(dens($10, $6, $7)) with lines lw 2 lc 1 title (q eq "0" ? "from x" : ""), \
	     for [q in "0 180"] Or using (pick(e, s, "x") ? q - ($6+$7)/2 : 1/0):(dens($10, $6, $7)) with lines lw 2 lc 1 notitle, \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q + ($6+$7)/2 : 1/0):(dens($10, $6, $7)) with lines lw 2 lc 2 title (q eq "90" ? "from z" : ""), \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q - ($6+$7)/2 : 1/0):(dens($10, $6, $7)) with lines lw 2 lc 2 notitle, \
	     1 with lines dt 2 lc rgb "gray" title "isotropic"
}
unset multiplot
unset polar
set size nosquare
set autoscale
set key outside right

set output O."/temperature_field.png"
set title "temperature field, heat flowing along z (iso 1500 kPa, 6000 spheres)"
set xlabel "x (mm)"
set ylabel "y (mm)"
set zlabel "z (mm)"
set view 65, 30
set palette rgbformulae 22,13,-31
set cblabel "T (K)"
T = O."/temps.tsv"
splot T using ($4*1000):($5*1000):($6*1000):14 with points pt 7 ps 0.4 palette notitle
