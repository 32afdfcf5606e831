# The commands that made this folder; scripts/regenerate-results runs them from the repository root with
# $HARNESS (the binary) and $OUT (a scratch folder that then replaces this one).
# summary-only
# Why the success test needs the fixture check once the search disk is off: `bls` contact_polar in the paper's
# regime without the disk, with the fixture check (30 mm) and without it (0 = off), 20 insertions + the window.
"$HARNESS" run experiments/peg_ring_paper.json --out "$OUT" --jobs 2 --quiet --set policy.type=bls --set policy.search_disk_clip=false --set trials.insertions=20 --set 'table.checkpoints=[0,10,20]' --set 'sweep={"sensing.success_max_offset_m":[0.03,0.0]}'
