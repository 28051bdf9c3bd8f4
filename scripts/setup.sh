#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), then configures and builds ompl_semantic.
# Sourced by scripts/main.sh and scripts/test.sh; BUILD_DIR (default build) and BUILD_TYPE may be set, and
# BUILD_TYPE_FLAGS, the compiler flags of that build type (CMAKE_CXX_FLAGS_<TYPE>) in place of CMake's.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}"

PACKAGES=(build-essential cmake ninja-build pkg-config
          libompl-dev ompl-demos libfcl-dev libassimp-dev libyaml-cpp-dev libeigen3-dev
          libboost-dev libboost-graph-dev libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
          liboctomap-dev libcli11-dev nlohmann-json3-dev libfmt-dev
          libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib sqlite3
          clang-14 libclang-rt-14-dev llvm-14)  # clang, libFuzzer and llvm-symbolizer for scripts/fuzz.sh
missing=()
for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

JOBS="${JOBS:-$(nproc)}"
TYPE_FLAGS=()
if [ -n "${BUILD_TYPE_FLAGS:-}" ]; then
    TYPE_FLAGS=("-DCMAKE_CXX_FLAGS_${BUILD_TYPE^^}=$BUILD_TYPE_FLAGS")
fi
cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "${TYPE_FLAGS[@]}" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
