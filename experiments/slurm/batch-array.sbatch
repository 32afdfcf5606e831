#!/usr/bin/env bash
# One experiment batch as a Slurm job array: array task K of N runs `harness run --shard K/N`.
# Afterwards, join the shards with `harness merge` (scripts/slurm-smoke does both, on a one-node Slurm).
#
#   HARNESS=/path/to/harness EXPERIMENT=/path/to/exp.json OUT_ROOT=/shared/results/exp \
#     sbatch --array=1-N --export=ALL experiments/slurm/batch-array.sbatch
#   (pass values through the environment: --export=VAR=value splits at commas, as in "[0,1]")
#   # when all tasks are done:
#   harness merge "$OUT_ROOT"/shard-*-of-N --out "$OUT_ROOT"/merged
#
# Optional: SEEDS (A..B), SETS (space-separated key=value overrides for --set), JOBS (runs in parallel per
# task; default: the CPUs Slurm gave the task). A task that was killed or preempted can simply be
# requeued: --resume keeps its finished runs and redoes the interrupted one, so the merge is unaffected.
#SBATCH --job-name=harness-batch
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
#SBATCH --requeue
set -euo pipefail
: "${HARNESS:?set HARNESS to the harness binary}"
: "${EXPERIMENT:?set EXPERIMENT to the experiment file}"
: "${OUT_ROOT:?set OUT_ROOT to a directory on a file system all nodes share}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))}
index=$(( SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1 ))
out="$OUT_ROOT/shard-$index-of-$count"
args=(run "$EXPERIMENT" --out "$out" --shard "$index/$count" --jobs "${JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --quiet)
[[ -n "${SEEDS:-}" ]] && args+=(--seeds "$SEEDS")
for s in ${SETS:-}; do args+=(--set "$s"); done
# Resume whenever the shard was started before (a requeued or restarted task).
[[ -f "$out/batch.json" ]] && args+=(--resume)
echo "harness-batch: task $index/$count on $(hostname): ${args[*]}"
exec "$HARNESS" "${args[@]}"
