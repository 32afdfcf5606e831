# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010: the paper-regime calibration (how many probes K) chosen on the frozen model.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.type=bls_frozen --set trials.insertions=5 --set 'table.checkpoints=[0,5]' --set 'sweep={"policy.inputs":["raw","contact_polar"],"policy.calibration_directions":[2,3,4,8]}'
