#!/usr/bin/env bash
# The calibration page (samples/web) in a real browser. Builds opencv.js with the module
# (scripts/build_js.sh), puts the page, opencv.js and OpenCV's left*.jpg (data/) in build/web,
# runs test/web/test_bindings.js on opencv.js under node, serves the page on 127.0.0.1 and runs
# test/web/test_page.py in headless Chromium (Debian's chromium,
# chromium-driver, python3-selenium): bad inputs, then the 13 photos, each method's RMS against the
# main job's (scripts/run_main.sh) on the same photos within 1e-3 px.
#   bash scripts/test_web.sh [--screenshot PNG]      the test (exit 1 on a failure)
#   bash scripts/test_web.sh --serve [PORT]          only build and serve the page (default port 8000)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
serve=""; shot=""
while [ $# -gt 0 ]; do
  case $1 in
    --serve) serve=8000; shift; if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then serve=$1; shift; fi ;;
    --screenshot) shot=$(realpath -m "$2"); shift 2 ;;
    *) echo "usage: test_web.sh [--screenshot PNG] | --serve [PORT]" >&2; exit 2 ;;
  esac
done
bash "$REPO/scripts/install_deps.sh" chromium chromium-driver python3-selenium python3-opencv >&2
JS=$(bash "$REPO/scripts/build_js.sh" | tail -n 1)
DATA=$(SUBPIX_OPENCV_VERSION=5.1.0 bash "$REPO/scripts/fetch_opencv.sh")/samples/data
WEB=$REPO/build/web
rm -rf "$WEB"; mkdir -p "$WEB/data"
cp "$REPO"/samples/web/*.html "$REPO"/samples/web/*.js "$REPO"/samples/web/*.css "$JS" "$WEB/"
cp "$DATA"/left[0-9]*.jpg "$WEB/data/"
if [ -n "$serve" ]; then
  echo "[subpix] the page: http://127.0.0.1:$serve/ (Ctrl-C to stop)" >&2
  exec python3 -m http.server --bind 127.0.0.1 --directory "$WEB" "$serve"
fi
# the module's functions in opencv.js, under node (test/web/test_bindings.js)
node "$REPO/test/web/test_bindings.js" "$JS"
# the main job on the same photos: its RMS per method
main=$(bash "$REPO/scripts/run_main.sh" "$WEB/data")
rms() { printf '%s\n' "$main" | awk -F'|' -v m="$1" '{ gsub(/^ +| +$/, "", $2) } $2 == m { gsub(/ /, "", $3); print $3; exit }'; }
grad=$(rms "cv::cornerSubPix"); model=$(rms "cornerSubPixModel EXACT")
[ -n "$grad" ] && [ -n "$model" ] || { printf '%s\n' "$main" >&2; echo "no RMS in the main job's table" >&2; exit 1; }
echo "[subpix] main job: cv::cornerSubPix $grad px, cornerSubPixModel EXACT $model px" >&2
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server --bind 127.0.0.1 --directory "$WEB" "$port" > "$REPO/build/web_server.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf "http://127.0.0.1:$port/index.html" > /dev/null && break; sleep 0.1; done
/usr/bin/python3 "$REPO/test/web/test_page.py" "http://127.0.0.1:$port/index.html" "$WEB/data" \
  --expect "cv.cornerSubPix=$grad" --expect "cv.cornerSubPixModel=$model" --bad-photo "$DATA/aloeL.jpg" \
  ${shot:+--screenshot "$shot"}
