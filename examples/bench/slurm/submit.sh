#!/bin/bash
# Submits a bench as N Slurm array tasks and a merge job that runs when all have succeeded.
#   examples/bench/slurm/submit.sh CONFIG OUT N [bench options, e.g. --quick]
# Prints the two job ids (array, merge). The merged folder is OUT/merged. REFINERY names
# the executable (default: `refinery` on PATH); sbatch passes it on to the jobs.
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 CONFIG OUT N [bench options]" >&2
  exit 2
fi
config=$1
out=$2
n=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
export REFINERY=${REFINERY:-refinery}
mkdir -p "$out"
array=$(sbatch --parsable --array="1-$n" --chdir="$PWD" --output="$out/shard%a.out" \
  "$here/bench_array.sbatch" "$config" "$out" "$@")
array=${array%%;*}  # "JOB;CLUSTER" on a federation
merge=$(sbatch --parsable --dependency="afterok:$array" --chdir="$PWD" --output="$out/merge.out" \
  "$here/merge.sbatch" "$out" "$n")
echo "$array ${merge%%;*}"
