# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
"$HARNESS" run experiments/peg_ring_policies.json --out "$OUT" --jobs 2 --quiet --set 'sweep={"policy.type":["spiral","random"]}' --set trials.insertions=20 --set 'table.checkpoints=[0,5,10,20]'
"$HARNESS" plot "$OUT" >/dev/null
