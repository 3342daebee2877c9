# alpha4_ladder: the constants of several rate_check runs (one per q/p) against the loading time alpha4 (log x),
# and the worst normalised change against 2*alpha4 with the 5 % line (docs/examples/rate_check.md).
# usage: gnuplot -e "root='DIR'; runs='qp0 qp0.3 qp0.5'" examples/figures/alpha4_ladder.gp
#   reads DIR/<run>/rate_check.csv and DIR/<run>/rate_changes.csv, writes DIR/alpha4_ladder.png
if (!exists("root")) root = "out/ladder"
if (!exists("runs")) runs = "qp0 qp0.3 qp0.5"
set terminal pngcairo size 1800,900 font "sans,11"
set output root."/alpha4_ladder.png"
set datafile separator ","
set datafile missing "nan"
n = words(runs)
f(i) = root."/".word(runs, i)."/rate_check.csv"
g(i) = root."/".word(runs, i)."/rate_changes.csv"

set multiplot layout 2,4 title "the loading time at 20x20: constants against alpha4 = t_0/t_s (each curve one state, same sample)"
set logscale x 2
set grid
set xlabel "alpha4"
set key top right box opaque font ",9"

set title "Young modulus E (MPa)"
plot for [i=1:n] f(i) skip 1 u 1:($2 / 1e6) w lp pt 7 lw 2 lc i t word(runs, i)
set title "Poisson ratio nu"
plot for [i=1:n] f(i) skip 1 u 1:3 w lp pt 7 lw 2 lc i t word(runs, i)
set title "anisotropy alpha"
plot for [i=1:n] f(i) skip 1 u 1:4 w lp pt 7 lw 2 lc i t word(runs, i)
set title "relaxed axial strain at the end of the preparation (10^{-3})"
plot for [i=1:n] f(i) skip 1 u 1:($15 * 1e3) w lp pt 7 lw 2 lc i t word(runs, i)
set title "yield direction phi (deg)"
plot for [i=1:n] f(i) skip 1 u 1:8:11 w yerrorlines pt 7 lw 2 lc i t word(runs, i)
set title "flow direction psi (deg)"
plot for [i=1:n] f(i) skip 1 u 1:9:12 w yerrorlines pt 7 lw 2 lc i t word(runs, i)
set title "plastic modulus h (MPa)"
set logscale y
plot for [i=1:n] f(i) skip 1 u 1:($10 / 1e6):($13 / 1e6) w yerrorlines pt 7 lw 2 lc i t word(runs, i)
unset logscale y
set title "worst normalised change against 2 alpha4 (line: 5 %)"
set logscale y
set format y "10^{%L}"
set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 2 lw 2 lc rgb "black" front
plot for [i=1:n] g(i) skip 1 u 1:12 w lp pt 7 lw 2 lc i t word(runs, i)
unset multiplot
