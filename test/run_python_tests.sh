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
