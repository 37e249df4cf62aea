#!/usr/bin/env bash
# Builds and runs the whole test suite. Usage:
#   ./tests/run.sh                 release build in build/, all tests
#   ./tests/run.sh --sanitize address   (or thread) instrumented build in build/sanitize-*/
#   ./tests/run.sh -R unit.control      extra arguments go to ctest
#   ./tests/run.sh --fuzz SECONDS       clang libFuzzer build in build/fuzz/, each fuzzer SECONDS
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../deploy/lib/common.sh"

if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  # The usage is this file's header comment.
  sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "${BASH_SOURCE[0]}"
  echo "The build's whole output is in its folder's build.log; the suite's logs in Testing/Temporary/."
  exit 0
fi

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

if [ "${1:-}" = "--fuzz" ]; then
  if ! [[ "${2:-}" =~ ^[1-9][0-9]*$ ]]; then
    echo "tests/run.sh: --fuzz takes the seconds each fuzzer runs (a whole number >= 1), got '${2:-}'" >&2
    exit 2
  fi
  HELI_PACKAGES+=(clang libclang-rt-14-dev)
  heli_ensure_packages
  dir="$HELI_ROOT/build/fuzz"
  heli_build "$dir" heli_fuzzers -DCMAKE_CXX_COMPILER=clang++ -DHELI_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHELI_BUILD_TESTS=OFF -DHELI_BUILD_BENCHMARKS=OFF
  heli_log "fuzzing $2 s per target in $dir (crashes: $dir/tests/fuzz/crashes/)"
  cd "$dir"
  HELI_FUZZ_SECONDS="$2" ctest -L fuzz --output-on-failure -j "$(nproc)" "${@:3}"
  exit
fi

HELI_PACKAGES+=("${HELI_TEST_PACKAGES[@]}")
heli_ensure_packages
heli_node_modules
heli_build "$dir" all "${cmake_args[@]}"
heli_log "running tests in $dir"
cd "$dir"
ctest --output-on-failure --timeout 900 -j "$(nproc)" "$@"
