# Fig. 12: contact forces and orientation roses at q/p = 0.1, 0.35, 0.65 (columns). A state that did not relax is
# an empty panel "not reached"; where the preset's grid lacks a q/p, the nearest relaxed state is drawn in its place
# and named in the panel title. Top: f_t/<f_n> against f_n/<f_n> (red: sliding) with the Coulomb
# lines |f_t| = mu f_n. Bottom: rose of all branch vectors Omega(phi) (blue, outer) and of the sliding ones
# Omega^s(phi) (red, inner), 36 bins, with the fitted 3-term series; phi from x_1 (the sigma_1 axis, horizontal).
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig12_force_distributions.gp   (reads DIR/fig12_states.csv,
# DIR/forces_qp*.csv, DIR/roses_qp*.csv)
if (!exists("outdir")) outdir = "out/fig12_force_distributions"
set terminal pngcairo size 1650,1150 font "sans,11"
set output outdir."/fig12_force_distributions.png"
set datafile separator ","
states = outdir."/fig12_states.csv"
field(label, col) = system(sprintf("awk -F, '$1==\"%s\"{print $%d}' %s", label, col, states))
deg = pi/180
labels = "qp0.10 qp0.35 qp0.65"

set multiplot layout 2,3 title "Fig. 12: force distributions and orientation roses at p = const (x_1 = sigma_1 axis, horizontal)"
# An empty panel for a q/p that was not reached.
not_reached(target) = sprintf("q/p = %.2f: not reached (did not relax)", target)
do for [label in labels] {
  target = real(field(label, 2))
  qp = real(field(label, 3))
  relaxed = int(field(label, 4))
  mu = real(field(label, 5))
  ns = real(field(label, 13))
  drawn = int(field(label, 16))
  f = outdir."/forces_".label.".csv"
  if (!drawn) {
    set title not_reached(target)
    set xrange [0:1]
    set yrange [-1:1]
    unset key
    plot NaN notitle
  } else {
  set size noratio
  set xrange [*:*]
  set yrange [*:*]
  stats f skip 1 u 3:4 nooutput
  X = STATS_max_x * 1.05
  Y = (STATS_max_y > -STATS_min_y ? STATS_max_y : -STATS_min_y) * 1.15
  Y = (Y > mu*X ? Y : mu*X*1.05)
  set xrange [0:X]
  set yrange [-Y:Y]
  set title sprintf("q/p = %.2f%s%s: n_s = %.3f", target, abs(qp - target) > 1e-9 ? sprintf(" (not in the grid: state %.2f drawn)", qp) : "", relaxed ? "" : " NOT relaxed", ns)
  set xlabel "f_n / <f_n>"
  set ylabel "f_t / <f_n>"
  set key top left box opaque
  plot f skip 1 u ($5 == 0 ? $3 : 1/0):4 w p pt 7 ps 0.5 lc rgb "#555555" t "non-sliding", \
       f skip 1 u ($5 == 1 ? $3 : 1/0):4 w p pt 7 ps 0.8 lc rgb "#d62728" t "sliding", \
       mu*x w l dt 2 lw 1.5 lc rgb "black" t sprintf("|f_t| = %.2f f_n", mu), \
       -mu*x w l dt 2 lw 1.5 lc rgb "black" notitle
  }
}
do for [label in labels] {
  target = real(field(label, 2))
  N0 = real(field(label, 6))
  a0 = real(field(label, 7))
  a1 = real(field(label, 8))
  a2 = real(field(label, 9))
  c0 = real(field(label, 10))
  c1 = real(field(label, 11))
  c2 = real(field(label, 12))
  m = real(field(label, 14))
  qp = real(field(label, 3))
  drawn = int(field(label, 16))
  rose = outdir."/roses_".label.".csv"
  if (!drawn) {
    set size ratio -1
    set title not_reached(target)
    set xrange [-1:1]
    set yrange [-1:1]
    unset key
    plot NaN notitle
  } else {
  petal(col) = sprintf("< awk -F, 'NR>1{r=$%d; lo=$1*%.15g; hi=$2*%.15g; print 0\",\"0; for(k=0;k<=8;k++){t=lo+(hi-lo)*k/8; print r*cos(t)\",\"r*sin(t)}; print 0\",\"0; print \"\"}' %s", col, deg, deg, rose)
  set xrange [*:*]
  set yrange [*:*]
  stats rose skip 1 u 4 nooutput
  R = STATS_max * 1.1
  set size ratio -1
  set xrange [-R:R]
  set yrange [-R:R]
  set title sprintf("q/p = %.2f%s: a1 = %.3f, c0 = %.3f, c1 = %.3f\nmean folded sliding orientation %.1f deg from x_1", target, abs(qp - target) > 1e-9 ? sprintf(" (state %.2f drawn)", qp) : "", a1, c0, c1, m)
  unset xlabel
  set ylabel "Omega(phi), Omega^s(phi) per polygon and radian"
  set key outside bottom center horizontal
  set parametric
  set trange [0:2*pi]
  set samples 361
  om(t) = N0/(2*pi)*(a0 + a1*cos(2*t) + a2*cos(4*t))
  oms(t) = N0/(2*pi)*(c0 + c1*cos(2*t) + c2*cos(4*t))
  plot petal(4) u 1:2 w filledcurves closed fc rgb "#1f77b4" fs transparent solid 0.3 border lc rgb "#1f77b4" t "Omega", \
       petal(5) u 1:2 w filledcurves closed fc rgb "#d62728" fs transparent solid 0.6 border lc rgb "#d62728" t "Omega^s (sliding)", \
       om(t)*cos(t), om(t)*sin(t) w l lw 2 lc rgb "black" t "fit a0..a2", \
       oms(t)*cos(t), oms(t)*sin(t) w l lw 2.5 dt 2 lc rgb "#5a0000" t "fit c0..c2"
  unset parametric
  }
}
unset multiplot
