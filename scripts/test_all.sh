#!/usr/bin/env bash
# README command 2: set up, build both ways, run every test:
#   1. standalone GoogleTest suite (ctest)            4. in-tree perf sanity (opencv_perf_subpix)
#   2. installed package + consumer project           5. Python tests of the in-tree cv2
#   3. in-tree accuracy tests (opencv_test_subpix)    6. repo-level tests (samples on real photos, bench)
#   7. a smoke run of the libFuzzer targets (scripts/fuzz.sh 20000)
#   8. OpenCV 5.1.0 in-tree (from its PyPI sdist): opencv_test_subpix, perf sanity, the Python tests
#      and the main job (scripts/test_opencv_versions.sh 5.1.0; SUBPIX_CI_VERSIONS="" skips it,
#      SUBPIX_CI_VERSIONS="4.14.0 5.1.0" adds others)
#   9. the pip package (scripts/build_pip.sh, test/test_pip.sh): its wheel, installed in fresh venvs
#      beside opencv-python 4.x, opencv-contrib-python 5.x and opencv-python 4.6 from PyPI, their
#      tests and OpenCV's calibrate.py with the drop-in; bit-identical to the in-tree 5.1.0 cv2 of 8
#  10. Java: OpenCV 5.1.0 in-tree with its Java bindings, the module's Java tests (scripts/test_java.sh;
#      its static objects are those of 9's private OpenCV: mostly ccache hits after it)
# Ends with one line "N passed, N failed" counting the groups.
set -uo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
passed=0; failed=0; failures=()
step() {  # step NAME command...
  local name=$1; shift
  echo; echo "=== $name"
  local t0=$SECONDS
  if "$@"; then passed=$((passed + 1)); echo "=== $name: OK ($((SECONDS - t0)) s)"
  else failed=$((failed + 1)); failures+=("$name"); echo "=== $name: FAILED ($((SECONDS - t0)) s)"; fi
}
set -e
bash "$REPO/scripts/install_deps.sh"
BUILD=$(bash "$REPO/scripts/build_standalone.sh")
set +e
step "standalone tests" ctest --test-dir "$BUILD" --output-on-failure
consumer() {
  local prefix; prefix=$(mktemp -d)
  cmake --install "$BUILD" --prefix "$prefix" >/dev/null &&
  cmake -S "$REPO/test/consumer" -B "$prefix/consumer-build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null &&
  cmake --build "$prefix/consumer-build" >/dev/null && "$prefix/consumer-build/consumer"
}
step "installed package consumer" consumer
INTREE=$(bash "$REPO/scripts/build_intree.sh" | tail -n 1)
if [ -x "$INTREE/bin/opencv_test_subpix" ]; then
  step "in-tree opencv_test_subpix" "$INTREE/bin/opencv_test_subpix"
  step "in-tree opencv_perf_subpix sanity" "$INTREE/bin/opencv_perf_subpix" --perf_min_samples=1 --perf_force_samples=1
  step "python tests" bash "$REPO/test/run_python_tests.sh" "$INTREE"
else
  failed=$((failed + 3)); failures+=("in-tree build")
fi
step "repo-level tests" bash "$REPO/test/run_repo_tests.sh" "$BUILD"
step "fuzz smoke (20000 executions per target)" bash "$REPO/scripts/fuzz.sh" 20000
for v in ${SUBPIX_CI_VERSIONS-5.1.0}; do
  step "OpenCV $v in-tree: tests, perf sanity, Python tests, main job" bash "$REPO/scripts/test_opencv_versions.sh" "$v"
done
pip_package() {
  local wheel intree=""
  wheel=$(bash "$REPO/scripts/build_pip.sh" --no-sdist | tail -n 1) || return 1
  case " ${SUBPIX_CI_VERSIONS-5.1.0} " in
    *" 5.1.0 "*) intree=$(SUBPIX_PRINT_TREE=1 SUBPIX_OPENCV_VERSION=5.1.0 bash "$REPO/scripts/build_intree.sh" | tail -n 1) ;;
  esac
  bash "$REPO/test/test_pip.sh" "$wheel" $intree
}
step "pip package: wheel, fresh venvs beside PyPI's cv2, bit-identity with the in-tree 5.1.0 cv2" pip_package
step "Java: OpenCV 5.1.0 with Java bindings, the module's Java tests" bash "$REPO/scripts/test_java.sh"
echo
[ ${#failures[@]} -eq 0 ] || echo "failed: ${failures[*]}"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
