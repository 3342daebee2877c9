# Fig. 4: the branch-vector network (segments centroid -> contact point; grey interior, red sliding, light blue
# ends on polygons of the external contour) and the 36-bin orientation rose of the interior polygons with the fit
# (N0/2pi)(a0 + a1 cos 2phi + a2 cos 4phi), at q/p = 0 (top) and at the paper's q/p = 0.7 (bottom), or, when 0.7 did
# not relax, at the largest relaxed q/p, with the replacement said in the panel titles.
# x1 (the sigma1 axis, the load) is horizontal here; the paper draws it vertical.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig04_branch_network.gp   (reads DIR/fig04_states.csv,
# DIR/network_qp*.csv, DIR/rose_qp*.csv)
if (!exists("outdir")) outdir = "out/fig04_branch_network"
set terminal pngcairo size 1400,1300 font "sans,11"
set output outdir."/fig04_branch_network.png"
set datafile separator ","
states = outdir."/fig04_states.csv"
field(role, col) = system(sprintf("awk -F, '$1==\"%s\"{print $%d}' %s", role, col, states))
deg = pi/180

set multiplot layout 2,2 title "Fig. 4: branch-vector network and orientation rose Omega(phi) (x_1 = sigma_1 axis, horizontal)"
# " (in place of q/p = 0.70: not reached, did not relax)" when the drawn state replaces the paper's
instead(role) = (field(role, 10) eq "nan" || field(role, 10) eq "") ? "" : sprintf(" (for %.2f: not reached)", real(field(role, 10)))
do for [role in "zero high"] {
  label = field(role, 2)
  qp = real(field(role, 3))
  relaxed = int(field(role, 4))
  net = outdir."/network_".label.".csv"
  set size ratio -1
  set title sprintf("network at q/p = %.2f%s%s", qp, relaxed ? "" : " (NOT relaxed)", instead(role))
  set xlabel "x_1 / l"
  set ylabel "x_2 / l"
  set key outside bottom center horizontal
  unset xrange
  unset yrange
  plot net skip 1 u ($7 == 1 ? $3 : 1/0):4:($5-$3):($6-$4) w vectors nohead lw 1 lc rgb "#9ecae1" t "boundary polygon", \
       net skip 1 u ($7 == 0 ? $3 : 1/0):4:($5-$3):($6-$4) w vectors nohead lw 1.3 lc rgb "#333333" t "interior", \
       net skip 1 u ($7 == 2 ? $3 : 1/0):4:($5-$3):($6-$4) w vectors nohead lw 2.2 lc rgb "#d62728" t "sliding contact"
}
do for [role in "zero high"] {
  label = field(role, 2)
  qp = real(field(role, 3))
  a0 = real(field(role, 5))
  a1 = real(field(role, 6))
  a2 = real(field(role, 7))
  rose = outdir."/rose_".label.".csv"
  N0 = real(field(role, 9))
  rose = outdir."/rose_".label.".csv"
  # Each 10-degree bin becomes a closed petal (origin, arc at radius Omega, origin), one block per bin.
  petal(col) = sprintf("< awk -F, 'NR>1{r=$%d; lo=$1*%.15g; hi=$2*%.15g; print 0\",\"0; for(k=0;k<=8;k++){t=lo+(hi-lo)*k/8; print r*cos(t)\",\"r*sin(t)}; print 0\",\"0; print \"\"}' %s", col, deg, deg, rose)
  set xrange [*:*]
  set yrange [*:*]
  stats rose skip 1 u 4 nooutput
  R = STATS_max * 1.1
  set size ratio -1
  set xrange [-R:R]
  set yrange [-R:R]
  set title sprintf("rose at q/p = %.2f%s: a0 = %.3f, a1 = %.3f, a2 = %.3f", qp, instead(role), a0, a1, a2)
  unset xlabel
  set ylabel "Omega(phi) per polygon and radian; phi from x_1 (horizontal)"
  set key outside bottom center horizontal
  set parametric
  set trange [0:2*pi]
  set samples 361
  om(t) = N0/(2*pi)*(a0 + a1*cos(2*t) + a2*cos(4*t))
  plot petal(4) u 1:2 w filledcurves closed fc rgb "#1f77b4" fs transparent solid 0.35 border lc rgb "#1f77b4" t "all branch vectors (36 bins)", \
       petal(5) u 1:2 w filledcurves closed fc rgb "#d62728" fs transparent solid 0.6 border lc rgb "#d62728" t "sliding", \
       om(t)*cos(t), om(t)*sin(t) w l lw 2.5 lc rgb "black" t "fit a0, a1, a2"
  unset parametric
}
unset multiplot
