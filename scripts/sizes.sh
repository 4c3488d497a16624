#!/usr/bin/env bash
# scripts/sizes.sh [TREE]: the functions over 80 lines and the files over 600 lines of the
# C++ in core/ and plugins/ (docs/architecture.md, "Sizes"). Needs universal-ctags
# (apt-get install universal-ctags), which gives each function's first and last line.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
ctags -x --_xformat='%{line} %{end} %F %N' --kinds-C++=f --languages=C++ -R core plugins |
  awk '{n = $2 - $1 + 1; if (n > 80) print n, $3 ":" $1, $4}' | sort -rn |
  awk '{print} END {print NR " functions over 80 lines"}'
find core plugins \( -name '*.cpp' -o -name '*.hpp' \) -exec wc -l {} + |
  awk '$2 != "total" && $1 > 600 {print; n++} END {print n + 0 " files over 600 lines"}'
