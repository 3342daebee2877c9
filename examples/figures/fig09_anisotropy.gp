# Fig. 9: elastic anisotropy alpha against the internal variable a = 1 - a0 (every probed state of every pressure),
# with the linear Taylor fit alpha = alpha(0) + alpha'(0) a of taylor_fits.json.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig09_anisotropy.gp   (reads DIR/stiffness_vs_a.csv,
# DIR/taylor_fits.json)
if (!exists("outdir")) outdir = "out/fig09_anisotropy"
set terminal pngcairo size 1100,800 font "sans,12"
set output outdir."/fig09_anisotropy.png"
set datafile separator ","
csv = outdir."/stiffness_vs_a.csv"
json = outdir."/taylor_fits.json"
jnum(k) = real(system(sprintf("v=$(grep -o '\"%s\":[^,}]*' '%s' | head -1 | sed 's/.*://; s/null/NaN/'); echo ${v:-NaN}", k, json)))
a0 = jnum("alpha0"); a1 = jnum("alpha1"); s0 = jnum("alpha0_se"); s1 = jnum("alpha1_se"); R2 = jnum("R2_alpha")
pressures = system("awk -F, 'NR>1{print $1}' ".csv." | sort -g -u | tr '\\n' ' '")
np = words(pressures)
unrelaxed = system("awk -F, 'NR>1 && $20==0 {printf \"%.0f/%.2f  \", $1/1e3, $2}' ".csv)
if (strlen(unrelaxed) > 0) set label 9 "not relaxed (not probed, not fitted), p (kPa)/q/p:  ".unrelaxed at graph 0.0, graph -0.13 font ",9" tc rgb "#aa0000"
set bmargin 6
# x range: the states of the fit (the unrelaxed ones have a but no E, nu, alpha)
amin = real(system("awk -F, 'NR>1 && $22==1 {if (n==0 || $3<m) m=$3; n++} END {print (n ? m : 0)}' ".csv))
amax = real(system("awk -F, 'NR>1 && $22==1 {if (n==0 || $3>m) m=$3; n++} END {print (n ? m : 1)}' ".csv))
set xrange [amin - 0.1*(amax - amin) - 0.005 : amax + 0.1*(amax - amin) + 0.005]
set title sprintf("Fig. 9: alpha(a) = alpha(0) + alpha'(0) a;  alpha(0) = %.4f +- %.4f,  alpha'(0) = %.3f +- %.3f,  R^2 = %.3f", \
                  a0, s0, a1, s1, R2)
set xlabel "a = 1 - a_0 = (N_0 - N)/N_0"
set ylabel "alpha"
set key top left box opaque
set grid
set offsets 0, 0, graph 0.05, graph 0.05
colors = "#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e"
plot for [i=1:np] csv u ($1 == real(word(pressures, i)) ? $3 : NaN):6:14 w yerrorbars \
       pt 7 ps 1.3 lc rgb word(colors, (i-1)%5+1) t sprintf("p = %.0f kPa", real(word(pressures, i))/1e3), \
     csv u ($6 == $6 ? $3 : NaN):6:(sprintf("%.1f", $2)) w labels offset 1.2,0.7 font ",9" tc rgb "#555555" notitle, \
     csv u ($22 == 0 && $6 == $6 ? $3 : NaN):6 w p pt 6 ps 3 lc rgb "black" t "dropped from the fit", \
     0.02 w l dt 2 lc rgb "#2ca02c" t "|alpha| = 0.02", -0.02 w l dt 2 lc rgb "#2ca02c" notitle, \
     a0 + a1*x w l lw 2 lc rgb "black" t "linear fit"
