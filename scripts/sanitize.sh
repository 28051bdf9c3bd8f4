#!/usr/bin/env bash
# The whole test suite in a build with AddressSanitizer and UndefinedBehaviorSanitizer (docs/hardening.md):
# configures and builds SAN_BUILD_DIR (default build-asan) with OMPL_SEMANTIC_SANITIZE=ON, then runs every
# test with CTest. A sanitizer report fails its test (UBSan does not recover); the runtime options and the
# suppressions (test/sanitizers/, third-party libraries only) come from the build's sanitizer_env.sh.
# The Google Benchmark executables are not built here; every unit test is.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export BUILD_DIR="${SAN_BUILD_DIR:-$ROOT/build-asan}"
# One instrumented build serves both the sanitizer suite and the fuzz targets (scripts/fuzz.sh with
# FUZZ_BUILD_DIR=build-asan FUZZ_BUILD=0): clang with ASan, UBSan and libFuzzer's coverage
# (OMPL_SEMANTIC_FUZZ=ON); -O1 with line tables only, which compiles in about half the time of -O2 -g and
# still gives symbolized reports. SAN_COMPILER=gcc builds with GCC and OMPL_SEMANTIC_SANITIZE instead.
if [ "${SAN_COMPILER:-clang}" = clang ] && command -v clang++-14 >/dev/null 2>&1; then
    SAN_FLAGS="-DCMAKE_CXX_COMPILER=clang++-14 -DOMPL_SEMANTIC_FUZZ=ON"
else
    SAN_FLAGS="-DOMPL_SEMANTIC_SANITIZE=ON"
fi
export CMAKE_ARGS="$SAN_FLAGS -DOMPL_SEMANTIC_BUILD_BENCHMARKS=OFF ${SAN_CMAKE_ARGS:-}"
# A build type of its own, so that only these flags apply (CMake reads CXXFLAGS at the first configure).
export BUILD_TYPE=Sanitize
export CXXFLAGS="${SAN_CXXFLAGS:--O1 -gline-tables-only -DNDEBUG}"
start=$(date +%s)
source "$ROOT/scripts/setup.sh"
built=$(date +%s)
source "$BUILD_DIR/sanitizer_env.sh"
cd "$BUILD_DIR"
rc=0
# The install test (a consumer project built against the installed package) checks packaging, which the
# normal suite has checked already; under the sanitizers it would only compile a second project.
ctest --output-on-failure -j "${JOBS:-2}" --timeout 900 ${SAN_CTEST_ARGS:--LE install} || rc=$?
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
exit "$rc"
