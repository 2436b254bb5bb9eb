# The Pareto front of the predicted objectives, projected pairwise, with
# the chosen design (chosen = 1). Data: pareto.csv (each output in its unit).
# Written by `rotorsfd study`; rerun in this directory: gnuplot pareto.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1200,500 font "sans,11"
} else {
  set terminal png enhanced size 1200,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'pareto.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 1,3 title "misalignment-rubbing, reference model" noenhanced
set size square
set key bmargin center horizontal samplen 1
set title "Pareto front: 1X and 2X" noenhanced
set xlabel "predicted 1X (µm)" noenhanced
set ylabel "predicted 2X (µm)" noenhanced
set logscale x
set xrange [8.10055:17.8092]
set format x "%g"
set xtics (9, 10)
set logscale y
set yrange [0.392036:1.14674]
set format y "%g"
set ytics (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1)
plot 'pareto.csv' skip 1 using ($4*1e+06):($5*1e+06) with points pt 7 ps 0.7 lc rgb "#1f4e9c" title "front", \
     'pareto.csv' skip 1 using ($7 == 1 ? $4*1e+06 : NaN):($5*1e+06) with points pt 6 ps 2.5 lw 2 lc rgb "#c03020" title "chosen design"
set title "Pareto front: 1X and 3X" noenhanced
set xlabel "predicted 1X (µm)" noenhanced
set ylabel "predicted 3X (µm)" noenhanced
set logscale x
set xrange [8.10055:17.8092]
set format x "%g"
set xtics (9, 10)
set logscale y
set yrange [0.00047312:0.0306625]
set format y "%g"
set ytics (0.0005, 0.001, 0.002, 0.005, 0.01, 0.02)
plot 'pareto.csv' skip 1 using ($4*1e+06):($6*1e+06) with points pt 7 ps 0.7 lc rgb "#1f4e9c" title "front", \
     'pareto.csv' skip 1 using ($7 == 1 ? $4*1e+06 : NaN):($6*1e+06) with points pt 6 ps 2.5 lw 2 lc rgb "#c03020" title "chosen design"
set title "Pareto front: 2X and 3X" noenhanced
set xlabel "predicted 2X (µm)" noenhanced
set ylabel "predicted 3X (µm)" noenhanced
set logscale x
set xrange [0.392036:1.14674]
set format x "%g"
set xtics (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1)
set logscale y
set yrange [0.00047312:0.0306625]
set format y "%g"
set ytics (0.0005, 0.001, 0.002, 0.005, 0.01, 0.02)
plot 'pareto.csv' skip 1 using ($5*1e+06):($6*1e+06) with points pt 7 ps 0.7 lc rgb "#1f4e9c" title "front", \
     'pareto.csv' skip 1 using ($7 == 1 ? $5*1e+06 : NaN):($6*1e+06) with points pt 6 ps 2.5 lw 2 lc rgb "#c03020" title "chosen design"
unset multiplot
