#!/bin/bash
# One shard of a `refinery bench` per Slurm array task (docs/bench.md, "On a cluster").
#   sbatch --array=1-N bench_array.sbatch CONFIG OUT [bench options, e.g. --quick]
# Task K of N runs `refinery bench CONFIG --shard K/N` into OUT/shardK. It always passes
# --resume, so a task that was preempted and requeued runs only what its folder lacks.
# submit.sh submits the array and the merge job that waits for it.
#SBATCH --job-name=refinery-bench
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --output=refinery-bench-%A_%a.out
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: sbatch --array=1-N $0 CONFIG OUT [bench options]" >&2
  exit 2
fi
config=$1
out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}"
# 1-based K whatever the array's first index (--array=0-3 works too).
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n=${SLURM_ARRAY_TASK_COUNT:?}
mkdir -p "$out"
exec "${REFINERY:-refinery}" bench "$config" --shard "$k/$n" --resume "$out/shard$k" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
