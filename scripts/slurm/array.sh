#!/usr/bin/env bash
# Submits a sweep as Slurm job arrays, for clusters without MPI. Usage:
#   scripts/slurm/array.sh [--time T] [--cpus-per-task N] [--mem M] [--signal-s S] \
#     SWEEP OUT [sweep options] [-- sbatch options]
# e.g. scripts/slurm/array.sh --time 02:00:00 --mem 4G configs/paper.yaml out/paper --seeds 20 \
#        -- --partition=short
# - Only the runs not finished are submitted: running it again redoes what failed, what the
#   time limit cut, what never ran.
# - Runs that need no other (level 0) go in job arrays, chunked so that no task id reaches
#   the cluster's MaxArraySize: a task's run is its id plus the chunk's HEBBSIM_ARRAY_OFFSET.
# - A run that needs others (weights_from, demos_from) is a job of its own that waits for
#   exactly those runs (afterok on their array tasks), not for their whole level.
# - Each run gets --time (01:00:00), --cpus-per-task (1), --mem (the cluster's default) and
#   SIGTERM S seconds (120) before its time limit: the run ends interrupted and its task is
#   requeued (array_task.sbatch, at most 3 times).
# - Slurm's output files go to OUT/slurm/. Last, a gather job (after all of them) writes the
#   tables and fails, naming them, when runs are missing.
# $HEBBSIM names the executable (default: hebbsim on PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
time_limit=01:00:00 cpus=1 mem="" lead=120
while [ $# -gt 0 ]; do
  case "$1" in
    --time) time_limit=$2 && shift 2 ;;
    --cpus-per-task) cpus=$2 && shift 2 ;;
    --mem) mem=$2 && shift 2 ;;
    --signal-s) lead=$2 && shift 2 ;;
    *) break ;;
  esac
done
if [ $# -lt 2 ]; then
  echo "usage: $0 [--time T] [--cpus-per-task N] [--mem M] [--signal-s S] SWEEP OUT [sweep options] [-- sbatch options]" >&2
  exit 2
fi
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
mkdir -p "$out/slurm"
max_array=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" {print $3}' || true)
max_array=${max_array:-1001}
run_options=(--time="$time_limit" --cpus-per-task="$cpus" --signal=B:TERM@"$lead" --requeue
  --output="$out/slurm/hebbsim-run-%A_%a.out")
[ -z "$mem" ] || run_options+=(--mem="$mem")
# index level study cell seed dir needs done, tab-separated.
list=$("$hebbsim" sweep "$sweep" --out "$out" "${sweep_args[@]}" --list | tail -n +2)
declare -A task_of  # run index -> JOB_TASK of its array task
jobs=()
submit() {  # ARRAY OFFSET [sbatch options]: the job id
  local array=$1 offset=$2
  shift 2
  sbatch --parsable "${sbatch_args[@]}" "${run_options[@]}" "$@" --array="$array" \
    --export=ALL,HEBBSIM_ARRAY_OFFSET="$offset" "$here/array_task.sbatch" "$sweep" "$out" \
    "${sweep_args[@]}"
}

# Level 0: the missing runs, a job array per chunk of task ids.
level0=$(echo "$list" | awk -F'\t' '$2 == 0 && $8 == "no" {print $1}')
for chunk in $(echo "$level0" | awk -v m="$max_array" 'NF {print int($1 / m)}' | sort -un); do
  offset=$((chunk * max_array))
  runs=$(echo "$level0" | awk -v m="$max_array" -v c="$chunk" 'NF && int($1 / m) == c')
  tasks=$(echo "$runs" | awk -v o="$offset" '{print $1 - o}' | paste -sd, -)
  job=$(submit "$tasks" "$offset")
  jobs+=("$job")
  for i in $runs; do task_of[$i]=${job}_$((i - offset)); done
  echo "runs $(echo "$runs" | head -1) to $(echo "$runs" | tail -1) (missing ones): job array $job"
done
# Levels 1 and up: a job per missing run, after the runs it needs (those resubmitted now).
while IFS=$'\t' read -r index level _ _ _ _ needs done; do
  [ -n "$index" ] && [ "$level" -gt 0 ] && [ "$done" = no ] || continue
  after=()
  for n in ${needs//,/ }; do
    [ -z "${task_of[$n]:-}" ] || after+=("${task_of[$n]}")
  done
  dependency=()
  [ ${#after[@]} -eq 0 ] || dependency=(--dependency="afterok:$(IFS=:; echo "${after[*]}")" --kill-on-invalid-dep=yes)
  offset=$((index / max_array * max_array))
  job=$(submit "$((index - offset))" "$offset" "${dependency[@]}")
  jobs+=("$job")
  task_of[$index]=${job}_$((index - offset))
  echo "run $index: job $job${after[*]:+, after ${after[*]}}"
done <<< "$list"
gather=()
[ ${#jobs[@]} -eq 0 ] || gather=(--dependency="afterany:$(IFS=:; echo "${jobs[*]}")")
job=$(sbatch --parsable "${sbatch_args[@]}" "${gather[@]}" --output="$out/slurm/hebbsim-gather-%j.out" \
  "$here/gather.sbatch" "$sweep" "$out" "${sweep_args[@]}")
echo "gather: job $job (fails, naming them, when runs are missing)"
