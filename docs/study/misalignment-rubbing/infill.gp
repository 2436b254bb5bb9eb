# The objectives' largest relative validation errors against the number of
# training designs: the first hypercube, then each infill round (infill.csv,
# max_error_*, fractions), and the target (dashed).
# Written by `rotorsfd study`; rerun in this directory: gnuplot infill.gp
set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size 700,500 font "sans,11"
} else {
  set terminal png enhanced size 700,500
}
# rotorsfd draws into a temporary file (rsfd_png) and renames it when done
if (!exists("rsfd_png")) rsfd_png = 'infill.png'
set output rsfd_png
undefine rsfd_png
# the CSVs: comma-separated, one header line (skip 1); an empty field
# (a failed design's amplitudes) is missing and its row not drawn
set datafile separator comma
set grid lc rgb "#dddddd"
set title "misalignment-rubbing, reference model: validation error against the designs" noenhanced
set xlabel "training designs"
set ylabel "largest relative validation error (%)"
set logscale y
set format y "%g"
set key outside right top samplen 2
plot 10 with lines dt 2 lw 1.5 lc rgb "#555555" title "target", \
     'infill.csv' skip 1 using 1:($2 > 0 ? 100*$2 : NaN) with linespoints pt 7 ps 0.8 lw 2 lc rgb "#1f4e9c" title "1X" noenhanced, \
     'infill.csv' skip 1 using 1:($3 > 0 ? 100*$3 : NaN) with linespoints pt 7 ps 0.8 lw 2 lc rgb "#c03020" title "2X" noenhanced, \
     'infill.csv' skip 1 using 1:($4 > 0 ? 100*$4 : NaN) with linespoints pt 7 ps 0.8 lw 2 lc rgb "#2a9d3a" title "3X" noenhanced
