#!/usr/bin/env bash
# Installs what is missing (scripts/install-deps.sh), then configures and builds toonc into
# build/ (override with TOONC_BUILD_DIR). Safe to run again: only what changed is rebuilt.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir="${TOONC_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${TOONC_BUILD_TYPE:-RelWithDebInfo}"
# TOONC_BUILD_TARGETS (e.g. "toonc") limits the build to those targets: the Quick start's first
# command builds the compiler only, not the test suite.
cmake --build "$build_dir" -j"$(nproc)" ${TOONC_BUILD_TARGETS:+--target $TOONC_BUILD_TARGETS}
