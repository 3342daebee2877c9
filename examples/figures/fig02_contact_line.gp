# Fig. 2: the contact line through a 2 -> 4 -> 2 crossing transition.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig02_contact_line.gp   (reads DIR/fig02_*.csv)
if (!exists("outdir")) outdir = "out/fig02_contact_line"
set terminal pngcairo size 1500,950 font "sans,11"
set output outdir."/fig02_contact_line.png"
set datafile separator ","
set datafile missing "nan"
shapes = outdir."/fig02_shapes.csv"
steps = outdir."/fig02_steps.csv"

set multiplot layout 2,2 title "Fig. 2: contact points C_k and contact line C before (left) and after (right) a pathological contact forms"
set size ratio -1
set xrange [-1.3:1.3]
set yrange [-0.6:1.1]
set key top right box opaque
do for [panel=0:1] {
  set title (panel == 0 ? "before: 2 crossings" : "after: 4 crossings")
  plot shapes u ($1==panel && strcol(3) eq "plate" ? $4 : 1/0):5 w l lw 2 lc rgb "#1f77b4" t "polygon i", \
       shapes u ($1==panel && strcol(3) eq "tip" ? $4 : 1/0):5 w l lw 2 lc rgb "#2ca02c" t "polygon j", \
       shapes u ($1==panel && strcol(3) eq "crossing" ? $4 : 1/0):5 w p pt 7 ps 1.6 lc rgb "#d62728" t "C_k", \
       "< awk -F, -v p=".panel." '$1==p && $3==\"C_from\"{x=$4;y=$5} $1==p && $3==\"C_to\"{print x\",\"y\",\"$4-x\",\"$5-y}' ".shapes \
         u 1:2:3:4 w vectors head filled lw 2.5 lc rgb "black" t "C (drawn at x_c)"
}
set size noratio
set autoscale
set xrange [*:*]
set yrange [*:*]
set title "along the stroke (apex down through the plate and back)"
set xlabel "step"
set ylabel "L_c / l,  f_n / (k_n l)"
set y2label "crossings"
set y2range [0:7]
set y2tics 0,2,6
set ytics nomirror
set key top left
plot steps u 1:7 w l lw 2 t "L_c = |C|", steps u 1:10 w l lw 2 t "f_n = k_n A / L_c", \
     steps u 1:3 axes x1y2 w steps lw 1 lc rgb "gray" t "number of crossings"
set title "area of overlap"
set ylabel "A / l^2"
unset y2label
unset y2tics
plot steps u 1:4 w l lw 2 lc rgb "#9467bd" t "A"
unset multiplot
