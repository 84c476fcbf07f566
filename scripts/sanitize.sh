#!/usr/bin/env bash
# Builds ringtoss with clang, AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/ and
# runs the tests there: every test, or those whose name matches a CTest regex. clang's UBSan also
# catches float-to-int overflows (a step count from a tiny time step) that gcc's does not. Any
# report fails its test (halt_on_error); leaks inside libfontconfig (via librsvg, the plot tests'
# rasteriser) are the one suppression (tests/sanitizers/lsan.supp).
#   scripts/sanitize.sh                        # everything (slow: about 3x the normal suite)
#   scripts/sanitize.sh 'Cli|Session|bad_'     # a subset
#   RINGTOSS_ASAN_DIR=dir scripts/sanitize.sh  # another build folder
# Needs clang and its sanitizer runtime (scripts/setup.sh installs both).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RINGTOSS_ASAN_DIR:-$root/build-asan}
jobs=$(nproc 2>/dev/null || echo 2)

command -v clang++ >/dev/null || { echo "sanitize: clang++ missing; run scripts/setup.sh" >&2; exit 1; }
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRINGTOSS_SANITIZE=ON \
  -DRINGTOSS_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --parallel "$jobs" -- --no-print-directory >/dev/null ||
  cmake --build "$build" --parallel 1

export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
cd "$build"
exec ctest --output-on-failure --parallel "$jobs" ${1:+-R "$1"}
