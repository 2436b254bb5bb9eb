# The surrogates of the outputs against the simulation: the training designs
# at their leave-one-out predictions (designs.csv, loo_*) and the validation
# designs (validation.csv, pred_*). Designs whose status is not "ok" are
# left out; so are values <= 0, which the log axes cannot show.
# Written by `rotorsfd study`; rerun in this directory: gnuplot surrogate.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1200,1000 font "sans,11"
} else {
  set terminal png enhanced size 1200,1000
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'surrogate.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 2,3 title "misalignment, examples/models/overhung.json" noenhanced
set size square
# a surrogate is seldom far above the simulation: the top left is free
set key top left Left reverse samplen 1
set title "1X" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [10.6184:25.8193]
set format x "%g"
set xtics (20)
set logscale y
set yrange [10.6184:25.8193]
set format y "%g"
set ytics (20)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $5*1e+06 : NaN):($11*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $5*1e+06 : NaN):($11*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "ground" noenhanced
set xlabel "simulated value (N)" noenhanced
set ylabel "surrogate prediction (N)" noenhanced
set logscale x
set xrange [236.017:550.934]
set format x "%g"
set xtics (300, 400, 500)
set logscale y
set yrange [236.017:550.934]
set format y "%g"
set ytics (300, 400, 500)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $6*1 : NaN):($12*1) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $6*1 : NaN):($12*1) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "eps" noenhanced
set xlabel "simulated value" noenhanced
set ylabel "surrogate prediction" noenhanced
set logscale x
set xrange [0.0150079:0.136663]
set format x "%g"
set xtics (0.02, 0.05, 0.1)
set logscale y
set yrange [0.0150079:0.136663]
set format y "%g"
set ytics (0.02, 0.05, 0.1)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $7*1 : NaN):($13*1) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $7*1 : NaN):($13*1) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "2X" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [1.77687:4.39918]
set format x "%g"
set xtics (2, 3, 4)
set logscale y
set yrange [1.77687:4.39918]
set format y "%g"
set ytics (2, 3, 4)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $8*1e+06 : NaN):($14*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $8*1e+06 : NaN):($14*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "orbit1X@Md" noenhanced
set xlabel "simulated amplitude (µm)" noenhanced
set ylabel "surrogate prediction (µm)" noenhanced
set logscale x
set xrange [10.6173:25.8196]
set format x "%g"
set xtics (20)
set logscale y
set yrange [10.6173:25.8196]
set format y "%g"
set ytics (20)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $9*1e+06 : NaN):($15*1e+06) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $9*1e+06 : NaN):($15*1e+06) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
set title "force@bearing1" noenhanced
set xlabel "simulated value (N)" noenhanced
set ylabel "surrogate prediction (N)" noenhanced
set logscale x
set xrange [16.3299:74.5912]
set format x "%g"
set xtics (20, 30, 40, 50, 60, 70)
set logscale y
set yrange [16.3299:74.5912]
set format y "%g"
set ytics (20, 30, 40, 50, 60, 70)
plot x with lines dt 2 lc rgb "#555555" title "y = x", \
     'designs.csv' skip 1 using (strcol(4) eq "ok" ? $10*1 : NaN):($16*1) with points pt 7 ps 0.6 lc rgb "#999999" title "training (leave-one-out)", \
     'validation.csv' skip 1 using (strcol(4) eq "ok" ? $10*1 : NaN):($16*1) with points pt 7 ps 1.2 lc rgb "#c03020" title "validation"
unset label 1
unset multiplot
