# Fig. 6: elastic envelopes de^e(theta) at p = 160 kPa for every q/p of the grid (points) with the ellipse of
# Eq. hooke2 from the Fourier E, nu, alpha (lines); R(theta); E, nu and alpha against q/p with the isotropy limit.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig06_elastic_envelopes.gp   (reads DIR/elastic_env_p160.csv,
# DIR/elastic_ellipse_p160.csv, DIR/elastic_constants_p160.csv, DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig06_elastic_envelopes"
set terminal pngcairo size 1500,1150 font "sans,11"
set output outdir."/fig06_elastic_envelopes.png"
set datafile separator ","
env = outdir."/elastic_env_p160.csv"
ell = outdir."/elastic_ellipse_p160.csv"
cst = outdir."/elastic_constants_p160.csv"
json = outdir."/summary.json"
jnum(k) = real(system(sprintf("v=$(grep -o '\"%s\":[^,}]*' '%s' | head -1 | sed 's/.*://; s/null/NaN/'); echo ${v:-NaN}", k, json)))
qlim = jnum("isotropy_limit_interpolated_qp")
set palette defined (0 "#1f3a93", 0.35 "#2ca02c", 0.7 "#f39c12", 1 "#c0392b")
set cblabel "q/p"
set cbrange [0:*]

set multiplot layout 2,2 title sprintf("Fig. 6: elastic envelopes at p = 160 kPa, q/p = 0 (inner) ... max (outer); isotropy limit (a < 0.01 and |alpha| < 0.02) at q/p = %.2f (paper: 0.4)", qlim)
set title "elastic envelopes de^e(theta) (points) and the Hooke ellipses (Eq. hooke2, lines)"
set size ratio -1
set xlabel "de^e (10^{-6})"
set ylabel "dgamma^e (10^{-6})"
set key off
plot ell u ($3*1e6):($4*1e6):1 w l lw 1.5 lc palette, \
     env u ($3*1e6):($4*1e6):1 w p pt 7 ps 0.8 lc palette

set size noratio
set title "directional compliance R(theta) = (dp de^e + dq dgamma^e)/|dsigma|^2"
set xlabel "theta (deg)"
set ylabel "R (1/GPa)"
set xrange [0:360]
set xtics 45
plot ell u 2:($5*1e9):1 w l lw 1.5 lc palette, \
     env u 2:($5*1e9):1 w p pt 7 ps 0.8 lc palette
unset xrange
set xtics autofreq

set title "E (Fourier sums; least-squares error bars) and nu against q/p"
set xlabel "q/p"
set ylabel "E (MPa)"
set y2label "nu"
set ytics nomirror
set y2tics
set key top right box opaque
stats cst u 1 nooutput
qmax = STATS_max
set xrange [-0.05:qmax + 0.08]
unset colorbox
plot cst u 1:($4/1e6):($5/1e6) w yerrorlines pt 7 lc rgb "#1f77b4" t "E", \
     cst u 1:6:7 axes x1y2 w yerrorlines pt 5 lc rgb "#d62728" t "nu", \
     cst u 1:($20 == 0 ? $4/1e6 : NaN) w p pt 6 ps 2.5 lc rgb "black" t "probe capped"
unset y2label
unset y2tics
set ytics mirror

set title "anisotropy alpha against q/p: isotropic band |alpha| < 0.02 and the isotropy limit"
set ylabel "alpha"
set key top left box opaque
if (qlim == qlim) set arrow 1 from qlim, graph 0 to qlim, graph 1 nohead dt 2 lw 2 lc rgb "black"
set arrow 2 from 0.4, graph 0 to 0.4, graph 1 nohead dt 3 lc rgb "#888888"
set label 2 "paper 0.4" at 0.41, graph 0.93 tc rgb "#666666"
plot 0.02 w l dt 2 lc rgb "#2ca02c" t "|alpha| = 0.02", -0.02 w l dt 2 lc rgb "#2ca02c" notitle, \
     cst u 1:8:9 w yerrorlines pt 7 lc rgb "#8e44ad" t "alpha (Fourier, LS errors)", \
     cst u 1:14 w p pt 4 lc rgb "#e67e22" t "alpha (least squares)", \
     cst u 1:($19 == 0 ? 0 : NaN) w p pt 2 ps 2.5 lw 2 lc rgb "#aa0000" t "not relaxed: not probed"
unset multiplot
