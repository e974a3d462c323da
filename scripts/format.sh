#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Applies .clang-format to every tracked C++ file, or with --check lists the files that differ from it and exits 1.
# The suite runs the check (CTest test "format", label unit), so CI fails on unformatted code.
# Usage: scripts/format.sh [--check]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
tool=${CLANG_FORMAT:-clang-format}
command -v "$tool" >/dev/null || { echo "format.sh: $tool not found (scripts/setup.sh installs it)" >&2; exit 1; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.h')
[ ${#files[@]} -gt 0 ] || { echo "format.sh: no tracked C++ files under $here" >&2; exit 1; }
if [ "${1:-}" = "--check" ]; then
  bad=()
  for f in "${files[@]}"; do
    "$tool" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if [ ${#bad[@]} -gt 0 ]; then
    printf 'not formatted: %s\n' "${bad[@]}" >&2
    echo "format.sh: ${#bad[@]} of ${#files[@]} files differ from .clang-format; run scripts/format.sh" >&2
    exit 1
  fi
  echo "format.sh: ${#files[@]} files match .clang-format"
else
  "$tool" -i "${files[@]}"
fi
