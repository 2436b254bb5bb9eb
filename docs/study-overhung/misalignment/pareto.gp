# The Pareto front of the predicted objectives, projected pairwise, with
# the chosen design (chosen = 1). Data: pareto.csv (each output in its unit).
# Written by `rotorsfd study`; rerun in this directory: gnuplot pareto.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 600,500 font "sans,11"
} else {
  set terminal png enhanced size 600,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'pareto.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 1,1 title "misalignment, examples/models/overhung.json" noenhanced
set size square
set key bmargin center horizontal samplen 1
set title "Pareto front: 1X and ground" noenhanced
set xlabel "predicted 1X (µm)" noenhanced
set ylabel "predicted ground (N)" noenhanced
set logscale x
set xrange [12.2574:21.1112]
set format x "%g"
set xtics (20)
set logscale y
set yrange [272.167:468.972]
set format y "%g"
set ytics (300, 400)
plot 'pareto.csv' skip 1 using ($3*1e+06):($4*1) with points pt 7 ps 0.7 lc rgb "#1f4e9c" title "front", \
     'pareto.csv' skip 1 using ($9 == 1 ? $3*1e+06 : NaN):($4*1) with points pt 6 ps 2.5 lw 2 lc rgb "#c03020" title "chosen design"
unset multiplot
