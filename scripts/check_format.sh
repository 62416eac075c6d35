#!/usr/bin/env bash
# Every C++ file in the repository is as clang-format (the committed .clang-format, 100 columns)
# would write it. Lists the files that are not and exits 1. Fix with:
#   git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
# Another major version of clang-format lays the same code out differently.
if ! command -v clang-format >/dev/null || ! clang-format --version | grep -q "version 14\."; then
  echo "check_format: needs clang-format 14 (Debian 12's; bash scripts/setup.sh installs it)" >&2
  exit 2
fi
bad=()
while IFS= read -r f; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.hpp')
if ((${#bad[@]})); then
  echo "check_format: ${#bad[@]} file(s) differ from clang-format $(clang-format --version | grep -o '[0-9][0-9.]*' | head -1):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: $(git ls-files '*.cpp' '*.hpp' | wc -l) files formatted"
