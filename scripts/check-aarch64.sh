#!/usr/bin/env bash
# Cross-builds the core library and the headless front end for aarch64
# (Debian's g++-aarch64-linux-gnu), runs them under qemu-aarch64 and checks
# that a few frames of two seed scenes end in the x86-64 build's state hash.
# Needs build/clothsim (scripts/test.sh builds it). The GoogleTest suites are
# not cross-built: Debian 12 has no arm64 GoogleTest without a multiarch setup.
# Usage: scripts/check-aarch64.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
"$root/scripts/install-deps.sh" aarch64

cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DCMAKE_BUILD_TYPE=Release \
  -DCLOTHSIM_BUILD_VIEWER=OFF -DCLOTHSIM_BUILD_TESTS=OFF -DCLOTHSIM_BUILD_BENCH=OFF
cmake --build build-aarch64 -j "$(nproc 2>/dev/null || echo 2)" --target clothsim

hash_of() { sed -n 's/^  "state_hash": \([0-9]*\),\{0,1\}$/\1/p' "$1"; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for scene in pinned2 selfCollision; do
  args=(--headless -f "scene/$scene.json" --frames 4 --threads 1)
  build/clothsim "${args[@]}" --summary "$work/x86.json" > /dev/null 2>&1
  qemu-aarch64 -L /usr/aarch64-linux-gnu build-aarch64/clothsim "${args[@]}" --summary "$work/arm.json" > /dev/null 2>&1
  grep -q '"simd": "neon"' "$work/arm.json" || { echo "FAIL: $scene: the aarch64 build did not run neon"; exit 1; }
  [ "$(hash_of "$work/arm.json")" = "$(hash_of "$work/x86.json")" ] ||
    { echo "FAIL: $scene: aarch64 state hash $(hash_of "$work/arm.json"), x86-64 $(hash_of "$work/x86.json")"; exit 1; }
  echo "$scene: aarch64 (neon, qemu) gives the x86-64 bits"
done
