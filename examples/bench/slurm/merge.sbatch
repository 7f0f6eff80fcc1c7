#!/bin/bash
# Joins the N shards of bench_array.sbatch into OUT/merged (run after the array:
# submit.sh adds --dependency=afterok:ARRAY_JOB).
#   sbatch --dependency=afterok:JOB merge.sbatch OUT N [merge options, e.g. --ompl-log DIR]
#SBATCH --job-name=refinery-bench-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=refinery-bench-merge-%j.out
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: sbatch $0 OUT N [merge options]" >&2
  exit 2
fi
out=$1
n=$2
shift 2
shards=()
for ((k = 1; k <= n; k++)); do shards+=("$out/shard$k"); done
exec "${REFINERY:-refinery}" bench merge "${shards[@]}" --out "$out/merged" "$@"
