#!/usr/bin/env bash
# A soak of one campaign process (issue 25): RUNS short GTO runs of the sorter's cuboid insertion, with the process's
# resident memory, open file descriptors and finished runs sampled every 2 s into OUT/rss.txt
# (unix time, runs finished, VmRSS in kB, open fds). Prints the memory after 100 runs and after the last one.
#   bash scripts/soak.sh [RUNS (default 2000)] [OUT (default soak_out)]    BIN=path/to/ompl-semantic
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUNS="${1:-2000}"
OUT="$(realpath -m "${2:-soak_out}")"
BIN="${BIN:-$ROOT/build/bin/ompl-semantic}"
rm -rf "$OUT"
mkdir -p "$OUT"
cat >"$OUT/soak.yaml" <<YAML
scene: $ROOT/scenes/shape_sorter/scene.yaml
actions:
  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}
campaign:
  runs: $RUNS
  time: 1
  seed: 1
  planners:
    - {strategy: GTO}
YAML
"$BIN" bench "$OUT/soak.yaml" --out "$OUT/campaign" --quiet >"$OUT/bench.log" 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
    runs=$( (find "$OUT/campaign/runs" -name '*.json' 2>/dev/null || true) | wc -l)
    rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    fds=$( (ls "/proc/$pid/fd" 2>/dev/null || true) | wc -l)
    if [ -n "$rss" ]; then echo "$(date +%s) $runs $rss $fds" >>"$OUT/rss.txt"; fi
    sleep 2
done
wait "$pid"
awk -v n="$RUNS" '$2 >= 100 && !a {print "soak: after " $2 " runs " $3 " kB, " $4 " fds"; a = 1}
                  $2 < n {last = $0} END {split(last, f, " "); print "soak: after " f[2] " runs " f[3] " kB, " f[4] " fds"}' "$OUT/rss.txt"
