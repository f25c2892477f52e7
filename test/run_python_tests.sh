#!/usr/bin/env bash
# Python tests of the in-tree cv2: the module's misc/python/test through OpenCV's test runner.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
INTREE=$1
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
# shellcheck disable=SC1091
set +u; source "$INTREE/setup_vars.sh" >/dev/null; set -u
work=$(mktemp -d)
cd "$work"
echo "$REPO/modules/subpix/misc/python/test" > opencv_python_tests.cfg
/usr/bin/python3 -c "import cv2, sys; assert hasattr(cv2, 'cornerSubPixModel'), 'cv2 lacks cornerSubPixModel'; print('cv2', cv2.__version__, 'from', cv2.__file__)"
OPENCV_PYTEST_FILTER=test_subpix /usr/bin/python3 "$SRC/modules/python/test/test.py" --repo "$SRC" -v
# the Python sample on OpenCV's photos: its table, both methods, the model's RMS below cornerSubPix's
out=$(/usr/bin/python3 "$REPO/samples/python/calibrate_compare.py" "$SRC"/samples/data/left0*.jpg "$SRC"/samples/data/left1*.jpg)
echo "$out"
csp=$(echo "$out" | awk -F'|' '/cv2.cornerSubPix \|/ {print $3}')
mod=$(echo "$out" | awk -F'|' '/cv2.cornerSubPixModel \|/ {print $3}')
[ -n "$csp" ] && [ -n "$mod" ] && awk "BEGIN{exit !($mod < $csp)}" || { echo "FAIL: calibrate_compare.py table ($mod vs $csp)"; exit 1; }
if /usr/bin/python3 "$REPO/samples/python/calibrate_compare.py" /nonexistent.jpg 2>/dev/null; then
  echo "FAIL: calibrate_compare.py accepted no usable view"; exit 1
fi
echo "ok: python sample"
