# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The pushed profile with the cell's disturbance guard: an attempt whose flange was more than 0.3 mm off its
# commanded xy when the guard tripped is not learned (sensing.disturbance_tracking_m).
"$HARNESS" run experiments/peg_ring_pushed.json --out "$OUT" --jobs 2 --quiet --set sensing.disturbance_tracking_m=0.0003
"$HARNESS" plot "$OUT" >/dev/null
