#!/usr/bin/env bash
# Builds the library, CLI and tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (the `asan` preset, build-asan/) and runs the whole test suite under them,
# except the soak and tests labelled `slow` (see the asan test preset). Any sanitizer
# report fails its test.
#   scripts/sanitize.sh [extra ctest arguments]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"

cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"

# halt on the first report, with a stack; leaks fail the test too
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --preset asan -j "$jobs" "$@"
