#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for RUNS executions
# (default 1,000,000; CI runs a smoke of 20,000). A finding stops with a non-zero exit and the
# crashing input in the work directory.
#   bash scripts/fuzz.sh [RUNS]
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
RUNS=${1:-1000000}
bash "$REPO/scripts/install_deps.sh" >&2
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >&2
fi
BUILD=${SUBPIX_FUZZ_DIR:-$REPO/build-fuzz}
cmake -S "$REPO/test/fuzz" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ >&2
cmake --build "$BUILD" -j "$(nproc)" >&2
work=$(mktemp -d)
# the targets run side by side (one process each), each for RUNS executions from seed 1
targets="fuzz_corner_subpix fuzz_pnp_weighted"
for t in $targets; do
  mkdir -p "$work/$t"
  ( cd "$work/$t" && ASAN_OPTIONS=detect_leaks=1 "$BUILD/$t" -runs="$RUNS" -max_len=2048 -timeout=120 -seed=1 \
      -print_final_stats=1 2> "$work/$t.log"; echo $? > "$work/$t.rc" ) &
done
wait
status=0
for t in $targets; do
  if [ "$(cat "$work/$t.rc")" != 0 ]; then
    tail -n 40 "$work/$t.log"; echo "fuzz: $t found a problem (input in $work/$t)"; status=1
  else
    echo "fuzz: $t $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t.log" | grep -o '[0-9]*$') executions, no finding"
  fi
done
exit $status
