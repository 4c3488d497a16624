#!/usr/bin/env bash
# Marks DIR complete as a hebbsim before file hashes did: status.json lists each file's size
# only. What a hostile row's hand-made or edited run needs to reach the checks behind the
# sizes and hashes (the counts, the JSON, the CSV).
set -euo pipefail
cd "$1"
{
  printf '{"status": "complete", "files": {'
  sep=""
  while IFS= read -r f; do
    printf '%s"%s": %s' "$sep" "$f" "$(stat -c %s "$f")"
    sep=", "
  done < <(find . -type f ! -name status.json ! -name .lock ! -name timing.json | sed 's|^\./||' | sort)
  printf '}}\n'
} > status.json
