#!/usr/bin/env bash
# Size rules of the sources (issue 11): no file in core/ widgets/ app/ over MAX_FILE lines unless its
# first 15 lines give the reason ("over 800 lines because ..."), and no function body over
# MAX_FUNCTION lines (lambdas count in their enclosing function). Usage: check_sizes.sh [ROOT]
set -euo pipefail
root=${1:-.}
max_file=${MAX_FILE:-800}
max_function=${MAX_FUNCTION:-150}
report=$(mktemp)
trap 'rm -f "$report"' EXIT
status=0
while IFS= read -r file; do
  relative=${file#"$root"/}
  layer=${relative%%/*}
  if ! grep -qE "(^|[[:space:]])${relative#*/}([[:space:]]|\)|$)" "$root/$layer/CMakeLists.txt" &&
     [ "$relative" != app/main.cpp ]; then
    echo "$file: not listed in $layer/CMakeLists.txt"
    status=1
  fi
  lines=$(wc -l <"$file")
  if [ "$lines" -gt "$max_file" ] && ! head -n 15 "$file" | grep -qi "over $max_file lines because"; then
    echo "$file: $lines lines (limit $max_file; say why in the header, or split it)"
    status=1
  fi
  # Brace depth outside namespace/class/struct/enum/extern/union scopes marks a function body.
  awk -v limit="$max_function" -v file="$file" '
    BEGIN { depth = 0; scopes = 0; start = 0; incomment = 0; status = 0 }
    {
      line = $0
      if (incomment) { if (sub(/.*\*\//, "", line)) incomment = 0; else next }
      gsub(/\/\*([^*]|\*+[^*\/])*\*+\//, "", line)
      if (match(line, /\/\*/)) { line = substr(line, 1, RSTART - 1); incomment = 1 }
      gsub(/\\\\/, "", line); gsub(/\\"/, "", line); gsub(/"[^"]*"/, "\"\"", line)
      gsub(/\x27[^\x27]*\x27/, "0", line)
      sub(/\/\/.*/, "", line)
      context = context " " line
      n = length(line)
      for (i = 1; i <= n; i++) {
        c = substr(line, i, 1)
        if (c == "{") {
          if (start == 0 && depth == scopes) {
            head = context; sub(/.*[;}]/, "", head)
            if (head ~ /(namespace|class|struct|enum|union|extern "")[^(]*$/ && head !~ /\)[^(]*$/) {
              scope[++scopes] = depth
            } else if (head ~ /\)/ || head ~ /(try|else)[ \t]*$/) {
              start = NR; signature = head
            } else {
              scope[++scopes] = depth  # an initializer list or a table: not a function
            }
          }
          depth++
        } else if (c == "}") {
          depth--
          if (start > 0 && depth == scopes) {
            if (NR - start + 1 > limit) {
              gsub(/^[ \t]+|[ \t]+$/, "", signature)
              printf "%s:%d: function of %d lines (limit %d): %s\n", file, start, NR - start + 1, limit, substr(signature, 1, 90)
              status = 1
            }
            start = 0
          } else if (scopes > 0 && depth == scope[scopes]) {
            scopes--
          }
          context = ""
        } else if (c == ";") {
          context = ""
        }
      }
      if (length(context) > 2000) context = substr(context, length(context) - 1000)
    }
    END { exit status }' "$file" || status=1
done < <(find "$root/core" "$root/widgets" "$root/app" -type f \( -name '*.cpp' -o -name '*.h' \) | sort) | tee "$report"
breaches=$(wc -l <"$report")
if [ "$breaches" -gt 0 ]; then
  echo "$breaches breaches of the source rules under $root"
  exit 1
fi
echo "sources of $root: listed, files <= $max_file lines, functions <= $max_function lines"
