# gnuplot -e "O='examples/out'; P='EXPERIMENTS'" examples/plots.gp: the paper's
# figures; P lists the experiments present in summary.tsv (the others are skipped)
set terminal pngcairo size 900,650 noenhanced
set datafile separator "\t"
# every table has a header line: the tools' columns are read by name
set datafile columnheaders
set key outside right
set grid
S = O."/summary.tsv"
Bd = O."/bounds.tsv"
if (!exists("P")) P = ""
P = " ".P." "
here(e) = strstrt(P, " ".e." ") > 0

set output O."/fig8_keff_porosity_bounds.png"
set title "k_eff (network, mean of x y z) against porosity, with the theoretical models"
set xlabel "porosity"
set ylabel "k (W/(m K))"
set logscale y
plot Bd using (column("porosity")):(column("series")) with linespoints title "series", \
     Bd using (column("porosity")):(column("parallel")) with linespoints title "parallel", \
     Bd using (column("porosity")):(column("geometric")) with linespoints title "geometric", \
     Bd using (column("porosity")):(column("hs_upper")) with linespoints title "HS upper", \
     Bd using (column("porosity")):(column("hs_lower")) with linespoints title "HS lower", \
     Bd using (column("porosity")):(column("self_consistent")) with linespoints title "self-consistent", \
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
SP = ""
do for [e in "paper_iso paper_k0 quick_iso quick_k0 iso_N6000 k0_N1000"] { if (here(e)) { SP = SP." ".e } }
if (SP eq "") { set xrange [0:1500]; set yrange [0:1]; plot 1/0 notitle; set autoscale } else {
plot for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):12 with linespoints pt 7 title e." k_x", \
     for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):13 with linespoints pt 5 title e." k_y", \
     for [e in SP] S using (strcol(1) eq e ? $10/1000 : 1/0):14 with linespoints pt 9 title e." k_z"
}

do for [set in "paper quick"] {
set output O."/fig14_k_strain".(set eq "paper" ? "" : "_quick").".png"
set multiplot layout 2,2 title "triaxial tests (".set."_*): k_x, k_y, k_z against the strain of the moving walls (%)"
set key inside top left font ",8"
set xlabel "strain (%)"
do for [t in "triax_dense triax_loose latext latcomp"] {
	e = set."_".t
	set title e
	col = (t eq "latext" || t eq "latcomp") ? 5 : 7
	sg = (t eq "latext") ? -100 : 100
	if (!here(e)) { set xrange [0:30]; set yrange [0:1]; set label 1 "not run yet" at 10,0.5; plot 1/0 notitle; unset label 1; set autoscale } else {
	set xrange [0:30]
	plot S using (strcol(1) eq e ? sg*column(col) : 1/0):12 with linespoints pt 7 title "k_x", \
	     S using (strcol(1) eq e ? sg*column(col) : 1/0):13 with linespoints pt 5 title "k_y", \
	     S using (strcol(1) eq e ? sg*column(col) : 1/0):14 with linespoints pt 9 title "k_z"
	set autoscale }
}
unset multiplot
}
set key outside right font ""

set output O."/fig13_anisotropy.png"
set title "k_z / k_x against (R A/L)_z / (R A/L)_x (paired; R normalised by the box)"
set xlabel "(R A/L)_z / (R A/L)_x"
set ylabel "k_z / k_x"
set xrange [0.5:2]
set yrange [0.5:2]
AN = ""
do for [e in "paper_iso paper_k0 paper_triax_dense paper_triax_loose paper_latext paper_latcomp quick_iso quick_k0 quick_triax_dense quick_triax_loose quick_latext quick_latcomp iso_N6000 k0_N1000"] { if (here(e)) { AN = AN." ".e } }
plot for [e in AN] \
     S using (strcol(1) eq e ? $25/$23 : 1/0):($14/$12) with points pt (strstrt(e, "paper_") == 1 ? 7 : strstrt(e, "quick_") == 1 ? 6 : 4) ps 1.2 title e, \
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
pick(e, s, ax) = strcol(1) eq e && strcol(2) eq s && strcol("kind") eq "contact" && strcol("axis") eq ax
RO = "iso_N6000:s1_compacted iso_N6000:s3_iso1500kPa k0_N1000:s2_iso100kPa k0_N1000:sB_K0_end"
if (here("paper_iso") && here("paper_k0")) { RO = "paper_iso:s1 paper_iso:s9 paper_k0:s1 paper_k0:s9" }
do for [st in RO] {
	e = st[1:strstrt(st, ":")-1]; s = st[strstrt(st, ":")+1:]
	set title e." ".s
	plot for [q in "0 180"] Or using (pick(e, s, "x") ? q + (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 1 title (q eq "0" ? "from x" : ""), \
	     for [q in "0 180"] Or using (pick(e, s, "x") ? q - (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 1 notitle, \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q + (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 2 title (q eq "90" ? "from z" : ""), \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q - (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 2 notitle, \
	     1 with lines dt 2 lc rgb "gray" title "isotropic"
}
unset multiplot
unset polar
set size nosquare
set autoscale
set key outside right

set output O."/rose_triaxial.png"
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
pick(e, s, ax) = strcol(1) eq e && strcol(2) eq s && strcol("kind") eq "contact" && strcol("axis") eq ax
RO = "quick_triax_dense:e30 quick_triax_loose:e30 quick_latext:e30 quick_latcomp:e30"
if (here("paper_triax_dense")) { RO = "paper_triax_dense:s0 paper_triax_dense:e30 paper_triax_loose:e30 paper_latext:e30" }
do for [st in RO] {
	e = st[1:strstrt(st, ":")-1]; s = st[strstrt(st, ":")+1:]
	set title e." ".s
	plot for [q in "0 180"] Or using (pick(e, s, "x") ? q + (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 1 title (q eq "0" ? "from x" : ""), \
	     for [q in "0 180"] Or using (pick(e, s, "x") ? q - (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 1 notitle, \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q + (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 2 title (q eq "90" ? "from z" : ""), \
	     for [q in "90 270"] Or using (pick(e, s, "z") ? q - (column("theta_lo")+column("theta_hi"))/2 : 1/0):(dens(column("fraction"), column("theta_lo"), column("theta_hi"))) with lines lw 2 lc 2 notitle, \
	     1 with lines dt 2 lc rgb "gray" title "isotropic"
}
unset multiplot
unset polar
set size nosquare
set autoscale
set key outside right

set output O."/fig_R_k_one_curve.png"
set terminal pngcairo size 1400,1100 noenhanced
if (!exists("RPE")) { RPE = "nan"; RPB = "nan"; RQE = "nan"; RQB = "nan" }
set multiplot layout 2,2 title "does R fall on one curve with 1/k across paths and directions? (paired R, normalised by the box: R A / L; colour: experiment, symbol: axis x o, y square, z triangle)"
set key inside top left font ",8"
set xlabel "R A / L (m K / W)"
# top: 1/k_eff (plates at the walls); bottom: 1/k_bulk (the interior slope)
do for [kk in "k_eff k_bulk"] {
do for [set in "paper quick"] {
	r = (kk eq "k_eff") ? (set eq "paper" ? RPE : RQE) : (set eq "paper" ? RPB : RQB)
	set title set."_* (".(set eq "paper" ? "5968 / 9549 spheres, quasi-static" : "1000 spheres, walls at 0.2 m/s")."): 1/".kk.", Pearson r ".r
	set ylabel "1 / ".kk." (m K / W)"
	c0 = (kk eq "k_eff") ? 12 : 31
	L = ""
	do for [t in "iso k0 triax_dense triax_loose latext latcomp"] { if (here(set."_".t)) { L = L." ".set."_".t } }
	if (L eq "") { set xrange [0:0.3]; set yrange [0:3]; set label 1 "not run yet" at 0.1,1.5; plot 1/0 notitle; unset label 1; set autoscale } else {
	plot for [i = 1:words(L)] S using (strcol(1) eq word(L, i) ? $23 : 1/0):(1/column(c0)) with points pt 7 lc i title word(L, i), \
	     for [i = 1:words(L)] S using (strcol(1) eq word(L, i) ? $24 : 1/0):(1/column(c0 + 1)) with points pt 5 lc i notitle, \
	     for [i = 1:words(L)] S using (strcol(1) eq word(L, i) ? $25 : 1/0):(1/column(c0 + 2)) with points pt 9 lc i notitle }
}
}
unset multiplot
set terminal pngcairo size 900,650 noenhanced
set key outside right font ""

# the quasi-static check: the seeds of the dense sample at the standard rate
# against the ten times slower tests
QS = ""; QL = ""
do for [i = 1:words(P)] { w = word(P, i)
	if (strstrt(w, "paper_triax_dense") == 1) { if (strstrt(w, "_slow") > 0) { QL = QL." ".w } else { QS = QS." ".w } } }
set output O."/fig_quasistatic.png"
set terminal pngcairo size 1400,500 noenhanced
set multiplot layout 1,3 title "quasi-static check, dense axial compression: seeds at 20 /s (thin lines) against the ten times slower tests from the samples of triax_dense and triax_dense2 (thick)"
set key inside top right font ",8"
set xlabel "axial strain (%)"
set xrange [0:30]
do for [q in "12:k_x 14:k_z 25:R_z"] {
	c = int(q[1:strstrt(q, ":")-1]); nm = q[strstrt(q, ":")+1:]
	set title nm.(nm eq "R_z" ? " (R A/L paired, m K/W)" : " (W/(m K))")
	set ylabel nm
	if (nm eq "R_z") { set key inside bottom right font ",8" } else { set key inside top right font ",8" }
	if (QS eq "") { set yrange [0:1]; set label 1 "not run yet" at 10,0.5; plot 1/0 notitle; unset label 1; set yrange [*:*] } else {
	plot for [i = 1:words(QS)] S using (strcol(1) eq word(QS, i) ? 100*$7 : 1/0):(column(c)) with linespoints lw 1 pt 7 ps 0.6 lc i title word(QS, i)[7:], \
	     for [i = 1:words(QL)] S using (strcol(1) eq word(QL, i) ? 100*$7 : 1/0):(column(c)) with linespoints lw 3 pt 5 ps 1 lc rgb (i == 1 ? "black" : "red") title word(QL, i)[7:] }
}
unset multiplot
set autoscale
set terminal pngcairo size 900,650 noenhanced
set key outside right font ""

set output O."/temperature_field.png"
set title "temperature field, heat flowing along z (iso 1500 kPa, 6000 spheres)"
set xlabel "x (mm)"
set ylabel "y (mm)"
set zlabel "z (mm)"
set view 65, 30
set palette rgbformulae 22,13,-31
set cblabel "T (K)"
T = O."/temps.tsv"
splot T using (column("x")*1000):(column("y")*1000):(column("z")*1000):(column("T_z")) with points pt 7 ps 0.4 palette notitle
