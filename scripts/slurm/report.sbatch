#!/usr/bin/env bash
# Slurm job for `atamp eval`'s report stage: one job, after the whole trials array. It gathers
# every trial into trials.ron (failing, with the missing trials named, if any is not there) and
# writes the results, the plot and the report exactly as `atamp eval` does.
#
# submit.sh submits it; by hand, from the folder the experiment's paths are relative to:
#   sbatch --dependency=afterok:TRIALS_ID scripts/slurm/report.sbatch EXPERIMENT [--quick] [--out DIR]
# $ATAMP names the binary (default: atamp on PATH).
#SBATCH --job-name=atamp-report
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: sbatch report.sbatch EXPERIMENT [--quick] [--out DIR]" >&2
  exit 2
fi
command=("${ATAMP:-atamp}" eval "$@" --stage report --threads "${SLURM_CPUS_PER_TASK:-1}")
echo "+ ${command[*]}"
exec "${command[@]}"
