#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, OMPL_SEMANTIC_FUZZ=ON, in FUZZ_BUILD_DIR, default build-fuzz) and
# runs each for a bounded time (docs/hardening.md). Prints the executions of each target at the end; fails
# if a target crashed, leaked, timed out, ran out of memory or reported a sanitizer error, and says where
# the reproducer is.
#   FUZZ_SECONDS  seconds per target (default 60)       FUZZ_TARGETS  names to run (default all)
#   FUZZ_TIMEOUT  seconds per input (default 10)        FUZZ_RSS_MB   memory limit (default 2048)
#   FUZZ_MAX_LEN  bytes per input (default 8192)        FUZZ_ARGS     more libFuzzer flags (e.g. -jobs=2)
#   FUZZ_BUILD=0  do not (re)build
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$(realpath -m "${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}")"
SECONDS_PER_TARGET="${FUZZ_SECONDS:-60}"
JOBS="${JOBS:-$(nproc)}"
CXX_FUZZ="${FUZZ_CXX:-$(command -v clang++-14 || command -v clang++ || true)}"
if [ -z "$CXX_FUZZ" ]; then
    echo "fuzz: clang++ not found (bash scripts/setup.sh installs clang-14 and libclang-rt-14-dev)" >&2
    exit 2
fi

start=$(date +%s)
if [ "${FUZZ_BUILD:-1}" != 0 ]; then
    cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
        -DOMPL_SEMANTIC_FUZZ=ON -DOMPL_SEMANTIC_BUILD_BENCHMARKS=OFF ${FUZZ_CMAKE_ARGS:-} >/dev/null
    cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzz_targets
fi
built=$(date +%s)
source "$BUILD_DIR/sanitizer_env.sh"
# Symbolized stack traces in the reports.
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ]; then
    for s in llvm-symbolizer-14 llvm-symbolizer /usr/lib/llvm-14/bin/llvm-symbolizer; do
        if command -v "$s" >/dev/null 2>&1; then export ASAN_SYMBOLIZER_PATH="$(command -v "$s")"; break; fi
    done
fi

summary=()
failed=0
while IFS='|' read -r name bin dict regressions seeds; do
    [ -n "$name" ] || continue
    if [ -n "${FUZZ_TARGETS:-}" ] && [[ " ${FUZZ_TARGETS//,/ } " != *" $name "* ]]; then
        continue
    fi
    corpus="$BUILD_DIR/fuzz/corpus/$name"      # the corpus grows here (kept between local runs)
    artifacts="$BUILD_DIR/fuzz/artifacts/$name"  # crash-*, leak-*, timeout-*, oom-* reproducers
    log="$BUILD_DIR/fuzz/$name.log"
    mkdir -p "$corpus" "$artifacts"
    echo "fuzz: $name for ${SECONDS_PER_TARGET} s (log $log)" >&2
    rc=0
    # shellcheck disable=SC2086  # seeds is a list of directories
    (cd "$BUILD_DIR/fuzz" && "$bin" -max_total_time="$SECONDS_PER_TARGET" -timeout="${FUZZ_TIMEOUT:-10}" \
        -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -max_len="${FUZZ_MAX_LEN:-8192}" -dict="$dict" \
        -print_final_stats=1 -artifact_prefix="$artifacts/" ${FUZZ_ARGS:-} \
        "$corpus" "$regressions" $seeds) >"$log" 2>&1 || rc=$?
    execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)"
    if [ -z "$execs" ]; then
        execs="$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#' || true)"
    fi
    cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)"
    units="$(find "$corpus" -type f | wc -l)"
    if [ "$rc" -ne 0 ]; then
        failed=1
        echo "fuzz: $name FAILED (exit $rc); the reproducer is in $artifacts, the end of the log:" >&2
        tail -n 60 "$log" >&2
        summary+=("$(printf '%-10s %12s executions  coverage %6s  corpus %5s  FAILED (exit %s)' "$name" "${execs:-?}" "${cov:-?}" "$units" "$rc")")
    else
        summary+=("$(printf '%-10s %12s executions  coverage %6s  corpus %5s  ok' "$name" "${execs:-?}" "${cov:-?}" "$units")")
    fi
done <"$BUILD_DIR/fuzz_targets.txt"

echo "fuzz: build $((built - start)) s, runs $(($(date +%s) - built)) s; executions per target (${SECONDS_PER_TARGET} s each):"
printf '  %s\n' "${summary[@]}"
if [ "$failed" -ne 0 ]; then
    echo "fuzz: a target failed; save the reproducer under test/fuzz/regressions/<target>/ once it is fixed" >&2
    exit 1
fi
