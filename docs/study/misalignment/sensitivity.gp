# The surrogates' outputs along each variable, the others held at the
# optimum (dashed line; optimum.csv); a column per variable, a row per
# unit of the outputs. Data: sensitivity_<variable>.csv (the value in the
# variable's SI unit, then each output's prediction in its own).
# Written by `rotorsfd study`; rerun in this directory: gnuplot sensitivity.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 1200,500 font "sans,11"
} else {
  set terminal png enhanced size 1200,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'sensitivity.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set multiplot layout 1,3 title "misalignment, reference model" noenhanced
set key bmargin center horizontal samplen 2
set ylabel "predicted amplitude (µm)" noenhanced
set title "along the clearance C_S" noenhanced
set xlabel "C_S (µm)" noenhanced
unset logscale x
set xrange [*:*]
set autoscale xfix
set format x "%g"
set xtics autofreq
set logscale y
set yrange [8.08508e-05:15.492]
set format y "%g"
set ytics autofreq
set arrow 1 from 163.3413648, graph 0 to 163.3413648, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 163.3413648, graph 0.04 right offset -0.5,0
plot 'sensitivity_cs.csv' skip 1 using ($1*1e+06):($2*1e+06) with lines lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'sensitivity_cs.csv' skip 1 using ($1*1e+06):($3*1e+06) with lines lw 2 lc rgb "#c03020" title "2X" noenhanced, \
     'sensitivity_cs.csv' skip 1 using ($1*1e+06):($4*1e+06) with lines lw 2 lc rgb "#2a9d3a" title "3X" noenhanced
unset arrow 1
unset label 1
set title "along the stiffness K_a" noenhanced
set xlabel "K_a (MN/m)" noenhanced
set logscale x
set xrange [0.6:10]
set format x "%g"
set xtics (1, 2, 5, 10)
set logscale y
set yrange [7.18743e-05:18.5302]
set format y "%g"
set ytics autofreq
set arrow 1 from 0.600000002, graph 0 to 0.600000002, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 0.600000002, graph 0.04 left offset 0.5,0
plot 'sensitivity_ka.csv' skip 1 using ($1*1e-06):($2*1e+06) with lines lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'sensitivity_ka.csv' skip 1 using ($1*1e-06):($3*1e+06) with lines lw 2 lc rgb "#c03020" title "2X" noenhanced, \
     'sensitivity_ka.csv' skip 1 using ($1*1e-06):($4*1e+06) with lines lw 2 lc rgb "#2a9d3a" title "3X" noenhanced
unset arrow 1
unset label 1
set title "along the viscosity μ_s" noenhanced
set xlabel "μ_s (Pa s)" noenhanced
set logscale x
set xrange [0.005:0.05]
set format x "%g"
set xtics (0.005, 0.01, 0.02, 0.05)
set logscale y
set yrange [0.000109079:13.9003]
set format y "%g"
set ytics autofreq
set arrow 1 from 0.005, graph 0 to 0.005, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555"
set label 1 "optimum" at first 0.005, graph 0.04 left offset 0.5,0
plot 'sensitivity_mu.csv' skip 1 using ($1*1):($2*1e+06) with lines lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'sensitivity_mu.csv' skip 1 using ($1*1):($3*1e+06) with lines lw 2 lc rgb "#c03020" title "2X" noenhanced, \
     'sensitivity_mu.csv' skip 1 using ($1*1):($4*1e+06) with lines lw 2 lc rgb "#2a9d3a" title "3X" noenhanced
unset arrow 1
unset label 1
unset multiplot
