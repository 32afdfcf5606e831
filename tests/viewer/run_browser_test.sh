#!/usr/bin/env bash
# The ctests "viewer: ...": a short recorded peg-ring run, its `harness view` page, and browser_test.mjs on
# that page in Debian's headless Chromium. MODE "flange" (default): 2 seeds x 10 insertions, every trial
# recorded; "arm": the same experiment on the URDF arm worlds/robots/cobot6.json, 1 seed x 2 insertions;
# "wiping": the nominal wiping experiment, seed 1, cut at 12 s (the approach and two strokes; one run, one
# recorded trial); "mesh_arm": as "arm" on worlds/robots/ur5_mesh.json, whose links are convex hulls of meshes.
# "arm" also rewrites its recordings in the older layout (link poses, tests/viewer/old_layout.mjs) and tests
# that page too.
# Exit 77 (ctest: skipped, not passed) when there is no browser or no node.
# Usage: run_browser_test.sh HARNESS SOURCE_DIR WORK_DIR [MODE]
set -euo pipefail
harness=$1 source=$2 work=$3 mode=${4:-flange}
chromium=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$chromium" ]]; then
  echo "SKIP: no chromium on PATH, the replay page was not tested (scripts/install-deps installs Debian's chromium)"
  exit 77
fi
if ! command -v node >/dev/null; then
  echo "SKIP: no node on PATH (scripts/install-deps installs it)"
  exit 77
fi
experiment=$source/experiments/peg_ring.json
case $mode in
  flange) run=(--seeds 1..2 --jobs 2 --set trials.insertions=10 --set 'table.checkpoints=[0,5]' --set table.window=5) ;;
  arm) run=(--set world.robot=robots/cobot6.json --seeds 1..1 --set trials.insertions=2 --set 'table.checkpoints=[0,1]'
            --set table.window=1) ;;
  mesh_arm) run=(--set world.robot=robots/ur5_mesh.json --seeds 1..1 --set trials.insertions=2 --set 'table.checkpoints=[0,1]'
                 --set table.window=1) ;;
  wiping) experiment=$source/experiments/wiping/nominal.json run=(--seeds 1..1 --set max_sim_time_s=12) ;;
  *) echo "run_browser_test.sh: unknown mode '$mode' (flange, arm, mesh_arm, wiping)" >&2; exit 2 ;;
esac
rm -rf "$work"
mkdir -p "$work"
"$harness" run "$experiment" --out "$work/result" --quiet "${run[@]}" --record all >/dev/null
"$harness" view "$work/result" --out "$work/page.html"
node "$source/tests/viewer/browser_test.mjs" "$chromium" "$work/page.html" "$work/result" "$work/screenshot.png"
# "arm": the same trials rewritten in the older layout (every link's pose per frame) still open and draw.
if [[ $mode == arm ]]; then
  node "$source/tests/viewer/old_layout.mjs" "$work/result" "$work/old_layout"
  "$harness" view "$work/old_layout" --out "$work/old_layout.html"
  node "$source/tests/viewer/browser_test.mjs" "$chromium" "$work/old_layout.html" "$work/old_layout" "$work/old_layout.png"
fi
