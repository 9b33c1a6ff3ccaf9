#!/usr/bin/env bash
# Slurm test: brings up a one-node Slurm cluster on this machine (munged, slurmctld and slurmd on
# localhost, every file of theirs in a temporary folder), runs the quick NAMO pipeline through it
# with submit.sh in two shards, runs the same pipeline with one `atamp eval`, and checks that the
# two results folders agree byte for byte in everything but the stage wall times.
#
# Runs as root (it installs Debian's slurm-wlm and munge when they are missing, and starts the
# daemons); python3 picks free ports. The atamp binary comes from $ATAMP (default
# target/release/atamp); the wait for the cluster's jobs is capped at $SLURM_TEST_TIMEOUT_S
# seconds (default 1200). Prints one PASS or
# FAIL line per check, then `slurm-test: N passed, N failed`, and exits 1 on any failure. The
# daemons are stopped and the temporary folder removed on exit, whatever happened (kept, for a
# look, when $SLURM_TEST_KEEP is set).
set -euo pipefail
caller_dir=$PWD
cd "$(dirname "$0")/../.."
repo_root=$PWD

timeout_s=${SLURM_TEST_TIMEOUT_S:-1200}
experiment=domains/namo/experiment.ron
shards=2

ATAMP=${ATAMP:-$repo_root/target/release/atamp}
case "$ATAMP" in
  /*) ;;
  *) ATAMP=$caller_dir/$ATAMP ;;
esac
export ATAMP

passed=0
failed=0
pass() {
  echo "PASS $1"
  passed=$((passed + 1))
}
fail() {
  echo "FAIL $1"
  failed=$((failed + 1))
}
finish() {
  echo "slurm-test: $passed passed, $failed failed"
  if [ "$failed" = 0 ]; then
    exit 0
  fi
  exit 1
}

if [ "$(id -u)" != 0 ]; then
  echo "slurm-test: run it as root (it installs slurm-wlm and munge and starts their daemons)" >&2
  exit 1
fi
# The help is read whole first: `grep -q` stops reading at its match, which under pipefail
# would fail a writer still writing.
eval_help=$("$ATAMP" eval --help 2>/dev/null || true)
if ! grep -q -e '--stage' <<<"$eval_help"; then
  echo "slurm-test: \`$ATAMP eval\` has no --stage option (build it, or set ATAMP)" >&2
  exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
  ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge
fi

# munged refuses a socket in a folder that not everyone may enter, and mktemp's is 0700.
work_dir=$(mktemp -d /tmp/slurm-test.XXXXXX)
chmod 755 "$work_dir"
conf_dir=$work_dir/cluster
mkdir -p "$conf_dir/munge" "$conf_dir/spool" "$conf_dir/state" "$conf_dir/log" "$work_dir/logs"
chmod 700 "$conf_dir/state" "$conf_dir/spool"
export SLURM_CONF=$conf_dir/slurm.conf
munge_socket=$conf_dir/munge/munge.socket
job_ids=()

# Stops only what this script started: its jobs, then its daemons by their pid files.
stop_cluster() {
  if [ ${#job_ids[@]} -gt 0 ]; then
    scancel "${job_ids[@]}" 2>/dev/null || true
  fi
  scontrol shutdown >/dev/null 2>&1 || true
  local name pid
  for name in slurmctld slurmd; do
    pid=$(cat "$conf_dir/$name.pid" 2>/dev/null || true)
    for _ in $(seq 50); do
      [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
    fi
  done
  if [ -S "$munge_socket" ]; then
    munged --stop --socket="$munge_socket" >/dev/null 2>&1 || true
  fi
}
cleanup() {
  stop_cluster
  if [ -n "${SLURM_TEST_KEEP:-}" ]; then
    echo "slurm-test: kept $work_dir (SLURM_TEST_KEEP)" >&2
  else
    rm -rf "$work_dir"
  fi
}
trap cleanup EXIT

# A free TCP port on localhost, so that a cluster left running elsewhere cannot answer for ours.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

show_daemon_logs() {
  local log
  for log in "$conf_dir"/log/*.log "$conf_dir"/munge/munged.log; do
    [ -f "$log" ] || continue
    echo "--- $log (last 30 lines)"
    tail -n 30 "$log"
  done
}

start_cluster() {
  mungekey --create --keyfile="$conf_dir/munge/munge.key" || return 1
  munged --key-file="$conf_dir/munge/munge.key" --socket="$munge_socket" \
    --pid-file="$conf_dir/munge/munged.pid" --log-file="$conf_dir/munge/munged.log" \
    --seed-file="$conf_dir/munge/munged.seed" || return 1

  # The node is configured as slurmd measures it, with at most 2 CPUs so that two shards run at
  # once on a machine of 2 cores and the test asks no more of a larger one.
  local hardware cpus memory
  hardware=$(slurmd -C)
  cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$hardware")
  memory=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$hardware")
  [ "$cpus" -le 2 ] || cpus=2
  cat >"$SLURM_CONF" <<EOF
# A one-node cluster for scripts/slurm/test.sh, written and removed by it.
ClusterName=atamp-test
SlurmctldHost=localhost
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MinJobAge=3600
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$conf_dir/state
SlurmdSpoolDir=$conf_dir/spool
SlurmctldPidFile=$conf_dir/slurmctld.pid
SlurmdPidFile=$conf_dir/slurmd.pid
SlurmctldLogFile=$conf_dir/log/slurmctld.log
SlurmdLogFile=$conf_dir/log/slurmd.log
NodeName=localhost CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  slurmctld -f "$SLURM_CONF" || return 1
  slurmd -f "$SLURM_CONF" -N localhost || return 1

  local state
  for _ in $(seq 60); do
    state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
    [ "$state" = idle ] && return 0
    sleep 1
  done
  echo "slurm-test: the node is not idle after 60 s (sinfo: ${state:-no answer})" >&2
  return 1
}

# Waits until none of the jobs is pending or running; fails after $timeout_s seconds.
wait_for_jobs() {
  local waited=0
  while [ -n "$(squeue -h -j "$(IFS=,; echo "${job_ids[*]}")" -o %i 2>/dev/null)" ]; do
    if [ "$waited" -ge "$timeout_s" ]; then
      echo "slurm-test: the jobs still run after $timeout_s s" >&2
      return 1
    fi
    sleep 2
    waited=$((waited + 2))
  done
}

# True when every job, and every task of each array, completed with exit code 0.
jobs_completed() {
  local id states
  for id in "${job_ids[@]}"; do
    states=$(scontrol -o show job "$id" | grep -o 'JobState=[A-Z_]*' | sort -u)
    [ "$states" = JobState=COMPLETED ] || return 1
  done
}

show_jobs() {
  local id log
  for id in "${job_ids[@]}"; do
    echo "--- scontrol show job $id"
    scontrol show job "$id" || true
  done
  for log in "$work_dir"/logs/*.out; do
    [ -f "$log" ] || continue
    echo "--- $log"
    cat "$log"
  done
}

# The results folder's files with the stage wall times taken out and the folder's own path
# replaced by OUT: results.ron without its `stages` record, RESULTS.md without its "Wall time"
# section (the Commands section names the output folder, which differs on purpose).
normalise() {
  local results=$1 copy=$2
  mkdir -p "$copy"
  awk '
    skipping { if ($0 ~ /^  \),?$/) skipping = 0; next }
    /^  stages: / { if ($0 ~ /\($/) skipping = 1; next }
    { print }
  ' "$results/results.ron" >"$copy/results.ron"
  awk '
    /^## / { skipping = ($0 == "## Wall time") }
    !skipping { print }
  ' "$results/RESULTS.md" | sed "s|$results|OUT|g" >"$copy/RESULTS.md"
}

# PASS when the two files are identical, FAIL with a diff (local first) otherwise.
compare_file() {
  local name=$1 slurm_file=$2 local_file=$3
  if [ ! -f "$slurm_file" ]; then
    fail "$name: Slurm's results have none"
  elif [ ! -f "$local_file" ]; then
    fail "$name: the local results have none"
  elif cmp -s "$slurm_file" "$local_file"; then
    pass "$name identical"
  else
    fail "$name differs (diff local Slurm, first 60 lines)"
    diff -u --label "local/$name" --label "slurm/$name" "$local_file" "$slurm_file" | head -n 60 ||
      true
  fi
}

compare_folder() {
  local name=$1 slurm_dir=$2 local_dir=$3
  if diff -rq "$local_dir" "$slurm_dir" >"$work_dir/folder-diff" 2>&1; then
    pass "$name/ identical"
  else
    fail "$name/ differs"
    sed "s|$work_dir/||g" "$work_dir/folder-diff"
    local first
    first=$(sed -n 's|^Files .*/\([^/]*\) and .* differ$|\1|p' "$work_dir/folder-diff" | head -n 1)
    if [ -n "$first" ]; then
      echo "(diff local Slurm of $name/$first, first 40 lines)"
      diff -u --label "local/$name/$first" --label "slurm/$name/$first" "$local_dir/$first" \
        "$slurm_dir/$first" | head -n 40 || true
    fi
  fi
}

if start_cluster; then
  pass "one-node cluster up (sinfo: localhost idle)"
else
  fail "one-node cluster up"
  show_daemon_logs
  finish
fi

slurm_results=$work_dir/slurm-results
local_results=$work_dir/local-results
cluster_started=$SECONDS
if ! submitted=$(scripts/slurm/submit.sh "$experiment" --quick --out "$slurm_results" \
  --shards "$shards" --train-cpus 2 --logs "$work_dir/logs"); then
  fail "submit.sh submitted the pipeline"
  show_daemon_logs
  finish
fi
while read -r stage id; do
  job_ids+=("$id")
done <<<"$submitted"
pass "submit.sh submitted the pipeline ($(tr '\n' ' ' <<<"$submitted" | sed 's/ $//'))"
if wait_for_jobs && jobs_completed; then
  pass "the pipeline's jobs completed through Slurm in $((SECONDS - cluster_started)) s"
else
  fail "the pipeline's jobs completed through Slurm"
  show_jobs
  show_daemon_logs
  finish
fi

local_started=$SECONDS
if "$ATAMP" eval "$experiment" --quick --out "$local_results" >"$work_dir/local.log" 2>&1; then
  pass "atamp eval ran the same pipeline on one machine in $((SECONDS - local_started)) s"
else
  fail "atamp eval ran the same pipeline on one machine"
  cat "$work_dir/local.log"
  finish
fi

normalise "$slurm_results" "$work_dir/normalised/slurm"
normalise "$local_results" "$work_dir/normalised/local"
for file in trials.ron results.csv cost-per-task.svg eval.ron label-check.ron model.safetensors; do
  compare_file "$file" "$slurm_results/$file" "$local_results/$file"
done
compare_file "results.ron (without stages)" "$work_dir/normalised/slurm/results.ron" \
  "$work_dir/normalised/local/results.ron"
compare_file "RESULTS.md (without Wall time)" "$work_dir/normalised/slurm/RESULTS.md" \
  "$work_dir/normalised/local/RESULTS.md"
compare_folder data "$slurm_results/data" "$local_results/data"
compare_folder label-check "$slurm_results/label-check" "$local_results/label-check"
echo "slurm-test: took $SECONDS s in all"
finish
