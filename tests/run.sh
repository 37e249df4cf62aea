#!/usr/bin/env bash
# Builds and runs the whole test suite. Usage:
#   ./tests/run.sh                 release build in build/, all tests
#   ./tests/run.sh --sanitize address   (or thread) instrumented build in build/sanitize-*/
#   ./tests/run.sh -R unit.control      extra arguments go to ctest
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../deploy/lib/common.sh"

dir="$HELI_ROOT/build"
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  case "${2:-}" in
    address) san="address;undefined" ;;
    thread) san="thread" ;;
    *) echo "tests/run.sh: --sanitize takes 'address' (address+undefined) or 'thread', got '${2:-}'" >&2; exit 2 ;;
  esac
  dir="$HELI_ROOT/build/sanitize-$2"
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DHELI_SANITIZER=$san" -DHELI_BUILD_BENCHMARKS=OFF)
  shift 2
fi

HELI_PACKAGES+=("${HELI_TEST_PACKAGES[@]}")
heli_ensure_packages
heli_build "$dir" "${cmake_args[@]}"
heli_log "running tests in $dir"
cd "$dir"
ctest --output-on-failure --timeout 900 -j "$(nproc)" "$@"
