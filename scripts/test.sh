#!/usr/bin/env bash
# Quick start, part 2: install, build, install the Godot check, and run the whole test suite
# with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
bash scripts/install-godot-check.sh   # the real Godot 4.6 check the test suite runs (tests/godot)
bash scripts/install-sarif-schema.sh  # the SARIF 2.1.0 schema tests/cli/sarif_schema_test.py checks against
cd "${TOONC_BUILD_DIR:-build}"
ctest --output-on-failure -j"$(nproc)" "$@"
