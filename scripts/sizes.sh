#!/usr/bin/env bash
# scripts/sizes.sh [TREE]: the functions over 80 lines and the files over 600 lines of the
# C++ in core/ and plugins/ (docs/architecture.md, "Sizes"). Needs universal-ctags
# (apt-get install universal-ctags), which gives each function's first and last line.
#
# A function or file that is long for a reason says so in a comment line starting
# "// Long:" in the comment block directly above the function, or in the file's opening
# comment block. Those are listed apart, with their reason, and not counted.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

# The reason ("Long: ...") in the comment block that ends just above line $2 of file $1, or
# nothing.
reason() {
  awk -v n="$2" 'NR == n { exit }
    /^[[:space:]]*\/\// { block = block "\n" $0; next }
    { block = "" }
    END { if (match(block, /\/\/ Long: [^\n]*/)) print substr(block, RSTART + 9, RLENGTH - 9) }' "$1"
}

# The first line of file $1 that is not a comment.
after_opening_comment() {
  awk '!/^[[:space:]]*\/\// { print NR; found = 1; exit } END { if (!found) print NR + 1 }' "$1"
}

excused=()
count=0
while read -r n file line name; do
  why=$(reason "$file" "$line")
  if [ -n "$why" ]; then
    excused+=("$n $file:$line $name ($why)")
  else
    echo "$n $file:$line $name"
    count=$((count + 1))
  fi
done < <(ctags -x --_xformat='%{line} %{end} %F %N' --kinds-C++=f --languages=C++ -R core plugins |
  awk '{n = $2 - $1 + 1; if (n > 80) print n, $3, $1, $4}' | sort -k1,1rn -k2,2 -k3,3n)
echo "$count functions over 80 lines"
for e in "${excused[@]+"${excused[@]}"}"; do echo "  with a reason: $e"; done

count=0
excused=()
while read -r n file; do
  why=$(reason "$file" "$(after_opening_comment "$file")")
  if [ -n "$why" ]; then
    excused+=("$n $file ($why)")
  else
    printf '%7d %s\n' "$n" "$file"
    count=$((count + 1))
  fi
done < <(find core plugins \( -name '*.cpp' -o -name '*.hpp' \) -exec wc -l {} + |
  awk '$2 != "total" && $1 > 600 {print $1, $2}' | sort -k1,1rn -k2,2)
echo "$count files over 600 lines"
for e in "${excused[@]+"${excused[@]}"}"; do echo "  with a reason: $e"; done
