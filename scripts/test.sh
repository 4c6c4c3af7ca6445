#!/usr/bin/env bash
# Sets up (Debian packages), builds everything and runs every test:
#   1. the release build's suite (unit, end-to-end, viewer under Xvfb, reliability,
#      and the browser build against it: scripts/build-web.sh first),
#   2. the same suite under AddressSanitizer + UndefinedBehaviorSanitizer,
#   3. a bounded libFuzzer run over the scene loader,
#   4. the soak tests (10 simulated minutes of selfCollision and sphere).
# Set CLOTHSIM_QUICK=1 to run only step 1.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"
"$root/scripts/install-deps.sh" all

start=$SECONDS
scripts/build-web.sh
echo "browser build: $((SECONDS - start)) s"

start=$SECONDS
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
(cd build && ctest -j "$jobs" --output-on-failure -LE soak)
echo "release suite: $((SECONDS - start)) s"
[ "${CLOTHSIM_QUICK:-0}" = 1 ] && exit 0

start=$SECONDS
scripts/sanitize.sh --output-on-failure
echo "sanitizer suite: $((SECONDS - start)) s"

start=$SECONDS
scripts/fuzz.sh 60
echo "fuzzing: $((SECONDS - start)) s"

start=$SECONDS
(cd build && ctest -j "$jobs" --output-on-failure -L soak)
echo "soak: $((SECONDS - start)) s"
