#!/usr/bin/env bash
# The default experiment: condition 1 of the paper at one seed (40 training attempts, 40
# test attempts with takeover after 4 s), a video of the first test attempts, and the report.
set -euo pipefail
build=${1:-build}
out=${DEMO_OUT:-out/demo}
hebbsim="$build/bin/hebbsim"
"$hebbsim" run configs/condition1.yaml --seed 1 --out "$out" --video "$out/demo.mp4" --video-attempts 40-43
"$hebbsim" report "$out"
echo
echo "demo: results in $out (summary.json, attempts.csv), video $out/demo.mp4, report $out/report/index.html"
