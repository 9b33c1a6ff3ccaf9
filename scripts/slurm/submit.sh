#!/usr/bin/env bash
# Submits `atamp eval`'s pipeline to Slurm as four jobs chained by dependencies: the datagen array
# (N shards), then the train job, then the trials array (N shards), then the report job. Each
# waits for the whole of the one before (`--dependency=afterok:ID`; for an array, every task), and
# a job whose dependency failed is cancelled, not left pending (`--kill-on-invalid-dep=yes`).
#
#   scripts/slurm/submit.sh EXPERIMENT [--quick] [--out DIR] [--shards N] [--partition P]
#                           [--cpus C] [--train-cpus C] [--logs DIR]
#
# --shards N     tasks in each of the two arrays (default 4)
# --partition P  the partition of every job (default: the cluster's default partition)
# --cpus C       CPUs, and atamp worker threads, of each array task (default 1)
# --train-cpus C CPUs of the train and report jobs (default: --cpus)
# --logs DIR     where the jobs' output goes (default slurm-logs/ here), one file per job or task
#
# Submit from a folder that every node sees at the same path: the jobs start there, so EXPERIMENT
# and --out may be relative to it, and the results folder must be shared (the shards write into
# it at once). $ATAMP names the atamp binary (default: atamp on PATH); a path with a slash is made
# absolute here. Other sbatch settings come from sbatch's own variables (SBATCH_ACCOUNT,
# SBATCH_TIMELIMIT, …). Prints one line per job, `STAGE JOBID`, on standard output.
set -euo pipefail

usage() {
  echo "usage: submit.sh EXPERIMENT [--quick] [--out DIR] [--shards N] [--partition P] [--cpus C]" \
    "[--train-cpus C] [--logs DIR]" >&2
  exit 2
}

script_dir=$(cd "$(dirname "$0")" && pwd)
experiment=
eval_options=()
shards=4
partition=
cpus=1
train_cpus=
logs=slurm-logs
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) eval_options+=(--quick) ;;
    --out) [ $# -ge 2 ] || usage; eval_options+=(--out "$2"); shift ;;
    --shards) [ $# -ge 2 ] || usage; shards=$2; shift ;;
    --partition) [ $# -ge 2 ] || usage; partition=$2; shift ;;
    --cpus) [ $# -ge 2 ] || usage; cpus=$2; shift ;;
    --train-cpus) [ $# -ge 2 ] || usage; train_cpus=$2; shift ;;
    --logs) [ $# -ge 2 ] || usage; logs=$2; shift ;;
    -h | --help) usage ;;
    -*) echo "submit.sh: unknown option \`$1\`" >&2; usage ;;
    *) [ -z "$experiment" ] || usage; experiment=$1 ;;
  esac
  shift
done
[ -n "$experiment" ] || usage
for number in "$shards" "$cpus" "${train_cpus:-1}"; do
  if ! [[ "$number" =~ ^[1-9][0-9]*$ ]]; then
    echo "submit.sh: \`$number\` is not a positive whole number" >&2
    exit 2
  fi
done
train_cpus=${train_cpus:-$cpus}
if [ ! -f "$experiment" ]; then
  echo "submit.sh: no experiment file \`$experiment\` here ($PWD)" >&2
  exit 2
fi

ATAMP=${ATAMP:-atamp}
case "$ATAMP" in
  /*) ;;
  */*) ATAMP=$PWD/$ATAMP ;;
esac
export ATAMP
# Fail here, not in a job minutes later, when the binary is missing or predates the stages.
# The help is read whole first: `grep -q` stops reading at its match, which under pipefail
# would fail a writer still writing.
eval_help=$("$ATAMP" eval --help 2>/dev/null || true)
if ! grep -q -e '--stage' <<<"$eval_help"; then
  echo "submit.sh: \`$ATAMP eval\` has no --stage option (set ATAMP to a newer atamp)" >&2
  exit 2
fi

mkdir -p "$logs"
logs=$(cd "$logs" && pwd)
common=(--parsable --chdir "$PWD" --kill-on-invalid-dep=yes)
if [ -n "$partition" ]; then
  common+=(--partition "$partition")
fi

# Prints the id of the job sbatch submitted (`--parsable` prints `ID` or `ID;CLUSTER`).
submit() {
  local reply
  reply=$(sbatch "${common[@]}" "$@")
  echo "${reply%%;*}"
}

datagen=$(submit --array="1-$shards" --cpus-per-task="$cpus" --job-name=atamp-datagen \
  --output="$logs/%x-%A_%a.out" "$script_dir/datagen.sbatch" "$shards" "$experiment" \
  "${eval_options[@]}")
echo "datagen $datagen"
train=$(submit --dependency="afterok:$datagen" --cpus-per-task="$train_cpus" \
  --job-name=atamp-train --output="$logs/%x-%j.out" "$script_dir/train.sbatch" "$experiment" \
  "${eval_options[@]}")
echo "train $train"
trials=$(submit --dependency="afterok:$train" --array="1-$shards" --cpus-per-task="$cpus" \
  --job-name=atamp-trials --output="$logs/%x-%A_%a.out" "$script_dir/trials.sbatch" "$shards" \
  "$experiment" "${eval_options[@]}")
echo "trials $trials"
report=$(submit --dependency="afterok:$trials" --cpus-per-task="$train_cpus" \
  --job-name=atamp-report --output="$logs/%x-%j.out" "$script_dir/report.sbatch" "$experiment" \
  "${eval_options[@]}")
echo "report $report"
echo "submit.sh: follow with \`squeue -j $datagen,$train,$trials,$report\`; logs in $logs" >&2
