#!/usr/bin/env bash
# Quick start, part 2: install, build, and run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd "${TOONC_BUILD_DIR:-build}"
ctest --output-on-failure -j"$(nproc)" "$@"
