# Amplitude spectra of the response before and after the optimisation.
# Data: spectrum_before.csv, spectrum_after.csv (order, amplitude in m).
# Written by `rotorsfd study`; rerun in this directory: gnuplot spectra.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1200,500 font "sans,11"
} else {
  set terminal png enhanced size 1200,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'spectra.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set title "misalignment-rubbing, reference model: amplitude spectra, y direction" noenhanced
# the largest amplitude of the two spectra (m); the axis shows 7 decades
# under it, and smaller values (zeros too) are drawn at its floor so that
# the lines do not break
top = 1.373952967e-05
floor = top * 1e-7
clip(a) = a > floor ? a : floor
set xlabel "frequency / shaft frequency (order)"
set ylabel "amplitude (m)"
set xrange [0:6.25]
set xtics 1
set mxtics 4
set logscale y
set format y "10^{%L}"
set yrange [floor:top * 5]
set key top right opaque box
set arrow from 1, graph 0 to 1, graph 1 nohead dt 2 lc rgb "#888888"
set label "1X" at first 1, graph 0.96 left offset 0.4,0
set arrow from 2, graph 0 to 2, graph 1 nohead dt 2 lc rgb "#888888"
set label "2X" at first 2, graph 0.96 left offset 0.4,0
set arrow from 3, graph 0 to 3, graph 1 nohead dt 2 lc rgb "#888888"
set label "3X" at first 3, graph 0.96 left offset 0.4,0
# the VC line of the bearing
set arrow from 2.8, graph 0 to 2.8, graph 1 nohead dt 3 lw 1.5 lc rgb "#e08000"
set label "VC" at first 2.8, graph 0.89 right offset -0.4,0 tc rgb "#e08000"
plot 'spectrum_before.csv' skip 1 using 1:(clip($2)) with lines lw 1.2 lc rgb "#c03020" title "before (the state's start design)", \
     'spectrum_after.csv' skip 1 using 1:(clip($2)) with lines lw 1.5 lc rgb "#1f4e9c" title "after (optimum)"
