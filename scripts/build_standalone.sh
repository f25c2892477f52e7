#!/usr/bin/env bash
# Standalone build against Debian's OpenCV (libopencv-dev): library, tests, samples, benchmarks.
#   SUBPIX_BUILD_DIR (default <repo>/build)   extra cmake arguments are passed through
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" >&2
BUILD=${SUBPIX_BUILD_DIR:-$REPO/build}
cmake -S "$REPO" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >&2
cmake --build "$BUILD" -j "$(nproc)" >&2
echo "$BUILD"
