#!/usr/bin/env bash
# Compare cv2.cornerSubPixModel with the corner refiners of other projects that install from PyPI.
# Writes doc/results/peers.md. Not part of CI. Usage: bash scripts/peers.sh
# Env: SUBPIX_BUILD (in-tree OpenCV build with the subpix module), PEERS_VENV, PEERS_WORK.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cache="${XDG_CACHE_HOME:-/var/cache}/subpix"
[ -w /var/cache/subpix ] && cache=/var/cache/subpix
build="${SUBPIX_BUILD:-$(ls -d "$cache"/build-bookworm-* 2>/dev/null | head -1)}"
venv="${PEERS_VENV:-$cache/peers-venv}"
work="${PEERS_WORK:-$cache/peers-work}"
data="$(ls -d "$cache"/opencv-src-bookworm/opencv-4.6.0*/samples/data | head -1)"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 NUMBA_NUM_THREADS=1 PYTHONHASHSEED=0

# 1. the peers, pinned, in their own venv (they may pull numpy 2 / opencv-python: kept out of the system python)
if ! command -v java >/dev/null 2>&1; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends openjdk-17-jre-headless; fi
if [ ! -x "$venv/bin/python" ]; then /usr/bin/python3 -m venv "$venv"; fi
stamp="$venv/.peers-installed-v1"
if [ ! -f "$stamp" ]; then
    "$venv/bin/pip" install -q --upgrade pip
    "$venv/bin/pip" install -q libcbdetect==1.0.5 chess-corners==1.6.0 PyBoof==0.43.1
    "$venv/bin/pip" install -q scipy==1.17.1  # checkerboard needs it (not declared with --no-deps)
    "$venv/bin/pip" install -q --no-deps pycbd==1.5.1 checkerboard==0.2.4
    touch "$stamp"
fi
"$venv/bin/pip" freeze > "$work.freeze.txt" 2>/dev/null || true
# 2. images (system python + this module's cv2), each peer in its own process, evaluation
[ -f "$build/setup_vars.sh" ] || { echo "no in-tree build with the subpix module in $cache/build-bookworm-*" >&2; exit 1; }
# shellcheck disable=SC1091
set +u; source "$build/setup_vars.sh" >/dev/null; set -u
rm -rf "$work" && mkdir -p "$work"
mv "$work.freeze.txt" "$work/freeze.txt" 2>/dev/null || true
/usr/bin/python3 "$here/perf/peers/make_images.py" "$work" "$data"
peers="libcbdetect pycbd chess_corners pyboof checkerboard"
for p in $peers; do
    echo "running $p" >&2
    env -u PYTHONPATH -u LD_LIBRARY_PATH "$venv/bin/python" "$here/perf/peers/run_peer.py" "$p" "$work/manifest.json" "$work/peer_$p.npz" 2>"$work/log_$p.txt" \
        || { echo "$p failed, see $work/log_$p.txt" >&2; exit 1; }
done
{
    /usr/bin/python3 -c 'import cv2, numpy; print("OpenCV %s with subpix (%s)" % (cv2.__version__, "'"$(basename "$build")"'")); print("system numpy " + numpy.__version__)'
    for pkg in libCBDetect PyCBD chess_corners PyBoof checkerboard numpy opencv-python-headless scipy; do
        grep -i "^$pkg==" "$work/freeze.txt" | sed 's/^/venv /'
    done
    java -version 2>&1 | head -1
} > "$work/versions.txt"
/usr/bin/python3 "$here/perf/peers/evaluate.py" "$work" "$here/doc/results/peers.md" $peers >/dev/null
echo "wrote $here/doc/results/peers.md" >&2
