#!/usr/bin/env bash
# Quick start, part 1: install, build, and run the main job: every bundled preset compiled to
# Godot 4, GLSL and HLSL, validated, and written to out/<preset name>/.
set -euo pipefail
cd "$(dirname "$0")/.."
TOONC_BUILD_TARGETS=toonc bash scripts/build.sh   # the compiler only, not the test suite
presets=()
for p in style_presets/*.json; do
  case "$p" in *.schema.json) ;; *) presets+=("$p") ;; esac
done
"${TOONC_BUILD_DIR:-build}/toonc" build "${presets[@]}" -o out "$@"
