# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010 (bls at the tolerance 0.02 that dev_rank_tolerance chooses): the input map of the learned policies, in the paper's regime (K = 4).
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.bls.rank_tolerance=0.02 --set trials.insertions=20 --set 'table.checkpoints=[0,10,20]' --set 'sweep={"policy.type":["bls_rr","bls"],"policy.inputs":["raw","tool_frame","contact_polar"]}'
