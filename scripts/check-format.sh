#!/usr/bin/env bash
# Fails, listing the files, when a C++ file of the repository differs from what clang-format
# (.clang-format at the root) makes of it. `make test` runs it; `clang-format -i FILE` fixes a file.
set -euo pipefail
cd "$(dirname "$0")/.."
# The repository's files; outside a git checkout (an unpacked archive), every C++ file but builds'.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cxx' '*.h' | grep -v '^Testing/Fuzz/corpus/')
else
  mapfile -t files < <(find . \( -name 'build*' -o -name .git -o -name out \) -prune -o \
    \( -name '*.cxx' -o -name '*.h' \) -type f -print | sed 's|^\./||' | grep -v '^Testing/Fuzz/corpus/' | sort)
fi
unformatted=()
for f in "${files[@]}"; do
  if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    unformatted+=("$f")
  fi
done
if [ ${#unformatted[@]} -gt 0 ]; then
  echo "not formatted as .clang-format says (clang-format -i FILE):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} files as .clang-format says"
