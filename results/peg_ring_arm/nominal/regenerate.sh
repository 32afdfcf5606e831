# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# `make run`'s experiment (bls, seeds 1-10, 105 insertions each) with the peg on the UR5e-class URDF arm
# (worlds/robots/cobot6.json, operational-space impedance), the free ring and the paper's force rule as on the
# flange; two runs at a time.
"$HARNESS" run experiments/peg_ring_arm.json --out "$OUT" --jobs 2 --quiet
"$HARNESS" plot "$OUT" >/dev/null
