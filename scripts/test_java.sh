#!/usr/bin/env bash
# The module through OpenCV's Java bindings: OpenCV 5.1.0 (the PyPI sdist) in-tree with BUILD_JAVA,
# as the desktop and Android SDK builds do it (static modules in one libopencv_java library, the
# generated org.opencv.subpix.Subpix class in the opencv jar), then the module's Java tests
# (modules/subpix/misc/java/test) through OpenCV's own Java test harness (ant + JUnit).
#   bash scripts/test_java.sh        SUBPIX_CACHE=<dir>   SUBPIX_JOBS=<n>
# Prints the JUnit summary; exits non-zero when a test fails.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" openjdk-17-jdk-headless ant ant-optional >&2
export SUBPIX_OPENCV_VERSION=5.1.0
# Debian's JDK (CMake's FindJNI looks there first)
export JAVA_HOME=${JAVA_HOME:-/usr/lib/jvm/java-17-openjdk-amd64}
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
OPTS=(
  -DCMAKE_BUILD_TYPE=Release
  # imgcodecs: OpenCV's Java test harness reads images with it
  -DBUILD_LIST=core,imgproc,imgcodecs,flann,geometry,java,java_bindings_generator,subpix
  -DBUILD_SHARED_LIBS=OFF -DBUILD_JAVA=ON -DBUILD_FAT_JAVA_LIB=ON -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=OFF
  -DOPENCV_BUILD_TEST_MODULES_LIST=subpix
  -DBUILD_EXAMPLES=OFF -DBUILD_opencv_apps=OFF -DBUILD_DOCS=OFF -DBUILD_opencv_python3=OFF -DBUILD_opencv_python2=OFF
  -DWITH_EIGEN=ON -DWITH_IPP=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF -DWITH_LAPACK=OFF -DWITH_ADE=OFF -DWITH_QUIRC=OFF
  -DWITH_PROTOBUF=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_GTK=OFF -DWITH_QT=OFF
  -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENEXR=OFF -DWITH_JASPER=OFF -DWITH_OPENJPEG=OFF -DWITH_HARFBUZZ=OFF
  -DWITH_AVIF=OFF -DWITH_IMGCODEC_GIF=OFF -DWITH_VA=OFF -DWITH_VA_INTEL=OFF -DCPU_DISPATCH=
  -DBUILD_ZLIB=ON -DBUILD_PNG=ON -DBUILD_JPEG=ON  # (static copies inside the Java library, as Android's)
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
)
KEY=$(printf '%s\n' "$SRC" "${OPTS[@]}" | sha1sum | cut -c1-10)
BUILD=$CACHE/build-java-5.1.0-$KEY
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=/ CCACHE_MAXSIZE=5G CCACHE_COMPILERCHECK=content
mkdir -p "$BUILD"
echo "[subpix] Java build tree: $BUILD" >&2
t0=$SECONDS
cmake -S "$SRC" -B "$BUILD" -G Ninja "${OPTS[@]}" -DOPENCV_EXTRA_MODULES_PATH="$REPO/modules" > "$BUILD/configure.log" 2>&1 \
  || { tail -n 40 "$BUILD/configure.log" >&2; exit 1; }
grep -q "Java wrappers:.*YES" "$BUILD/configure.log" || { grep -A6 "Java:" "$BUILD/configure.log" >&2; echo "Java bindings not configured" >&2; exit 1; }
grep -E "^--     To be built:" "$BUILD/configure.log" | grep -qw subpix || { echo "subpix not in the Java build" >&2; exit 1; }
cmake --build "$BUILD" -j "${SUBPIX_JOBS:-$(nproc)}" > "$BUILD/build.log" 2>&1 || { tail -n 40 "$BUILD/build.log" >&2; exit 1; }
echo "[subpix] built in $((SECONDS - t0)) s: $(ls "$BUILD"/bin/opencv-*.jar) and $(ls "$BUILD"/lib/libopencv_java*.so)" >&2
# the generated class holds every function of the module
for f in cornerSubPixModel cornerSubPixModelEx cornerSubPixQuad cornerWeights solvePnPWeighted cornerPositionCRLB \
         renderChessboard renderPlanarTarget projectChessboardCorners; do
  grep -q "public static .* $f(" "$BUILD/modules/java_bindings_generator/gen/java/org/opencv/subpix/Subpix.java" ||
    { echo "Subpix.$f missing from the generated Java class" >&2; exit 1; }
done
# the module's tests only (opencv.test.package), through OpenCV's harness
cd "$BUILD/java_test"
rm -rf testResults
ant -noinput -Dopencv.build.type=Release -Dopencv.test.package=subpix buildAndTest > ant.log 2>&1 || true
grep -E "Tests run|subpix Java" ant.log || true
xml=$(ls testResults/TEST-*subpix*.xml 2>/dev/null | head -n 1)
[ -n "$xml" ] || { tail -n 40 ant.log; echo "no JUnit results" >&2; exit 1; }
python3 - "$xml" <<'PY'
import sys, xml.etree.ElementTree as ET
s = ET.parse(sys.argv[1]).getroot()
n, f, e = int(s.get('tests')), int(s.get('failures')), int(s.get('errors'))
for c in s.iter('testcase'):
    bad = c.find('failure') if c.find('failure') is not None else c.find('error')
    print('%-50s %s' % (c.get('name'), 'FAILED: ' + (bad.get('message') or '') if bad is not None else 'ok'))
print('java: %d passed, %d failed' % (n - f - e, f + e))
sys.exit(1 if f + e or n == 0 else 0)
PY
