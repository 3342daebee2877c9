# Fig. 3: load-unload probes at sigma1 = 200 kPa, sigma3 = 120 kPa: stress paths (top), strain paths with the
# total and plastic envelopes (bottom left), and the plastic envelope with the fitted flow direction (bottom right).
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig03_envelopes.gp   (reads DIR/envelopes_p160_q40.csv,
# DIR/paths_p160_q40.csv, DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig03_envelopes"
set terminal pngcairo size 1500,1100 font "sans,11"
set output outdir."/fig03_envelopes.png"
set datafile separator ","
env = outdir."/envelopes_p160_q40.csv"
paths = outdir."/paths_p160_q40.csv"
json = outdir."/summary.json"
phi = real(system("grep -o '\"phi_deg\": *[-0-9.e+]*' ".json." | sed 's/.*: *//'"))
psi = real(system("grep -o '\"psi_deg\": *[-0-9.e+]*' ".json." | sed 's/.*: *//'"))
deg = pi/180

set multiplot layout 2,2 title sprintf("Fig. 3: load-unload envelopes from (p, q) = (160, 40) kPa; fitted yield direction phi = %.1f deg, flow direction psi = %.1f deg (paper: 87.2, 76.7)", phi, psi)
set size ratio -1
set title "stress paths: reference -> sigma + dsigma(theta) -> reference"
set xlabel "dp (kPa)"
set ylabel "dq (kPa)"
set key off
plot env u (0):(0):($2/1e3):($3/1e3) w vectors nohead dt 3 lc rgb "#555555", \
     env u ($2/1e3):($3/1e3) w p pt 7 ps 0.8 lc rgb "black"

set title "strain paths (grey), total envelope de(theta) (dash-dot), plastic envelope de^p(theta) (solid)"
set xlabel "de (10^{-6})"
set ylabel "dgamma (10^{-6})"
set key bottom right box opaque
plot paths u ($6*1e6):($7*1e6) w l lc rgb "#bbbbbb" t "probe paths", \
     "< awk -F, 'NR==2{first=$0} NR>1{print} END{print first}' ".env u ($4*1e6):($5*1e6) w lp dt 4 pt 6 lc rgb "#1f77b4" t "total de", \
     "< awk -F, 'NR==2{first=$0} NR>1{print} END{print first}' ".env u ($6*1e6):($7*1e6) w lp pt 7 ps 0.7 lw 2 lc rgb "#d62728" t "plastic de^p"

set size noratio
set title "plastic envelope and the fitted flow direction psi"
set xlabel "de^p (10^{-6})"
set ylabel "dgamma^p (10^{-6})"
stats env u ($6*1e6):($7*1e6) nooutput
r = sqrt(STATS_max_x**2 + STATS_max_y**2)
set arrow 1 from 0,0 to r*cos(psi*deg), r*sin(psi*deg) lw 2 lc rgb "black" head filled
plot "< awk -F, 'NR==2{first=$0} NR>1{print} END{print first}' ".env u ($6*1e6):($7*1e6) w lp pt 7 lw 2 lc rgb "#d62728" t "de^p(theta)"
unset arrow 1

set title "|de^p| against theta, with the truncated cosine of the fit"
set xlabel "theta (deg)"
set ylabel "|de^p| (10^{-6})"
stats env u (sqrt($6**2+$7**2)*1e6) nooutput
amp = STATS_max
set xrange [0:360]
f(t) = (cos((t-phi)*deg) > 0 ? cos((t-phi)*deg) : 0)
plot env u 1:(sqrt($6**2+$7**2)*1e6) w p pt 7 lc rgb "#d62728" t "Bardet |de^p|", \
     env u 1:(sqrt(($4-$10)**2+($5-$11)**2)*1e6) w p pt 6 lc rgb "#2ca02c" t "Calvetti |de - de^{ns}|", \
     amp*f(x) w l lc rgb "black" t "fit shape <cos(theta - phi)>"
unset multiplot
