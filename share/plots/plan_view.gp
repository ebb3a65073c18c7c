# A trapezoid axle in plan view at the left lock, straight ahead and the right lock, from
# axle-kin --plan-view (share/doc/axles.md, share/doc/model.md section 13).
# gnuplot -e "segments='plan.csv'; output='plan.svg'; name='t6-180-trapezoid'" plan_view.gp
# Axle frame: x toward the right wheel, y forward (the direction of travel), metres.
set encoding utf8
set terminal svg size 1200,460 font "sans,12" background "white"
set output output
set datafile separator ","
set datafile columnheaders
set size ratio -1
set xrange [-1.75:1.75]
set yrange [-0.95:0.95]
set xtics 0.5
set ytics 0.5
set grid lc rgb "#e0e0e0"
set key off
poses = "left-lock straight-ahead right-lock"
titles = "left lock|straight ahead|right lock"
# The parts: element name prefix, colour, width.
part(p, e) = (strcol(1) eq p && strstrt(strcol(2), e) == 1)
set multiplot layout 1,3 title sprintf("%s in plan view (x toward the right wheel, y forward, m)", name)
do for [i = 1:3] {
  pose = word(poses, i)
  set title (i == 1 ? "left lock" : (i == 2 ? "straight ahead" : "right lock"))
  plot segments using (part(pose, "wheel") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 1.5 lc rgb "#7f7f7f", \
       segments using (part(pose, "beam") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 6 lc rgb "#bdbdbd", \
       segments using (part(pose, "arm") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 3 lc rgb "black", \
       segments using (part(pose, "knuckle") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 3 lc rgb "black", \
       segments using (part(pose, "track_rod") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 2.5 lc rgb "#1f77b4", \
       segments using (part(pose, "cylinder") ? $3 : NaN):4:($5 - $3):($6 - $4) with vectors nohead lw 5 lc rgb "#d62728", \
       segments using (part(pose, "beam") ? $3 : NaN):4 with points pt 7 ps 0.8 lc rgb "black", \
       segments using (part(pose, "beam") ? $5 : NaN):6 with points pt 7 ps 0.8 lc rgb "black"
}
unset multiplot
