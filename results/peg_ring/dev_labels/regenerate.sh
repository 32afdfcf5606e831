# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010, the paper's regime (K = 4): the paper's labels (p*) against the located centre
# (policy.relabel located_centre) for the three learned groups of experiments/peg_ring_paper.json, 50 insertions;
# rr_polar_located_budget40: the same with a 40-attempt budget (is insertion 10 limited by insertions that run
# out of budget and so teach nothing?). labels.md: |p* - c| and |h - c| over the successes, the simulated seconds
# locating took, the insertions 0-9 that ran out of budget (scripts/label-error, before the logs are pruned).
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set trials.insertions=50 --set 'table.checkpoints=[0,10,20,50]' --set 'sweep={"groups":[{"name":"rr_polar_paper","policy.type":"bls_rr","policy.inputs":"contact_polar"},{"name":"rr_polar_located","policy.type":"bls_rr","policy.inputs":"contact_polar","policy.relabel":"located_centre"},{"name":"bls_polar_paper","policy.type":"bls","policy.inputs":"contact_polar"},{"name":"bls_polar_located","policy.type":"bls","policy.inputs":"contact_polar","policy.relabel":"located_centre"},{"name":"bls_raw_paper","policy.type":"bls","policy.inputs":"raw"},{"name":"bls_raw_located","policy.type":"bls","policy.inputs":"raw","policy.relabel":"located_centre"},{"name":"rr_polar_located_budget40","policy.type":"bls_rr","policy.inputs":"contact_polar","policy.relabel":"located_centre","trials.max_attempts":40}]}'
scripts/label-error "$OUT" >"$OUT/labels.md"
