#!/usr/bin/env bash
# Every experiment and sweep file shipped in configs/ loads: experiments validate, sweeps plan
# (which loads each study's experiment and scene). A broken diagnostic scene once slipped by.
#   shipped_configs.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=$1 hebbsim=$2/bin/hebbsim
fail=0
for f in "$src"/configs/*.yaml "$src"/configs/*/*.yaml; do
  # configs/teach.yaml is what `hebbsim teach` puts in an experiment (tests/teach_keyboard.sh).
  if grep -q '^person:' "$f"; then continue; fi
  if grep -q '^sweep:' "$f"; then
    "$hebbsim" sweep "$f" --list --out "$(mktemp -d)" > /dev/null 2> /tmp/shipped_configs.err
  else
    "$hebbsim" validate "$f" > /dev/null 2> /tmp/shipped_configs.err
  fi || { echo "does not load: $f"; cat /tmp/shipped_configs.err; fail=1; }
done
exit $fail
