# rate_check: the quasi-static criterion. Top left: the axial-loading curves q(eps_a) for every alpha4 (open
# circle = the relaxed end point); then E, nu and alpha, phi and psi, h against alpha4 (log x); bottom right: the
# normalised changes against 2*alpha4 with the 5 % line, and the cost (steps) per alpha4.
# usage: gnuplot -e "outdir='DIR'" examples/figures/rate_check.gp   (reads DIR/rate_*.csv)
if (!exists("outdir")) outdir = "out/rate_check"
set terminal pngcairo size 1650,1000 font "sans,11"
set output outdir."/rate_check.png"
set datafile separator ","
set datafile missing "nan"
runs = outdir."/rate_check.csv"
changes = outdir."/rate_changes.csv"
curves = outdir."/rate_curves.csv"
alphas = system("awk -F, 'NR>1{print $1}' '".runs."'")
n = words(alphas)

set multiplot layout 2,3 title "rate check: halving the loading time alpha4 = t_0/t_s (same sample, same state)"
set key top left box opaque
set grid

set title "axial loading at constant sigma_3 (o = relaxed end)"
set xlabel "axial strain eps_a = -d eps_{11}  (10^{-3})"
set ylabel "q (kPa)"
plot for [i=1:n] curves skip 1 u (abs($1 - real(word(alphas, i))) < 1e-9 * real(word(alphas, i)) && $7 == 0 ? $5 * 1e3 : 1/0):($3 / 1e3) \
       w lp pt 7 ps 0.5 lw 1.5 lc i t "alpha4 = ".word(alphas, i), \
     for [i=1:n] curves skip 1 u (abs($1 - real(word(alphas, i))) < 1e-9 * real(word(alphas, i)) && $7 == 1 ? $5 * 1e3 : 1/0):($3 / 1e3) \
       w p pt 6 ps 2 lw 2 lc i notitle

set logscale x 2
set xlabel "alpha4"
# E and h on a +-5 % band around their mean: the scale of the criterion.
stats runs skip 1 u ($2 / 1e6) nooutput
set title "Young modulus E (Fourier), axis = mean +- 5 %"
set yrange [0.95 * STATS_mean:1.05 * STATS_mean]
set ylabel "E (MPa)"
unset key
plot runs skip 1 u 1:($2 / 1e6) w lp pt 7 lw 2 lc rgb "#1f77b4"

set autoscale y
set title "Poisson ratio nu and anisotropy alpha"
set ylabel "nu, alpha"
set key top right box opaque
plot runs skip 1 u 1:3 w lp pt 7 lw 2 lc rgb "#1f77b4" t "nu", \
     runs skip 1 u 1:4 w lp pt 5 lw 2 lc rgb "#d62728" t "alpha"

set title "yield direction phi and flow direction psi (fit)"
set ylabel "angle (deg)"
plot runs skip 1 u 1:8:11 w yerrorlines pt 7 lw 2 lc rgb "#1f77b4" t "phi", \
     runs skip 1 u 1:9:12 w yerrorlines pt 5 lw 2 lc rgb "#d62728" t "psi"

stats runs skip 1 u ($10 / 1e6) nooutput
set title "plastic modulus h (fit), axis = mean +- 5 %"
set yrange [0.95 * STATS_mean:1.05 * STATS_mean]
set ylabel "h (MPa)"
unset key
plot runs skip 1 u 1:($10 / 1e6):($13 / 1e6) w yerrorlines pt 7 lw 2 lc rgb "#9467bd"

set title "change against 2 alpha4 (normalised) and cost, vs alpha4"
unset xlabel
set logscale y
set format y "10^{%L}"
set ylabel "normalised change"
set y2label "steps per alpha4 (10^5, preparation + probes)"
set y2tics
set y2range [0:*]
set ytics nomirror
set key below box font ",9" maxcols 3
set yrange [1e-7:1]
unit(d) = 2 * sin(d * pi / 360)
clip(x) = x > 1e-7 ? x : 1e-7
plot changes skip 1 u 1:(clip($3)) w lp pt 7 lw 2.5 lc rgb "black" t "curve (eps_a at same q)", \
     changes skip 1 u 1:(clip($6)) w lp pt 5 lw 1.5 t "E (rel)", \
     changes skip 1 u 1:(clip($7)) w lp pt 9 lw 1.5 t "nu (abs)", \
     changes skip 1 u 1:(clip($8)) w lp pt 11 lw 1.5 t "alpha (abs)", \
     changes skip 1 u 1:(clip(unit($9))) w lp pt 13 lw 1.5 t "phi (unit vector)", \
     changes skip 1 u 1:(clip(unit($10))) w lp pt 3 lw 1.5 t "psi (unit vector)", \
     changes skip 1 u 1:(clip($11)) w lp pt 2 lw 1.5 t "h (rel)", \
     0.05 w l dt 2 lw 2 lc rgb "red" t "5 %", \
     runs skip 1 u 1:($19 / 1e5) axes x1y2 w lp pt 4 dt 3 lw 1.5 lc rgb "gray40" t "cost: steps (right)"
unset multiplot
