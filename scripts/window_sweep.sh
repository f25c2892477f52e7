#!/usr/bin/env bash
# The main job's calibration RMS vs the refinement window on OpenCV's left*.jpg and right*.jpg
# (markdown table on stdout; doc/results/window_sweep.md). The corner spacing on these photos is
# 25-45 px, so from winSize 11 on the window reaches the neighbouring corners' edges.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
tmp=$(mktemp -d)
echo "### Calibration RMS vs window on OpenCV's photos"
echo
echo "Regenerate: \`bash scripts/window_sweep.sh\` (subpix_calibrate --win N, 9×6 board; RMS reprojection error in px of the"
echo "calibration from each refinement's corners, the model's after its rounds; the window is (2N+1)×(2N+1))"
echo
echo "| photos | winSize | cv::cornerSubPix | cornerSubPixModel EXACT | removed by self-check |"
echo "|---|---|---|---|---|"
for set in left right; do
  for w in 3 5 7 9 11 13 15; do
    out=$("$BUILD/samples/subpix_calibrate" --win "$w" --out "$tmp/cal.yml" "$SRC"/samples/data/${set}[0-9]*.jpg)
    csp=$(echo "$out" | awk -F'|' '$2 ~ /^ cv::cornerSubPix $/ {gsub(/ /, "", $3); print $3; exit}')
    mod=$(echo "$out" | awk -F'|' '$2 ~ /^ cornerSubPixModel EXACT $/ {gsub(/ /, "", $3); gsub(/ /, "", $10); print $3 " | " $10; exit}')
    [ -n "$csp" ] && [ -n "$mod" ] || { echo "window_sweep: no table from subpix_calibrate --win $w ($set)" >&2; exit 1; }
    echo "| ${set}*.jpg | $w | $csp | $mod |"
  done
done
rm -rf "$tmp"
