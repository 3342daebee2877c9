# size_study: each constant against the sample's side N (N×N polygons), one panel per constant: every run at
# equilibrium as a small point, runs not at equilibrium as crosses (not in the mean), and the mean ± SD over the
# equilibrium runs of each size as a bar.
# usage: gnuplot -e "outdir='DIR'" examples/figures/size_study.gp   (reads DIR/size_study.csv, size_study_sizes.csv)
if (!exists("outdir")) outdir = "out/size_study"
set terminal pngcairo size 1800,800 font "sans,11"
set output outdir."/size_study.png"
set datafile separator ","
set datafile missing "nan"
runs = outdir."/size_study.csv"
sizes = outdir."/size_study_sizes.csv"
# value k (0-based, as in `values` of size_study.cpp): run column 5 + k; size mean 5 + 3k, SD 6 + 3k. eqs: the run
# column saying whether the value's state is at equilibrium (3: q = 0, 4: q/p = 0.3, 0: both).
ks = "3 4 5 6 9 10 11 7 13 14"
eqs = "3 3 3 3 4 4 4 3 0 0"
scales = "1 1000000 1 1 1 1 1000000 1000000000 1000000000 1"
titles = "'N0 (q = 0)' 'E0 (MPa, q = 0)' 'nu0 (q = 0)' 'alpha0 (q = 0)' 'phi (deg, q/p = 0.3)' 'psi (deg, q/p = 0.3)' 'h (MPa, q/p = 0.3)' 'h at q = 0 (GPa)' 'h0, two states (GPa)' 'n0, two states'"
set multiplot layout 2,5 title "size study: the constants against the sample's side (points: runs; bars: mean ± SD over the runs at equilibrium; x: not at equilibrium)"
set logscale x 2
set grid
set xlabel "side N (N×N polygons)"
set key off
set offsets graph 0.1, graph 0.1, graph 0.05, graph 0.05
# The x range is fixed from the sizes, so that a panel whose values are all undefined stays an empty panel.
stats sizes skip 1 u 1 nooutput
set xrange [STATS_min / 1.4 : STATS_max * 1.4]
do for [i=1:words(ks)] {
  k = word(ks, i) + 0
  ec = word(eqs, i) + 0
  sc = word(scales, i) + 0.0
  set title word(titles, i)
  # A size with one state at equilibrium has no SD: its mean is drawn with a bar of 0. The two-state law of a run with
  # a failed state is meaningless (orders of magnitude off), so those panels draw no crosses.
  plot runs skip 1 u 1:((ec == 0 ? $3 * $4 : column(ec)) == 1 ? column(5 + k) / sc : 1/0) w p pt 7 ps 0.6 lc rgb "#7f7f7f", \
       runs skip 1 u 1:(ec != 0 && column(ec) == 0 ? column(5 + k) / sc : 1/0) w p pt 2 ps 1 lc rgb "#d62728", \
       sizes skip 1 u 1:(column(5 + 3 * k) / sc):(valid(6 + 3 * k) ? column(6 + 3 * k) / sc : 0) w yerrorlines pt 5 ps 1.2 lw 2 lc rgb "#1f77b4"
}
unset multiplot
