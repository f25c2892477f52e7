#!/usr/bin/env bash
# opencv.js with the subpix module: OpenCV 5.1.0 (the PyPI sdist) through OpenCV's own
# platforms/js/build_js.py with Debian 12's emscripten (3.1.6, apt), the module as an extra module
# (its functions enter the JS white list through modules/subpix/misc/js/gen_dict.json, which
# OpenCV 5's JS generator reads from every module it wraps; cornerPositionCRLB is left out: its
# cv::Point2d argument has no JS type in OpenCV's core bindings). WebAssembly in one file
# (SINGLE_FILE), C++ exceptions caught (a cv::Exception reaches JS as a catchable error, see
# samples/web/README.md), no threads; OpenCV's code without SIMD, the module's kernels with
# WebAssembly SIMD (its CMakeLists.txt: 3x faster), so opencv.js needs an engine with Wasm SIMD.
# Prints the path of opencv.js on stdout.
#   bash scripts/build_js.sh        SUBPIX_CACHE=<dir> (its build tree; build_js.py compiles on every core)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
bash "$REPO/scripts/install_deps.sh" emscripten >&2
export SUBPIX_OPENCV_VERSION=5.1.0
SRC=$(bash "$REPO/scripts/fetch_opencv.sh")
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
# Debian's emscripten runs its JS tools with the system's node and looks for their modules (acorn)
# in /usr/share/nodejs, where Debian's node-acorn puts them; a node from elsewhere (NodeSource's)
# does not look there by itself.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
EMROOT=$(em-config EMSCRIPTEN_ROOT)
# Debian's prebuilt system libraries are in a frozen cache (read only for a user): fine as they are.
EIGEN=/usr/include/eigen3
[ -f "$EIGEN/Eigen/Core" ] || bash "$REPO/scripts/install_deps.sh" libeigen3-dev >&2
OPTS=(
  # the modules the module and the calibration page need, the generators of the JS bindings, and
  # photo (OpenCV 5.1's core_bindings.cpp uses its namespace cv::segmentation unconditionally)
  -DBUILD_LIST=core,imgproc,flann,features,geometry,objdetect,stereo,calib,photo,js,js_bindings_generator,subpix
  -DBUILD_TESTS=OFF -DBUILD_PERF_TESTS=OFF -DBUILD_EXAMPLES=OFF
  # (HarfBuzz, putText's text shaper in 5.x, compiles with -fno-exceptions, which emscripten refuses
  # beside the exception catching)
  -DWITH_HARFBUZZ=OFF
  # the module's solver is on Eigen (header only); the toolchain's find_* look in its sysroot only
  -DWITH_EIGEN=ON -DEIGEN_INCLUDE_PATH=$EIGEN
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
)
KEY=$( (printf '%s\n' "$SRC" "${OPTS[@]}"; emcc --version | head -n 1) | sha1sum | cut -c1-10)
BUILD=$CACHE/build-js-5.1.0-$KEY
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=/ CCACHE_MAXSIZE=5G CCACHE_COMPILERCHECK=content
mkdir -p "$BUILD"
echo "[subpix] opencv.js build tree: $BUILD (log: $BUILD/build_js.log)" >&2
t0=$SECONDS
args=(--build_wasm --enable_exception --emscripten_dir "$EMROOT" --extra_modules "$REPO/modules")
# build_js.py configures again on every run (2 minutes of emcc checks): not when the tree was
# configured from this checkout with the same white list, module CMake and list of module files
stamp=$( (echo "$REPO"; cat "$REPO/modules/subpix/misc/js/gen_dict.json" "$REPO/modules/subpix/CMakeLists.txt"; \
          cd "$REPO/modules/subpix" && find . -type f -name '*.[ch]pp' | sort) | sha1sum | cut -c1-40)
if [ -f "$BUILD/CMakeCache.txt" ] && [ "$(cat "$BUILD/subpix-config.stamp" 2>/dev/null)" = "$stamp" ]; then
  args+=(--skip_config)
fi
for o in "${OPTS[@]}"; do args+=("--cmake_option=$o"); done
# build_js.py runs make -j<cpu count>
python3 "$SRC/platforms/js/build_js.py" "$BUILD" "${args[@]}" > "$BUILD/build_js.log" 2>&1 \
  || { tail -n 40 "$BUILD/build_js.log" >&2; exit 1; }
# the modules wrapped in JavaScript (the list of the run that configured the tree)
if grep -q "Wrapped in JavaScript" "$BUILD/build_js.log"; then
  sed -n '/Wrapped in JavaScript/,/^-- [^ ]/p' "$BUILD/build_js.log" > "$BUILD/wrapped.log"
fi
grep -q "^--  *opencv_subpix$" "$BUILD/wrapped.log" || { echo "subpix is not among the modules wrapped in JavaScript" >&2; exit 1; }
echo "$stamp" > "$BUILD/subpix-config.stamp"
JS=$BUILD/bin/opencv.js
# the bindings hold every function of the module's white list
for f in cornerSubPixModel cornerSubPixModelEx cornerSubPixQuad cornerWeights solvePnPWeighted \
         renderChessboard renderPlanarTarget projectChessboardCorners cornerSubPix findChessboardCorners CornerModelParams; do
  grep -q "\"$f\"" "$BUILD/modules/js_bindings_generator/gen/bindings.cpp" || { echo "cv.$f missing from the JS bindings" >&2; exit 1; }
done
echo "[subpix] built in $((SECONDS - t0)) s: $JS, $(stat -c %s "$JS") bytes (emscripten $(emcc --version | head -n 1 | grep -o '[0-9][0-9.]*' | tail -n 1))" >&2
echo "$JS"
