# What accuracy costs (issue 30): each headline number and its statistical error against the CPU hours of
# LAMMPS behind it (ngf-systematics --series over the first 1/8, 1/4, 1/2 and all of the 20 long windows).
#   gnuplot -e "data='cost.tsv'; out='cost.png'" cost.gp
# The table's column header is its one line starting "#name[": made the first line and stripped of units,
# so that column("name") finds each quantity by its name.
if (!exists("data")) data = 'cost.tsv'
if (!exists("out")) out = 'cost.png'
src = sprintf("< grep -v '^# ' '%s' | sed -e '1s/^#//' -e '1s/\\[[^]]*\\]//g'", data)
set datafile separator "\t"
set datafile columnheaders
set terminal pngcairo size 1800,900 font ',11' noenhanced
set output out
set multiplot layout 2,4 title "Headline numbers against the LAMMPS CPU hours of the 20 long flows (error bars: statistical)"
set grid
set xlabel "CPU h"
set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1
array name[8] = ["F_densest_phi", "F_at_densest_phi", "F_zero_phi", "b", "A_chute", "A_gravity", "F_offset_gravity_vs_chute_window", "F_lnI_slope"]
array label[8] = ["densest unflagged Φs", "g·d/δv there (±0.005 in Φ)", "Φ where the fitted F = 0 (a bound)", "b", "A (chutes)", "A (gravity flows)", "gravity − chute ln offset, Φ 0.57–0.59", "d ln(g·d/δv)/d ln I at fixed Φ"]
do for [k = 1:8] {
  set title label[k]
  plot src u (column("x")):(column(name[k])):(column(name[k] . "_se")) w yerrorlines pt 7 lw 2 notitle
}
unset multiplot
