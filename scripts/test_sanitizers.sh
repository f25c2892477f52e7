#!/usr/bin/env bash
# The standalone test suite under AddressSanitizer + UndefinedBehaviorSanitizer (leak checks on).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" >&2
BUILD=${SUBPIX_ASAN_DIR:-$REPO/build-asan}
cmake -S "$REPO" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUBPIX_SANITIZE=ON \
      -DSUBPIX_BUILD_BENCHMARKS=OFF -DSUBPIX_BUILD_SAMPLES=OFF >&2
cmake --build "$BUILD" -j "$(nproc)" >&2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$BUILD/subpix_test"
