#!/usr/bin/env bash
# Every file hebbsim reads goes through its one door in (InputFile, hebbsim/files.hpp), every
# library through Library (hebbsim/library.hpp), every artefact through the door out
# (StagedOutput, write_file_atomically, AppendFile). This fails naming any call in core/,
# plugins/ or examples/ that opens, maps, loads or renames a file some other way, unless the
# list below allows it in that file, with why. A new reader or writer goes through a door, or
# here with its reason.
set -euo pipefail
source_dir=$1
cd "$source_dir"
calls='std::[io]?fstream|fopen\(|freopen\(|::open\(|[^a-zA-Z_.>:]open\(|openat\(|creat\(|mmap\(|dlopen\(|H5Fopen|H5Fcreate|popen\(|LoadFile|imread|imwrite|writer_\.open|rename\(|renameat|fs::copy|copy_file'
# file: the calls it may make, and why.
allowed=(
  "core/sdk/files.cpp:::open\(|rename\(|renameat"        # the doors themselves
  "core/sdk/library.cpp:dlopen\("                        # the door for libraries
  "core/src/run_dir.cpp:::open\("                        # lock files (flock), not read
  "core/src/sweep_run.cpp:[^a-zA-Z_.>:]open\(|rename\("  # a child's stdin, its log, moved into its staged run
  "core/src/record/load_demos.cpp:::open\("              # /proc/self/statm, after fork: no allocation
  "core/src/record/demos.cpp:H5Fcreate"                  # the dataset, at its staging name
  "core/src/record/read_demos.cpp:H5Fopen"               # an image in memory, in the sandboxed child
  "core/src/render/codecs.cpp:writer_\.open"             # a video, at its staging name
  "core/src/bench/python_step.cpp:popen\("               # a benchmark's python3 child, its stdout
  "core/src/inspect/graph.cpp:popen\("                   # Graphviz, drawing to a staging name
)
status=0
while IFS= read -r hit; do
  file=${hit%%:*}
  rest=${hit#*:}
  code=${rest#*:}
  code=${code#"${code%%[![:space:]]*}"}
  case "$code" in //*) continue ;; esac  # a comment
  ok=false
  for a in "${allowed[@]}"; do
    [ "${a%%:*}" = "$file" ] && echo "$code" | grep -qE "${a#*:}" && ok=true
  done
  if ! $ok; then
    echo "$file:${rest%%:*}: $code"
    status=1
  fi
done < <(grep -rnE "$calls" core plugins examples --include='*.cpp' --include='*.hpp' |
  grep -vE "(Library|Loader|NetworkLog)::open\(|\b(lib|log_|library|module)\.?(->)?open\(|void open\(|open\(options\)|open\(f\.string|> open\(const" || true)
if [ $status -ne 0 ]; then
  echo "doors: the calls above open, load or rename files outside hebbsim's doors" \
    "(InputFile, Library, StagedOutput, write_file_atomically, AppendFile: hebbsim/files.hpp," \
    "hebbsim/library.hpp)"
  exit 1
fi
echo "doors: every reader, library and writer goes through its door"
