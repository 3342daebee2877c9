# Fig. 10: plastic profiles kappa1 (circles) and kappa2 (dots) against theta - phi, superposed over the probed
# states at the main pressure (colour = q/p), with the truncated cosine <cos(theta - phi)>; right: the RMS misfits
# per state against the thresholds of docs/model.md §3.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig10_kappa_profiles.gp   (reads DIR/kappa_profiles.csv,
# DIR/kappa_rms.csv, DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig10_kappa_profiles"
set terminal pngcairo size 1500,650 font "sans,11"
set output outdir."/fig10_kappa_profiles.png"
set datafile separator ","
prof = outdir."/kappa_profiles.csv"
rms = outdir."/kappa_rms.csv"
json = outdir."/summary.json"
p_kPa = real(system("grep -o '\"p_Pa\": *[-0-9.e+]*' ".json." | head -1 | sed 's/.*: *//'"))/1e3
deg = pi/180
tc(t) = (cos(t*deg) > 0 ? cos(t*deg) : 0)

set multiplot layout 1,2 title sprintf("Fig. 10: plastic profiles at p = %.0f kPa (phi, psi, h from the truncated-cosine fit over all probes; crosses: reference not relaxed;\nat q = 0 the envelope has a second lobe on the dq < 0 side, see lobe\\_ratio in kappa\\_rms.csv)", p_kPa)
set title "kappa_1 = h de^p . psi-hat (circles), kappa_2 = h de^p . psi-hat_{perp} (dots), both per |dsigma|"
set xlabel "theta - phi (deg)"
set ylabel "kappa_1, kappa_2"
set xrange [-180:180]
set xtics 45
set yrange [-0.6:1.4]
set palette defined (0 "#1f4e9c", 0.35 "#2ca02c", 0.7 "#d62728")
set cbrange [0:0.7]
set cblabel "q/p"
set key top left box opaque
set grid
plot tc(x) w l lw 2 lc rgb "black" t "<cos(theta - phi)>", \
     0 w l dt 2 lc rgb "#777777" notitle, \
     prof u 4:($8 == 1 ? $5 : NaN):2 w p pt 6 ps 1.2 lw 1.5 lc palette t "kappa_1", \
     prof u 4:($8 == 1 ? $6 : NaN):2 w p pt 7 ps 0.6 lc palette t "kappa_2", \
     prof u 4:($8 == 0 ? $5 : NaN) w p pt 2 ps 1.2 lc rgb "#999999" t "kappa_1, not relaxed", \
     prof u 4:($8 == 0 ? $6 : NaN) w p pt 1 ps 0.8 lc rgb "#999999" t "kappa_2, not relaxed"

unset colorbox
set title "RMS misfit per state (targets: RMS(kappa_1 - <cos>) < 0.15, RMS(kappa_2) < 0.2)"
set xlabel "q/p"
set ylabel "RMS"
set xrange [-0.05:0.75]
set xtics 0.1
set yrange [0:0.25<*]
set key top left box opaque
plot rms u 2:16 w lp pt 7 lc rgb "#d62728" t "RMS(kappa_1 - <cos(theta - phi)>)", \
     rms u 2:17 w lp pt 5 lc rgb "#1f77b4" t "RMS(kappa_2)", \
     rms u 2:($18 == 0 ? $16 : NaN) w p pt 2 ps 2 lc rgb "black" t "not relaxed", \
     0.15 w l dt 2 lc rgb "#d62728" t "0.15", \
     0.2 w l dt 2 lc rgb "#1f77b4" t "0.2"
unset multiplot
