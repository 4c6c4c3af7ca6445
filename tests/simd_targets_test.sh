#!/usr/bin/env bash
# The default binary on other processors and under every SIMD target: a few
# frames of scene/selfCollision.json (forces, self-collision, sphere, Provot),
# with each solver (verlet, xpbd)
#   - natively under each target this machine supports (CLOTHSIM_SIMD=...),
#   - under qemu-x86_64 -cpu Haswell-v4 (must choose avx2) and -cpu Nehalem
#     (must choose sse4), when qemu-x86_64 is installed (skipped otherwise),
# each giving the native run's state hash and byte-identical OBJ frames; and
# an unknown or unsupported CLOTHSIM_SIMD is an error naming it (exit 2).
# Usage: simd_targets_test.sh BUILD_DIR
set -euo pipefail
build="$1"
bin="$build/clothsim"
scene="$build/scene/selfCollision.json"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# run NAME [LAUNCHER...]: 4 frames with $solver into $work/NAME/
run() {
  local name="$1"; shift
  "$@" "$bin" --headless -f "$scene" --solver "$solver" --frames 4 --threads 1 --export-obj "$work/$name" \
    --summary "$work/$name.json" > /dev/null 2> "$work/$name.err" || fail "$name: $(cat "$work/$name.err")"
}
field() { sed -n "s/^  \"$2\": \"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" "$work/$1.json"; }
same_as_native() {
  [ "$(field "$1" state_hash)" = "$(field native state_hash)" ] ||
    fail "$1: state hash $(field "$1" state_hash), native $(field native state_hash)"
  diff -r -q "$work/native" "$work/$1" > /dev/null || fail "$1: OBJ frames differ from the native run's"
}

case "$(uname -m)" in
  x86_64) all=(avx512 avx2 sse4 sse2) ;;
  aarch64) all=(neon) ;;
  *) all=(scalar) ;;
esac

# every target this machine supports against the default's run, with $solver
native_targets() {
  rm -rf "$work"/*
  run native env
  best="$(field native simd)"
  echo "$solver, native: simd $best, state hash $(field native state_hash)"
  local supported=0
  for t in "${all[@]}"; do
    if CLOTHSIM_SIMD=$t "$bin" --headless -f "$scene" --frames 0 > /dev/null 2> "$work/err"; then
      run "$t" env CLOTHSIM_SIMD="$t"
      [ "$(field "$t" simd)" = "$t" ] || fail "CLOTHSIM_SIMD=$t ran $(field "$t" simd)"
      same_as_native "$t"
      echo "$solver, CLOTHSIM_SIMD=$t: same bits"
      supported=$((supported + 1))
    else
      grep -q "CLOTHSIM_SIMD: SIMD target '$t' is not supported by this machine" "$work/err" ||
        fail "CLOTHSIM_SIMD=$t: $(cat "$work/err")"
      echo "CLOTHSIM_SIMD=$t: not supported here ($(cat "$work/err"))"
    fi
  done
  [ "$supported" -ge 1 ] || fail "no target ran"
  [ "$best" = "$(for t in "${all[@]}"; do [ -d "$work/$t" ] && echo "$t" && break; done)" ] ||
    fail "the default chose $best, not the best supported target"
}

set +e
CLOTHSIM_SIMD=avx3 "$bin" --headless -f "$scene" --frames 0 > /dev/null 2> "$work/err"
code=$?
set -e
[ "$code" = 2 ] || fail "CLOTHSIM_SIMD=avx3 exited $code, not 2"
names="${all[*]}"
grep -q "clothsim: CLOTHSIM_SIMD: unknown SIMD target 'avx3' (this build has: ${names// /, })" "$work/err" ||
  fail "CLOTHSIM_SIMD=avx3: $(cat "$work/err")"

# the emulated processors against the default's run, with $solver
emulated() {
  for cpu in Haswell-v4:avx2 Nehalem:sse4; do
    model="${cpu%%:*}" want="${cpu##*:}"
    run "$model" qemu-x86_64 -cpu "$model"
    [ "$(field "$model" simd)" = "$want" ] || fail "qemu -cpu $model chose $(field "$model" simd), not $want"
    same_as_native "$model"
    echo "$solver, qemu-x86_64 -cpu $model: simd $want, same bits"
  done
}

emulate=0
if [ "$(uname -m)" = x86_64 ]; then
  if command -v qemu-x86_64 > /dev/null; then
    emulate=1
  else
    echo "qemu-x86_64 not installed (Debian: qemu-user): the emulated processors are skipped"
  fi
fi
for solver in verlet xpbd; do
  native_targets
  [ "$emulate" = 1 ] && emulated
done
[ "$(uname -m)" != x86_64 ] || [ "$emulate" = 1 ] || exit 77
