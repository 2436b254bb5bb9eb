# The surrogates of the outputs against the simulation: the training designs
# at their leave-one-out predictions (designs.csv, loo_*) and the validation
# designs (validation.csv, pred_*). Designs whose status is not "ok" are
# left out; so are values <= 0, which the log axes cannot show.
# Written by `rotorsfd study`; rerun in this directory: gnuplot surrogate.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1200,500 font "sans,11"
} else {
  set terminal png enhanced size 1200,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'surrogate.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 1,3 title "normal, reference model" noenhanced
set size square
# a surrogate is seldom far above the simulation: the top left is free
set key top left Left reverse samplen 1
set title "1X" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [6.86482:22.3858]
set format x "%g"
set xtics (7, 8, 9, 10, 20)
set logscale y
set yrange [6.86482:22.3858]
set format y "%g"
set ytics (7, 8, 9, 10, 20)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(5) eq "ok" ? $6*1e+06 : NaN):($9*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(5) eq "ok" ? $6*1e+06 : NaN):($9*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "2X" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [1.16109e-05:0.270863]
set format x "%g"
set xtics autofreq
set logscale y
set yrange [1.16109e-05:0.270863]
set format y "%g"
set ytics autofreq
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(5) eq "ok" ? $7*1e+06 : NaN):($10*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(5) eq "ok" ? $7*1e+06 : NaN):($10*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "3X" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [3.70499e-05:0.0509464]
set format x "%g"
set xtics autofreq
set logscale y
set yrange [3.70499e-05:0.0509464]
set format y "%g"
set ytics autofreq
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(5) eq "ok" ? $8*1e+06 : NaN):($11*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(5) eq "ok" ? $8*1e+06 : NaN):($11*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
unset multiplot
