set terminal pngcairo size 1650,560 font 'Sans,10'
set output 'results/wiping_arm/nominal/plots/path-wiping_nominal_arm-seed1.png'
set datafile separator ','
col(s, d) = d > 0 ? 0xd62728 : (s == 1 ? 0x8c8c8c : (s == 2 ? 0xe6b000 : (s == 3 ? 0x1f5fbf : 0x2b2b2b)))
set multiplot layout 1,3 title 'wiping_nominal_arm (seed 1): table clean, 4 strokes, 0 recoveries' noenhanced
set key top left
set title '(a) pad path: skill 1 grey, skill 2 yellow, skill 3 blue, disturbance red'
set xlabel 'x (m)'
set ylabel 'y (m)'
set zlabel 'z (m)' rotate
set view 58, 35
set ticslevel 0
splot 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-path.csv' skip 1 using 2:3:4:(col($5,$6)) with lines lc rgb variable lw 2 notitle, NaN with lines lc rgb 0x8c8c8c lw 2 title 'skill 1 (transfer)', NaN with lines lc rgb 0xe6b000 lw 2 title 'skill 2 (leave / return)', NaN with lines lc rgb 0x1f5fbf lw 2 title 'skill 3 (stroke)', NaN with lines lc rgb 0xd62728 lw 2 title 'human disturbance'
set title '(b) top view: parts before (open) and after (filled), end line dashed'
set size ratio -1
set key bottom left
set arrow 1 from 0.75,-0.3 to 0.75,0.3 nohead dt 2 lc 'black'
set arrow 2 from 0.3,0 to 0.75,0 lw 2 lc rgb 0x4a90d9 filled
plot 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-path.csv' skip 1 using 2:3:(col($5,$6)) with lines lc rgb variable lw 1.5 notitle, 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-parts.csv' skip 1 using 1:2 with points pt 6 ps 1 lc 'dark-gray' title 'parts before', 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-parts.csv' skip 1 using 4:5 with points pt 7 ps 1 lc 'dark-green' title 'parts after'
unset arrow 1
unset arrow 2
set size noratio
set title '(c) normal force on the pad during strokes (true contact force)'
set xlabel 't (s)'
set ylabel 'F_n (N)'
set key top right
set yrange [0:25]
plot 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-path.csv' skip 1 using 1:($5 == 3 ? $7 : NaN) with lines lc rgb 0x1f5fbf title 'F_n (skill 3)', 10 with lines dt 2 lc 'black' title 'set force', 'results/wiping_arm/nominal/runs/wiping_nominal_arm-seed1-path.csv' skip 1 using 1:($6 > 0 ? 24 : NaN) with lines lw 6 lc rgb 0xd62728 title 'disturbance'
unset multiplot
