# Fig. 11: yield direction phi and flow direction psi against q/p at the main pressure (truncated-cosine fit over the
# full circle of probes, the paper's definition, with standard errors; raw and interpolated argmax and the
# loading-branch alternative (dq >= 0) as small symbols; other pressures in grey), with our
# stress-dilatancy lines (solid) and the paper's (dashed); right: phi - psi (non-associated flow: > 5 deg).
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig11_flow_rule.gp   (reads DIR/phi_psi_vs_qp.csv,
# DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig11_flow_rule"
set terminal pngcairo size 1500,700 font "sans,11"
set output outdir."/fig11_flow_rule.png"
set datafile separator ","
csv = outdir."/phi_psi_vs_qp.csv"
json = outdir."/summary.json"
jnum(k) = system("grep -o '\"".k."\": *[-0-9.e+a-z]*' ".json." | head -1 | sed 's/.*: *//'")
fitok = jnum("fit_ok") eq "true"
p_kPa = real(jnum("p_Pa"))/1e3
if (fitok) {
  phi0 = real(jnum("phi0_deg")); phi1 = real(jnum("phi1_deg"))
  psi0 = real(jnum("psi0_deg")); psi1 = real(jnum("psi1_deg"))
  label = sprintf("ours: phi = %.1f + %.1f q/p, psi = %.1f + %.1f q/p", phi0, phi1, psi0, psi1)
} else {
  phi0 = NaN; phi1 = NaN; psi0 = NaN; psi1 = NaN
  label = "ours: no stress-dilatancy fit (too few relaxed states, see summary.json)"
}
main(m) = strcol(6) eq m && $12 == 1
sel(m, col) = (main(m) && $10 == 1 ? column(col) : NaN)

set multiplot layout 1,2 title sprintf("Fig. 11: yield and flow directions at p = %.0f kPa; %s; paper: phi = 78.9 + 59.1 q/p, psi = 46 + 88.3 q/p", p_kPa, label)
set title "phi (circles) and psi (squares) vs q/p, full circle of probes"
set xlabel "q/p"
set ylabel "angle (deg)"
set xrange [-0.05:0.75]
set xtics 0.1
set grid
set yrange [-100:300]
set key inside bottom right box opaque font ",8" spacing 0.8
plot phi0 + phi1*x w l lw 2 lc rgb "#d62728" t "phi, our fit", \
     psi0 + psi1*x w l lw 2 lc rgb "#1f77b4" t "psi, our fit", \
     78.9 + 59.1*x w l dt 2 lw 1.5 lc rgb "#d62728" t "phi, paper", \
     46 + 88.3*x w l dt 2 lw 1.5 lc rgb "#1f77b4" t "psi, paper", \
     90 w l dt 3 lc rgb "#555555" t "psi = 90 (contractancy -> dilatancy)", \
     csv u 2:(sel("fit", 3)):7 w yerrorbars pt 7 ps 1.2 lc rgb "#d62728" t "phi (truncated-cosine fit)", \
     csv u 2:(sel("fit", 4)):8 w yerrorbars pt 5 ps 1.1 lc rgb "#1f77b4" t "psi (truncated-cosine fit)", \
     csv u ($2 - 0.008):(sel("interpolated", 3)) w p pt 6 ps 0.8 lc rgb "#ff9896" t "phi, psi: interpolated argmax", \
     csv u ($2 - 0.008):(sel("interpolated", 4)) w p pt 6 ps 0.8 lc rgb "#aec7e8" notitle, \
     csv u ($2 + 0.008):(sel("raw", 3)) w p pt 4 ps 0.8 lc rgb "#ff9896" t "phi, psi: raw argmax", \
     csv u ($2 + 0.008):(sel("raw", 4)) w p pt 4 ps 0.8 lc rgb "#aec7e8" notitle, \
     csv u 2:(sel("fit_loading_branch", 3)) w p pt 1 ps 1.2 lc rgb "#444444" t "phi, psi: loading branch dq >= 0 only (alternative)", \
     csv u 2:(sel("fit_loading_branch", 4)) w p pt 1 ps 1.2 lc rgb "#444444" notitle, \
     csv u 2:(strcol(6) eq "fit" && $12 == 0 && $10 == 1 ? $3 : NaN) w p pt 9 ps 1 lc rgb "#888888" t "other pressures (phi up, psi down triangles)", \
     csv u 2:(strcol(6) eq "fit" && $12 == 0 && $10 == 1 ? $4 : NaN) w p pt 11 ps 1 lc rgb "#888888" notitle, \
     csv u 2:(strcol(6) eq "fit" && $10 == 0 ? $3 : NaN) w p pt 2 ps 1.5 lc rgb "black" t "reference not relaxed (dropped)", \
     csv u 2:(strcol(6) eq "fit" && $10 == 0 ? $4 : NaN) w p pt 2 ps 1.5 lc rgb "black" notitle

set title "non-associated flow: phi - psi (target > 5 deg for all q/p)"
set ylabel "phi - psi (deg)"
set yrange [0:*]
set key inside top right box opaque font ",8" spacing 0.8
plot (phi0 - psi0) + (phi1 - psi1)*x w l lw 2 lc rgb "black" t "our fits", \
     (78.9 - 46) + (59.1 - 88.3)*x w l dt 2 lc rgb "black" t "paper's fits", \
     5 w l dt 3 lc rgb "#d62728" t "5 deg", \
     csv u 2:(main("fit") ? $3 - $4 : NaN) w p pt 7 ps 1.2 lc rgb "#2ca02c" t "truncated-cosine fit, main pressure", \
     csv u 2:(main("interpolated") ? $3 - $4 : NaN) w p pt 6 lc rgb "#98df8a" t "interpolated argmax", \
     csv u 2:(strcol(6) eq "fit" && $12 == 0 ? $3 - $4 : NaN) w p pt 9 lc rgb "#888888" t "other pressures", \
     csv u 2:(strcol(6) eq "fit" && $10 == 0 ? $3 - $4 : NaN) w p pt 2 ps 1.5 lc rgb "black" t "reference not relaxed (dropped)"
unset multiplot
