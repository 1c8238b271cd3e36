# The SemanticKITTI colour legend as a PNG, from legend.dat (written by
# `cndt labels --format tsv`: id, name, group, r, g, b). Run by
# make-legend.sh:  gnuplot -e "data='legend.dat'; out='legend.png'" legend.gp
if (!exists("data")) data = 'legend.dat'
if (!exists("out")) out = 'legend.png'

stats data using 1 nooutput
n = STATS_records
columns = 2
rows = ceil(n / real(columns))

set terminal pngcairo size 760, 52 + 22 * rows font "DejaVu Sans,10" background rgb "white"
set output out
unset key
unset border
unset tics
set lmargin at screen 0.01
set rmargin at screen 0.99
set tmargin at screen 1 - 30.0 / (52 + 22 * rows)
set bmargin at screen 12.0 / (52 + 22 * rows)
set xrange [0:columns]
set yrange [rows:0]
set title "SemanticKITTI label colours (cndt export --color label)" font ",11"

# Record i (0-based, table order) goes to column i / rows, row i % rows.
col(i) = floor(i / rows)
row(i) = i - col(i) * rows
rgb(r, g, b) = int(r) * 65536 + int(g) * 256 + int(b)

plot data using (col($0) + 0.06):(row($0) + 0.5):(0.045):(0.38):(rgb($4, $5, $6)) \
       with boxxyerror fillstyle solid 1.0 border lc rgb "#444444" lc rgb variable, \
     '' using (col($0) + 0.13):(row($0) + 0.5):(sprintf("%3d  %s  (%s)", $1, strcol(2), strcol(3))) \
       with labels left font ",10"
