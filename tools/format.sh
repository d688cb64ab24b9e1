#!/usr/bin/env bash
# usage: tools/format.sh [--check]
# Formats every C++ source of the project with clang-format (.clang-format);
# --check changes nothing and fails, listing the files, where one differs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp')
else
  mapfile -t files < <(find sph coupling output scenes tests bench tools -name '*.cpp' -o -name '*.hpp')
fi
existing=()
for f in "${files[@]}"; do [[ -f "$f" ]] && existing+=("$f"); done
if [[ "${1:-}" == "--check" ]]; then
  mapfile -t bad < <(clang-format --dry-run --Werror "${existing[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)
  if [[ ${#bad[@]} -gt 0 ]]; then
    echo "format: ${#bad[@]} of ${#existing[@]} files differ from .clang-format (run tools/dev format): ${bad[*]}"
    exit 1
  fi
  echo "format: ok (${#existing[@]} files)"
else
  clang-format -i "${existing[@]}"
fi
