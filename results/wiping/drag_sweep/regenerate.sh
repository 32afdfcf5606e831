# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# One human drag during stroke 1 over distance x duration (3 x 3 cells, seeds 1-3 each, lean run logs), two
# runs at a time. About 3 min of CPU.
"$HARNESS" run experiments/wiping/drag_sweep.json --jobs 2 --out "$OUT" --quiet
