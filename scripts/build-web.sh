#!/usr/bin/env bash
# Builds the browser page into build-web/ (docs/web.md): installs Debian's
# emscripten and the header packages, unpacks Debian's ImGui sources into
# build-web/cmake/, then emcmake + cmake. Serve it with
#   python3 -m http.server -d build-web
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"
"$root/scripts/install-deps.sh" web

out="$root/build-web"
work="$out/cmake"
mkdir -p "$work"

# Dear ImGui's own sources (libimgui-dev ships only headers and a static
# library): Debian's source package, through a private apt source list so the
# system's apt configuration stays as it is.
imgui_version="$(dpkg-query -W -f='${source:Version}' libimgui-dev)"
imgui_upstream="${imgui_version%%+*}"
imgui_dir="$work/imgui-$imgui_upstream"
if [ ! -f "$imgui_dir/imgui.cpp" ]; then
  apt_dir="$work/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$work/imgui-src"
  cat >"$apt_dir/sources.list" <<SOURCES
deb-src http://deb.debian.org/debian bookworm main
SOURCES
  apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o "Dir::Etc::SourceParts=$apt_dir/none"
    -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache" -o "APT::Sandbox::User=root")
  apt-get "${apt_opts[@]}" update -qq
  (cd "$work/imgui-src" && apt-get "${apt_opts[@]}" source --download-only -qq "imgui=$imgui_version")
  tar -xf "$work"/imgui-src/imgui_"${imgui_version%%-*}".orig.tar.* -C "$work"
  [ -f "$imgui_dir/imgui.cpp" ] || { echo "build-web: no imgui.cpp in $imgui_dir" >&2; exit 1; }
fi

# emcc runs its JavaScript tools on node; Debian's acorn lives in /usr/share/nodejs
export NODE_PATH=/usr/share/nodejs
# (emcmake would run the build-time tools with a flag node 20 refuses)
emcmake cmake -S . -B "$work" -DCLOTHSIM_WEB=ON -DCLOTHSIM_NATIVE=OFF -DCMAKE_BUILD_TYPE=Release \
  -DIMGUI_SOURCE_DIR="$imgui_dir" -DCLOTHSIM_WEB_SITE_DIR="$out" \
  -DCMAKE_CROSSCOMPILING_EMULATOR="$(command -v node)" >/dev/null
cmake --build "$work" -j "$jobs" --target clothsim_web clothsim_position_dump
echo "build-web: the page is $out/index.html; serve it with: python3 -m http.server -d build-web"
