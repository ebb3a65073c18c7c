# The paper's Fig. 5.2: hub torque and cylinder force of both tractors across the four soils,
# lock to lock and back (paper preset).
# gnuplot -e "dir='out'; output='fig.svg'" fig52.gp
set encoding utf8
set terminal svg size 1100,800 font "sans,12" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
set key box opaque top left font ",10"
soils = "asphalt standard-sandy-loam fertile-loam moist-heavy-clay"
names = "A SSL FL MHC"
colours = "#7f7f7f #ff7f0e #2ca02c #1f77b4"
file(t, s) = sprintf("%s/%s_%s_paper.dc.csv", dir, t, s)
set multiplot layout 2,2 title "Steering loads across soils (paper preset, lock to lock and back)"
do for [t in "t4-75-4rm t6-180"] {
  label = t eq "t4-75-4rm" ? "T4.75.4RM" : "T6.180"
  set title sprintf("%s: right hub torque", label)
  set xlabel "right hub angle γ_R [deg]"
  set ylabel "torque about the kingpin [N m]"
  plot for [i=1:4] file(t, word(soils, i)) using "gamma_R_deg":"M_R_Nm" with lines lw 2 lc rgb word(colours, i) title word(names, i)
  set title sprintf("%s: steering-cylinder force", label)
  set xlabel "rod position u [m]"
  set ylabel "force [N]"
  plot for [i=1:4] file(t, word(soils, i)) using "u_m":"force_N" with lines lw 2 lc rgb word(colours, i) title word(names, i)
}
unset multiplot
