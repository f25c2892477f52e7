#!/usr/bin/env bash
# The ablation table of the fit's decision procedure (#38 item 2): each attempt of
# CornerRefinement::kFinishAttempts (corner_refine.cpp) turned off in turn (OPENCV_SUBPIX_SKIP_ATTEMPTS),
# the studies run at TRIALS trials and the main job on OpenCV's photos; prints doc/results/ablation.md.
#   bash scripts/ablation.sh [TRIALS] [OUT_DIR]     (default 12 trials, a temporary directory)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
TRIALS=${1:-12}
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
OUT=${2:-$(mktemp -d)}
ATTEMPTS=("low contrast" "neighbours' cell" "central half" "other type" "other type, central half" "caller's window" "gradient method")
run() {  # run NAME SKIP
  local d="$OUT/$1"; mkdir -p "$d"
  for t in accuracy lcorner robustness neighbours; do
    OPENCV_SUBPIX_SKIP_ATTEMPTS="$2" "$BUILD/perf/subpix_bench" "$t" --trials "$TRIALS" --out "$d/$t.md" > "$d/$t.log" 2>&1
  done
  OPENCV_SUBPIX_SKIP_ATTEMPTS="$2" "$BUILD/perf/subpix_bench" features --data "$SRC/samples/data" --out "$d/features.md" > "$d/features.log" 2>&1
  (cd "$d" && OPENCV_SUBPIX_SKIP_ATTEMPTS="$2" SUBPIX_DATA="$SRC/samples/data" "$BUILD/samples/subpix_calibrate" --out "$d/cal.yml" > "$d/main.txt" 2>&1)
}
run default ""
names=()
for i in "${!ATTEMPTS[@]}"; do
  run "skip$i" "${ATTEMPTS[$i]}"
  names+=("skip$i")
done
echo "### Ablation of the fit's decision procedure"
echo
echo "Regenerate: \`bash scripts/ablation.sh $TRIALS\`"
echo
echo "Each attempt of \`CornerRefinement::kFinishAttempts\` (corner_refine.cpp) turned off in turn"
echo "(\`OPENCV_SUBPIX_SKIP_ATTEMPTS\`; the attempts after it still run), against the default: per study at $TRIALS trials"
echo "(features: OpenCV's photos), the cells of its table that differ from the default's and the change of the sum of"
echo "its failure columns; the main job's cornerSubPixModel EXACT RMS on OpenCV's left*.jpg (default row: as it is)."
echo
for i in "${!ATTEMPTS[@]}"; do echo "- skip$i: ${ATTEMPTS[$i]}"; done
echo
python3 "$REPO/scripts/ablation.py" "$OUT" default "${names[@]}"
