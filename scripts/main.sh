#!/usr/bin/env bash
# The main job: set up, build, check both paper scenes, then run both paper campaigns with a few runs
# (about five minutes on 2 cores) and print their summary tables. FULL=1 runs the full campaigns
# (20 runs per planner, 60 s limit, every planner of the campaign files).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/setup.sh"
OUT="${OUT:-$ROOT/out}"
for scene in pen_penbox shape_sorter; do
    "$BUILD_DIR/bin/ompl-semantic" check "$ROOT/scenes/$scene/scene.yaml"
    echo
done
for campaign in pen_penbox shape_sorter; do
    if [ "${FULL:-0}" = 1 ]; then
        # The full campaign resumes where an interrupted one stopped.
        "$BUILD_DIR/bin/ompl-semantic" bench "$ROOT/config/$campaign.yaml" --out "$OUT/full/$campaign" --resume
    else
        rm -rf "$OUT/small/$campaign"
        "$BUILD_DIR/bin/ompl-semantic" bench "$ROOT/config/$campaign.yaml" --out "$OUT/small/$campaign" \
            --runs 2 --time 8 --only G,GO,GTO,RRTConnect,KPIECE1
    fi
    echo
done
echo "results (logs, results.db for Planner Arena, plots, trajectories) are in $OUT"
