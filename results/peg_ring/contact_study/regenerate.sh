# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# The conclusion under other contact settings: the linear contact's stiffness x1, x10, x100 (steel and wood,
# 4e5 -> 4e6 -> 4e7 N/m, damping unchanged) and Hunt-Crossley (the world's hc_* parameters), for the best
# learned policy (bls_rr on contact_polar) and torque_direction in the paper's regime, evaluation seeds 1-10.
# landing.md: how well the tip lever of the first landings predicts the offset, held out (scripts/landing-information
# on torque_direction's runs, whose start points do not depend on learning).
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --set 'table.checkpoints=[0,20,100]' --set 'sweep={"groups":[{"world.contact.model":"linear"},{"world.materials.steel.linear_stiffness_n_per_m":4e6,"world.materials.wood.linear_stiffness_n_per_m":4e6},{"world.materials.steel.linear_stiffness_n_per_m":4e7,"world.materials.wood.linear_stiffness_n_per_m":4e7},{"world.contact.model":"hunt_crossley"}],"policy.type":["bls_rr","torque_direction"]}'
{
  for g in "contact.model=linear" "linear_stiffness_n_per_m=4000000.0" "linear_stiffness_n_per_m=40000000.0" "contact.model=hunt_crossley"; do
    echo "* $(scripts/landing-information "$OUT" "$g" policy.type=torque_direction)"
  done
} >"$OUT/landing.md"
