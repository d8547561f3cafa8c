#!/usr/bin/env bash
# Builds and runs the whole test suite: the Release build with every label, then an
# AddressSanitizer + UndefinedBehaviorSanitizer build running the unit tests.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600

if [ "${RHEOCHAOS_SKIP_SANITIZERS:-0}" != "1" ]; then
  # -O1 with minimal line tables: sanitizer reports keep file:line, the build stays short.
  BUILD_DIR=build-asan BUILD_TYPE=Debug bash scripts/build.sh -DRHEOCHAOS_SANITIZE=ON -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DRHEOCHAOS_BUILD_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L unit --timeout 600
fi
