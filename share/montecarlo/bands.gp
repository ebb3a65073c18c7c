# p5/p50/p95 bands of the force table from share/montecarlo/reduce.py.
set encoding utf8
set terminal svg size 900,560 font "sans,13" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
set key top center box opaque
set title name
set xlabel "rod position u [mm]"
set ylabel "resisting force [N]"
plot bands using "u_mm":"pos_p5_N":"pos_p95_N" with filledcurves fs transparent solid 0.25 lc rgb "#1f77b4" title "toward +u: p5–p95", \
     bands using "u_mm":"pos_p50_N" with lines lw 2 lc rgb "#1f77b4" title "toward +u: median", \
     bands using "u_mm":"neg_p5_N":"neg_p95_N" with filledcurves fs transparent solid 0.25 lc rgb "#d62728" title "toward -u: p5–p95", \
     bands using "u_mm":"neg_p50_N" with lines lw 2 lc rgb "#d62728" title "toward -u: median"
