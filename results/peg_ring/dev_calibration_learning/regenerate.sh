# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010 (bls at the tolerance 0.02 that dev_rank_tolerance chooses): how the learned policies on contact_polar (the file's map) recover from K = 2, 3, 4 probes.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.bls.rank_tolerance=0.02 --set trials.insertions=20 --set 'table.checkpoints=[0,10,20]' --set 'sweep={"policy.type":["bls_rr","bls"],"policy.calibration_directions":[2,3,4]}'
