# The surrogates' outputs along each variable, the others held at the
# optimum (dashed line; optimum.csv); a column per variable, a row per
# unit of the outputs. Data: sensitivity_<variable>.csv (the value in the
# variable's SI unit, then each output's prediction in its own).
# Written by `rotorsfd study`; rerun in this directory: gnuplot sensitivity.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 800,1500 font "sans,11"
} else {
  set terminal png enhanced size 800,1500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'sensitivity.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 3,2 title "normal, examples/models/overhung.json" noenhanced
set key bmargin center horizontal samplen 2
set ylabel "predicted amplitude (µm)" noenhanced
set title "along the sfd1.clearance" noenhanced
set xlabel "sfd1.clearance (µm)" noenhanced
unset logscale x
set xrange [*:*]
set autoscale xfix
set format x "%g"
set xtics autofreq
set logscale y
set yrange [0.002972:22.0013]
set format y "%g"
set ytics autofreq
set arrow 1 from 41.12886779, graph 0 to 41.12886779, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 41.12886779, graph 0.04 left offset 0.5,0
plot 'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($2*1e+06) with lines lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($5*1e+06) with lines lw 2 lc rgb "#e08000" title "2X" noenhanced, \
     'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($6*1e+06) with lines lw 2 lc rgb "#7b3294" title "orbit1X@Md" noenhanced
unset arrow 1
unset label 1
set title "along the cage1.stiffness" noenhanced
set xlabel "cage1.stiffness (MN/m)" noenhanced
set logscale x
set xrange [0.6:10]
set format x "%g"
set xtics (1, 2, 5, 10)
set logscale y
set yrange [0.0272004:21.2508]
set format y "%g"
set ytics autofreq
set arrow 1 from 3.391815214, graph 0 to 3.391815214, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 3.391815214, graph 0.04 right offset -0.5,0
plot 'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($2*1e+06) with lines lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($5*1e+06) with lines lw 2 lc rgb "#e08000" title "2X" noenhanced, \
     'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($6*1e+06) with lines lw 2 lc rgb "#7b3294" title "orbit1X@Md" noenhanced
unset arrow 1
unset label 1
set ylabel "predicted value (N)" noenhanced
set title "along the sfd1.clearance" noenhanced
set xlabel "sfd1.clearance (µm)" noenhanced
unset logscale x
set xrange [*:*]
set autoscale xfix
set format x "%g"
set xtics autofreq
set logscale y
set yrange [19.8878:424.859]
set format y "%g"
set ytics (20, 50, 100, 200)
set arrow 1 from 41.12886779, graph 0 to 41.12886779, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 41.12886779, graph 0.04 left offset 0.5,0
plot 'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($3*1) with lines lw 2 lc rgb "#c03020" title "ground" noenhanced, \
     'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($7*1) with lines lw 2 lc rgb "#008080" title "force@bearing1" noenhanced
unset arrow 1
unset label 1
set title "along the cage1.stiffness" noenhanced
set xlabel "cage1.stiffness (MN/m)" noenhanced
set logscale x
set xrange [0.6:10]
set format x "%g"
set xtics (1, 2, 5, 10)
set logscale y
set yrange [27.8083:414.687]
set format y "%g"
set ytics (50, 100, 200)
set arrow 1 from 3.391815214, graph 0 to 3.391815214, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 3.391815214, graph 0.04 right offset -0.5,0
plot 'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($3*1) with lines lw 2 lc rgb "#c03020" title "ground" noenhanced, \
     'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($7*1) with lines lw 2 lc rgb "#008080" title "force@bearing1" noenhanced
unset arrow 1
unset label 1
set ylabel "predicted value" noenhanced
set title "along the sfd1.clearance" noenhanced
set xlabel "sfd1.clearance (µm)" noenhanced
unset logscale x
set xrange [*:*]
set autoscale xfix
set format x "%g"
set xtics autofreq
set logscale y
set yrange [0.0166755:0.0726764]
set format y "%g"
set ytics (0.02, 0.03, 0.04, 0.05, 0.06, 0.07)
set arrow 1 from 41.12886779, graph 0 to 41.12886779, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 41.12886779, graph 0.04 left offset 0.5,0
plot 'sensitivity_sfd1_clearance.csv' skip 1 using ($1*1e+06):($4*1) with lines lw 2 lc rgb "#2a9d3a" title "eps" noenhanced
unset arrow 1
unset label 1
set title "along the cage1.stiffness" noenhanced
set xlabel "cage1.stiffness (MN/m)" noenhanced
set logscale x
set xrange [0.6:10]
set format x "%g"
set xtics (1, 2, 5, 10)
set logscale y
set yrange [0.02961:0.0836136]
set format y "%g"
set ytics (0.03, 0.04, 0.05, 0.06, 0.07, 0.08)
set arrow 1 from 3.391815214, graph 0 to 3.391815214, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 3.391815214, graph 0.04 right offset -0.5,0
plot 'sensitivity_cage1_stiffness.csv' skip 1 using ($1*1e-06):($4*1) with lines lw 2 lc rgb "#2a9d3a" title "eps" noenhanced
unset arrow 1
unset label 1
unset multiplot
