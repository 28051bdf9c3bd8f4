#!/usr/bin/env bash
# Writes what a refactoring must not change into OUT_DIR, for one ompl-semantic binary: `check` (text and
# --json) of every shipped scene, `query --json` of every shipped experiment, and the path files of `plan`
# with GTO and GO (seed 1) on every action of every shipped campaign. Compare two binaries with
#   bash scripts/behaviour_snapshot.sh OLD_BIN /tmp/old && bash scripts/behaviour_snapshot.sh NEW_BIN /tmp/new
#   diff -r /tmp/old /tmp/new
# FILTER (a grep -E pattern over the file names) restricts it; PLAN=0 skips the plans; TIME is plan's limit (s).
# Timings are removed from the text and JSON before they are written (lines or keys naming a time).
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="$(realpath "$1")"
OUT="$(realpath -m "$2")"
FILTER="${FILTER:-.}"
TIME="${TIME:-10}"
mkdir -p "$OUT"/check "$OUT"/query "$OUT"/plan
cd "$ROOT"

# Drops what depends on the clock: JSON keys and text lines that carry a time.
scrub() { grep -Ev '"[^"]*(time|seconds|elapsed|_ms|_s)"[[:space:]]*:|[0-9.]+ (ms|s)\b|time' || true; }

for scene in $(find scenes -name '*.yaml' | sort | grep -E "$FILTER"); do
    name="$(echo "$scene" | tr '/' '_')"
    "$BIN" check "$scene" 2>&1 | scrub >"$OUT/check/$name.txt"; echo "exit ${PIPESTATUS[0]}" >>"$OUT/check/$name.txt"
    "$BIN" check "$scene" --json 2>&1 | scrub >"$OUT/check/$name.json"
done

for exp in $(find config -name '*.yaml' | sort | grep -E "$FILTER"); do
    name="$(echo "$exp" | tr '/' '_')"
    "$BIN" query "$exp" --json 2>&1 | scrub >"$OUT/query/$name.json"; echo "exit ${PIPESTATUS[0]}" >>"$OUT/query/$name.json"
done

[ "${PLAN:-1}" = 0 ] && exit 0
for exp in $(find config -name '*.yaml' ! -name '*_plan.yaml' | sort | grep -E "$FILTER"); do
    name="$(echo "$exp" | tr '/' '_')"
    actions=$(python3 -c "import yaml,sys; print(len(yaml.safe_load(open(sys.argv[1]))['actions']))" "$exp")
    for ((a = 1; a <= actions; a++)); do
        for strategy in GTO GO; do
            dir="$OUT/plan/$name/$a"
            "$BIN" plan "$exp" --action "$a" --strategy "$strategy" --seed 1 --time "$TIME" --out "$dir" >/dev/null 2>&1
            echo "$strategy exit $?" >>"$OUT/plan/$name.status"
        done
    done
done
