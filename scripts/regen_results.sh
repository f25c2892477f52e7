#!/usr/bin/env bash
# Regenerates doc/results/*.md with the benchmark study and the main job (standalone build).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
OUT=$REPO/doc/results
mkdir -p "$OUT"
"$BUILD/perf/subpix_bench" accuracy --trials "${TRIALS:-100}" --out "$OUT/accuracy.md" >/dev/null
"$BUILD/perf/subpix_bench" distortion --trials "${TRIALS:-100}" --out "$OUT/distortion.md" >/dev/null
"$BUILD/perf/subpix_bench" fisheye --trials "${TRIALS:-100}" --out "$OUT/fisheye.md" >/dev/null
"$BUILD/perf/subpix_bench" plot --outdir "$OUT"
"$BUILD/perf/subpix_bench" speed --trials 200 --out "$OUT/speed.md" >/dev/null
"$BUILD/perf/subpix_bench" pnp --trials 500 --out "$OUT/pnp.md" >/dev/null
"$BUILD/perf/subpix_bench" pose --trials 200 --out "$OUT/pose.md" >/dev/null
"$BUILD/perf/subpix_bench" posecov --trials 500 --out "$OUT/pose_covariance.md" >/dev/null
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
# corners that are not X-corners: L-corners, general features on photos, ArUco and ChArUco
"$BUILD/perf/subpix_bench" lcorner --trials "${LCORNER_TRIALS:-500}" --out "$OUT/lcorner.md" >/dev/null  # (500: at 100 one trial moves a cell by 6 %, at 300 by 5 %)
"$BUILD/perf/subpix_bench" robustness --trials "${TRIALS:-100}" --out "$OUT/robustness.md" >/dev/null
"$BUILD/perf/subpix_bench" coverage --trials 200 --out "$OUT/coverage.md" >/dev/null
bash "$REPO/scripts/install_deps.sh" python3-numpy python3-scipy python3-opencv >&2
/usr/bin/python3 "$REPO/scripts/jpeg_weighting.py" > "$OUT/jpeg_weighting.md"  # (what a weighted fit could gain under JPEG)
/usr/bin/python3 "$REPO/scripts/jpeg_bound.py" > "$OUT/jpeg_bound.md"  # (the Cramér–Rao bound of a JPEG image of the corner)
"$BUILD/perf/subpix_bench" neighbours --trials 3 --out "$OUT/neighbours.md" >/dev/null
bash "$REPO/scripts/window_sweep.sh" > "$OUT/window_sweep.md"
"$BUILD/perf/subpix_bench" features --data "$SRC/samples/data" --out "$OUT/features.md" >/dev/null
"$BUILD/perf/subpix_bench" markers --trials 30 --out "$OUT/markers.md" >/dev/null
{ echo "### ChArUco calibration on rendered views"; echo
  echo "Regenerate: \`subpix_calibrate --charuco --views 12\` (8×6 squares of 32 mm, 24 mm DICT_4X4_50 markers, rendered by"
  echo "cv::renderPlanarTarget: 1280×960, f = 1100 px, k1 = −0.25, σ_f = 1 px, σ_n = 2; corners from cv::aruco::interpolateCornersCharuco,"
  echo "then each refinement; window from the corner spacing, an eighth of a square)"; echo
  "$BUILD/samples/subpix_calibrate" --charuco --views 12 --out "$(mktemp -d)/cal.yml" | sed -n "/^| method/,/^$/p;/^Rounds/,/^$/p;/^| round/,/^$/p"; } > "$OUT/charuco_calibration.md"
{ echo "### Calibration from OpenCV's samples/data/left*.jpg"; echo
  echo "Regenerate: \`bash scripts/run_main.sh\` (subpix_calibrate on the 13 left*.jpg photos, 9×6 board, window 19×19 from the corner spacing)"; echo
  SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/subpix_calibrate" --out "$OUT/calibration.yml" | sed -n "/^| method/,/^$/p;/^Rounds/,/^$/p;/^| round/,/^$/p;/^Per-view/,/^$/p;/^| view/,\$p" | grep -v "^wrote"
  for model in rational fisheye; do
    echo; echo "With \`--model $model\` (the rounds' lens and the calibration in that model; main table and rounds)"; echo
    SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/subpix_calibrate" --model $model --out "$(mktemp -d)/cal.yml" | sed -n "/^| method/,/^$/p;/^| round/,/^$/p;/^Residual against/,/^Corner noise/p"
  done
  echo; echo "OpenCV's right*.jpg (the other camera of the pair): \`subpix_calibrate <opencv>/samples/data/right[0-9]*.jpg\`"; echo
  "$BUILD/samples/subpix_calibrate" --out "$(mktemp -d)/cal.yml" "$SRC"/samples/data/right[0-9]*.jpg | sed -n "/^| method/,/^$/p;/^| round/,/^$/p;/^Residual against/,/^Corner noise/p"
  # where the residual comes from on views whose corners' noise is all there is, and on views whose renderer places edges within 1/8 px
  for ss in 16 4; do
    echo; echo "Rendered views (\`subpix_calibrate --rendered 0.4 --supersample $ss\`: 12 views, 640×480, f = 520 px, k1 = −0.25, σ_f = 1 px, σ_n = 2, $ss×$ss points per pixel)"; echo
    "$BUILD/samples/subpix_calibrate" --rendered 0.4 --supersample $ss --out "$(mktemp -d)/cal.yml" | sed -n "/^| method/,/^$/p;/^Residual against/,/^Corner noise/p"
  done; } > "$OUT/calibration.md"
{ echo "### Pose with the self-check on OpenCV's samples/data/left*.jpg"; echo
  echo "Regenerate: \`SUBPIX_DATA=<opencv>/samples/data pose_selfcheck --outdir doc/results\` (intrinsics from OpenCV's left_intrinsics.yml;"
  echo "A = cornerSubPix → solvePnP, B = cornerSubPixModelEx → cornerWeights → solvePnPWeighted; window from the corner spacing)"; echo
  SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/pose_selfcheck" --outdir "$OUT/pose_photos" | grep '^|'; } > "$OUT/pose_photos.md"
find "$OUT/pose_photos" -name "*.png" ! -name pose_left01.png -delete  # keep one figure in the repository
SUBPIX_BAD_INPUT_TABLE="$REPO/doc/bad_inputs.md" "$BUILD/subpix_test" --gtest_filter="*table_of_behaviours" >/dev/null
