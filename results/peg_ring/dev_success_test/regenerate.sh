# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010: the success test's constants re-checked, h2 (sensing.success_threshold_n) x the
# depth check (sensing.success_depth_m, 0 = the force rule alone), frozen K = 8 raw model (the K = 8 experiment),
# 20 insertions + the window: detection TP/FP/TN/FN against the ground truth.
"$HARNESS" run experiments/peg_ring.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.type=bls_frozen --set trials.insertions=20 --set 'table.checkpoints=[0,10,20]' --set 'sweep={"sensing.success_threshold_n":[1.5,2.0,2.5],"sensing.success_depth_m":[0.0,0.0015]}'
