#!/usr/bin/env bash
# Builds and runs the whole test suite, as CI does, in timed stages:
#   release      Release build (build/), every test label
#   consumer     cmake --install, then find_package(rheochaos), pkg-config and add_subdirectory
#                consumers (scripts/consumer_test.sh)
#   asan         AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/), every label
#   tsan         ThreadSanitizer build (build-tsan/) of the `threads` tests, which run
#                std::thread-parallel runs (OpenMP at one thread: TSan cannot see libgomp's
#                barriers on Debian; the DEM team test annotates them, src/dem/team_sync.hpp)
# RHEOCHAOS_SKIP_SANITIZERS=1 skips asan and tsan.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
stages=()
started=$(date +%s)

stage() {  # stage NAME COMMAND...
  local name=$1 t0 t1
  shift
  echo "== stage ${name}: $*"
  t0=$(date +%s)
  "$@"
  t1=$(date +%s)
  stages+=("$(printf '%-10s %5d s' "$name" $((t1 - t0)))")
  echo "== stage ${name} done in $((t1 - t0)) s"
}

sanitizer_build() {  # sanitizer_build DIR SANITIZER [TARGET...]
  local dir=$1 sanitizer=$2
  shift 2
  # -O1 with minimal line tables: reports keep file:line, the builds stay short.
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DRHEOCHAOS_SANITIZE="$sanitizer" -DRHEOCHAOS_BUILD_BENCHMARKS=OFF >/dev/null
  if [ $# -gt 0 ]; then
    cmake --build "$dir" -j"$jobs" --target "$@"
  else
    cmake --build "$dir" -j"$jobs"
  fi
}

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/sanitizers/tsan.supp"

stage release-build bash scripts/build.sh
stage release-tests ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600
stage consumer bash scripts/consumer_test.sh build

if [ "${RHEOCHAOS_SKIP_SANITIZERS:-0}" != "1" ]; then
  stage asan-build sanitizer_build build-asan address
  stage asan-tests ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900
  stage tsan-build sanitizer_build build-tsan thread test_threads
  stage tsan-tests env OMP_NUM_THREADS=1 ctest --test-dir build-tsan --output-on-failure -L threads --timeout 900
fi

echo "== stage times"
printf '   %s\n' "${stages[@]}"
echo "   total      $(( $(date +%s) - started )) s"
