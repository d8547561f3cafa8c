#!/usr/bin/env bash
# Builds and runs the whole test suite: the Release build with every label, then an
# AddressSanitizer + UndefinedBehaviorSanitizer build running the unit tests.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600

if [ "${RHEOCHAOS_SKIP_SANITIZERS:-0}" != "1" ]; then
  BUILD_DIR=build-asan BUILD_TYPE=RelWithDebInfo bash scripts/build.sh -DRHEOCHAOS_SANITIZE=ON \
    -DRHEOCHAOS_BUILD_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L unit --timeout 600
fi
