# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The nominal wiping experiment over the depth camera's noise x resolution (3 x 3 cells, seeds 1-3 each, lean
# run logs), two runs at a time. About 4 min of CPU.
"$HARNESS" run experiments/wiping/camera_sweep.json --jobs 2 --out "$OUT" --quiet
