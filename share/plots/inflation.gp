# The flexible tyre across the inflation pressure (share/doc/model.md section 11): for every
# surface, the torque terms M_sh + M_bu + M_roll (the hub's friction torque straight ahead,
# before the cos(delta) projection) and the sinkage of both tractors and both presets against
# p_i. Solid where the tyre flattens (tyre_mode flexible), dashed where Bekker's criterion keeps
# the rigid wheel: the jump between them is the model's discontinuity at the switch.
# gnuplot -e "dir='out'; output='fig.svg'" inflation.gp
# Reads dir/inflation_TRACTOR_SOIL_PRESET.csv: the sweep's input column inflation_pressure_Pa
# pasted in front of soil-sinkage's filter output.
set encoding utf8
set terminal svg size 1500,760 font "sans,11" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
soils = "asphalt standard-sandy-loam fertile-loam moist-heavy-clay"
titles = "Asphalt|Standard sandy loam|Fertile loam|Moist heavy clay"
cases = "t4-75-4rm_paper t4-75-4rm_extended t6-180_paper t6-180_extended"
labels = "T4.75.4RM paper|T4.75.4RM extended|T6.180 paper|T6.180 extended"
colours = "#1f77b4 #aec7e8 #d62728 #ff9896"
file_of(s, i) = sprintf("%s/inflation_%s_%s_%s.csv", dir, word(cases, i)[1:strstrt(word(cases, i), "_") - 1], s, word(cases, i)[strstrt(word(cases, i), "_") + 1:])
title_of(list, i) = system(sprintf("echo '%s' | cut -d'|' -f%d", list, i))
flat(v) = strcol("tyre_mode") eq "flexible" ? v : 1/0
stiff(v) = strcol("tyre_mode") eq "rigid" ? v : 1/0
torque = 'column("shear_Nm") + column("bulldozing_Nm") + column("rolling_Nm")'
set multiplot layout 2,4 title "Flexible tyre: hub torque terms and sinkage against the inflation pressure (p_c = 0.3 bar; solid: tyre flattened, dashed: rigid by Bekker's criterion)"
set xrange [0.8:2.4]
set key top right font ",9" box opaque
do for [j=1:4] {
  s = word(soils, j)
  set title title_of(titles, j)
  set xlabel "inflation pressure p_i [bar]"
  set ylabel "M_{sh} + M_{bu} + M_{roll} [N m]"
  set yrange [0:*]
  plot for [i=1:4] file_of(s, i) using (column("inflation_pressure_Pa")/1e5):(flat(@torque)) with lines lw 2.5 lc rgb word(colours, i) title title_of(labels, i), \
       for [i=1:4] file_of(s, i) using (column("inflation_pressure_Pa")/1e5):(stiff(@torque)) with lines lw 1.5 dt 2 lc rgb word(colours, i) notitle
  unset key
}
do for [j=1:4] {
  s = word(soils, j)
  set title title_of(titles, j)
  set xlabel "inflation pressure p_i [bar]"
  set ylabel "sinkage z [cm]"
  if (s eq "asphalt") {
    set yrange [0:1]
    set label 1 "a rigid surface: the flexible tyre always flattens, z_0 = 0" at graph 0.05, 0.9 font ",9"
  } else {
    set yrange [0:*]
    unset label 1
  }
  plot for [i=1:4] file_of(s, i) using (column("inflation_pressure_Pa")/1e5):(flat(100*column("sinkage_m"))) with lines lw 2.5 lc rgb word(colours, i) notitle, \
       for [i=1:4] file_of(s, i) using (column("inflation_pressure_Pa")/1e5):(stiff(100*column("sinkage_m"))) with lines lw 1.5 dt 2 lc rgb word(colours, i) notitle
}
unset multiplot
