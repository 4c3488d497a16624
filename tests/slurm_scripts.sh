#!/usr/bin/env bash
# scripts/slurm/ on a stand-in Slurm. `sbatch` records each submission (its options, array
# and dependency) and runs the job at once, an array task per id (SLURM_ARRAY_TASK_ID); a
# run whose index is $STANDIN_CUT gets SIGTERM once it has started, as --signal sends it
# before a time limit. `scontrol` answers MaxArraySize ($STANDIN_MAX_ARRAY) and requeues a
# task by running it again. `srun` starts the tasks with mpirun (or one task without it).
# Checked: the array submission and the srun sweep give the tables of `hebbsim sweep
# --jobs 1`; task ids stay under MaxArraySize; a resubmission queues only the missing runs;
# a run that needs another waits for that run's task only; --time, --cpus-per-task, --mem
# reach sbatch; a run cut by the time limit ends interrupted and is requeued.
set -euo pipefail
source_dir=$1 binary_dir=$2
hebbsim=$binary_dir/bin/hebbsim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin" "$work/jobs"
cat > "$work/bin/sbatch" <<'SH'
#!/usr/bin/env bash
set -euo pipefail
array="" export_vars="" options=()
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do
  case "$1" in
    --array=*) array=${1#--array=} ;;
    --export=*) export_vars=${1#--export=ALL,} ;;
  esac
  options+=("$1")
  shift
done
id=$(( $(ls "$STANDIN_DIR/jobs" | wc -l) + 1000 ))
printf '%s %s\n' "$id" "${options[*]}" >> "$STANDIN_DIR/submitted"
printf '%q ' "$export_vars" "$@" > "$STANDIN_DIR/jobs/$id"
script=$1
shift
args=("$@")
if [ -n "$array" ]; then
  offset=${export_vars#HEBBSIM_ARRAY_OFFSET=}
  for part in ${array//,/ }; do
    for i in $(seq "${part%-*}" "${part#*-}"); do
      if [ "$((i + offset))" = "${STANDIN_CUT:-}" ] && [ ! -e "$STANDIN_DIR/cut_done" ]; then
        touch "$STANDIN_DIR/cut_done"
        (
          env SLURM_ARRAY_JOB_ID="$id" SLURM_ARRAY_TASK_ID="$i" HEBBSIM_ARRAY_OFFSET="$offset" \
            bash "$script" "${args[@]}" >> "$STANDIN_LOG" 2>&1 &
          pid=$!
          for _ in $(seq 600); do [ -e "$STANDIN_CUT_WAIT/attempts.csv" ] && break; sleep 0.05; done
          kill -TERM "$pid"
          wait "$pid" || true
        )
      else
        SLURM_ARRAY_JOB_ID="$id" SLURM_ARRAY_TASK_ID="$i" HEBBSIM_ARRAY_OFFSET="$offset" \
          bash "$script" "${args[@]}" >> "$STANDIN_LOG" 2>&1 || true
      fi
    done
  done
else
  bash "$script" "${args[@]}" >> "$STANDIN_LOG" 2>&1 || echo "job $id failed" >> "$STANDIN_LOG"
fi
echo "$id"
SH
cat > "$work/bin/scontrol" <<'SH'
#!/usr/bin/env bash
set -euo pipefail
if [ "$1 $2" = "show config" ]; then
  echo "MaxArraySize            = ${STANDIN_MAX_ARRAY:-1001}"
elif [ "$1" = requeue ]; then
  echo "requeue $2" >> "$STANDIN_DIR/requeued"
  job=${2%_*} task=${2#*_}
  eval "set -- $(cat "$STANDIN_DIR/jobs/$job")"
  offset=${1#HEBBSIM_ARRAY_OFFSET=}
  shift
  script=$1
  shift
  SLURM_RESTART_COUNT=1 SLURM_ARRAY_JOB_ID="$job" SLURM_ARRAY_TASK_ID="$task" \
    HEBBSIM_ARRAY_OFFSET="$offset" bash "$script" "$@" >> "$STANDIN_LOG" 2>&1 &
fi
SH
cat > "$work/bin/srun" <<'SH'
#!/usr/bin/env bash
while [ "${1#-}" != "$1" ]; do shift; done
if command -v mpirun > /dev/null && "$HEBBSIM" sweep --help | grep -q rank-timeout; then
  exec mpirun --oversubscribe --allow-run-as-root -n 2 "$@"
fi
exec "$@"
SH
chmod +x "$work/bin/"*
export PATH=$work/bin:$PATH HEBBSIM=$hebbsim STANDIN_LOG=$work/jobs.log STANDIN_DIR=$work
args=(--quiet --plugin-path "$binary_dir/test_plugins")
fail() { echo "slurm scripts: $*"; cat "$STANDIN_LOG" "$work/submitted" 2> /dev/null; exit 1; }
same_tables() {  # REF OUT
  for f in results.csv table.md sweep.json; do cmp -s "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"; done
}

# Arrays chunked under MaxArraySize 3 (4 runs: task ids 0-2, then 0 with offset 3), and the
# srun sweep: the tables of --jobs 1.
sweep=$source_dir/tests/tables/sweep/small_grid.yaml
"$hebbsim" sweep "$sweep" --out "$work/ref" "${args[@]}" --jobs 1 > /dev/null
STANDIN_MAX_ARRAY=3 bash "$source_dir/scripts/slurm/array.sh" --time 00:20:00 --cpus-per-task 2 \
  --mem 3G "$sweep" "$work/array" "${args[@]}" -- --partition=test > /dev/null
same_tables "$work/ref" "$work/array"
grep -q -- "--array=0,1,2 .*HEBBSIM_ARRAY_OFFSET=0" "$work/submitted" || fail "no first chunk 0-2"
grep -q -- "--array=0 .*HEBBSIM_ARRAY_OFFSET=3" "$work/submitted" || fail "no second chunk at offset 3"
for o in --time=00:20:00 --cpus-per-task=2 --mem=3G --signal=B:TERM@120 --requeue --partition=test \
  "--output=$work/array/slurm/"; do
  grep -q -- "$o" "$work/submitted" || fail "sbatch was not given $o"
done
bash "$source_dir/scripts/slurm/sweep.sbatch" "$sweep" "$work/srun" "${args[@]}" > /dev/null
same_tables "$work/ref" "$work/srun"
grep -q "failed" "$STANDIN_LOG" && fail "a job failed"

# A resubmission after one run was lost queues that run only (and the gather job).
rm -rf "$work/array/runs/first/p_success=0.7/seed81"
: > "$work/submitted"
bash "$source_dir/scripts/slurm/array.sh" "$sweep" "$work/array" "${args[@]}" > /dev/null
[ "$(grep -c -- --array= "$work/submitted")" = 1 ] || fail "resubmitted more than the lost run"
grep -q -- "--array=3 " "$work/submitted" || fail "the lost run (index 3) was not resubmitted"
same_tables "$work/ref" "$work/array"

# Per-run dependencies: a run of level 1 waits for the task of the run it needs, only.
: > "$work/submitted"
bash "$source_dir/scripts/slurm/array.sh" "$source_dir/tests/tables/sweep/chain.yaml" "$work/chain" \
  "${args[@]}" > /dev/null || true
first=$(head -1 "$work/submitted" | cut -d' ' -f1)
for run in 4 5 6 7; do
  grep -q -- "--dependency=afterok:${first}_$((run - 4)) --kill-on-invalid-dep=yes.*--array=$run " \
    "$work/submitted" || fail "run $run does not wait for run $((run - 4)) alone"
done

# A run cut by the time limit ends interrupted and is requeued, then finishes.
slow=$source_dir/tests/tables/sweep/slow.yaml
"$hebbsim" sweep "$slow" --out "$work/slow_ref" "${args[@]}" --jobs 1 > /dev/null
STANDIN_CUT=1 STANDIN_CUT_WAIT=$work/slow/runs/slow/seed71.partial \
  bash "$source_dir/scripts/slurm/array.sh" "$slow" "$work/slow" "${args[@]}" > /dev/null
grep -q "requeue 10[0-9]*_1" "$work/requeued" || fail "the cut run was not requeued"
grep -q "interrupted by the time limit" "$STANDIN_LOG" || fail "the cut run did not end interrupted"
wait
for _ in $(seq 100); do [ -f "$work/slow/runs/slow/seed71/status.json" ] && break; sleep 0.1; done
"$hebbsim" sweep "$slow" --out "$work/slow" "${args[@]}" --gather > /dev/null || fail "the requeued run did not finish"
same_tables "$work/slow_ref" "$work/slow"
echo "slurm scripts: chunked arrays, resubmission, per-run dependencies, options, requeue"
