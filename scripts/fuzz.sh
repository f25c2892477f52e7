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
# each target runs on all cores: JOBS independent workers (seeds 1..JOBS, own corpora), each for
# RUNS/JOBS executions; the executions of a target are the sum over its workers
JOBS=${SUBPIX_FUZZ_JOBS:-$(nproc)}
per=$(( (RUNS + JOBS - 1) / JOBS ))
status=0
for t in fuzz_corner_subpix fuzz_corner_quad fuzz_pnp_weighted; do
  for k in $(seq 1 "$JOBS"); do
    mkdir -p "$work/$t.$k"
    ( cd "$work/$t.$k" && ASAN_OPTIONS=detect_leaks=1 "$BUILD/$t" -runs="$per" -max_len=2048 -timeout=120 -seed="$k" \
        -print_final_stats=1 2> "$work/$t.$k.log"; echo $? > "$work/$t.$k.rc" ) &
  done
  wait
  total=0; failed=0
  for k in $(seq 1 "$JOBS"); do
    if [ "$(cat "$work/$t.$k.rc")" != 0 ]; then
      tail -n 40 "$work/$t.$k.log"; echo "fuzz: $t worker $k found a problem (input in $work/$t.$k)"; failed=1
    fi
    n=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t.$k.log" | grep -o '[0-9]*$' || echo 0)
    total=$((total + n))
  done
  if [ "$failed" = 0 ]; then echo "fuzz: $t $total executions ($JOBS workers), no finding"; else status=1; fi
done
exit $status
