#!/usr/bin/env bash
# The main job: set up, build, and check both paper scenes (every layer of the environment model).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/setup.sh"
for scene in pen_penbox shape_sorter; do
    "$BUILD_DIR/bin/ompl-semantic" check "$ROOT/scenes/$scene/scene.yaml"
    echo
done
