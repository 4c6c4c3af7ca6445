#!/usr/bin/env bash
# Builds the `fuzz` preset (clang, libFuzzer, ASan + UBSan) and fuzzes the scene
# loader for a bounded time. Fails on any crash, leak, timeout, out-of-memory or
# sanitizer report; the input that caused it is left in build-fuzz/artifacts/.
#   scripts/fuzz.sh [SECONDS]    (default 60)
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"

build="$root/build-fuzz"
corpus="$build/fuzz/corpus"           # seeded from scene/ and fuzz/corpus/ by the build
artifacts="$build/artifacts"
rm -rf "$artifacts"
mkdir -p "$artifacts"

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
echo "fuzz.sh: fuzzing the scene loader for ${seconds} s ($(ls "$corpus" | wc -l) seed inputs)"
status=0
"$build/fuzz/scene_fuzzer" "$corpus" \
  -dict="$root/fuzz/scene.dict" \
  -max_total_time="$seconds" \
  -max_len=8192 \
  -timeout=10 \
  -rss_limit_mb=2560 \
  -artifact_prefix="$artifacts/" \
  -print_final_stats=1 || status=$?

if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts")" ]; then
  echo "fuzz.sh: FAILED (exit $status); reproduce with: $build/fuzz/scene_fuzzer $artifacts/<file>" >&2
  ls -l "$artifacts" >&2
  exit 1
fi
echo "fuzz.sh: no crash, leak or sanitizer report in ${seconds} s"
