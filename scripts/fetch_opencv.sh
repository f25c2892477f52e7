#!/usr/bin/env bash
# Fetches OpenCV's source (with opencv_contrib and the sample data) from Debian's source package
# into a cache outside the clone, using a private apt directory for the deb-src entry (the
# system's apt sources are not touched). Prints the source directory on stdout.
#   SUBPIX_OPENCV_SUITE=bookworm (4.6.0, default) | trixie (4.10.0)
#   SUBPIX_CACHE=<dir>   (default: $XDG_CACHE_HOME/subpix or /var/cache/subpix)
set -euo pipefail
SUITE=${SUBPIX_OPENCV_SUITE:-bookworm}
if [ -n "${SUBPIX_CACHE:-}" ]; then CACHE=$SUBPIX_CACHE
elif [ "$(id -u)" = 0 ]; then CACHE=/var/cache/subpix
else CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/subpix; fi
SRCROOT=$CACHE/opencv-src-$SUITE
mkdir -p "$SRCROOT"
existing=$(find "$SRCROOT" -maxdepth 1 -type d -name 'opencv-[0-9]*' | sort | tail -n 1)
if [ -n "$existing" ] && [ -f "$existing/CMakeLists.txt" ] && [ -f "$SRCROOT/.complete" ]; then
  echo "$existing"; exit 0
fi
command -v dpkg-source >/dev/null || { echo "dpkg-dev is missing: apt-get install dpkg-dev" >&2; exit 1; }
APTDIR=$CACHE/apt-$SUITE
mkdir -p "$APTDIR/sources.list.d" "$APTDIR/lists/partial" "$APTDIR/archives/partial"
echo "deb-src http://deb.debian.org/debian $SUITE main" > "$APTDIR/sources.list.d/subpix-src.list"
: > "$APTDIR/sources.list"
APTOPTS=(-o Dir::Etc::SourceList="$APTDIR/sources.list"
         -o Dir::Etc::SourceParts="$APTDIR/sources.list.d"
         -o Dir::State::Lists="$APTDIR/lists"
         -o Dir::Cache::Archives="$APTDIR/archives"
         -o APT::Sandbox::User=root)
echo "[subpix] apt-get source opencv ($SUITE) into $SRCROOT" >&2
apt-get "${APTOPTS[@]}" update -qq >&2
( cd "$SRCROOT" && apt-get "${APTOPTS[@]}" source -qq opencv >&2 )
src=$(find "$SRCROOT" -maxdepth 1 -type d -name 'opencv-[0-9]*' | sort | tail -n 1)
[ -n "$src" ] && [ -f "$src/CMakeLists.txt" ] || { echo "OpenCV source not found in $SRCROOT" >&2; exit 1; }
touch "$SRCROOT/.complete"
echo "$src"
