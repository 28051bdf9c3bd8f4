#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run): the normal build and every test with CTest; then the same
# suite in a build with ASan and UBSan (scripts/sanitize.sh); then each libFuzzer target for a bounded
# time (scripts/fuzz.sh, FUZZ_SECONDS per target). See docs/hardening.md. Prints the time of each phase.
#   HARDENING=0   the normal suite only        SANITIZE=0 / FUZZ=0   skip one of the two later phases
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

phases=()
phase_start=0
begin() { phase_start=$(date +%s); echo "=== test.sh: $1" >&2; }
end() { phases+=("$(printf '%-28s %5d s' "$1" $(($(date +%s) - phase_start)))"); }
report() {
    echo "=== test.sh: time per phase"
    printf '  %s\n' "${phases[@]}"
}
trap report EXIT

begin "normal build"
# Line tables only (-g1), not full debug information: a third less compile time for the same code (-O2) and
# still file:line in a backtrace. BUILD_TYPE_FLAGS= (empty) keeps CMake's -O2 -g.
BUILD_TYPE_FLAGS="${BUILD_TYPE_FLAGS--O2 -g1 -DNDEBUG}" source "$ROOT/scripts/setup.sh"
end "normal build"

begin "normal tests"
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${JOBS:-2}" --timeout 900)
end "normal tests"

if [ "${HARDENING:-1}" != 0 ] && [ "${SANITIZE:-1}" != 0 ]; then
    begin "ASan/UBSan build and tests"
    bash "$ROOT/scripts/sanitize.sh"
    end "ASan/UBSan build and tests"
fi

if [ "${HARDENING:-1}" != 0 ] && [ "${FUZZ:-1}" != 0 ]; then
    begin "fuzz build and runs"
    # The sanitizer build has the fuzz targets already (scripts/sanitize.sh); without it, fuzz.sh builds its own.
    # A fixed seed (FUZZ_SEED, default 1): CI mutates the same way on every run, so that a change is not
    # refused for a bug that chance found elsewhere; random runs are for scripts/fuzz.sh (docs/hardening.md).
    export FUZZ_ARGS="-seed=${FUZZ_SEED:-1} ${FUZZ_ARGS:-}"
    if [ "${SANITIZE:-1}" != 0 ] && [ -x "$ROOT/build-asan/bin/fuzz_rules" ]; then
        FUZZ_BUILD_DIR="$ROOT/build-asan" FUZZ_BUILD=0 FUZZ_SECONDS="${FUZZ_SECONDS:-45}" bash "$ROOT/scripts/fuzz.sh"
    else
        FUZZ_SECONDS="${FUZZ_SECONDS:-45}" bash "$ROOT/scripts/fuzz.sh"
    fi
    end "fuzz build and runs"
fi
