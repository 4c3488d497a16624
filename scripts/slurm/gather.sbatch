#!/usr/bin/env bash
# After the arrays: results.csv, table.md and sweep.json from the finished runs; fails,
# naming them, when runs are missing. Submitted by array.sh.
#SBATCH --job-name=hebbsim-gather
#SBATCH --ntasks=1
#SBATCH --time=00:10:00
#SBATCH --output=hebbsim-gather-%j.out
set -euo pipefail
sweep=$1 out=$2
shift 2
exec "${HEBBSIM:-hebbsim}" sweep "$sweep" --out "$out" "$@" --gather
