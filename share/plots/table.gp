# One look-up table: resisting force against the index, both directions of motion, with the
# passive-limited and pressure-limited points marked.
# gnuplot -e "table='t.tsv'; area=0.0015896; output='t.svg'; name='T4.75.4RM on fertile loam, paper'" table.gp
# area: the load cylinder's annulus, m² (from the sidecar), to scale the set-point axis. A
# differential load cylinder gives each valve its own chamber: pass areaA and areaB (m²) and
# chamberA, chamberB instead; the set-point axis then cannot serve both and the key names them.
set encoding utf8
set terminal svg size 900,560 font "sans,13" background "white"
set output output
set datafile separator "\t"
set datafile columnheaders
set key top center box opaque
set grid
set title sprintf("Look-up table: %s", name)
index_column = system(sprintf("head -1 '%s' | cut -f1", table))
index_label = index_column eq "u_mm" ? "rod position u [mm]" : (index_column eq "hub_angle_deg" ? "right hub angle γ_R [deg]" : "steering-wheel angle [deg]")
set xlabel index_label
set ylabel "resisting force [N]"
titleA = "rod toward +u (valve A)"
titleB = "rod toward -u (valve B)"
if (exists("areaA")) {
  titleA = sprintf("rod toward +u (valve A, load %s %.0f mm², Δp = F/A)", chamberA, areaA*1e6)
  titleB = sprintf("rod toward -u (valve B, load %s %.0f mm², Δp = F/A)", chamberB, areaB*1e6)
} else {
  set y2label "load-generator set-point Δp = F/A [bar]"
  set ytics nomirror
  set y2tics format "%.1f"
}
set offsets graph 0, 0, 0.05, 0.05
if (!exists("areaA")) set link y2 via y/(area*1e5) inverse y*area*1e5
plot table using 1:"force_pos_N" with linespoints lw 2 pt 7 ps 0.4 lc rgb "#1f77b4" title titleA, \
     table using 1:"force_neg_N" with linespoints lw 2 pt 7 ps 0.4 lc rgb "#d62728" title titleB, \
     table using 1:(column("passive_pos") > 0 ? column("force_pos_N") : 1/0) with points pt 6 ps 1.5 lc rgb "#ff7f0e" title "passive-limited (set to 0)", \
     table using 1:(column("passive_neg") > 0 ? column("force_neg_N") : 1/0) with points pt 6 ps 1.5 lc rgb "#ff7f0e" notitle, \
     table using 1:(column("limited_A") > 0 ? column("force_pos_N") : 1/0) with points pt 5 ps 1.2 lc rgb "black" title "pressure-limited (clamped)", \
     table using 1:(column("limited_B") > 0 ? column("force_neg_N") : 1/0) with points pt 5 ps 1.2 lc rgb "black" notitle
