#!/usr/bin/env bash
# Submits a sweep as Slurm job arrays, for clusters without MPI: one array task per run
# (`hebbsim sweep --only INDEX`), one array per dependency level (studies with
# weights_from wait for the level before), then a gather job that writes the tables. Usage:
#   scripts/slurm/array.sh SWEEP OUT [sweep options] [-- sbatch options]
# e.g. scripts/slurm/array.sh configs/paper.yaml out/paper --seeds 20 -- --partition=short
# $HEBBSIM names the executable (default: hebbsim on PATH). Run it again to redo what failed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sweep=$1 out=$2
shift 2
sweep_args=() sbatch_args=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then
    shift
    sbatch_args=("$@")
    break
  fi
  sweep_args+=("$1")
  shift
done
hebbsim=${HEBBSIM:-hebbsim}
mkdir -p "$out"
# index level study cell seed dir; indices of one level are contiguous.
list=$("$hebbsim" sweep "$sweep" --out "$out" "${sweep_args[@]}" --list)
after=()
for level in $(echo "$list" | awk 'NR > 1 {print $2}' | sort -un); do
  range=$(echo "$list" | awk -v l="$level" 'NR > 1 && $2 == l {if (!a) a = $1 "-"; b = $1} END {print a b}')
  job=$(sbatch --parsable "${sbatch_args[@]}" "${after[@]}" --array="$range" \
    "$here/array_task.sbatch" "$sweep" "$out" "${sweep_args[@]}")
  after=(--dependency=afterany:"$job")
  echo "level $level: runs $range, job $job"
done
job=$(sbatch --parsable "${sbatch_args[@]}" "${after[@]}" "$here/gather.sbatch" "$sweep" "$out" \
  "${sweep_args[@]}")
echo "gather: job $job (fails, naming them, when runs are missing)"
