#!/usr/bin/env bash
# The Slurm integration test ([G6]): starts a single-node Slurm on this machine (munged,
# slurmctld and slurmd as root, with a generated slurm.conf and munge key in a temporary
# folder; no system config is read), submits examples/bench/slurm/submit.sh for CONFIG
# --quick in 4 array tasks plus the dependent merge job, waits, and compares the merged
# folder with an unsharded --quick run (timings aside). The daemons and any job are
# stopped on every exit, failure included. Exit 77 (ctest: skipped) without root or Slurm.
#   slurm_test.sh REFINERY SOURCE_DIR CONFIG
set -uo pipefail
refinery=$(realpath "$1")  # the jobs run in other folders
source_dir=$2
config=$3
skip() { echo "SKIPPED: $*"; exit 77; }
[[ $(id -u) -eq 0 ]] || skip "the single-node Slurm needs root (slurmd runs jobs as their user)"
for tool in munged munge slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: slurm-wlm, munge)"
done

tmp=$(mktemp -d /tmp/refinery-slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged wants its socket's folder searchable by all
export SLURM_CONF=$tmp/slurm.conf
cleanup() {
  local status=$?
  # Jobs first (their slurmstepd would outlive slurmd), then the daemons, newest first.
  [[ -f $tmp/slurmctld.pid ]] && scancel --quiet --user=root 2>/dev/null
  for _ in $(seq 20); do
    [[ -z $(squeue -h 2>/dev/null) ]] && break
    sleep 0.5
  done
  for daemon in slurmd slurmctld munged; do
    [[ -f $tmp/$daemon.pid ]] || continue
    pid=$(cat "$tmp/$daemon.pid")
    kill "$pid" 2>/dev/null
    for _ in $(seq 40); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.25
    done
    kill -9 "$pid" 2>/dev/null
  done
  if [[ $status -ne 0 && $status -ne 77 ]]; then
    for log in "$tmp"/*.log "$tmp"/out/*.out; do
      [[ -f $log ]] && { echo "--- $log"; tail -20 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() { echo "FAILED: $*"; exit 1; }

host=$(hostname -s)
# Ports away from Slurm's defaults, so that a cluster on this machine is left alone.
ctld_port=$((20000 + $$ % 20000))
cat >"$tmp/slurm.conf" <<CONF
ClusterName=refinery-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$tmp/state" "$tmp/spool"
touch "$tmp/plugstack.conf"
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" ||
  fail "munged did not start"
slurmctld -f "$tmp/slurm.conf" || fail "slurmctld did not start"
slurmd -f "$tmp/slurm.conf" || fail "slurmd did not start"
for _ in $(seq 60); do
  [[ $(sinfo -h -o %t 2>/dev/null) == idle ]] && break
  sleep 0.5
done
[[ $(sinfo -h -o %t 2>/dev/null) == idle ]] || fail "the node did not come up: $(sinfo 2>&1)"
echo "single-node Slurm up: $(sinfo -h -o '%P %D %t %C')"

# The unsharded run, then the array of 4 and the merge.
"$refinery" bench "$config" --quick --jobs 2 --quiet --out "$tmp/whole" >"$tmp/whole.log" 2>&1 ||
  fail "the unsharded --quick run failed: $(tail -3 "$tmp/whole.log")"
ids=$(cd "$tmp" && REFINERY=$refinery "$source_dir/examples/bench/slurm/submit.sh" "$config" \
  "$tmp/out" 4 --quick) || fail "submit.sh failed: $ids"
read -r array merge <<<"$ids"
echo "submitted array $array and merge $merge"
for _ in $(seq 600); do
  state=$(squeue -h -j "$merge" -o '%T %r' 2>/dev/null)
  [[ -z $state ]] && break
  [[ $state == *DependencyNeverSatisfied* ]] && fail "a shard failed, so the merge never ran"
  sleep 0.5
done
[[ -z $(squeue -h -j "$merge" 2>/dev/null) ]] || fail "the jobs did not finish in 300 s"
[[ -f $tmp/out/merged/runs.jsonl ]] || fail "no merged runs.jsonl: $(cat "$tmp/out/merge.out")"

# Timings aside, byte for byte.
clockless_runs() { sed -E 's/"(mp_time_s|wall_time_s)":[-+0-9.eE]+/"\1":T/g' "$1/runs.jsonl"; }
clockless_csv() { awk -F, -v OFS=, 'NF >= 7 { $4 = "T"; $6 = "T" } { print }' "$1/table1.csv"; }
cmp <(clockless_runs "$tmp/whole") <(clockless_runs "$tmp/out/merged") || fail "runs.jsonl differs"
cmp <(clockless_csv "$tmp/whole") <(clockless_csv "$tmp/out/merged") || fail "table1.csv differs"
cmp "$tmp/whole/table1.svg" "$tmp/out/merged/table1.svg" || fail "table1.svg differs"
diff -r "$tmp/whole/weights" "$tmp/out/merged/weights" || fail "the weights differ"
[[ $(wc -l <"$tmp/out/merged/runs.jsonl") -eq $(wc -l <"$tmp/whole/runs.jsonl") ]] ||
  fail "the merged folder has another number of runs"
echo "PASSED: 4 Slurm array tasks merged equal the unsharded --quick run ($(wc -l <"$tmp/whole/runs.jsonl") runs)"
