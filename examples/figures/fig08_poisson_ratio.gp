# Fig. 8: Poisson ratio nu against the internal variable a = 1 - a0 (every probed state of every pressure), with the
# quadratic Taylor fit nu = nu(0) + nu'(0) a + nu''(0) a^2 of taylor_fits.json.
# usage: gnuplot -e "outdir='DIR'" examples/figures/fig08_poisson_ratio.gp   (reads DIR/stiffness_vs_a.csv,
# DIR/taylor_fits.json)
if (!exists("outdir")) outdir = "out/fig08_poisson_ratio"
set terminal pngcairo size 1100,800 font "sans,12"
set output outdir."/fig08_poisson_ratio.png"
set datafile separator ","
csv = outdir."/stiffness_vs_a.csv"
json = outdir."/taylor_fits.json"
jnum(k) = real(system(sprintf("v=$(grep -o '\"%s\":[^,}]*' '%s' | head -1 | sed 's/.*://; s/null/NaN/'); echo ${v:-NaN}", k, json)))
n0 = jnum("nu0"); n1 = jnum("nu1"); n2 = jnum("nu2"); R2 = jnum("R2_nu")
s0 = jnum("nu0_se"); s1 = jnum("nu1_se"); s2 = jnum("nu2_se")
pressures = system("awk -F, 'NR>1{print $1}' ".csv." | sort -g -u | tr '\\n' ' '")
np = words(pressures)
unrelaxed = system("awk -F, 'NR>1 && $20==0 {printf \"%.0f/%.2f  \", $1/1e3, $2}' ".csv)
if (strlen(unrelaxed) > 0) set label 9 "not relaxed (not probed, not fitted), p (kPa)/q/p:  ".unrelaxed at graph 0.0, graph -0.13 font ",9" tc rgb "#aa0000"
set bmargin 6
# x range: the states of the fit (the unrelaxed ones have a but no E, nu, alpha)
amin = real(system("awk -F, 'NR>1 && $22==1 {if (n==0 || $3<m) m=$3; n++} END {print (n ? m : 0)}' ".csv))
amax = real(system("awk -F, 'NR>1 && $22==1 {if (n==0 || $3>m) m=$3; n++} END {print (n ? m : 1)}' ".csv))
set xrange [amin - 0.1*(amax - amin) - 0.005 : amax + 0.1*(amax - amin) + 0.005]
set title sprintf("Fig. 8: nu(a) = nu(0) + nu'(0) a + nu''(0) a^2;  nu(0) = %.4f +- %.4f,  nu'(0) = %.3f +- %.3f,  nu''(0) = %.2f +- %.2f,  R^2 = %.3f", \
                  n0, s0, n1, s1, n2, s2, R2) font ",11"
set xlabel "a = 1 - a_0 = (N_0 - N)/N_0"
set ylabel "nu"
set key top left box opaque
set grid
set offsets 0, 0, graph 0.05, graph 0.05
colors = "#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e"
plot for [i=1:np] csv u ($1 == real(word(pressures, i)) ? $3 : NaN):5:13 w yerrorbars \
       pt 7 ps 1.3 lc rgb word(colors, (i-1)%5+1) t sprintf("p = %.0f kPa", real(word(pressures, i))/1e3), \
     csv u ($5 == $5 ? $3 : NaN):5:(sprintf("%.1f", $2)) w labels offset 1.2,0.7 font ",9" tc rgb "#555555" notitle, \
     csv u ($22 == 0 && $5 == $5 ? $3 : NaN):5 w p pt 6 ps 3 lc rgb "black" t "dropped from the fit", \
     n0 + n1*x + n2*x**2 w l lw 2 lc rgb "black" t "quadratic fit"
