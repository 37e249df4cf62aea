#!/usr/bin/env bash
# Fails if a tracked C++ file differs from what the repository's .clang-format makes of it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
if ! command -v clang-format >/dev/null; then
  echo "clang-format not found: install the Debian package clang-format" >&2
  exit 1
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find common services tests -name '*.[ch]pp')
# One clang-format process for all files (one per file took most of a minute): --dry-run
# --Werror reports "FILE:LINE:COL: error: code should be clang-formatted" for each difference.
report="$(clang-format --dry-run --Werror "${files[@]}" 2>&1 >/dev/null || true)"
mapfile -t bad_files < <(printf '%s\n' "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)
if [ -n "$report" ] && [ "${#bad_files[@]}" -eq 0 ]; then
  printf '%s\n' "$report" >&2
  echo "clang-format failed without naming a file" >&2
  exit 1
fi
for f in "${bad_files[@]}"; do
  echo "not formatted: $f (run: clang-format -i $f)"
done
echo "checked ${#files[@]} files, ${#bad_files[@]} not formatted"
[ "${#bad_files[@]}" -eq 0 ]
