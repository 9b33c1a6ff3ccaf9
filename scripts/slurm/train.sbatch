#!/usr/bin/env bash
# Slurm job for `atamp eval`'s train stage: one job, after the whole datagen array. It trains the
# estimator on the whole dataset (model.safetensors in the results folder) and runs the label
# check when the experiment asks for one.
#
# submit.sh submits it; by hand, from the folder the experiment's paths are relative to:
#   sbatch --dependency=afterok:DATAGEN_ID scripts/slurm/train.sbatch EXPERIMENT [--quick] [--out DIR]
# $ATAMP names the binary (default: atamp on PATH); --cpus-per-task sets atamp's worker threads.
#SBATCH --job-name=atamp-train
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: sbatch train.sbatch EXPERIMENT [--quick] [--out DIR]" >&2
  exit 2
fi
command=("${ATAMP:-atamp}" eval "$@" --stage train --threads "${SLURM_CPUS_PER_TASK:-1}")
echo "+ ${command[*]}"
exec "${command[@]}"
