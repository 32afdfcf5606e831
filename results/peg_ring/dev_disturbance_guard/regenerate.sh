# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010: the disturbance guard's threshold (0.3 mm of xy tracking error at the guard's trip)
# on the pushed profile (a push every 4th insertion from the 3rd) and without pushes (the push's first
# insertion moved beyond the run), 20 insertions + the window; guard.md counts the flagged attempts and gives the
# tracking error at the trip of the pushed first attempts (smallest) and of all other attempts (largest), in mm.
"$HARNESS" run experiments/peg_ring_pushed.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set trials.insertions=20 --set 'table.checkpoints=[0,10,20]' --set sensing.disturbance_tracking_m=0.0003 --set 'sweep={"disturbances.0.first":[2,1000]}'
{
  echo "| group | pushes | flagged attempts | flagged first attempts of pushed insertions | tracking at the trip: pushed first attempts, smallest | all other attempts, largest |"
  echo "|---|---|---|---|---|---|"
  for g in 2 1000; do
    f=$(ls "$OUT"/runs/*first=$g-seed*.jsonl)
    pushes=$(cat $f | grep '"record":"trial"' | jq '.disturbances | length' | paste -sd+ | bc)
    flagged=$(cat $f | grep '"record":"trial"' | jq '[.attempt_log[] | select(.disturbed == true)] | length' | paste -sd+ | bc)
    hit=$(cat $f | grep '"record":"trial"' | jq 'select((.disturbances | length) > 0) | [.attempt_log[0] | select(.disturbed == true)] | length' | paste -sd+ | bc)
    lo=$(cat $f | grep '"record":"trial"' | jq -s '[.[] | select((.disturbances | length) > 0) | .attempt_log[0].tracking_at_contact_m // 0] | (min // 0) * 1e6 | round / 1000')
    hi=$(cat $f | grep '"record":"trial"' | jq -s '[.[] | (if (.disturbances | length) > 0 then .attempt_log[1:] else .attempt_log end) | .[] | (.tracking_at_contact_m // 0)] | (max // 0) * 1e6 | round / 1000')
    echo "| disturbances.0.first=$g | $pushes | $flagged | ${hit:-0} | $lo | $hi |"
  done
} >"$OUT/guard.md"
