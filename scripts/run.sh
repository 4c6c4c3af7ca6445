#!/usr/bin/env bash
# Sets up (Debian packages), builds, and opens the viewer on the default scene.
# Extra arguments go to clothsim, e.g. scripts/run.sh -f scene/sphere.json
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh" build
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCLOTHSIM_BUILD_TESTS=OFF -DCLOTHSIM_BUILD_BENCH=OFF
cmake --build "$root/build" -j "$(nproc)" --target clothsim
exec "$root/build/clothsim" "$@"
