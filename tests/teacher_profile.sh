#!/usr/bin/env bash
# The paper's description of its demonstrations as thresholds (docs/teacher_profile.md),
# checked on the profile of a short run of each teacher in tests/tables/teacher_profile_runs.csv:
# 40 demonstrations at d = 40 mm and 40 at d = 20 mm, seed 1 (a tuning seed), no test attempts.
# A row says whether that teacher must meet every threshold (pass) or miss some (fail).
#   teacher_profile.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 hebbsim=$2/bin/hebbsim
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
while IFS=, read -r name config expect; do
  [[ $name == name || $name == \#* ]] && continue
  for d in 0.04 0.02; do
    "$hebbsim" run "$src/$config" --seed 1 --out "$tmp/$name-$d" --set phases.test.attempts=0 \
      --set plugins.pushing.params.d=$d > "$tmp/$name-$d.log" 2>&1 ||
      { echo "$name: the run failed"; cat "$tmp/$name-$d.log"; exit 1; }
  done
  status=0
  python3 "$src/scripts/teacher_profile.py" "$tmp/$name-0.04" --d20 "$tmp/$name-0.02" \
    --check "$src/tests/tables/teacher_profile_thresholds.csv" > "$tmp/$name.txt" || status=$?
  [[ $status -le 1 ]] || { echo "$name: teacher_profile.py failed"; cat "$tmp/$name.txt"; exit 1; }
  got=$([[ $status -eq 0 ]] && echo pass || echo fail)
  sed -n '/^## Thresholds/,$p' "$tmp/$name.txt" | sed "s/^/$name: /"
  if [[ $got != "$expect" ]]; then
    echo "$name: expected the thresholds to $expect, they $got"
    fail=1
  fi
done < "$src/tests/tables/teacher_profile_runs.csv"
exit $fail
