#!/usr/bin/env bash
# The pip package `subpix` (pyproject.toml, python/): its wheel and sdist, the wheel repaired to its
# manylinux tag by auditwheel. Prints the wheel's path on the last line of stdout.
#   bash scripts/build_pip.sh [--out DIR] [--no-sdist] [--test [INTREE]]     (DIR default <repo>/dist)
#   --test: then test/test_pip.sh on the wheel (fresh venvs beside PyPI's cv2; with INTREE, an in-tree
#   5.1.0 build, the bit-identity with its cv2; with the sdist, its build in a fresh venv too)
#   SUBPIX_CACHE=<dir> (the OpenCV source, ccache, the build tools' venv)   SUBPIX_JOBS=<n>
# The wheel is built by pip from the checkout (PEP 517, scikit-build-core + nanobind) in
# <repo>/build/python/<tag>, so a second build recompiles only what changed.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
out=$REPO/dist
sdist=1
test=0
intree=""
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --no-sdist) sdist=0; shift ;;
    --test) test=1; shift; if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then intree=$1; shift; fi ;;
    *) echo "usage: build_pip.sh [--out DIR] [--no-sdist] [--test [INTREE]]" >&2; exit 2 ;;
  esac
done
bash "$REPO/scripts/install_deps.sh" python3-pip python3-venv >&2
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
# the private OpenCV's source (the package's CMake would fetch it itself, the same way)
SUBPIX_OPENCV_SOURCE_DIR=$(SUBPIX_OPENCV_VERSION=5.1.0 bash "$REPO/scripts/fetch_opencv.sh")
export SUBPIX_OPENCV_SOURCE_DIR
# the build front end and auditwheel, in a venv of their own
tools=$CACHE/pip-tools
if [ ! -x "$tools/bin/auditwheel" ]; then
  /usr/bin/python3 -m venv "$tools"
  "$tools/bin/pip" install -q build auditwheel patchelf >&2
fi
export PATH=$tools/bin:$PATH  # (auditwheel runs patchelf)
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=/ CCACHE_MAXSIZE=5G CCACHE_COMPILERCHECK=content
export CMAKE_BUILD_PARALLEL_LEVEL=${SUBPIX_JOBS:-$(nproc)}
mkdir -p "$out"
raw=$(mktemp -d)
log=$out/build_pip.log
echo "[subpix] building the wheel (log: $log)" >&2
t0=$SECONDS
"$tools/bin/pip" wheel --no-deps -v --wheel-dir "$raw" "$REPO" > "$log" 2>&1 || { tail -n 60 "$log" >&2; exit 1; }
echo "[subpix] wheel built in $((SECONDS - t0)) s" >&2
built=$(ls "$raw"/subpix-*.whl)
"$tools/bin/auditwheel" show "$built" >&2
"$tools/bin/auditwheel" repair --wheel-dir "$out" "$built" >&2
wheel=$(ls -t "$out"/subpix-*manylinux*.whl | head -n 1)
if [ "$sdist" = 1 ]; then
  "$tools/bin/python" -m build --sdist --outdir "$out" "$REPO" >> "$log" 2>&1 || { tail -n 30 "$log" >&2; exit 1; }
  echo "[subpix] sdist: $(ls -t "$out"/subpix-*.tar.gz | head -n 1)" >&2
fi
rm -rf "$raw"
echo "[subpix] $(du -h "$wheel" | cut -f1) $wheel" >&2
if [ "$test" = 1 ]; then
  args=("$wheel")
  [ -z "$intree" ] || args+=("$intree")
  [ "$sdist" = 0 ] || args+=(--sdist "$(ls -t "$out"/subpix-*.tar.gz | head -n 1)")
  bash "$REPO/test/test_pip.sh" "${args[@]}" >&2
fi
echo "$wheel"
