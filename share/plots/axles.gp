# The library of axles (share/doc/model.md section 13, share/doc/axles.md): the T6.180 with the
# paper's through-rod linkage and with the two representative trapezoids, lock to lock and back
# on one soil (paper preset), against the right hub angle.
# gnuplot -e "dir='out'; soil='fertile-loam'; output='axles.svg'" axles.gp
set encoding utf8
set terminal svg size 1100,800 font "sans,12" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
set key box opaque top left font ",10"
tractors = "t6-180 t6-180-trapezoid t6-180-twin-cylinder"
names = "through-rod|single-cylinder trapezoid|twin-cylinder trapezoid"
name(i) = i == 1 ? "through rod" : (i == 2 ? "trapezoid, one cylinder" : "trapezoid, twin cylinders")
colours = "#1f77b4 #d62728 #2ca02c"
file(t) = sprintf("%s/%s_%s_paper.dc.csv", dir, t, soil)
# Every 40th sample (25 Hz of the 1 kHz cycle) draws the same curves at a fortieth of the size.
set multiplot layout 2,2 title sprintf("T6.180: three steering axles on %s (paper preset, lock to lock and back)", soil)
set xlabel "right hub angle γ_R [deg]"
set title "outer wheel follows: left hub angle"
set ylabel "left hub angle γ_L [deg]"
plot for [i=1:3] file(word(tractors, i)) every 40 using "gamma_R_deg":"gamma_L_deg" with lines lw 2 lc rgb word(colours, i) title name(i)
set title "steering wheel (the differential cylinder's kink at straight ahead)"
set ylabel "steering-wheel angle [deg]"
plot for [i=1:3] file(word(tractors, i)) every 40 using "gamma_R_deg":"wheel_angle_deg" with lines lw 2 lc rgb word(colours, i) title name(i)
set title "generalised force along u (rod position or cylinder travel)"
set ylabel "force [N]"
plot for [i=1:3] file(word(tractors, i)) every 40 using "gamma_R_deg":"force_N" with lines lw 2 lc rgb word(colours, i) title name(i)
set title "load-generator set-point (each tractor's bench)"
set ylabel "Δp [bar]"
plot for [i=1:3] file(word(tractors, i)) every 40 using "gamma_R_deg":"delta_p_bar" with lines lw 2 lc rgb word(colours, i) title name(i)
unset multiplot
