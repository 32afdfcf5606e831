set terminal pngcairo noenhanced size 900,560 font ',10'
set output 'results/peg_ring/pushed_guarded/plots/learning_curve.png'
set title 'Attempts to a successful insertion (mean, 95% CI across seeds)'
set xlabel 'insertions so far'
set ylabel 'attempts'
set key top right
set grid
set yrange [0:*]
set style fill transparent solid 0.2 noborder
plot 'results/peg_ring/pushed_guarded/plots/curve_0.dat' using 1:3:4 with filledcurves lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/curve_0.dat' using 1:2 with lines lw 2 lc 1 title 'bls', 'results/peg_ring/pushed_guarded/plots/paper_table2.dat' using 1:2 with linespoints pt 7 ps 1.2 lc rgb 'black' dt 2 title 'paper Table II'
set terminal pngcairo noenhanced size 900,560 font ',10'
set output 'results/peg_ring/pushed_guarded/plots/per_seed.png'
set title 'Attempts per seed (sliding mean over the table window)'
set xlabel 'insertions so far'
set ylabel 'attempts'
set key top right
set grid
set yrange [0:*]
plot 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 0 using 1:2 with lines lw 1 lc 1 title 'bls', 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 1 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 2 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 3 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 4 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 5 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 6 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 7 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 8 using 1:2 with lines lw 1 lc 1 notitle, 'results/peg_ring/pushed_guarded/plots/per_seed_0.dat' index 9 using 1:2 with lines lw 1 lc 1 notitle
set terminal pngcairo noenhanced size 640,640 font ',10'
set output 'results/peg_ring/pushed_guarded/plots/initial_offsets.png'
set title 'Initial insertion points (red) and calibration probes (blue), relative to the true centre'
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set size ratio -1
set grid
set xrange [-6:6]
set yrange [-6:6]
set object 1 circle at 0,0 size 1 fc rgb '#2ca02c' fs transparent solid 0.25 noborder
plot 'results/peg_ring/pushed_guarded/plots/starts.dat' using 1:2 with points pt 7 ps 0.5 lc rgb 'red' title 'start points', 'results/peg_ring/pushed_guarded/plots/probes.dat' using 1:2 with points pt 7 ps 1.5 lc rgb 'blue' title 'calibration probes'
set terminal pngcairo noenhanced size 640,640 font ',10'
set output 'results/peg_ring/pushed_guarded/plots/attempt_paths.png'
set title 'Attempt paths of successful trials, relative to the true centre (green: clearance)'
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set size ratio -1
set grid
set xrange [-6:6]
set yrange [-6:6]
set object 1 circle at 0,0 size 1 fc rgb '#2ca02c' fs transparent solid 0.25 noborder
plot for [i=0:3] 'results/peg_ring/pushed_guarded/plots/paths.dat' index i using 1:2 with linespoints pt 7 lw 1.5 title sprintf('trial %d', i+1)
