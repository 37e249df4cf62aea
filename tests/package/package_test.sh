#!/usr/bin/env bash
# package.consumer: `cmake --install` of this build into a fresh prefix, then a project outside
# the tree (tests/package/consumer) configured against it with find_package(heli-adrc), built,
# and run: one ADRC update from the installed preset and helicopter files.
# Usage: package_test.sh SOURCE_DIR BUILD_DIR WORK_DIR [COMPILER_FLAGS (a sanitizer build's)]
set -euo pipefail
src="$1"
build="$2"
work="$3"
flags="${4:-}"
fail() {
  echo "package.consumer: $*" >&2
  exit 1
}
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" ||
  fail "cmake --install failed: $(tail -5 "$work/install.log")"
config=$(find "$work/prefix" -name heli-adrcConfig.cmake)
[ -n "$config" ] || fail "no heli-adrcConfig.cmake installed under $work/prefix"
# The DDS-free libraries and nothing of Fast DDS or the services.
for lib in util math model linear_hover control sensors scenario metrics run config; do
  grep -q "heli::$lib" "$(dirname "$config")/heli-adrcTargets.cmake" || fail "heli::$lib not exported"
done
if find "$work/prefix" | grep -E "libheli_(dds|runtime|report|sim)|heli_idl|/bin/" >"$work/unwanted.txt"; then
  fail "installed what the package must not hold: $(tr '\n' ' ' <"$work/unwanted.txt")"
fi
[ -f "$work/prefix/include/heli/control/adrc.hpp" ] || fail "heli/control/adrc.hpp not installed"
cmake -S "$src/tests/package/consumer" -B "$work/consumer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/configure.log" 2>&1 ||
  fail "the consumer does not configure against the package: $(tail -20 "$work/configure.log")"
cmake --build "$work/consumer" >"$work/build.log" 2>&1 ||
  fail "the consumer does not build: $(tail -30 "$work/build.log")"
"$work/consumer/one_adrc_step" "$work/prefix/share/heli-adrc" ||
  fail "the consumer's ADRC step failed"
echo "package.consumer: installed, found, built and flown"
