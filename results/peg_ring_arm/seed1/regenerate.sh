# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# `make run`'s experiment, seed 1 only, with the peg on the UR5e-class URDF arm (worlds/robots/cobot6.json)
# (operational-space impedance), the free ring and the paper's force rule as on the flange.
"$HARNESS" run experiments/peg_ring_arm.json --seeds 1..1 --jobs 1 --out "$OUT" --quiet
