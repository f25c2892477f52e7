#!/usr/bin/env bash
# README command 1: set up, build, and run the main job (camera calibration with each corner
# refinement) on the bundled default data, OpenCV's samples/data/left*.jpg.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
export SUBPIX_DATA="$SRC/samples/data"
mkdir -p "$REPO/out"
cd "$REPO/out"
"$BUILD/samples/subpix_calibrate" --board 9x6 --out "$REPO/out/calibration.yml" "$@"
