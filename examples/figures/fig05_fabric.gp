# Fig. 5: fabric coefficients a0, a1, a2 of the branch-vector distribution against q/p at the main pressure (left,
# with the sin terms b1, b2 and the other pressures in grey), and the residual of the 3-term and 2-term forms
# relative to counting noise (right).
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig05_fabric.gp   (reads DIR/fabric_vs_qp.csv, DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig05_fabric"
set terminal pngcairo size 1500,720 font "sans,11"
set output outdir."/fig05_fabric.png"
set datafile separator ","
set datafile missing "nan"
csv = outdir."/fabric_vs_qp.csv"
json = outdir."/summary.json"
N0 = real(system("grep -o '\"N0\": *[-0-9.e+]*' ".json." | head -1 | sed 's/.*: *//'"))
lim = system("grep -o '\"isotropy_limit_q_over_p\": *[-0-9.e+a-z]*' ".json." | sed 's/.*: *//'")
lim = (lim eq "null" || lim eq "") ? "not reached" : sprintf("%.2f", real(lim))
P = real(system("grep -o '\"p_Pa\": *[-0-9.e+]*' ".json." | head -1 | sed 's/.*: *//'"))

# main pressure (column 3) and relaxed (column 4) selectors
ok(c) = ($3 == 1 && $4 == 1) ? column(c) : 1/0
bad(c) = ($3 == 1 && $4 == 0) ? column(c) : 1/0
other(c) = ($3 == 0 && $4 == 1) ? column(c) : 1/0

set multiplot layout 1,2 title sprintf("Fig. 5: fabric of the branch vectors vs q/p at p = %.0f kPa, interior polygons, N0 = %.3f (paper 6.0); isotropy limit (a < 0.01 and |alpha| < 0.02) at q/p = %s (paper 0.4, dashed)", P/1e3, N0, lim)
set xlabel "q/p"
set xrange [-0.03:0.75]
set grid
set bmargin 8
set arrow 1 from 0.4, graph 0 to 0.4, graph 1 nohead dt 2 lc rgb "#888888"
set title "Omega(phi) = (N0/2 pi)[a0 + a1 cos 2phi + a2 cos 4phi]; open symbols: state did not relax"
set ylabel "coefficient"
set key bmargin center horizontal maxrows 2 box opaque
plot csv skip 1 u 2:(ok(11)):(ok(12)) w yerrorlines pt 7 lw 2 lc rgb "#1f77b4" t "a0 = N/N0", \
     csv skip 1 u 2:(ok(13)):(ok(14)) w yerrorlines pt 5 lw 2 lc rgb "#d62728" t "a1 (cos 2phi)", \
     csv skip 1 u 2:(ok(15)):(ok(16)) w yerrorlines pt 9 lw 2 lc rgb "#2ca02c" t "a2 (cos 4phi)", \
     csv skip 1 u 2:(ok(17)) w lp pt 4 dt 3 lc rgb "#9467bd" t "b1 (sin 2phi)", \
     csv skip 1 u 2:(ok(19)) w lp pt 8 dt 3 lc rgb "#8c564b" t "b2 (sin 4phi)", \
     csv skip 1 u 2:(bad(11)) w p pt 6 ps 1.5 lc rgb "#1f77b4" notitle, \
     csv skip 1 u 2:(bad(13)) w p pt 4 ps 1.5 lc rgb "#d62728" notitle, \
     csv skip 1 u 2:(bad(15)) w p pt 8 ps 1.5 lc rgb "#2ca02c" notitle, \
     csv skip 1 u 2:(other(11)) w p pt 1 lc rgb "#999999" t "a0, a1, a2 at the other pressures", \
     csv skip 1 u 2:(other(13)) w p pt 1 lc rgb "#999999" notitle, \
     csv skip 1 u 2:(other(15)) w p pt 1 lc rgb "#999999" notitle

set title "residual of the fit to the 36-bin half-turn histogram, in units of counting noise"
set ylabel "RMS(histogram - fit) / RMS(noise)"
set yrange [0:1.5<*]
set key bmargin center horizontal box opaque
plot csv skip 1 u 2:(ok(21)/ok(23)) w lp pt 7 lw 2 lc rgb "#1f77b4" t "3 terms a0, a1, a2", \
     csv skip 1 u 2:(ok(22)/ok(23)) w lp pt 5 lw 2 dt 2 lc rgb "#d62728" t "2 terms a0, a1 (no a2)", \
     1 w l dt 3 lc rgb "black" t "noise level"
unset multiplot
