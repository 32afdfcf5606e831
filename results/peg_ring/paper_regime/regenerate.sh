# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The headline (`make run`'s experiment): the paper's regime, one group per policy, evaluation seeds 1-10.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet
"$HARNESS" plot "$OUT" >/dev/null
# |p* - c| and, for the groups that locate the centre, |h - c| and the seconds locating took (labels.md).
scripts/label-error "$OUT" >"$OUT/labels.md"
