# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010: Greville's branch tolerance (bls.rank_tolerance) for `bls` on contact_polar in
# the paper's regime, and how often each branch of eq. 19 is taken (branches.md: new-direction rows of all
# learned rows, summed over the seeds, from the runs' logs).
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.type=bls --set trials.insertions=50 --set 'table.checkpoints=[0,10,20,50]' --set 'sweep={"policy.bls.rank_tolerance":[1e-8,1e-6,1e-4,1e-3,1e-2,0.02,0.1]}'
{
  echo "| rank_tolerance | learned rows | new-direction branch | in-span branch |"
  echo "|---|---|---|---|"
  for t in 1e-08 1e-06 0.0001 0.001 0.01 0.02 0.1; do
    f=$(ls "$OUT"/runs/ | grep -F "rank_tolerance=$t-" | sed "s|^|$OUT/runs/|")
    # the last trial of each run: model samples (K calibration rows + learned rows) and new directions so far
    rows=0 newd=0
    for run in $f; do
      last=$(grep '"record":"trial"' "$run" | tail -1)
      s=$(echo "$last" | jq '.model_samples - 4')
      n=$(echo "$last" | jq '.model_new_directions // 0')
      rows=$((rows + s)); newd=$((newd + n))
    done
    echo "| $t | $rows | $newd | $((rows - newd)) |"
  done
} >"$OUT/branches.md"
