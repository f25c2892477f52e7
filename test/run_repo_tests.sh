#!/usr/bin/env bash
# Repo-level tests: the main job on OpenCV's real photos (table, files, exit codes, bad paths),
# and a short run of the benchmark study.
set -uo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
work=$(mktemp -d)
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
CAL="$BUILD/samples/subpix_calibrate"
SUBPIX_DATA="$SRC/samples/data" "$CAL" --mrcal-corners "$work/corners.vnl" --out "$work/cal.yml" > "$work/main.txt" 2>&1; rc=$?
cat "$work/main.txt"
check "main job exits 0 on the default data" "[ $rc -eq 0 ]"
check "table has the six methods" "[ \$(grep -c '^| \\(none\\|cv::cornerSubPix\\|cornerSubPixModel\\|findChessboardCornersSB\\)' '$work/main.txt') -eq 6 ]"
check "residual figure and overlay written" "[ -s '$work/residuals.png' ] && [ -s '$work/overlay.png' ]"
check "calibration YAML written" "grep -q camera_matrix '$work/cal.yml'"
# on real photos the model fit must beat cornerSubPix's reprojection RMS
csp=$(awk -F'|' '/^\| cv::cornerSubPix/ {print $3}' "$work/main.txt")
exact=$(awk -F'|' '/^\| cornerSubPixModel EXACT \|/ {print $3}' "$work/main.txt")
check "EXACT RMS ($exact) below cornerSubPix RMS ($csp)" "awk 'BEGIN{exit !($exact < $csp)}'"
# where the residual comes from: on the photos over twice the corners' noise (2.90x on left*.jpg; 4x4 renders,
# whose edges the renderer misplaces, 1.89x), on exact renders about it
ratio=$(awk -F'|' '/^\| RMS residual px/ {getline; getline; print $4}' "$work/main.txt")
check "photos: the residual budget (residual $ratio x the corners' noise), the sentence and the figure" "[ -n '$ratio' ] && awk 'BEGIN{exit !($ratio > 2)}' && grep -q 'the rest is the lens model, the board or the capture' '$work/main.txt' && [ -s '$work/residual_vectors.png' ] && [ \$(grep -c '^| y [123]/3 |' '$work/main.txt') -eq 3 ]"
# mrcal's corners cache (#37 item 4; scripts/mrcal_compare.sh calibrates from it with mrcal)
removed=$(awk -F'|' '/^\| cornerSubPixModel EXACT \|/ {print $10}' "$work/main.txt")
check "--mrcal-corners: mrcal's format, weights around 1, the self-check's $removed rejects left out, cv::cornerSubPix's file beside it" "python3 '$REPO/test/check_mrcal_cache.py' '$work/corners.vnl' '$work/corners.cornersubpix.vnl' 54 $removed 640 480"
"$CAL" --charuco --mrcal-corners "$work/ch.vnl" > /dev/null 2>&1; rc=$?
check "--mrcal-corners with --charuco: exit 2, nothing written" "[ $rc -eq 2 ] && [ ! -e '$work/ch.vnl' ]"
"$CAL" --rendered 0.4 --views 4 --supersample 12 --out "$work/exact/cal.yml" > "$work/exact.txt" 2>&1; rc=$?
sed -n '/^Residual against/,/^Corner noise/p' "$work/exact.txt"
ratio=$(awk -F'|' '/^\| RMS residual px/ {getline; getline; print $4}' "$work/exact.txt")
check "exact renders: the residual ($ratio x the corners' noise) within 30 % of the corners' noise" "[ $rc -eq 0 ] && [ -n '$ratio' ] && awk 'BEGIN{exit !($ratio < 1.3)}'"
"$CAL" /nonexistent/a.jpg /nonexistent/b.jpg > "$work/bad.txt" 2>&1; rc=$?
check "unreadable files: non-zero exit" "[ $rc -ne 0 ]"
check "unreadable files: message names the file" "grep -q '/nonexistent/a.jpg' '$work/bad.txt'"
"$CAL" --out "$work/mixed/cal.yml" "$SRC/samples/data/left01.jpg" "$SRC/samples/data/left02.jpg" "$SRC/samples/data/left03.jpg" /nonexistent/c.jpg > "$work/mixed.txt" 2>&1; rc=$?
check "3 good views and a bad file: exit 3, the table printed, the bad file named" "[ $rc -eq 3 ] && grep -q '^| cornerSubPixModel EXACT |' '$work/mixed.txt' && grep -q '/nonexistent/c.jpg' '$work/mixed.txt'"
"$CAL" --board 7x7 "$SRC/samples/data/left01.jpg" "$SRC/samples/data/left02.jpg" "$SRC/samples/data/left03.jpg" > "$work/nob.txt" 2>&1; rc=$?
check "no board found: non-zero exit and message" "[ $rc -ne 0 ] && grep -q 'no 7x7 board found' '$work/nob.txt'"
SUBPIX_DATA=/nonexistent "$CAL" --out "$work/fallback/cal.yml" > "$work/fb.txt" 2>&1; rc=$?
check "no photos: falls back to rendered views and says where the photos are expected" "[ $rc -eq 0 ] && grep -q 'not found' '$work/fb.txt' && grep -q 'rendered' '$work/fb.txt' && [ -s '$work/fallback/cal.yml' ]"
SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/pose_selfcheck" --outdir "$work/pose" > "$work/pose.txt" 2>&1; rc=$?
cat "$work/pose.txt"
check "pose_selfcheck: 13 poses, a row per image, PNGs written" "[ $rc -eq 0 ] && [ \$(grep -c '^| left' '$work/pose.txt') -eq 13 ] && [ -s '$work/pose/pose_left01.png' ]"
"$BUILD/samples/pose_selfcheck" --calib /nonexistent.yml /nonexistent.jpg > /dev/null 2>&1; rc=$?
check "pose_selfcheck: bad calibration file, non-zero exit" "[ $rc -ne 0 ]"
"$BUILD/perf/subpix_bench" accuracy --trials 3 --out "$work/acc.md" > /dev/null 2>&1; rc=$?
check "benchmark study runs and writes its table" "[ $rc -eq 0 ] && grep -q 'CRLB' '$work/acc.md'"
# ChArUco calibration on rendered views: the model's RMS below cv::cornerSubPix's and the detector's own
"$CAL" --charuco --views 4 --out "$work/charuco/cal.yml" > "$work/charuco.txt" 2>&1; rc=$?
cat "$work/charuco.txt"
ch_none=$(awk -F'|' '/^\| none/ {print $3}' "$work/charuco.txt")
ch_csp=$(awk -F'|' '/^\| cv::cornerSubPix/ {print $3}' "$work/charuco.txt")
ch_exact=$(awk -F'|' '/^\| cornerSubPixModel EXACT \|/ {print $3}' "$work/charuco.txt")
check "--charuco: exit 0, 4 rendered views, YAML written" "[ $rc -eq 0 ] && [ -s '$work/charuco/charuco/charuco04.png' ] && grep -q camera_matrix '$work/charuco/cal.yml'"
check "--charuco: EXACT RMS ($ch_exact) below cornerSubPix ($ch_csp) and interpolateCornersCharuco ($ch_none)" "[ -n '$ch_exact' ] && awk 'BEGIN{exit !($ch_exact < $ch_csp && $ch_exact < $ch_none)}'"
"$BUILD/perf/subpix_bench" features --data "$SRC/samples/data" --out "$work/features.md" > /dev/null 2>&1; rc=$?
check "features study: a row per photo and window" "[ $rc -eq 0 ] && [ \$(grep -c '^| [a-z0-9]*\.\(jpg\|png\) |' '$work/features.md') -eq 8 ]"
"$BUILD/perf/subpix_bench" markers --trials 1 --out "$work/markers.md" > /dev/null 2>&1; rc=$?
check "markers study runs and writes its three tables" "[ $rc -eq 0 ] && grep -q 'NONE + cornerSubPixModel' '$work/markers.md' && grep -q '+ cornerSubPixModel' '$work/markers.md' && [ \$(grep -c '^| [0-9]* | [0-9]* | [0-9.]* | [0-9]* | [0-9.]* |' '$work/markers.md') -eq 20 ]"
"$BUILD/perf/subpix_bench" robustness --trials 2 --out "$work/robustness.md" > /dev/null 2>&1; rc=$?
check "robustness study: a row per condition" "[ $rc -eq 0 ] && [ \$(grep -c '^| [a-zJ][a-zA-Z0-9 ,=%/.]* | 0\.' '$work/robustness.md') -eq 12 ]"
"$BUILD/perf/subpix_bench" coverage --trials 2 --out "$work/coverage.md" > /dev/null 2>&1; rc=$?
check "coverage study: a row per condition" "[ $rc -eq 0 ] && [ \$(grep -c '^| [a-zA-Z][a-zA-Z0-9 ,=%/.()+]* | [0-9.]* ± [0-9.]* | [0-9.]* % |' '$work/coverage.md') -eq 12 ]"
"$BUILD/perf/subpix_bench" posecov --trials 3 --out "$work/posecov.md" > /dev/null 2>&1; rc=$?
check "pose covariance study: its eight rows" "[ $rc -eq 0 ] && [ \$(grep -c '^| [rs][a-z]*[,:] .* | 3 | [0-9.]* |' '$work/posecov.md') -eq 8 ]"
# the JPEG bound's two facts (doc/results/jpeg_bound.md): OpenCV's quantisation steps, the interval observation's information
bash "$REPO/scripts/install_deps.sh" python3-scipy python3-opencv >&2
check "jpeg_bound.py: OpenCV's DQT steps and the Fisher information of a quantised value" "/usr/bin/python3 '$REPO/test/check_jpeg_bound.py'"
exit $fail
