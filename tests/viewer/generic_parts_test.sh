#!/usr/bin/env bash
# The ctest "viewer: only viewer/src/tasks/*.js knows a task": the page's generic files name no task and read
# no task-only field, so a new task's page is one new module (viewer/README.md, "A task's module").
# Usage: generic_parts_test.sh SOURCE_DIR
set -euo pipefail
src=$1/viewer/src
# Task names, and header/summary fields that only one task writes.
pattern="wiping|peg_ring|peg-ring|kind ===|ring_center|parts_(initial|final)|run_header|success_wrench|contact_force_n|attempt_log"
found=$(grep -nE "$pattern" "$src"/*.js || true)
if [[ -n "$found" ]]; then
  echo "FAIL: task-specific code outside viewer/src/tasks:"
  echo "$found"
  exit 1
fi
modules=$(ls "$src"/tasks/*.js | wc -l)
[[ $modules -ge 2 ]] || { echo "FAIL: expected the peg_ring and wiping modules in $src/tasks"; exit 1; }
echo "ok: $(ls "$src"/*.js | wc -l) generic files name no task; $modules task modules"
