# The accuracy study's plot: relative error in g against CPU seconds, every knob (ngf-study accuracy writes
# the .dat files beside it: "x y 0", or "x |shift| lo hi" for the series' law shifts with their error bars).
set terminal pngcairo size 1000,700 font ",11"
set output "accuracy-cost.png"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "cost, CPU seconds (LAMMPS for the run knobs, our tools for the analysis knobs)"
set ylabel "relative error in g (see the tables for each knob's definition)"
set key outside right
set grid
plot "frames-stride.dat" u 1:2 w lp pt 7 t "frames: interval (same window)", \
     "frames-window.dat" u 1:2 w lp pt 5 t "frames: window length", \
     "kappa-planar-V1.dat" u 1:2:3:4 w yerrorlines pt 9 t "stiffness (planar)", \
     "kappa-gravity-P1-V1.dat" u 1:2:3:4 w yerrorlines pt 11 t "stiffness (gravity)", \
     "height.dat" u 1:2:3:4 w yerrorlines pt 13 t "box height", \
     "width.dat" u 1:2:3:4 w yerrorlines pt 15 t "box width", \
     "layers.dat" u 1:2 w lp pt 4 t "layer width", \
     "pde-newton.dat" u 1:2 w lp pt 6 t "PDE grid, Newton", \
     "pde-transient.dat" u 1:2 w lp pt 8 t "PDE grid, transient"
