#!/usr/bin/env bash
# The wheel of scripts/build_wheel.sh in a fresh venv: pip install (numpy from PyPI), import,
# the module's Python tests (OpenCV's test runner from the same version's source) and the Python
# sample on OpenCV's photos. Not part of CI (the wheel takes an OpenCV build).
#   bash test/test_wheel.sh <wheel> [--opencv 5.1.0]
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
WHEEL=$1; shift
version=5.1.0
[ "${1:-}" = "--opencv" ] && version=$2
export SUBPIX_OPENCV_VERSION=$version
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
venv=$(mktemp -d)/venv
/usr/bin/python3 -m venv "$venv"
"$venv/bin/pip" install -q "$WHEEL"
cd "$(dirname "$venv")"
# (nothing of the build trees on the paths: the wheel's cv2 alone)
unset PYTHONPATH LD_LIBRARY_PATH
"$venv/bin/python" -c "import cv2, numpy; print(cv2.__version__, cv2.cornerSubPixModel, 'numpy', numpy.__version__)"
echo "$REPO/modules/subpix/misc/python/test" > opencv_python_tests.cfg
OPENCV_PYTEST_FILTER=test_subpix "$venv/bin/python" "$SRC/modules/python/test/test.py" --repo "$SRC" -v
out=$("$venv/bin/python" "$REPO/samples/python/calibrate_compare.py" "$SRC"/samples/data/left0*.jpg "$SRC"/samples/data/left1*.jpg)
echo "$out"
csp=$(echo "$out" | awk -F'|' '/cv2.cornerSubPix \|/ {print $3}')
mod=$(echo "$out" | awk -F'|' '/cv2.cornerSubPixModel \|/ {print $3}')
[ -n "$csp" ] && [ -n "$mod" ] && awk "BEGIN{exit !($mod < $csp)}" || { echo "FAIL: calibrate_compare.py ($mod vs $csp)"; exit 1; }
echo "ok: wheel $(basename "$WHEEL")"
