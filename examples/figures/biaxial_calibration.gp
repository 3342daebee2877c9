# The calibration biaxial test (docs/model.md §2, errata 24): sigma3 constant, sigma1 raised in relaxed steps until no
# equilibrium. Left: q/p against the axial strain, with the paper's friction range sin 30° … sin 40°. Right: the
# volumetric strain (compaction positive) against the axial strain, with the initial slope 1 - nu measured and the
# paper's (nu = 0.07), and the slopes of the paper's dilatancy angles 20° and 30° from the last stable state.
# usage: gnuplot -e "outdir='DIR'" examples/figures/biaxial_calibration.gp   (reads DIR/biaxial.csv)
if (!exists("outdir")) outdir = "out/biaxial_calibration"
set terminal pngcairo size 1500,650 font "sans,11"
set output outdir."/biaxial_calibration.png"
set datafile separator ","
set datafile missing "nan"
f = outdir."/biaxial.csv"
# columns: 1 step, 4 q_over_p, 9 relaxed (1 within the cap, 2 in the extension, 0 failed), 12 eps_axial, 13 eps_vol

# The initial slope of eps_vol against eps_axial (first loading step, row 2 of the data).
stats f skip 1 every ::1::1 using 12 nooutput
a1 = STATS_max
stats f skip 1 every ::1::1 using 13 nooutput
slope = STATS_max / a1
nu = 1 - slope
# The last stable state (largest axial strain among the relaxed rows).
stats f skip 1 using ($9 > 0 ? $12 : 1/0) nooutput
ilast = STATS_index_max
stats f skip 1 every ::ilast::ilast using 12 nooutput
xa = 100 * STATS_max
stats f skip 1 every ::ilast::ilast using 13 nooutput
ya = 100 * STATS_max
stats f skip 1 using (100 * $13) nooutput
vmin = STATS_min
vmax = STATS_max
stats f skip 1 using ($9 > 0 ? $4 : 1/0) nooutput
qpmax = STATS_max
stats f skip 1 using (100 * $12) nooutput
xmax = 1.08 * STATS_max
# In (eps_axial, eps_vol) a dilatancy angle psi is the slope -2 sin(psi)/(1 - sin(psi)).
dslope(psi) = -2 * sin(psi * pi / 180) / (1 - sin(psi * pi / 180))

set multiplot layout 1,2 title sprintf("calibration biaxial test: sigma_3 constant, sigma_1 in relaxed steps " \
    . "(max stable q/p = %.3f, phi_f = %.1f°)", qpmax, asin(qpmax) * 180 / pi)
set grid
set xlabel "axial strain -eps_{11} (%)"
set ylabel "q/p = (sigma_1 - sigma_3)/(sigma_1 + sigma_3)"
set key bottom right box opaque
set xrange [0:xmax]
set yrange [0:*]
set style fill transparent solid 0.15 noborder
set title "stress ratio"
plot '+' using 1:(sin(30 * pi / 180)):(sin(40 * pi / 180)) with filledcurves lc rgb "#2ca02c" \
       title "paper: phi_f = 30–40°", \
     f skip 1 using (100 * $12):($9 > 0 ? $4 : 1/0) with linespoints pt 7 ps 0.8 lw 1.5 \
       lc rgb "#1f77b4" title "relaxed steps", \
     f skip 1 using (100 * $12):($9 == 2 ? $4 : 1/0) with points pt 6 ps 1.6 lw 1.5 lc rgb "#ff7f0e" \
       title "relaxed only in the extended relaxation", \
     f skip 1 using (100 * $12):($9 == 0 ? $4 : 1/0) with points pt 2 ps 2 lw 2 lc rgb "#d62728" \
       title "no equilibrium (failure)"

set title "volumetric strain"
set ylabel "volumetric strain -(eps_{11} + eps_{22}) (%, compaction > 0)"
set yrange [(vmin < 0 ? 1.3 * vmin : 0) - 0.1 * vmax : 1.6 * vmax]
set key top left box opaque
plot f skip 1 using (100 * $12):($9 > 0 ? 100 * $13 : 1/0) with linespoints pt 7 ps 0.8 lw 1.5 lc rgb "#1f77b4" \
       title "relaxed steps", \
     f skip 1 using (100 * $12):($9 == 0 ? 100 * $13 : 1/0) with points pt 2 ps 2 lw 2 lc rgb "#d62728" \
       title "no equilibrium (failure)", \
     slope * x with lines dt 2 lw 1.5 lc rgb "#1f77b4" title sprintf("initial slope 1 - nu, nu = %.3f", nu), \
     0.93 * x with lines dt 3 lw 1.5 lc rgb "#2ca02c" title "paper: nu = 0.07", \
     (x >= xa && x <= xa + 0.1 * xa ? ya + dslope(20) * (x - xa) : 1/0) with lines lw 2 lc rgb "#9467bd" \
       title "paper's psi_d = 20° from the last stable state", \
     (x >= xa && x <= xa + 0.1 * xa ? ya + dslope(30) * (x - xa) : 1/0) with lines lw 2 lc rgb "#8c564b" \
       title "paper's psi_d = 30°"
unset multiplot
