# The paper's Fig. 5.1: T4.75.4RM on fertile loam, lock to lock and back; closed form (lines)
# against the multibody model (points).
# gnuplot -e "dutycycle='dc.csv'; multibody='mb.csv'; dt=0.001; output='fig.svg'" fig51.gp
set encoding utf8
set terminal svg size 1100,800 font "sans,12" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set grid
set key box opaque
every_n = 250
set multiplot layout 2,2 title "T4.75.4RM on fertile loam, paper preset: closed form (lines) and multibody (points)"
set title "(a) hub angles"
set xlabel "time [s]"
set ylabel "hub angle [deg]"
set key top left
plot dutycycle using "t_s":"gamma_R_deg" with lines lw 2 lc rgb "#1f77b4" title "right, closed form", \
     dutycycle using "t_s":"gamma_L_deg" with lines lw 2 lc rgb "#d62728" title "left, closed form", \
     multibody every every_n using ($0*every_n*dt):"gamma_R_deg" with points pt 6 lc rgb "#1f77b4" title "right, multibody", \
     multibody every every_n using ($0*every_n*dt):"gamma_L_deg" with points pt 6 lc rgb "#d62728" title "left, multibody"
set title "(b) the two wheels against each other"
set xlabel "right hub angle γ_R [deg]"
set ylabel "left hub angle γ_L [deg]"
plot dutycycle using "gamma_R_deg":"gamma_L_deg" with lines lw 2 lc rgb "#2ca02c" title "closed form", \
     x with lines dt 2 lc rgb "gray" title "symmetric linkage"
set title "(c) steering-cylinder force"
set xlabel "time [s]"
set ylabel "force [N]"
plot dutycycle using "t_s":"force_N" with lines lw 2 lc rgb "black" title "closed form", \
     multibody every every_n using ($0*every_n*dt):"force_N" with points pt 6 lc rgb "#ff7f0e" title "multibody"
set title "(d) hub torque"
set ylabel "torque about the kingpin [N m]"
plot dutycycle using "t_s":"M_R_Nm" with lines lw 2 lc rgb "#1f77b4" title "right", \
     dutycycle using "t_s":"M_L_Nm" with lines lw 2 lc rgb "#d62728" title "left"
unset multiplot
