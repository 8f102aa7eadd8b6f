#!/bin/bash
# A design study as a Slurm job array: each array task runs one shard of the same study,
# then one `acmlab study merge` joins the parts (and checks that no point is missing or
# doubled). Submit with:   sbatch examples/study_slurm.sbatch
# and, once every task has finished:
#   acmlab study merge study-part-*.csv --out study.csv --plot study.png --chart-output amplitude_deg
#
# The shard comes from the environment (--shard-from-env slurm): K from SLURM_ARRAY_TASK_ID,
# _MIN and _STEP (so --array=0-3 or --array=1-7:2 both work), N from SLURM_ARRAY_TASK_COUNT;
# the threads from SLURM_CPUS_PER_TASK. A task that is pre-empted and requeued continues its
# partial file (--resume) instead of starting again.
#SBATCH --job-name=acmlab-study
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --requeue
#SBATCH --output=study-%A_%a.log
set -euo pipefail
acmlab study \
  --vary excitation.frequency_hz=0.3:3:log:12 \
  --vary flap.counterweight_mass_kg=0.040:0.056:5 \
  --voltage 750 --cycles 5 \
  --shard-from-env slurm --resume \
  --out "study-part-${SLURM_ARRAY_TASK_ID}.csv"
