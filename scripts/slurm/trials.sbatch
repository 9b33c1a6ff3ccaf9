#!/usr/bin/env bash
# Slurm job array for `atamp eval`'s trials stage: array task K of N runs the trials whose index
# % N == K-1 and are not finished yet, each into trials/trial-NNNNN.ron of the shared results
# folder; it does not gather them (the report job does, once the whole array is done).
#
# submit.sh submits it after the train job; by hand, from the folder the experiment's paths are
# relative to:
#   sbatch --array=1-N scripts/slurm/trials.sbatch N EXPERIMENT [--quick] [--out DIR]
# N must be the array's size (passed, so that a rerun of some tasks keeps the same shards).
# $ATAMP names the binary (default: atamp on PATH); --cpus-per-task sets atamp's worker threads.
#SBATCH --job-name=atamp-trials
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N trials.sbatch N EXPERIMENT [--quick] [--out DIR]" >&2
  exit 2
fi
shards=$1
shift
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=1-N}"
command=("${ATAMP:-atamp}" eval "$@" --stage trials --shard "$SLURM_ARRAY_TASK_ID/$shards"
  --threads "${SLURM_CPUS_PER_TASK:-1}")
echo "+ ${command[*]}"
exec "${command[@]}"
