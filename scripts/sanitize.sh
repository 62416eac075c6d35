#!/usr/bin/env bash
# Build the tests with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and run them.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVEKTA_SANITIZE=ON \
      -DVEKTA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp" \
  ctest --test-dir build-asan -L unit --output-on-failure -j"$(nproc)"
