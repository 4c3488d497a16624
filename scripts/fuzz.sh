#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang) into build-fuzz/ and runs each one.
#   scripts/fuzz.sh smoke            a few seconds each (CI)
#   scripts/fuzz.sh RUNS [HARNESS]   RUNS executions each (e.g. 1000000), or of one harness
#   FUZZ_NO_BUILD=1                  run what is built, without building first
# New inputs found go to build-fuzz/corpus/HARNESS (the seed corpus, fuzz/corpus/, stays as
# committed); a crash, a leak or a hang (over 10 s) stops the run and leaves its input in
# build-fuzz/crash-*, and the script fails.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-smoke}
build=${FUZZ_BUILD:-build-fuzz}
harnesses=(${2:-fuzz_experiment fuzz_scene fuzz_weights fuzz_run_outputs fuzz_demos fuzz_demo_stream
  fuzz_trace fuzz_grid})
[ -f "$build/build.ninja" ] ||
  CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEBBSIM_FUZZ=ON \
    -DBUILD_TESTING=OFF >/dev/null
[ -n "${FUZZ_NO_BUILD:-}" ] || cmake --build "$build" --target "${harnesses[@]}"
# The harnesses write their inputs as files: in memory (tmpfs), they run many times faster.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
if [ "$mode" = smoke ]; then limit=(-max_total_time=5); else limit=(-runs="$mode"); fi
for h in "${harnesses[@]}"; do
  corpus=$build/corpus/${h#fuzz_}
  log=$build/$h.log
  mkdir -p "$corpus"
  echo "== $h"
  start=$SECONDS
  # -rss_limit_mb: an input may not make a reader allocate without bound.
  if ! "$build/bin/$h" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$build/crash-$h-" -print_final_stats=1 "$corpus" "fuzz/corpus/${h#fuzz_}" \
    >"$log" 2>&1; then
    grep -aE -A30 "==[0-9]+==ERROR|ERROR: libFuzzer|runtime error" "$log" | head -60 >&2
    echo "fuzz: $h failed (input in $build/crash-$h-*, log $log)" >&2
    exit 1
  fi
  grep -aE "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb" "$log"
  echo "$h: $((SECONDS - start)) s"
done
