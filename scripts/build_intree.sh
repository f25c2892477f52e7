#!/usr/bin/env bash
# In-tree build: OpenCV's source (scripts/fetch_opencv.sh) + this repo's modules/ as an extra module
# path. The OpenCV build tree (one per version and option set) and ccache live in a cache outside
# the clone, so a second run only rebuilds the subpix module. Prints the build directory on the
# last line of stdout.
#   SUBPIX_OPENCV_VERSION=4.6.0 (default, Debian 12's) | 4.10.0 | 4.14.0 | 5.1.0
#   SUBPIX_CACHE=<dir>   SUBPIX_JOBS=<n>   SUBPIX_TARGETS=<ninja targets>
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" >&2
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
source "$REPO/scripts/opencv_version.sh"
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
OPTS=(
  -DCMAKE_BUILD_TYPE=Release
  -DBUILD_LIST=$OCV_MODULES,subpix
  -DOPENCV_BUILD_TEST_MODULES_LIST=subpix -DOPENCV_BUILD_PERF_TEST_MODULES_LIST=subpix
  -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=ON -DBUILD_EXAMPLES=OFF -DBUILD_opencv_apps=OFF -DBUILD_DOCS=OFF
  -DBUILD_JAVA=OFF -DBUILD_opencv_python2=OFF -DBUILD_opencv_python3=ON
  -DPYTHON3_EXECUTABLE=/usr/bin/python3 -DPYTHON_DEFAULT_EXECUTABLE=/usr/bin/python3
  -DWITH_EIGEN=ON -DWITH_QUIRC=OFF -DWITH_ADE=OFF -DWITH_IPP=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF
  -DWITH_PROTOBUF=OFF -DWITH_GTK=OFF -DWITH_QT=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF
  -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENEXR=OFF
  -DWITH_JASPER=OFF -DWITH_OPENJPEG=OFF -DWITH_LAPACK=OFF -DWITH_VA=OFF -DWITH_VA_INTEL=OFF
  -DBUILD_ZLIB=OFF -DBUILD_PNG=OFF -DBUILD_JPEG=OFF
  -DCPU_DISPATCH=  # (no per-instruction-set copies of OpenCV's own kernels: the tests do not need them)
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  ${OCV_OPTIONS[@]+"${OCV_OPTIONS[@]}"}
)
KEY=$(printf '%s\n' "$SRC" "${OPTS[@]}" | sha1sum | cut -c1-10)
case $OCV_VERSION in 4.6.0) TAG=bookworm ;; *) TAG=$OCV_VERSION ;; esac
BUILD=$CACHE/build-$TAG-$KEY  # (4.6.0 keeps the name of the trees cached before versions)
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=/ CCACHE_MAXSIZE=5G CCACHE_COMPILERCHECK=content
[ -z "${SUBPIX_PRINT_TREE:-}" ] || { echo "$BUILD"; exit 0; }  # (where it would build)
fresh=1; [ -f "$BUILD/CMakeCache.txt" ] && fresh=0
mkdir -p "$BUILD" "$CCACHE_DIR"
echo "[subpix] OpenCV source: $SRC" >&2
echo "[subpix] build tree:    $BUILD" >&2
t0=$SECONDS
cmake -S "$SRC" -B "$BUILD" -G Ninja "${OPTS[@]}" -DOPENCV_EXTRA_MODULES_PATH="$REPO/modules" >"$BUILD/configure.log" 2>&1 \
  || { tail -n 60 "$BUILD/configure.log" >&2; exit 1; }
grep -q "subpix" "$BUILD/configure.log" || { echo "subpix module not picked up by OpenCV" >&2; exit 1; }
t1=$SECONDS
cmake --build "$BUILD" -j "${SUBPIX_JOBS:-$(nproc)}" ${SUBPIX_TARGETS:-} >&2
# the times of every build of this tree (the first one, on an empty tree: the cold build)
echo "$(date -u +%FT%TZ) fresh=$fresh configure_s=$((t1 - t0)) build_s=$((SECONDS - t1)) jobs=${SUBPIX_JOBS:-$(nproc)}" >> "$BUILD/subpix-build-times.log"
echo "$BUILD"
