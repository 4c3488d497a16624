#!/usr/bin/env bash
# One run of a sweep: the array task id is the run's index in `hebbsim sweep --list`.
# Submitted by array.sh; no tables (gather.sbatch writes them).
#SBATCH --job-name=hebbsim-run
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=hebbsim-run-%A_%a.out
set -euo pipefail
sweep=$1 out=$2
shift 2
exec "${HEBBSIM:-hebbsim}" sweep "$sweep" --out "$out" "$@" --only "$SLURM_ARRAY_TASK_ID"
