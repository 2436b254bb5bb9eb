# Orbits and phase portraits of the response station, before (top) and
# after (bottom). Data: phase_before.csv, phase_after.csv, the
# records' last revolutions (t, x, y, vx, vy in s, m, m, m/s, m/s).
# Written by `rotorsfd study`; rerun in this directory: gnuplot phase.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1000,900 font "sans,11"
} else {
  set terminal png enhanced size 1000,900
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'phase.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
# the lines use every step-th row (the records have 640 and 1280 rows; 1:
# all rows); the points are every rev-th row from the first, once per
# revolution (a Poincare section: a few points periodic, a closed curve
# or cloud quasi-periodic), each record at its own step
step = 1
rev0 = 64
rev1 = 128
set multiplot layout 2,2 title "normal, examples/models/overhung.json: orbits and phase portraits (dots: once per revolution)" noenhanced
unset key
# the data's ranges and a margin, so that dots on the extremes stay visible
set autoscale fix
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
set title "before (the state's start design): orbit"
set size ratio -1
set xlabel "x (µm)"
set ylabel "y (µm)"
plot 'phase_before.csv' skip 1 every step using ($2*1e6):($3*1e6) with lines lc rgb "#1f4e9c" title "orbit", \
     'phase_before.csv' skip 1 every rev0 using ($2*1e6):($3*1e6) with points pt 7 ps 0.7 lc rgb "#c03020" title "once per revolution"
set size noratio
set title "before (the state's start design): phase portrait of y"
set xlabel "y (µm)"
set ylabel "dy/dt (mm/s)"
plot 'phase_before.csv' skip 1 every step using ($3*1e6):($5*1e3) with lines lc rgb "#1f4e9c" title "y, dy/dt", \
     'phase_before.csv' skip 1 every rev0 using ($3*1e6):($5*1e3) with points pt 7 ps 0.7 lc rgb "#c03020" title "once per revolution"
set title "after (optimum): orbit"
set size ratio -1
set xlabel "x (µm)"
set ylabel "y (µm)"
plot 'phase_after.csv' skip 1 every step using ($2*1e6):($3*1e6) with lines lc rgb "#1f4e9c" title "orbit", \
     'phase_after.csv' skip 1 every rev1 using ($2*1e6):($3*1e6) with points pt 7 ps 0.7 lc rgb "#c03020" title "once per revolution"
set size noratio
set title "after (optimum): phase portrait of y"
set xlabel "y (µm)"
set ylabel "dy/dt (mm/s)"
plot 'phase_after.csv' skip 1 every step using ($3*1e6):($5*1e3) with lines lc rgb "#1f4e9c" title "y, dy/dt", \
     'phase_after.csv' skip 1 every rev1 using ($3*1e6):($5*1e3) with points pt 7 ps 0.7 lc rgb "#c03020" title "once per revolution"
unset multiplot
