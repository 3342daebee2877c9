# Fig. 13: fabric of the sliding contacts c0, c1, c2 against q/p at the main pressure (left, with the sin terms
# d1, d2 and the other pressures in grey), and the number of sliding branch vectors per interior polygon N_s and
# the sliding fraction n_s = N_s/N (right).
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig13_sliding_fabric.gp
#        (reads DIR/sliding_fabric_vs_qp.csv, DIR/summary.json)
if (!exists("outdir")) outdir = "out/fig13_sliding_fabric"
set terminal pngcairo size 1500,720 font "sans,11"
set output outdir."/fig13_sliding_fabric.png"
set datafile separator ","
set datafile missing "nan"
csv = outdir."/sliding_fabric_vs_qp.csv"
json = outdir."/summary.json"
N0 = real(system("grep -o '\"N0\": *[-0-9.e+]*' ".json." | head -1 | sed 's/.*: *//'"))
P = real(system("grep -o '\"p_Pa\": *[-0-9.e+]*' ".json." | head -1 | sed 's/.*: *//'"))

# main pressure (column 3) and relaxed (column 4) selectors
ok(c) = ($3 == 1 && $4 == 1) ? column(c) : 1/0
bad(c) = ($3 == 1 && $4 == 0) ? column(c) : 1/0
other(c) = ($3 == 0 && $4 == 1) ? column(c) : 1/0

set multiplot layout 1,2 title sprintf("Fig. 13: fabric of the sliding contacts vs q/p at p = %.0f kPa, interior polygons, normalised by N0 = %.3f", P/1e3, N0)
set xlabel "q/p"
set xrange [-0.03:0.75]
set grid
set bmargin 8
set title "Omega^s(phi) = (N0/2 pi)[c0 + c1 cos 2phi + c2 cos 4phi]; open symbols: state did not relax"
set ylabel "coefficient"
set key bmargin center horizontal maxrows 2 box opaque
plot csv skip 1 u 2:(ok(12)):(ok(13)) w yerrorlines pt 7 lw 2 lc rgb "#1f77b4" t "c0 = N_s/N0", \
     csv skip 1 u 2:(ok(14)):(ok(15)) w yerrorlines pt 5 lw 2 lc rgb "#d62728" t "c1 (cos 2phi)", \
     csv skip 1 u 2:(ok(16)):(ok(17)) w yerrorlines pt 9 lw 2 lc rgb "#2ca02c" t "c2 (cos 4phi)", \
     csv skip 1 u 2:(ok(18)) w lp pt 4 dt 3 lc rgb "#9467bd" t "d1 (sin 2phi)", \
     csv skip 1 u 2:(ok(20)) w lp pt 8 dt 3 lc rgb "#8c564b" t "d2 (sin 4phi)", \
     csv skip 1 u 2:(bad(12)) w p pt 6 ps 1.5 lc rgb "#1f77b4" notitle, \
     csv skip 1 u 2:(bad(14)) w p pt 4 ps 1.5 lc rgb "#d62728" notitle, \
     csv skip 1 u 2:(bad(16)) w p pt 8 ps 1.5 lc rgb "#2ca02c" notitle, \
     csv skip 1 u 2:(other(12)) w p pt 1 lc rgb "#999999" t "c0, c1, c2 at the other pressures", \
     csv skip 1 u 2:(other(14)) w p pt 1 lc rgb "#999999" notitle, \
     csv skip 1 u 2:(other(16)) w p pt 1 lc rgb "#999999" notitle, \
     0 w l lc rgb "black" notitle

set title "sliding branch vectors per interior polygon N_s, sliding fraction n_s = N_s/N"
set ylabel "N_s"
set y2label "n_s"
set yrange [0:*]
set y2range [0:*]
set ytics nomirror
set y2tics
plot csv skip 1 u 2:(ok(10)) w lp pt 7 lw 2 lc rgb "#1f77b4" t "N_s", \
     csv skip 1 u 2:(ok(11)) axes x1y2 w lp pt 5 lw 2 dt 2 lc rgb "#d62728" t "n_s (right axis)", \
     csv skip 1 u 2:(bad(10)) w p pt 6 ps 1.5 lc rgb "#1f77b4" notitle, \
     csv skip 1 u 2:(bad(11)) axes x1y2 w p pt 4 ps 1.5 lc rgb "#d62728" notitle, \
     csv skip 1 u 2:(other(11)) axes x1y2 w p pt 1 lc rgb "#999999" t "n_s at the other pressures"
unset multiplot
