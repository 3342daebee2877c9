# tradeoffs: work-precision plots. One panel per constant (N0, E0, nu0 at q = 0; phi, psi, h at q/p = 0.3): the
# deviation from each knob's most accurate setting (log) against the CPU seconds of the setting (log), one curve per
# knob; the dashed line is the spread over seeds (one SD), below which a numerical error does not matter. Settings
# equal to their reference (deviation 0) and failed settings are not drawn; float is drawn as a single point.
# usage: gnuplot -e "outdir='DIR'" examples/figures/tradeoffs.gp   (reads DIR/tradeoffs.csv, tradeoffs_spread.csv)
if (!exists("outdir")) outdir = "out/tradeoffs"
set terminal pngcairo size 1650,1000 font "sans,11"
set output outdir."/tradeoffs.png"
set datafile separator ","
set datafile missing "nan"
data = outdir."/tradeoffs.csv"
spread_file = outdir."/tradeoffs_spread.csv"

knobs = "dt integrator alpha4 relaxation directions size scalar roundoff"
names = "N0 E0 nu0 phi psi h"
titles = "'N0 (rel.)' 'E0 (rel.)' 'nu0 (abs.)' 'phi (unit vector)' 'psi (unit vector)' 'h (rel.)'"
# Columns: 14 cpu_s; 23..28 the deviations of N0, E0, nu0, phi, psi, h.
set multiplot layout 2,3 title "work-precision: deviation from each knob's most accurate setting against CPU seconds (one knob moved at a time from the baseline)"
set logscale xy
set grid
set format y "10^{%L}"
set xlabel "CPU seconds (two preparations and their probes)"
set ylabel "deviation"
set key bottom left box opaque font ",9"
do for [c=1:6] {
  set autoscale xy  # stats reads within the current ranges: a previous empty panel's must not clip it
  stats spread_file skip 1 u c nooutput
  sd = STATS_max
  set title word(titles, c)
  col = 22 + c
  # A panel where no setting deviates from its reference (N0 at 20x20: no knob adds or removes a contact) has no
  # point to autoscale on: it gets fixed ranges and says why it is empty.
  stats data skip 1 u (column(col) > 0 ? 1 : 0) nooutput
  empty = (STATS_sum == 0)
  if (empty) {
    stats data skip 1 u 14 nooutput
    set xrange [STATS_min / 1.5 : STATS_max * 1.5]
    set yrange [1e-12 : (sd > 0 ? 10 * sd : 1)]
    set label 2 "every setting equals its reference" at graph 0.5, graph 0.5 center front
  } else {
    # The seed-spread line must fall inside the panel even when every deviation is far below it.
    stats data skip 1 u (column(col) > 0 ? column(col) : 1/0) nooutput
    set yrange [* : 3 * (sd > STATS_max ? sd : STATS_max)]
  }
  set arrow 1 from graph 0, first sd to graph 1, first sd nohead dt 2 lw 2 lc rgb "black" front
  set label 1 "seed spread" at graph 0.98, first sd right offset 0, 0.6 front
  plot for [k=1:words(knobs)] data skip 1 u (strcol(1) eq word(knobs, k) && column(col) > 0 ? $14 : 1/0):(column(col) > 0 ? column(col) : 1/0) \
         w lp pt (k + 4) ps 1.3 lw 2 t word(knobs, k)
  unset arrow 1
  unset label 1
  unset label 2
}
unset multiplot
