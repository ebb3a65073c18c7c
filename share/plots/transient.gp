# Steering while driving (share/doc/model.md section 10), the T4.75.4RM's headland turn on each
# surface: left, the right hub's torque against its angle standing (V = 0: a pivot), transient
# preset (the shear builds up with the soil's displacement) against the extended preset (the full
# shear from the first degree); right, both hubs' torque at the end of the steer-in (the last
# sample before the stop) against the speed, total and its shear part.
# gnuplot -e "dir='out'; speeds='0 0.5 1'; output='fig.svg'" transient.gp
# Reads dir/transient_SOIL_SPEED.dc.csv and dir/transient_SOIL_extended.dc.csv (dutycycle-gen).
set encoding utf8
set terminal svg size 1400,600 font "sans,12" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
soils = "asphalt standard-sandy-loam fertile-loam moist-heavy-clay"
names = "asphalt|standard sandy loam|fertile loam|moist heavy clay"
colours = "#7f7f7f #ff7f0e #2ca02c #1f77b4"
name(i) = system(sprintf("echo '%s' | cut -d'|' -f%d", names, i))
file(s, v) = sprintf("%s/transient_%s_%s.dc.csv", dir, s, v)
steer_in(y) = column("u_dot_m_per_s") > 0 ? y : 1/0
# The end of the steer-in of each run: its last sample with u_dot > 0 (stats' largest t there);
# one block of (V, M_R + M_L, M_sh_R + M_sh_L) per soil.
set print $speed
do for [i=1:4] {
  s = word(soils, i)
  do for [v in speeds] {
    stats file(s, v) using (column("u_dot_m_per_s") > 0 ? column("t_s") : 1/0) nooutput
    t_end = STATS_max
    stats file(s, v) using (column("t_s") == t_end ? column("M_R_Nm") + column("M_L_Nm") : 1/0) nooutput
    total = STATS_max
    stats file(s, v) using (column("t_s") == t_end ? column("M_sh_R_Nm") + column("M_sh_L_Nm") : 1/0) nooutput
    print sprintf("%s %.6f %.6f", v, total, STATS_max)
  }
  print ""
  print ""
}
unset print
set datafile separator whitespace
set datafile nocolumnheaders
set multiplot layout 1,2 title "T4.75.4RM headland turn (180 deg/s at the steering wheel to the right stop): transient contact"
set title "standing (a pivot): right hub torque while steering in"
set xlabel "right hub angle γ_R [deg]"
set ylabel "hub torque M_R [N m]"
set key bottom right box opaque font ",10"
set datafile separator ","
set datafile columnheaders
plot for [i=1:4] file(word(soils, i), "0") using "gamma_R_deg":(steer_in(column("M_R_Nm"))) with lines lw 2.5 lc rgb word(colours, i) title name(i)." (transient)", \
     for [i=1:4] file(word(soils, i), "extended") using "gamma_R_deg":(steer_in(column("M_R_Nm"))) with lines lw 1.5 dt 2 lc rgb word(colours, i) title name(i)." (extended)"
set datafile separator whitespace
set datafile nocolumnheaders
set title "at the end of the steer-in, against the speed"
set xlabel "tractor speed V [m/s]"
set ylabel "M_R + M_L [N m] (solid), of it shear M_{sh,R} + M_{sh,L} (dashed)"
set key top right box opaque font ",10"
plot for [i=1:4] $speed index (i - 1) using 1:2 with linespoints lw 2.5 pt 7 lc rgb word(colours, i) title name(i), \
     for [i=1:4] $speed index (i - 1) using 1:3 with linespoints lw 1.5 dt 2 pt 6 lc rgb word(colours, i) notitle
unset multiplot
