#!/usr/bin/env bash
# Install the SDK into a temporary prefix, build examples/third_party_plugin against it
# out of tree, and run an experiment that loads it with the installed hebbsim.
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/examples/third_party_plugin" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null
listing=$("$work/prefix/bin/hebbsim" plugins --plugin-path "$work/example" --json)
grep -q '"name": "sine_sensor"' <<<"$listing"
grep -q '"name": "pixel_counters"' <<<"$listing"  # the installed plugins are found too
"$work/prefix/bin/hebbsim" run "$src/examples/third_party_plugin/experiment.yaml" --quiet \
  --plugin-path "$work/example" --out "$work/out"
rows=$(wc -l < "$work/out/sine_sensor.csv")
# 2 attempts x 1 s x 20 Hz = 40 rows, plus the header
[ "$rows" -eq 41 ] || { echo "expected 41 lines in sine_sensor.csv, got $rows"; exit 1; }
grep -q '"attempts": 2' "$work/out/summary.json"
echo "third-party plugin built out of tree and loaded"
