#!/usr/bin/env bash
# The ctest "viewer: ...": a short recorded peg-ring run (2 seeds x 10 insertions, every trial recorded),
# its `harness view` page, and browser_test.mjs on that page in Debian's headless Chromium.
# Exit 77 (ctest: skipped, not passed) when there is no browser or no node.
# Usage: run_browser_test.sh HARNESS SOURCE_DIR WORK_DIR
set -euo pipefail
harness=$1 source=$2 work=$3
chromium=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$chromium" ]]; then
  echo "SKIP: no chromium on PATH, the replay page was not tested (scripts/install-deps installs Debian's chromium)"
  exit 77
fi
if ! command -v node >/dev/null; then
  echo "SKIP: no node on PATH (scripts/install-deps installs it)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$harness" run "$source/experiments/peg_ring.json" --out "$work/result" --seeds 1..2 --jobs 2 --quiet \
  --set trials.insertions=10 --set 'table.checkpoints=[0,5]' --set table.window=5 --record all >/dev/null
"$harness" view "$work/result" --out "$work/page.html"
exec node "$source/tests/viewer/browser_test.mjs" "$chromium" "$work/page.html" "$work/result" "$work/screenshot.png"
