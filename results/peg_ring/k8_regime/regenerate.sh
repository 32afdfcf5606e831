# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The second table: the headline's groups with the 8 calibration probes of experiments/peg_ring.json (a good
# initial model), evaluation seeds 1-10.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --set policy.calibration_directions=8
"$HARNESS" plot "$OUT" >/dev/null
