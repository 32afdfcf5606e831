# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
"$HARNESS" run experiments/peg_ring_pushed.json --out "$OUT" --jobs 2 --quiet --set policy.type=spiral --set trials.insertions=15 --set 'table.checkpoints=[0,5,10]'
"$HARNESS" plot "$OUT" >/dev/null
