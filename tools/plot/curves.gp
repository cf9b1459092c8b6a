# Return and success ratio of one run against env steps and wall time (what `mmrl plot` draws;
# `mmrl plot` writes a run-specific copy of this into the run directory).
# Usage: gnuplot -e "run='runs/NAME'" tools/plot/curves.gp   -> runs/NAME/curves.png, curves.svg
if (!exists("run")) run = 'runs/plane'
csv = run.'/log.csv'
set datafile separator ','
set grid
set key bottom right
do for [term in "png svg"] {
  if (term eq "png") { set terminal pngcairo size 1400,900 font 'Sans,11'; set output run.'/curves.png' } \
  else { set terminal svg size 1400,900 dynamic font 'Sans,11'; set output run.'/curves.svg' }
  set multiplot layout 2,2 title 'PPO + motion matching: plane task'
  set title 'return vs steps'; set xlabel 'env steps'; set ylabel 'mean episode return'; set autoscale y
  plot csv skip 1 using 2:4 with lines lw 2 title run
  set title 'return vs wall time'; set xlabel 'wall time (s)'
  plot csv skip 1 using 3:4 with lines lw 2 title run
  set title 'success vs steps'; set xlabel 'env steps'; set ylabel 'success ratio'; set yrange [0:1.05]
  plot csv skip 1 using 2:5 with lines lw 2 title run
  set title 'success vs wall time'; set xlabel 'wall time (s)'
  plot csv skip 1 using 3:5 with lines lw 2 title run
  unset multiplot
  set autoscale y
}
set output
