# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# The clips ablated in the paper's regime (K = 4), evaluation seeds 1-10, 50 insertions + the window: the
# reversal clip (reversal_step_ratio 0.5 = on, 1 = off) and the search-disk clip, each on and off, for bls and
# bls_rr with each input map. The success test does not use the disk (sensing.success_max_offset_m).
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --set trials.insertions=50 --set 'table.checkpoints=[0,10,20,50]' --set 'sweep={"policy.type":["bls","bls_rr"],"policy.inputs":["raw","tool_frame","contact_polar"],"policy.reversal_step_ratio":[1.0,0.5],"policy.search_disk_clip":[true,false]}'
scripts/ablation-table "$OUT" >"$OUT/ablations.md"
