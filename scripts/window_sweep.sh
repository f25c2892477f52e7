#!/usr/bin/env bash
# The main job's calibration RMS vs the refinement window on OpenCV's left*.jpg and right*.jpg, and
# on rendered views of a board with small squares (markdown table on stdout; doc/results/window_sweep.md).
# The corner spacing on the photos is 25-45 px, so from winSize 11 on the window reaches the
# neighbouring corners' edges; on the rendered views 1.0 m away it is 12-14 px (from winSize 5 on).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
tmp=$(mktemp -d)
echo "### Calibration RMS vs window"
echo
echo "Regenerate: \`bash scripts/window_sweep.sh\` (subpix_calibrate --win N, 9×6 board; RMS reprojection error in px of the"
echo "calibration from each refinement's corners, the model's after its rounds; the window is (2N+1)×(2N+1)). \"whole windows\":"
echo "subpix_calibrate --whole-windows, the model without the cells the neighbouring corners bound (CornerModelParams::neighbourCells"
echo "= false). \"rendered 1.0 m\": subpix_calibrate --rendered 1.0, 12 views of the board 1 m away (640×480, f = 520 px, k1 = −0.25,"
echo "σ_f = 1 px, σ_n = 2; squares of 12–14 px), where the true RMS is the noise's alone."
echo
echo "| views | winSize | cv::cornerSubPix | cornerSubPixModel EXACT | removed by self-check | model, whole windows | removed |"
echo "|---|---|---|---|---|---|---|"
# the RMS of cv::cornerSubPix and of the model, with the model's corners removed by the self-check
row() {
  local out csp mod
  out=$("$BUILD/samples/subpix_calibrate" --win "$@" --out "$tmp/cal.yml")
  csp=$(echo "$out" | awk -F'|' '$2 ~ /^ cv::cornerSubPix $/ {gsub(/ /, "", $3); print $3; exit}')
  mod=$(echo "$out" | awk -F'|' '$2 ~ /^ cornerSubPixModel EXACT $/ {gsub(/ /, "", $3); gsub(/ /, "", $10); print $3 " | " $10; exit}')
  [ -n "$csp" ] && [ -n "$mod" ] || { echo "window_sweep: no table from subpix_calibrate --win $*" >&2; exit 1; }
  echo "$csp | $mod"
}
for set in left right rendered; do
  for w in 3 5 7 9 11 13 15; do
    if [ "$set" = rendered ]; then args=(--rendered 1.0); label="rendered 1.0 m"
    else args=("$SRC"/samples/data/${set}[0-9]*.jpg); label="${set}*.jpg"; fi
    cells=$(row "$w" "${args[@]}")
    whole=$(row "$w" --whole-windows "${args[@]}")
    echo "| $label | $w | $cells | ${whole#* | } |"
  done
done
rm -rf "$tmp"
