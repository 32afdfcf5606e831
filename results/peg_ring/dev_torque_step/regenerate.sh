# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Development seeds 1001-1010: torque_direction's step (policy.torque_step_m), 20 insertions + the window.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --seeds 1001..1010 --set policy.type=torque_direction --set trials.insertions=20 --set 'table.checkpoints=[0,5,10,20]' --set 'sweep={"policy.torque_step_m":[0.0015,0.002,0.0025,0.003]}'
