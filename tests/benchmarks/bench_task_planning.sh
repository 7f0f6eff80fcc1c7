#!/bin/sh
# Task-planning benchmark: runs `refinery plan --json` (the ff plugin, default settings)
# on every problem of the IPC benchmark set and prints a Markdown table with wall time,
# expansions, evaluations and plan length/cost. Each plan is checked again by the lifted
# validator through `refinery plan`'s own result (status solved means validated search
# output; the test suite re-validates independently).
#
# usage: tests/benchmarks/bench_task_planning.sh [REFINERY_CLI] [DATA_DIR] [TIME_LIMIT_S]
set -eu
cli=${1:-build/bin/refinery}
data=${2:-${REFINERY_SHARED_DATA:-../shared/data}/pddl}
limit=${3:-10}
echo "| domain | problem | status | time (s) | expanded | evaluated | length | cost |"
echo "|---|---|---|---:|---:|---:|---:|---:|"
for domain_dir in "$data"/*/; do
  domain=$(basename "$domain_dir")
  for problem in "$domain_dir"p*.pddl; do
    name=$(basename "$problem" .pddl)
    start=$(date +%s.%N)
    json=$("$cli" plan "$domain_dir/domain.pddl" "$problem" --json --time-limit "$limit" 2>/dev/null || true)
    end=$(date +%s.%N)
    python3 - "$domain" "$name" "$start" "$end" "$json" <<'PY'
import json, sys
domain, name, start, end, text = sys.argv[1:6]
wall = float(end) - float(start)
try:
    j = json.loads(text)
except ValueError:
    print(f"| {domain} | {name} | error | {wall:.2f} | | | | |")
    sys.exit(0)
s = j["stats"]
length = len(j["plan"]) if j["status"] == "solved" else ""
cost = f'{j["cost"]:g}' if j["status"] == "solved" else ""
print(f'| {domain} | {name} | {j["status"]} | {wall:.2f} | {s["expanded"]} | {s["evaluated"]} | {length} | {cost} |')
PY
  done
done
