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
#
# The array and the CPUs are sbatch's own flags (`sbatch --array=1-8 --cpus-per-task=4 …`
# overrides the lines below); the study is overridable from the environment
# (tests/study_slurm.rs submits this file to a real one-node Slurm with a small grid):
#   ACMLAB   the acmlab executable (default: acmlab on PATH)
#   VARY     the varied keys, space-separated KEY=LEVELS (default: a 12 × 5 grid)
#   BASE     the flags of every run (default: --voltage 750 --cycles 5)
#SBATCH --job-name=acmlab-study
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --requeue
#SBATCH --output=study-%A_%a.log
set -euo pipefail
ACMLAB=${ACMLAB:-acmlab}
VARY=${VARY:-"excitation.frequency_hz=0.3:3:log:12 flap.counterweight_mass_kg=0.040:0.056:5"}
BASE=${BASE:-"--voltage 750 --cycles 5"}
STUDY=()
for v in $VARY; do STUDY+=(--vary "$v"); done
# shellcheck disable=SC2206 # BASE is a list of flags
STUDY+=($BASE)
"$ACMLAB" study "${STUDY[@]}" \
  --shard-from-env slurm --resume \
  --out "study-part-${SLURM_ARRAY_TASK_ID}.csv"
