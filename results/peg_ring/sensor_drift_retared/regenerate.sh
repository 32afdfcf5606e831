# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The sensor-drift profile with a re-tare when unloaded: the mean of the first 10 ms of every insertion (the
# peg hanging still above its start point) is subtracted from that insertion's readings (sensing.retare_s).
"$HARNESS" run experiments/peg_ring_sensor_drift.json --out "$OUT" --jobs 2 --quiet --set sensing.retare_s=0.01
"$HARNESS" plot "$OUT" >/dev/null
