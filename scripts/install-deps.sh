#!/usr/bin/env bash
# Installs every Debian 12 package toonc needs to build, test and render.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  glslang-dev glslang-tools          # in-process compiler; the CLI only for the bench comparison
  spirv-tools                        # validator + optimizer (libs, headers and CLIs)
  libspirv-cross-c-shared-dev spirv-cross   # reflection libs; the CLI only for the bench comparison
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-tools   # Vulkan loader + lavapipe (CPU device)
  libvulkan-volk-dev                 # volk: the render path opens libvulkan.so.1 at run time
  libpng-dev
  python3-jsonschema                 # tests: bundled presets against the published schema
  libassimp-dev libstb-dev           # model files (render --model, smooth-normals) and their textures
  assimp-testmodels                  # tests: real models nobody here wrote (duck, Suzanne, glTF boxes)
)
# --sanitizers: also what the sanitizer and fuzzing builds need (scripts/test-sanitizers.sh,
# scripts/fuzz.sh): clang 14, its runtimes (libclang_rt.fuzzer, .asan, .ubsan) and
# llvm-symbolizer. Not part of the Quick start's install.
if [ "${1:-}" = "--sanitizers" ]; then
  packages+=(clang-14 libclang-rt-14-dev llvm-14)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
