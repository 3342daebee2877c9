# Fig. 1: the Voronoi construction of the polygons: one seed (dot) per cell of a square lattice, periodic
# tessellation. Cells of border seeds are complete and stick out of the periodic rectangle (dashed); red edges
# are shared with a periodic image, i.e. they form the jagged external contour of the finite sample.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig01_voronoi.gp   (reads DIR/voronoi_*.csv)
if (!exists("outdir")) outdir = "out/fig01_voronoi"
set terminal pngcairo size 1100,1100 font "sans,12"
set output outdir."/fig01_voronoi.png"
set datafile separator ","
edges = outdir."/voronoi_edges.csv"
seeds = outdir."/voronoi_seeds.csv"
box = outdir."/voronoi_box.csv"

stats box using 1:2 nooutput
W = STATS_max_x
H = STATS_max_y
set title sprintf("Fig. 1: periodic Voronoi tessellation of a jittered %.0f x %.0f lattice (one seed per cell)", W, H)
set size ratio -1
set xrange [-1.6:W + 1.6]
set yrange [-1.6:H + 1.6]
set xlabel "x / l"
set ylabel "y / l"
set key tmargin center horizontal maxrows 2 box opaque
# Each edge appears in both of its cells; drawing it twice is harmless.
plot edges skip 1 using ($10 == 0 ? $3 : 1/0):4:($5 - $3):($6 - $4) with vectors nohead lw 1.2 lc rgb "black" \
       title "edge between two cells of the sample", \
     edges skip 1 using ($10 == 1 ? $3 : 1/0):4:($5 - $3):($6 - $4) with vectors nohead lw 2 lc rgb "#d62728" \
       title "edge shared with a periodic image (external contour)", \
     box skip 1 using 1:2 with lines dt 2 lw 1.5 lc rgb "#1f77b4" title "periodic rectangle n_x l x n_y l", \
     seeds skip 1 using 2:3 with points pt 7 ps 0.7 lc rgb "#2ca02c" title "seed points"
