#!/usr/bin/env bash
# Installs the Debian 12 packages clothsim needs to build, test and run.
# Usage: scripts/install-deps.sh [build|test|web|all|aarch64]
#   (default: all; aarch64: all and the cross tools; web: the browser build alone)
set -euo pipefail
what="${1:-all}"

build_pkgs=(cmake g++ make pkg-config libeigen3-dev nlohmann-json3-dev libcli11-dev
  libstb-dev libomp-dev libglfw3-dev libimgui-dev libepoxy-dev libgl-dev
  python3-dev pybind11-dev python3-numpy)
# blender: the point cache test plays the caches in it (about 80 MB to fetch,
# three minutes to install); without it that one test is skipped
test_pkgs=(libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri
  libglx-mesa0 clang libclang-rt-14-dev python3-pytest blender qemu-user)

# scripts/check-aarch64.sh: the cross compiler and the emulator
aarch64_pkgs=(g++-aarch64-linux-gnu qemu-user)

# the browser page (scripts/build-web.sh) and its tests (tests/web): emscripten
# and node, the header-only libraries it compiles against, ImGui's version (its
# sources come from the source package), the headless browser
web_pkgs=(emscripten nodejs libeigen3-dev nlohmann-json3-dev libstb-dev libimgui-dev dpkg-dev xz-utils
  chromium-headless-shell python3)

case "$what" in
  build) pkgs=("${build_pkgs[@]}") ;;
  test) pkgs=("${build_pkgs[@]}" "${test_pkgs[@]}") ;;
  web) pkgs=("${web_pkgs[@]}") ;;
  all) pkgs=("${build_pkgs[@]}" "${test_pkgs[@]}" "${web_pkgs[@]}") ;;
  aarch64) pkgs=("${build_pkgs[@]}" "${test_pkgs[@]}" "${web_pkgs[@]}" "${aarch64_pkgs[@]}") ;;
  *) echo "install-deps.sh: unknown group '$what' (build, test, web, all or aarch64)" >&2; exit 2 ;;
esac

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
