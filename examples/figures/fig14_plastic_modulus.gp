# Fig. 14: plastic modulus h (MPa, docs/model.md erratum 18) against the sliding fraction n_s over the probed states of every
# pressure, with our exponential fits h = h0 exp(-n_s/n0) (log-linear solid, nonlinear dashed) and the paper's
# (h0 = 80 GPa, n0 = 0.066, dotted). Left: linear h axis, right: logarithmic.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig14_plastic_modulus.gp   (reads DIR/h_vs_ns.csv,
# DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig14_plastic_modulus"
set terminal pngcairo size 1500,650 font "sans,11"
set output outdir."/fig14_plastic_modulus.png"
set datafile separator ","
csv = outdir."/h_vs_ns.csv"
json = outdir."/summary.json"
jnum(k) = system("grep -o '\"".k."\": *[-0-9.e+a-z]*' ".json." | head -1 | sed 's/.*: *//'")
isnum(s) = s ne "" && s ne "null"
h0 = isnum(jnum("h0_Pa")) ? real(jnum("h0_Pa"))/1e6 : NaN
n0 = isnum(jnum("n0")) ? real(jnum("n0")) : NaN
h0n = isnum(jnum("nonlinear_h0_Pa")) ? real(jnum("nonlinear_h0_Pa"))/1e6 : NaN
n0n = isnum(jnum("nonlinear_n0")) ? real(jnum("nonlinear_n0")) : NaN
p_main = real(jnum("p_Pa"))
label = (h0 == h0) ? sprintf("ours (log-linear): h0 = %.3g GPa, n0 = %.3f", h0/1e3, n0) : "ours: no fit (too few states, see summary.json)"
ours(x) = h0*exp(-x/n0)
oursn(x) = h0n*exp(-x/n0n)
paper(x) = 8.0e4*exp(-x/0.066)
# point style per pressure: half the main pressure, main, twice the main
sel(pmul) = (abs($1 - pmul*p_main) < 1 && $12 == 1 ? $4/1e6 : NaN)

stats csv u 3:($4/1e6) nooutput
hmax = STATS_max_y
nsmax = STATS_max_x

set multiplot layout 1,2 title sprintf("Fig. 14: plastic modulus vs sliding fraction; %s; paper: h0 = 80.0 GPa, n0 = 0.066", label)
do for [lg = 0:1] {
  if (lg) { set logscale y; set title "logarithmic h axis"; set yrange [*:*] } else { unset logscale y; set title "h vs n_s (truncated-cosine h over the full circle of probes, error bars: standard error)"; set yrange [0:1.35*hmax] }
  set xlabel "n_s = N_s/N"
  set ylabel "h (MPa)"
  set xrange [0:1.1*nsmax]
  set grid
  set key top right box opaque
  plot ours(x) w l lw 2 lc rgb "black" t "our fit, log-linear", \
       oursn(x) w l dt 2 lw 2 lc rgb "#555555" t "our fit, nonlinear", \
       paper(x) w l dt 3 lw 2 lc rgb "#d62728" t "paper (h0 = 80 GPa, n0 = 0.066)", \
       csv u 3:(sel(1)):($5/1e6) w yerrorbars pt 7 ps 1.2 lc rgb "#1f77b4" t sprintf("p = %.0f kPa", p_main/1e3), \
       csv u 3:(sel(0.5)):($5/1e6) w yerrorbars pt 9 ps 1.2 lc rgb "#2ca02c" t sprintf("p = %.0f kPa", p_main/2e3), \
       csv u 3:(sel(2)):($5/1e6) w yerrorbars pt 5 ps 1.1 lc rgb "#9467bd" t sprintf("p = %.0f kPa", 2*p_main/1e3), \
       csv u 3:($12 == 1 ? $7/1e6 : NaN) w p pt 6 ps 0.7 lc rgb "#aaaaaa" t "interpolated argmax h", \
       csv u 3:($12 == 1 ? $14/1e6 : NaN) w p pt 1 ps 1.2 lc rgb "#444444" t "loading-branch h (dq >= 0, alternative)", \
       csv u 3:($11 == 0 ? $4/1e6 : NaN) w p pt 2 ps 1.5 lc rgb "black" t "reference not relaxed (dropped)"
}
unset multiplot
