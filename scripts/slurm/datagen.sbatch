#!/usr/bin/env bash
# Slurm job array for `atamp eval`'s datagen stage: array task K of N labels the dataset's parts
# whose index % N == K-1 into the results folder's data/. The tasks run at once on a shared
# folder; the train job waits for all of them (`--dependency=afterok:ARRAY_ID`).
#
# submit.sh submits it; by hand, from the folder the experiment's paths are relative to:
#   sbatch --array=1-N scripts/slurm/datagen.sbatch N EXPERIMENT [--quick] [--out DIR]
# N must be the array's size (it is passed, not read from the array, so that a rerun of some
# tasks, `--array=2,5`, keeps the same shards). $ATAMP names the binary (default: atamp on PATH);
# --cpus-per-task sets atamp's worker threads.
#SBATCH --job-name=atamp-datagen
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N datagen.sbatch N EXPERIMENT [--quick] [--out DIR]" >&2
  exit 2
fi
shards=$1
shift
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=1-N}"
command=("${ATAMP:-atamp}" eval "$@" --stage datagen --shard "$SLURM_ARRAY_TASK_ID/$shards"
  --threads "${SLURM_CPUS_PER_TASK:-1}")
echo "+ ${command[*]}"
exec "${command[@]}"
