#!/usr/bin/env bash
# House rules the build can check: no source file points at a document the
# repository does not ship (the input contract is docs/input.md) or speaks of
# issues, and no library source file is over about 600 lines (one concept a
# file). Prints every offender; exits 1 if there is any.
set -u
root=$1
cd "$root" || exit 1
status=0
sources=$(git ls-files 2>/dev/null | grep -E '\.(cpp|hpp|h|sh|txt|cmake|in|py)$' || \
          find . -path ./build -prune -o -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.sh' \) -print)
cited=$(echo "$sources" | xargs grep -nE 'DESIGN\.md|[Ii]ssue [0-9]+' 2>/dev/null | grep -v '^tests/house_test.sh:')
if [ -n "$cited" ]; then
  echo "FAIL: sources cite a document the repository does not have, or an issue:"
  echo "$cited"
  status=1
fi
for f in $(echo "$sources" | grep -E '^(support|predicates|corpus|kernels|fuzz|reports|cli|python)/.*\.(cpp|hpp)$'); do
  n=$(wc -l < "$f")
  if [ "$n" -gt 650 ]; then
    echo "FAIL: $f has $n lines (one concept a file: split it)"
    status=1
  fi
done
[ -f docs/input.md ] || { echo "FAIL: docs/input.md (the input contract) is missing"; status=1; }
[ $status -eq 0 ] && echo "house rules hold"
exit $status
