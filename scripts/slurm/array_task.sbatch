#!/usr/bin/env bash
# One run of a sweep (submitted by array.sh): its index in `hebbsim sweep --list` is the
# array task id plus $HEBBSIM_ARRAY_OFFSET (array.sh keeps task ids under MaxArraySize). No
# tables here (gather.sbatch writes them). The SIGTERM array.sh asks for before the time
# limit (--signal=B:TERM@S) ends the run interrupted (exit 143), and the task is requeued to
# run it again, at most 3 times.
#SBATCH --job-name=hebbsim-run
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
set -uo pipefail
sweep=$1 out=$2
shift 2
index=$((SLURM_ARRAY_TASK_ID + ${HEBBSIM_ARRAY_OFFSET:-0}))
"${HEBBSIM:-hebbsim}" sweep "$sweep" --out "$out" "$@" --only "$index" &
pid=$!
trap 'kill -TERM "$pid" 2> /dev/null' TERM
wait "$pid"
status=$?
# A trapped signal ends `wait` early: wait again, for how the run itself ended.
if kill -0 "$pid" 2> /dev/null; then
  wait "$pid"
  status=$?
fi
if [ "$status" -eq 143 ] && [ "${SLURM_RESTART_COUNT:-0}" -lt 3 ]; then
  echo "run $index: interrupted by the time limit, requeued"
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
fi
exit "$status"
