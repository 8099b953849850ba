#!/usr/bin/env bash
# The compiler the sanitizer and fuzzing builds use: Debian 12's clang 14 and its runtime
# libraries (libclang-rt-14-dev holds libclang_rt.fuzzer, .asan and .ubsan). Kept out of
# scripts/install-deps.sh, which the Quick start runs: only these builds need them.
set -euo pipefail
packages=(clang-14 libclang-rt-14-dev llvm-14)   # llvm-14: llvm-symbolizer for readable reports
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-fuzz-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-fuzz-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
