#!/usr/bin/env bash
# The sanitizer CI job: the whole test suite built with AddressSanitizer + UndefinedBehavior-
# Sanitizer (clang 14, cmake/sanitizers.cmake), plus the libFuzzer targets' smoke runs (a few
# seconds each, CTest label `fuzz`), in build-asan/ (override with TOONC_SANITIZE_BUILD_DIR).
# .ci/run calls it after the normal suite; extra arguments go to ctest (e.g. -R PresetReader).
# TOONC_SANITIZE_SUBSET=ci skips the tests that drive outside programs rather than toonc's code
# (the Godot engine in Chromium): see docs/fuzzing.md for why and for the measured times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --sanitizers
build_dir="${TOONC_SANITIZE_BUILD_DIR:-build-asan}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DTOONC_FUZZ=ON -DTOONC_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)"
# The Godot harness the suite's tests/godot use: the normal build's copy when there is one.
if [ -d build/godot-check ]; then export TOONC_GODOT_CHECK_DIR="$PWD/build/godot-check"
else TOONC_BUILD_DIR="$build_dir" bash scripts/install-godot-check.sh; fi
TOONC_BUILD_DIR="$build_dir" bash scripts/install-sarif-schema.sh  # tests/cli/sarif_schema_test.py's schema
source scripts/sanitizer-env.sh
exclude=()
if [ "${TOONC_SANITIZE_SUBSET:-}" = ci ]; then exclude=(-E 'Godot|godot'); fi
cd "$build_dir"
start=$(date +%s)
ctest --output-on-failure -j"$(nproc)" "${exclude[@]}" "$@"
echo "test-sanitizers: suite passed in $(( $(date +%s) - start )) s"
