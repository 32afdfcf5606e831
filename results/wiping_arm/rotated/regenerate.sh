# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# The wiping experiment rotated on the 7-DoF URDF arm (experiments/wiping/rotated_arm.json: worlds/robots/arm7.json) instead of the free flange.
# fast
"$HARNESS" run experiments/wiping/rotated_arm.json --out "$OUT" --quiet
"$HARNESS" plot "$OUT" >/dev/null
