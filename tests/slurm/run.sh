#!/usr/bin/env bash
# The real-Slurm test: a one-node Slurm cluster (Debian's slurm-wlm and munge) started here with a
# private slurm.conf (ports on localhost, state and spool under a temporary folder), and two
# studies' ci.yaml submitted as 3 shards each through `tabletop slurm`, and a sweep of two seeds
# as 3 shards. Each merged run must equal an unsharded run (`tabletop compare`, and the trial
# tables byte for byte). One study's shard 2 is made to fail first (its shard directory is
# occupied by a file): its merge job must never start, and resubmitting that task and the merge
# must complete the run.
# Exactly the daemons this script started are stopped, by their pids.
#   tests/slurm/run.sh TABLETOP_BINARY
# Exit 77 (a ctest skip) only where the daemons cannot be started: not root, or no slurm-wlm.
set -euo pipefail
tabletop="$(realpath "$1")"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "the Slurm test starts munged, slurmctld and slurmd, which needs root"
for d in munged slurmctld slurmd sbatch scontrol; do
  command -v "$d" >/dev/null || skip "$d is not installed (scripts/setup installs slurm-wlm and munge)"
done

tmp="$(mktemp -d /tmp/tabletop-slurm.XXXXXX)"
chmod 700 "$tmp"
pids=()
stop_daemons() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
on_exit() {
  local rc=$?
  stop_daemons
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$tmp"/*.log "$tmp"/results/*/*.slurm/logs/*; do
      [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$tmp"
}
trap on_exit EXIT

# munge: its own key, socket, pid and log under $tmp.
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" \
  --seed-file="$tmp/munge/munged.seed" || skip "munged did not start (see $tmp/munged.log)"
for _ in $(seq 50); do [ -s "$tmp/munge/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/munge/munged.pid")")

# Ports: two free ones above 20000 (another cluster on this machine keeps its own).
port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port="$(port)"
slurmd_port="$(port)"
node="$(hostname -s)"
cpus="$(nproc)"
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=tabletoptest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=tabletop Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start (see $tmp/slurmctld.log)"
for _ in $(seq 50); do [ -s "$tmp/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmctld.pid")")
slurmd -f "$SLURM_CONF" || skip "slurmd did not start (see $tmp/slurmd.log)"
for _ in $(seq 50); do [ -s "$tmp/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmd.pid")")
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo -h -o %T | grep -qE '^(idle|mixed|allocated)' || fail "the node did not come up: $(sinfo 2>&1)"
echo "slurm: one node ($node, $cpus CPUs), controller on 127.0.0.1:$ctld_port"

# The state of a job (COMPLETED, FAILED, PENDING, ...), or of the worst task of an array.
job_state() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
wait_done() {  # JOB [SECONDS]: until the job is neither pending nor running
  local id="$1" limit="${2:-600}" waited=0 state
  while :; do
    state="$(job_state "$id")"
    case "$state" in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|"") ;; *) echo "$state"; return ;; esac
    [ "$waited" -lt "$limit" ] || { echo "TIMEOUT $state"; return; }
    sleep 1; waited=$((waited + 1))
  done
}
submit() {  # CONFIG NAME [OPTIONS]: `tabletop slurm`; sets array_job and merge_job
  local out config="$1" name="$2"
  shift 2
  out="$(cd "$root" && "$tabletop" slurm "$config" --shards 3 --out "$tmp/results" --name "$name" \
    --time 0:20:00 "$@")"
  echo "$out"
  array_job="$(echo "$out" | sed -n 's/^submitted: job array \([0-9]*\).*/\1/p')"
  merge_job="$(echo "$out" | sed -n 's/.*merge job \([0-9]*\).*/\1/p')"
  [ -n "$array_job" ] && [ -n "$merge_job" ] || fail "no job ids in: $out"
}
same_as_unsharded() {  # STUDY CONFIG NAME [MERGED SINGLE]: the single run is made here unless given
  local merged="${4:-$tmp/results/$1/$3}" single="${5:-$tmp/single/$1/$3}"
  [ -f "$merged/trials.csv" ] || fail "$merged: no merged run"
  [ -n "${5:-}" ] || (cd "$root" && "$tabletop" run "$2" --out "$tmp/single" --name "$3" --quiet >/dev/null)
  "$tabletop" compare "$merged" "$single" >"$tmp/compare-$1.txt" ||
    fail "$1: the merged run differs from the unsharded one: $(tail -n 3 "$tmp/compare-$1.txt")"
  for f in trials.csv curves.csv; do
    [ -f "$single/$f" ] || continue
    cmp -s "$merged/$f" "$single/$f" || fail "$1: $f of the merged run differs from the unsharded one"
  done
  for f in "$single"/tables/*; do
    cmp -s "$f" "$merged/tables/$(basename "$f")" || fail "$1: tables/$(basename "$f") differs"
  done
  grep -q '"merged_from"' "$merged/manifest.json" || fail "$1: the manifest does not list the shards"
  echo "$1: merged run of 3 shards = unsharded run ($(tail -n 1 "$tmp/compare-$1.txt"))"
}

# Study 1: all three shards succeed.
submit experiments/example/ci.yaml ci
state="$(wait_done "$merge_job")"
[[ "$state" == *COMPLETED* ]] || fail "example: merge job $merge_job ended $state"
same_as_unsharded example experiments/example/ci.yaml ci

# Study 2: shard 2 fails (its directory is taken by a file), so the merge never starts; then the
# failed task is resubmitted alone and the merge after it.
mkdir -p "$tmp/results/segment-entropy"
touch "$tmp/results/segment-entropy/ci.shard-2-of-3"
submit experiments/segment-entropy/ci.yaml ci
state="$(wait_done "$array_job")"
[[ "$state" == *FAILED* ]] || fail "segment-entropy: the array should have a failed task, got $state"
sleep 2
merge_state="$(job_state "$merge_job")"
[[ "$merge_state" == *PENDING* || "$merge_state" == *CANCELLED* ]] ||
  fail "segment-entropy: the merge job ran after a failed shard ($merge_state)"
[ ! -e "$tmp/results/segment-entropy/ci" ] || fail "segment-entropy: a run directory without shard 2"
scancel "$merge_job" 2>/dev/null || true
[ -f "$tmp/results/segment-entropy/ci.shard-1-of-3/shard.json" ] || fail "shard 1 did not finish"
rm "$tmp/results/segment-entropy/ci.shard-2-of-3"
scripts="$tmp/results/segment-entropy/ci.slurm"
retry="$(sbatch --parsable --array=2 "$scripts/shards.sbatch")"
merge_again="$(sbatch --parsable --dependency=afterok:"$retry" "$scripts/merge.sbatch")"
state="$(wait_done "$merge_again")"
[[ "$state" == *COMPLETED* ]] || fail "segment-entropy: the merge after the resubmitted shard ended $state"
same_as_unsharded segment-entropy experiments/segment-entropy/ci.yaml ci
# A sweep of two seeds, each run as 3 shards; the merge job merges every run of the sweep.
submit experiments/example/ci.yaml seeds --sweep seed=1,2
state="$(wait_done "$merge_job")"
[[ "$state" == *COMPLETED* ]] || fail "example sweep: merge job $merge_job ended $state"
(cd "$root" && "$tabletop" run experiments/example/ci.yaml --sweep seed=1,2 --out "$tmp/single" \
  --name seeds --quiet >/dev/null)
for run in seed=1 seed=2; do
  same_as_unsharded example - "$run" "$tmp/results/example/seeds/$run" "$tmp/single/example/seeds/$run"
done
cmp -s "$tmp/results/example/seeds/index.csv" "$tmp/single/example/seeds/index.csv" ||
  fail "example sweep: the index differs from the unsharded sweep's"
echo "PASS: two studies and a sweep as 3 Slurm shards each, merged = unsharded; a failed shard resubmitted"
