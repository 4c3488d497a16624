#!/usr/bin/env bash
# Sweep scaling on this machine, as JSON: parallel efficiency of `hebbsim sweep` at 1 and 2
# MPI ranks on real (shortened) runs, and the coordinator's CPU per run with 16
# oversubscribed ranks on very short runs. Run it on an idle machine:
#   flock /work/.build.lock bash bench/sweep_mpi.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
hebbsim=$build/bin/hebbsim
mpirun=(mpirun --oversubscribe --allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { python3 -c "import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$@"; }
# wall seconds of one sweep into a fresh directory
sweep() {
  local out=$work/$1
  shift
  "$@" --quiet --out "$out" --plugin-path "$build/test_plugins" > /dev/null
  field "$out/sweep_timing.json" wall_s
}
eff=$here/sweep_efficiency.yaml
serial=$(sweep serial "$hebbsim" sweep "$eff" --jobs 1)
one=$(sweep one "${mpirun[@]}" -n 1 "$hebbsim" sweep "$eff")
two=$(sweep two "${mpirun[@]}" -n 2 "$hebbsim" sweep "$eff")
for d in one two; do cmp "$work/serial/table.md" "$work/$d/table.md"; done
sweep overhead "${mpirun[@]}" -n 16 "$hebbsim" sweep "$here/sweep_overhead.yaml" > /dev/null
python3 - "$serial" "$one" "$two" "$work/overhead/sweep_timing.json" <<'PY'
import json, sys
serial, one, two = map(float, sys.argv[1:4])
o = json.load(open(sys.argv[4]))
print(json.dumps({
    "runs": 10,
    "serial_wall_s": round(serial, 2),
    "mpi1_wall_s": round(one, 2),
    "mpi2_wall_s": round(two, 2),
    "efficiency_1_rank": round(serial / one, 3),   # against --jobs 1 without MPI
    "efficiency_2_ranks": round(one / (2 * two), 3),  # T1 / (2 T2), both over MPI
    "overhead_ranks": o["slots"],
    "overhead_runs": o["runs_started"],
    "overhead_wall_s": round(o["wall_s"], 2),
    "overhead_runs_per_s": round(o["runs_started"] / o["wall_s"], 1),
    "coordinator_cpu_ms_per_run": round(o["coordinator_cpu_ms_per_run"], 2),
}, indent=2))
PY
