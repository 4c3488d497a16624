#!/usr/bin/env bash
# scripts/slurm/ on a stand-in Slurm: `sbatch` runs the job at once (an array task per index,
# SLURM_ARRAY_TASK_ID set) and `srun` starts the tasks with mpirun (or one task without it).
# The array submission and the srun sweep must give the tables of `hebbsim sweep --jobs 1`.
set -euo pipefail
source_dir=$1 binary_dir=$2
hebbsim=$binary_dir/bin/hebbsim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
cat > "$work/bin/sbatch" <<'SH'
#!/usr/bin/env bash
set -euo pipefail
array=""
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do
  case "$1" in --array=*) array=${1#--array=} ;; esac
  shift
done
script=$1
shift
id=$((RANDOM + 1000))
if [ -n "$array" ]; then
  for i in $(seq "${array%-*}" "${array#*-}"); do
    SLURM_ARRAY_TASK_ID=$i bash "$script" "$@" >> "$STANDIN_LOG" 2>&1 || true
  done
else
  bash "$script" "$@" >> "$STANDIN_LOG" 2>&1 || echo "job $id failed" >> "$STANDIN_LOG"
fi
echo "$id"
SH
cat > "$work/bin/srun" <<'SH'
#!/usr/bin/env bash
while [ "${1#-}" != "$1" ]; do shift; done
if command -v mpirun > /dev/null && "$HEBBSIM" sweep --help | grep -q rank-timeout; then
  exec mpirun --oversubscribe --allow-run-as-root -n 2 "$@"
fi
exec "$@"
SH
chmod +x "$work/bin/sbatch" "$work/bin/srun"
export PATH=$work/bin:$PATH HEBBSIM=$hebbsim STANDIN_LOG=$work/jobs.log
sweep=$source_dir/tests/tables/sweep/small_grid.yaml
args=(--quiet --plugin-path "$binary_dir/test_plugins")

"$hebbsim" sweep "$sweep" --out "$work/ref" "${args[@]}" --jobs 1 > /dev/null
bash "$source_dir/scripts/slurm/array.sh" "$sweep" "$work/array" "${args[@]}" -- --partition=test
bash "$source_dir/scripts/slurm/sweep.sbatch" "$sweep" "$work/srun" "${args[@]}" > /dev/null
for out in array srun; do
  for f in results.csv table.md sweep.json; do
    cmp "$work/ref/$f" "$work/$out/$f" || { cat "$STANDIN_LOG"; exit 1; }
  done
done
grep -q "failed" "$STANDIN_LOG" && { cat "$STANDIN_LOG"; exit 1; }
echo "slurm scripts: array and srun sweeps equal --jobs 1"
