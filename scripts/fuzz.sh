#!/usr/bin/env bash
# Runs the libFuzzer targets for a long time (docs/fuzzing.md):
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default 3600 s, every target)
# Targets: preset_reader scene_reader png_reader compile. Builds build-fuzz/ (clang 14, ASan,
# UBSan, libFuzzer); each target's growing corpus stays in build-fuzz/fuzz/corpus-<target>/ (the
# seeds in fuzz/corpus/ are read, never written); a crash, leak, timeout (> 1 s for one input)
# or an allocation above 200 MB is written to build-fuzz/fuzz/findings-<target>/ and stops it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-3600}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(preset_reader scene_reader png_reader compile); fi
bash scripts/install-deps.sh --sanitizers
build_dir="${TOONC_FUZZ_BUILD_DIR:-build-fuzz}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DTOONC_FUZZ=ON -DTOONC_BUILD_TESTS=OFF -DTOONC_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)" --target toonc_fuzz_dict $(printf '%s_fuzz ' "${targets[@]}")
source scripts/sanitizer-env.sh
seeds() {
  case "$1" in
    preset_reader|compile) echo fuzz/corpus/preset style_presets tests/golden/inputs examples/hatching ;;
    scene_reader) echo fuzz/corpus/scene examples/scenes ;;
    png_reader) echo fuzz/corpus/png ;;
  esac
}
for t in "${targets[@]}"; do
  corpus="$build_dir/fuzz/corpus-$t" findings="$build_dir/fuzz/findings-$t"
  mkdir -p "$corpus" "$findings"
  dict=(-dict="$build_dir/fuzz/json.dict")
  timeout=1
  if [ "$t" = compile ]; then timeout=60; fi   # a valid preset may draw a 1024 px hatch texture
  if [ "$t" = png_reader ]; then dict=(); fi
  echo "fuzz: $t for $seconds s"
  # shellcheck disable=SC2046
  "$build_dir/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout="$timeout" -malloc_limit_mb=200 -rss_limit_mb=2048 \
    "${dict[@]}" -print_final_stats=1 -artifact_prefix="$findings/" \
    "$corpus" $(seeds "$t")
done
