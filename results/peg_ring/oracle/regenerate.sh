# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
"$HARNESS" run experiments/peg_ring.json --out "$OUT" --jobs 2 --quiet --set policy.type=oracle
"$HARNESS" plot "$OUT" >/dev/null
