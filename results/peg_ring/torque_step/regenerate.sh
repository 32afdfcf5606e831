# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
"$HARNESS" run experiments/peg_ring.json --out "$OUT" --jobs 2 --quiet --set policy.type=torque_direction --set trials.insertions=20 --set 'table.checkpoints=[0,5,10,20]' --set 'sweep={"policy.torque_step_m":[0.001,0.0015,0.002,0.0025,0.003,0.004]}'
"$HARNESS" plot "$OUT" >/dev/null
