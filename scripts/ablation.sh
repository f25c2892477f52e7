#!/usr/bin/env bash
# The ablation table of the fit's decision procedure (#38 item 2): each attempt of
# CornerRefinement::kFinishAttempts (corner_refine.cpp) turned off in turn, then each threshold that a
# measured case set (doc/results/thresholds.md) set to the value that turns its rule off; the studies
# run at TRIALS trials and the main job on OpenCV's photos; prints doc/results/ablation.md.
# The switches (modules/subpix/src/ablation.hpp) are read only by a library built with
# -DSUBPIX_ABLATION=ON: this script builds one in <repo>/build-ablation.
#   bash scripts/ablation.sh [TRIALS] [OUT_DIR]     (default 12 trials, a temporary directory)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
TRIALS=${1:-12}
BUILD=$(SUBPIX_BUILD_DIR="$REPO/build-ablation" bash "$REPO/scripts/build_standalone.sh" -DSUBPIX_ABLATION=ON \
        -DSUBPIX_BUILD_TESTS=ON -DSUBPIX_BUILD_SAMPLES=ON -DSUBPIX_BUILD_BENCHMARKS=ON)
[ "$(nm -C "$BUILD/libsubpix.a" | grep -c "ablatedThreshold")" -gt 0 ] || { echo "$BUILD/libsubpix.a reads no switch" >&2; exit 1; }
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
OUT=${2:-$(mktemp -d)}
SRCDIR="$REPO/modules/subpix/src"
ATTEMPTS=("low contrast" "neighbours' cell" "central half" "other type" "other type, central half" "gradient method")
# threshold=value (the value that turns the rule off) and what it means
THRESHOLDS=("kClippedLevelShare=0|no raised start or clipped-level check at a level within the band"
            "kCoarseMinSigma=0.1|the coarse grid's blur down to kMinSigma"
            "kLightPlaneChi2=1e300|the light planes never freed"
            "kCoarseGridPixels=25|the coarse grid from 11x11 windows"
            "kMinLevelsHalfWindow=0|the levels choose the first type at every window size"
            "kResidualFloor=0|no residual floor: the noise test alone"
            "kMinVisiblePixels=0|no visible-quadrant check"
            "kRecentreDeviation=1e300|never recentred"
            "kSettledChi2=1e300|a small step ends a stage whatever it predicts"
            "kRidgeMinExcess=1e300|no ridge scan")
# a name the library does not know would leave a row that moves nothing: check each
for a in "${ATTEMPTS[@]}"; do grep -qF "{\"$a\", &CornerRefinement::" "$SRCDIR/corner_refine.cpp" || { echo "unknown attempt: $a" >&2; exit 1; }; done
for t in "${THRESHOLDS[@]}"; do n=${t%%=*}; grep -q "SUBPIX_THRESHOLD([a-z_]*, $n, " "$SRCDIR"/*.[ch]pp || { echo "unknown threshold: $n" >&2; exit 1; }; done
run() {  # run NAME SKIPPED_ATTEMPTS THRESHOLDS
  local d="$OUT/$1"; mkdir -p "$d"
  export OPENCV_SUBPIX_SKIP_ATTEMPTS="$2" OPENCV_SUBPIX_THRESHOLDS="$3"
  for t in accuracy lcorner robustness neighbours markers; do
    "$BUILD/perf/subpix_bench" "$t" --trials "$TRIALS" --out "$d/$t.md" > "$d/$t.log" 2>&1
  done
  "$BUILD/perf/subpix_bench" features --data "$SRC/samples/data" --out "$d/features.md" > "$d/features.log" 2>&1
  (cd "$d" && SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/subpix_calibrate" --out "$d/cal.yml" > "$d/main.txt" 2>&1)
  "$BUILD/subpix_test" --gtest_brief=1 > "$d/tests.txt" 2>&1 || true  # (the failed tests: ablation.py)
  unset OPENCV_SUBPIX_SKIP_ATTEMPTS OPENCV_SUBPIX_THRESHOLDS
}
run default "" ""
names=()
for i in "${!ATTEMPTS[@]}"; do run "skip$i" "${ATTEMPTS[$i]}" ""; names+=("skip$i"); done
for t in "${THRESHOLDS[@]}"; do n=${t%%=*}; run "$n" "" "${t%%|*}"; names+=("$n"); done
echo "### Ablation of the fit's decision procedure"
echo
echo "Regenerate: \`bash scripts/ablation.sh $TRIALS\`"
echo
echo "Each attempt of \`CornerRefinement::kFinishAttempts\` (corner_refine.cpp) turned off in turn (the attempts after"
echo "it still run), then each threshold that a measured case set (thresholds.md) at the value that turns its rule off,"
echo "against the default; a library built with \`-DSUBPIX_ABLATION=ON\` reads them from \`OPENCV_SUBPIX_SKIP_ATTEMPTS\` and"
echo "\`OPENCV_SUBPIX_THRESHOLDS\` (src/ablation.hpp). Per study at $TRIALS trials (features: OpenCV's photos): the cells of its"
echo "table that differ from the default's and the change of the sum of its failure columns (\"fail\"); silently wrong:"
echo "the change of the fits that neither status nor covariance tell (markers.md's \"off\", lcorner.md's \"d² > 13.8\" and"
echo "features.md's model fits in windows without a corner);"
echo "the main job's cornerSubPixModel EXACT RMS on OpenCV's left*.jpg (default row: as it is); the unit tests"
echo "(subpix_test) that fail."
echo
for i in "${!ATTEMPTS[@]}"; do echo "- skip$i: the attempt \"${ATTEMPTS[$i]}\" off"; done
for t in "${THRESHOLDS[@]}"; do echo "- ${t%%=*}: ${t%%|*} (${t#*|})" | sed 's/=/ = /'; done
echo
python3 "$REPO/scripts/ablation.py" "$OUT" default "${names[@]}"
