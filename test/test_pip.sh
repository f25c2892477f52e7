#!/usr/bin/env bash
# The pip package in fresh venvs, as a user gets it: pip install the wheel beside a cv2 from PyPI
# (opencv-python 4.x, opencv-contrib-python 5.x, and the oldest supported, opencv-python 4.6), run
# its tests and the module's Python tests there, OpenCV's samples/python/calibrate.py with
# cv2.cornerSubPix = subpix.cornerSubPixModel; then, given an in-tree build, the package beside the
# in-tree cv2 in one process: the same API and bit-identical corners (python/tests/compare_intree.py).
#   bash test/test_pip.sh <wheel> [<in-tree 5.1.0 build dir>] [--sdist <sdist>]
# (the in-tree build: SUBPIX_OPENCV_VERSION=5.1.0 bash scripts/build_intree.sh; the sdist check
# builds the whole package again from the sdist in a fresh venv)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
WHEEL=$1; shift
INTREE=""; SDIST=""
while [ $# -gt 0 ]; do
  case $1 in
    --sdist) SDIST=$2; shift 2 ;;
    *) INTREE=$1; shift ;;
  esac
done
# (opencv-python's non-headless wheels need libGL and GLib to import)
bash "$REPO/scripts/install_deps.sh" python3-venv libgl1 libglib2.0-0 binutils >/dev/null
SRC=$(SUBPIX_OPENCV_VERSION=5.1.0 bash "$REPO/scripts/fetch_opencv.sh")
DATA=$SRC/samples/data
export OPENCV_SAMPLES_DATA=$DATA  # (the module's Python tests read OpenCV's photos)
work=$(mktemp -d)
unset PYTHONPATH LD_LIBRARY_PATH
status=0
fail() { echo "FAIL: $*"; status=1; }

venv_test() {  # venv_test NAME PIP_REQUIREMENTS...
  local name=$1; shift
  local v=$work/$name
  echo; echo "=== venv $name: pip install $* + $(basename "$WHEEL")"
  /usr/bin/python3 -m venv "$v"
  "$v/bin/pip" install -q "$@" pytest || { fail "$name: pip install $*"; return; }
  "$v/bin/pip" install "$WHEEL" | tail -n 1
  (cd "$work" && "$v/bin/python" -c "import cv2, subpix, numpy, sys; print('python', sys.version.split()[0], '| cv2', cv2.__version__, '| subpix', subpix.__version__, '(OpenCV', subpix.opencv_version + ') | numpy', numpy.__version__)")
  (cd "$work" && "$v/bin/python" -m pytest -q -p no:cacheprovider "$REPO/python/tests/test_package.py" \
     "$REPO/modules/subpix/misc/python/test/test_subpix.py") || fail "$name: tests"
  [ "${CALIBRATE:-1}" = 1 ] || return 0
  # OpenCV's calibration sample, as it is and with the drop-in
  local rms=()
  for mode in --no-swap swap; do
    local out
    out=$(cd "$work" && mkdir -p "cal-$name-$mode" && cd "cal-$name-$mode" &&
          "$v/bin/python" "$REPO/python/tests/calibrate_swap.py" $([ $mode = --no-swap ] && echo --no-swap) \
            "$SRC/samples/python/calibrate.py" -w 9 -h 6 --threads=4 "$DATA"/left0[1-9].jpg "$DATA"/left1[1-4].jpg 2>&1) ||
      { echo "$out" | tail -n 20; fail "$name: calibrate.py $mode"; return; }
    rms+=("$(echo "$out" | awk '/^RMS:/ {print $2}')")
    echo "calibrate.py $mode: RMS ${rms[-1]} px; $(echo "$out" | tail -n 1)"
    [ $mode = swap ] && { echo "$out" | grep -q "calls through subpix.cornerSubPixModel: 13$" || fail "$name: 13 swapped calls expected"; }
  done
  awk "BEGIN{exit !(${rms[1]} < ${rms[0]})}" || fail "$name: calibrate.py's RMS with subpix (${rms[1]}) not below cv2.cornerSubPix's (${rms[0]})"
}

venv_test opencv-python-4 "opencv-python<5"
venv_test opencv-contrib-python-5 "opencv-contrib-python>=5"
CALIBRATE=0 venv_test opencv-python-4.6 "opencv-python==4.6.0.66" "numpy<2"

if [ -n "$INTREE" ]; then
  echo; echo "=== beside the in-tree cv2 ($INTREE)"
  v=$work/intree
  # the system's Python and numpy, which the in-tree cv2 was built against; the wheel needs no numpy headers
  /usr/bin/python3 -m venv --system-site-packages "$v"
  "$v/bin/pip" install -q --no-deps "$WHEEL"
  # shellcheck disable=SC1091
  (set +u; source "$INTREE/setup_vars.sh" >/dev/null; cd "$work" &&
   "$v/bin/python" -c "import subpix, cv2; print('subpix first, then in-tree cv2', cv2.__version__, hasattr(cv2, 'cornerSubPixModel'))" &&
   "$v/bin/python" "$REPO/python/tests/compare_intree.py" "$DATA") || fail "bit-identity with the in-tree cv2"
fi

if [ -n "$SDIST" ]; then
  echo; echo "=== pip install $(basename "$SDIST") in a fresh venv (a whole build)"
  v=$work/sdist
  /usr/bin/python3 -m venv "$v"
  t0=$SECONDS
  # (its CMake fetches the OpenCV source itself, through scripts/fetch_opencv.sh in the sdist)
  (unset SUBPIX_OPENCV_SOURCE_DIR; "$v/bin/pip" install -q "$SDIST") || fail "pip install sdist"
  echo "built and installed in $((SECONDS - t0)) s"
  "$v/bin/pip" install -q pytest "opencv-python-headless<5"
  (cd "$work" && "$v/bin/python" -m pytest -q -p no:cacheprovider "$REPO/python/tests/test_package.py") || fail "sdist: tests"
fi
rm -rf "$work"
[ $status = 0 ] && echo "ok: pip package $(basename "$WHEEL")"
exit $status
