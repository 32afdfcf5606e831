# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The wiping experiment disturbed on the 7-DoF URDF arm (experiments/wiping/disturbed_arm.json: worlds/robots/arm7.json) over
# ten part layouts (seeds 1-10), two runs at a time; lean run logs (no tick trace, no per-frame detections, the
# path every 1 s) so the folder stays small. About 3 min of CPU.
"$HARNESS" run experiments/wiping/disturbed_arm.json --seeds 1..10 --jobs 2 --set log.tick_trace=false --set log.detections=false --set path_sample_period_s=1.0 --out "$OUT" --quiet
