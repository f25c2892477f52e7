#!/usr/bin/env bash
# Fetches OpenCV's source (with the sample data) into a cache outside the clone and prints the
# source directory on stdout.
#   SUBPIX_OPENCV_VERSION=4.6.0 (default)           Debian 12's source package (with opencv_contrib),
#                                                    through a private apt directory (the system's
#                                                    apt sources are not touched)
#                        4.10.0 | 4.14.0 | 5.1.0   the PyPI sdist opencv-python==<v>.<build> (full source
#                                                    with 3rdparty under opencv/), fetched from PyPI's
#                                                    index and checked against its sha256
#   SUBPIX_OPENCV_SUITE=bookworm|trixie  (older spelling of 4.6.0|4.10.0)
#   SUBPIX_CACHE=<dir>   (default: $XDG_CACHE_HOME/subpix or /var/cache/subpix)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=scripts/opencv_version.sh
source "$REPO/scripts/opencv_version.sh"
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi

if [ -n "$OCV_SUITE" ]; then  # ---- Debian's source package
  SRCROOT=$CACHE/opencv-src-$OCV_SUITE
  mkdir -p "$SRCROOT"
  existing=$(find "$SRCROOT" -maxdepth 1 -type d -name 'opencv-[0-9]*' | sort | tail -n 1)
  if [ -n "$existing" ] && [ -f "$existing/CMakeLists.txt" ] && [ -f "$SRCROOT/.complete" ]; then
    echo "$existing"; exit 0
  fi
  command -v dpkg-source >/dev/null || { echo "dpkg-dev is missing: apt-get install dpkg-dev" >&2; exit 1; }
  APTDIR=$CACHE/apt-$OCV_SUITE
  mkdir -p "$APTDIR/sources.list.d" "$APTDIR/lists/partial" "$APTDIR/archives/partial"
  echo "deb-src http://deb.debian.org/debian $OCV_SUITE main" > "$APTDIR/sources.list.d/subpix-src.list"
  : > "$APTDIR/sources.list"
  APTOPTS=(-o Dir::Etc::SourceList="$APTDIR/sources.list"
           -o Dir::Etc::SourceParts="$APTDIR/sources.list.d"
           -o Dir::State::Lists="$APTDIR/lists"
           -o Dir::Cache::Archives="$APTDIR/archives"
           -o APT::Sandbox::User=root)
  echo "[subpix] apt-get source opencv ($OCV_SUITE) into $SRCROOT" >&2
  apt-get "${APTOPTS[@]}" update -qq >&2
  ( cd "$SRCROOT" && apt-get "${APTOPTS[@]}" source -qq opencv >&2 )
  src=$(find "$SRCROOT" -maxdepth 1 -type d -name 'opencv-[0-9]*' | sort | tail -n 1)
  [ -n "$src" ] && [ -f "$src/CMakeLists.txt" ] || { echo "OpenCV source not found in $SRCROOT" >&2; exit 1; }
  touch "$SRCROOT/.complete"
  echo "$src"
  exit 0
fi

# ---- the PyPI sdist opencv-python==$OCV_PYPI
SRCROOT=$CACHE/opencv-src-$OCV_VERSION
# (the sdist's top directory is opencv_python-<v> or, in older ones, opencv-python-<v>)
for top in opencv_python-$OCV_PYPI opencv-python-$OCV_PYPI; do
  src=$SRCROOT/$top/opencv
  if [ -f "$src/CMakeLists.txt" ] && [ -f "$SRCROOT/.complete" ]; then echo "$src"; exit 0; fi
done
mkdir -p "$CACHE/pypi" "$SRCROOT"
tarball=$CACHE/pypi/opencv_python-$OCV_PYPI.tar.gz
if [ ! -f "$tarball" ] || ! echo "$OCV_SHA256  $tarball" | sha256sum -c --quiet - 2>/dev/null; then
  # PyPI's simple index (PEP 691 JSON) gives the sdist's URL; pip download would need the
  # package's build requirements (scikit-build) only to read its metadata.
  url=$(curl -sSfL -H 'Accept: application/vnd.pypi.simple.v1+json' https://pypi.org/simple/opencv-python/ |
        python3 -c "import json, sys; print(next(f['url'] for f in json.load(sys.stdin)['files']
                     if f['filename'] in ('opencv_python-$OCV_PYPI.tar.gz', 'opencv-python-$OCV_PYPI.tar.gz')))")
  echo "[subpix] downloading $url" >&2
  curl -sSfL -o "$tarball.part" "$url"
  echo "$OCV_SHA256  $tarball.part" | sha256sum -c --quiet - || { echo "sha256 mismatch: $url" >&2; exit 1; }
  mv "$tarball.part" "$tarball"
fi
echo "[subpix] unpacking $tarball into $SRCROOT" >&2
top=$(set +o pipefail; tar -tzf "$tarball" | head -n 1 | cut -d/ -f1)  # (tar ends on SIGPIPE when head has its line)
rm -rf "${SRCROOT:?}/$top"
tar -xzf "$tarball" -C "$SRCROOT" "$top/opencv"
src=$SRCROOT/$top/opencv
[ -f "$src/CMakeLists.txt" ] || { echo "OpenCV source not found in $tarball" >&2; exit 1; }
touch "$SRCROOT/.complete"
echo "$src"
