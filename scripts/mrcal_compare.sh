#!/usr/bin/env bash
# mrcal on subpix's corners (#37 item 4): subpix_calibrate --mrcal-corners writes mrcal's corners cache,
# Debian's mrcal-calibrate-cameras (apt mrcal, python3-mrcal 2.2) calibrates from it with the model's
# weights, without them and from cv::cornerSubPix's corners; on OpenCV's left/right photos and on rendered
# views of a known camera. Prints doc/results/mrcal.md's tables (scripts/mrcal_compare.py says what they hold).
#   bash scripts/mrcal_compare.sh [OUT_DIR]     (default: a temporary directory)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" mrcal python3-mrcal >&2
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
OUT=${1:-$(mktemp -d)}
mkdir -p "$OUT"
echo "### mrcal on subpix's corners"
echo
echo "Regenerate: \`bash scripts/mrcal_compare.sh\` (mrcal $(dpkg-query -W -f='${Version}' mrcal))."
# Debian's mrcal is a module of Debian's python3, not of another python3 on PATH
SUBPIX_DATA="$SRC/samples/data" /usr/bin/python3 "$REPO/scripts/mrcal_compare.py" "$BUILD" "$OUT"
