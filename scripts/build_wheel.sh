#!/usr/bin/env bash
# A pip-installable cv2 with subpix: the PyPI sdist opencv-python==<v> (scripts/fetch_opencv.sh)
# built as a headless wheel with this repo's modules/ as an extra module path and a small module
# list (what the module, its Python tests and samples/python use), so that it builds on 2 cores.
# Prints the wheel's path on the last line of stdout.
#   bash scripts/build_wheel.sh [--opencv 5.1.0|4.14.0] [--out DIR]   (default 5.1.0, DIR = <repo>/dist)
#   SUBPIX_CACHE=<dir>  (ccache and the unpacked sdist, as scripts/build_intree.sh)  SUBPIX_JOBS=<n>
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
version=5.1.0
out=$REPO/dist
while [ $# -gt 0 ]; do
  case $1 in
    --opencv) version=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: build_wheel.sh [--opencv 5.1.0|4.14.0] [--out DIR]" >&2; exit 2 ;;
  esac
done
bash "$REPO/scripts/install_deps.sh" python3-pip python3-venv >&2
export SUBPIX_OPENCV_VERSION=$version
# shellcheck source=scripts/opencv_version.sh
source "$REPO/scripts/opencv_version.sh"
[ -z "$OCV_SUITE" ] || { echo "build_wheel.sh: wheels from the PyPI sdists only (4.14.0, 5.1.0), not $version" >&2; exit 2; }
src=$(bash "$REPO/scripts/fetch_opencv.sh")  # <cache>/opencv-src-<v>/opencv_python-<pypi>/opencv
sdist=$(dirname "$src")
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
# the rest of the sdist (setup.py, its build backend and packaging hooks) beside the source
if [ ! -f "$sdist/setup.py" ]; then
  tar -xzf "$CACHE/pypi/opencv_python-$OCV_PYPI.tar.gz" -C "$(dirname "$sdist")" --exclude="opencv_python-$OCV_PYPI/opencv"
fi
# without ts and the Python-free modules; features is a dependency of objdetect (5.x) / calib3d (4.x).
# OpenCV's own kernels get one dispatched copy, AVX2 (besides the SSE3 baseline): PyPI's wheels also
# carry SSE4.x, AVX, FP16 and AVX-512 copies, which would make the build on 2 cores far longer
case $version in
  4.*) modules=core,imgproc,imgcodecs,calib3d,features2d,flann,python3,subpix ;;
  5.*) modules=core,imgproc,imgcodecs,features,flann,geometry,calib,stereo,objdetect,python3,subpix ;;
esac
# numpy's headers before Python's: Debian's python3-numpy puts a symlink /usr/include/python3.X/numpy
# (numpy 1.x) into Python's include directory, which OpenCV's python module lists first, and a cv2
# compiled against numpy 1.x does not import under numpy 2 ("_ARRAY_API not found"); the build's own
# numpy 2 headers then come first (a one-line change to the cached sdist's modules/python/common.cmake)
/usr/bin/python3 - "$src/modules/python/common.cmake" <<'PY'
import sys
p = sys.argv[1]; s = open(p).read()
a, b = '    "${${PYTHON}_INCLUDE_PATH}"\n', '    ${${PYTHON}_NUMPY_INCLUDE_DIRS}\n'
if a + b in s: open(p, 'w').write(s.replace(a + b, b + a))
PY
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=/ CCACHE_MAXSIZE=5G CCACHE_COMPILERCHECK=content
export ENABLE_HEADLESS=1 ENABLE_CONTRIB=0 CMAKE_BUILD_PARALLEL_LEVEL=${SUBPIX_JOBS:-$(nproc)}
export CMAKE_ARGS="-DOPENCV_EXTRA_MODULES_PATH=$REPO/modules -DBUILD_LIST=$modules -DWITH_EIGEN=ON
  -DWITH_IPP=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF -DWITH_PROTOBUF=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF
  -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENEXR=OFF -DBUILD_OPENEXR=OFF
  -DWITH_JASPER=OFF -DWITH_OPENJPEG=OFF -DWITH_LAPACK=OFF -DWITH_HARFBUZZ=OFF -DWITH_AVIF=OFF
  -DWITH_IMGCODEC_GIF=OFF -DWITH_ADE=OFF -DWITH_QUIRC=OFF -DCPU_DISPATCH=AVX2
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
mkdir -p "$out"
log=$out/build_wheel-$version.log
echo "[subpix] building the wheel of opencv-python $OCV_PYPI + subpix (log: $log)" >&2
t0=$SECONDS
# (pip's build isolation installs the sdist's build requirements: scikit-build, numpy, cmake)
/usr/bin/python3 -m pip wheel --no-deps --wheel-dir "$out" "$sdist" > "$log" 2>&1 \
  || { tail -n 40 "$log" >&2; exit 1; }
echo "[subpix] wheel built in $((SECONDS - t0)) s" >&2
wheel=$(ls -t "$out"/opencv_python*-"$OCV_PYPI"-*.whl | head -n 1)
echo "$wheel"
