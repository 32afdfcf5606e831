#!/usr/bin/env bash
# The ctest "results: compressed run logs read as plain ones": committed result folders keep their per-attempt
# logs as runs/*.jsonl.gz (scripts/regenerate-results). A short peg-ring and a short wiping batch are plotted
# from plain logs, then from the same logs gzip-compressed; the plot data must be byte-identical, and a log
# cut short must be refused with a one-line error naming it (exit 2).
# Usage: compressed_logs_test.sh HARNESS SOURCE_DIR WORK_DIR
set -euo pipefail
harness=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
check_folder() {
  local dir=$1
  "$harness" plot "$dir" >/dev/null
  mv "$dir/plots" "$dir/plots.plain"
  gzip -n -9 "$dir"/runs/*.jsonl
  ls "$dir"/runs/*.jsonl >/dev/null 2>&1 && fail "$dir: plain logs left after gzip"
  "$harness" plot "$dir" >/dev/null
  for f in "$dir"/plots.plain/*; do
    case $f in *.png) continue ;; esac  # images may embed nothing else, but compare what the plots are made of
    cmp -s "$f" "$dir/plots/$(basename "$f")" || fail "$dir: $(basename "$f") differs when the logs are compressed"
  done
  echo "ok: $dir plots the same from compressed logs ($(ls "$dir"/plots.plain | grep -vc '\.png$') data files)"
}
"$harness" run "$source/experiments/peg_ring.json" --out "$work/peg" --quiet --seeds 1..2 --set trials.insertions=3 \
  --set 'table.checkpoints=[0,1]' --set table.window=1 >/dev/null
check_folder "$work/peg"
"$harness" run "$source/experiments/wiping/nominal.json" --out "$work/wipe" --quiet --seeds 1..1 --set max_sim_time_s=4 >/dev/null
check_folder "$work/wipe"
# A truncated log: refused, naming the file.
log=$(ls "$work"/peg/runs/*.jsonl.gz | head -1)
head -c 200 "$log" >"$log.cut" && mv "$log.cut" "$log"
set +e
err=$("$harness" plot "$work/peg" 2>&1 >/dev/null)
code=$?
set -e
[[ $code -eq 2 ]] || fail "a truncated compressed log: exit $code, expected 2 ($err)"
[[ "$err" == *"$(basename "$log")"*"not a complete gzip file"* ]] || fail "a truncated compressed log: message '$err'"
[[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]] || fail "a truncated compressed log: more than one line: $err"
echo "ok: a truncated compressed log is refused: $err"
