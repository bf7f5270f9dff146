#!/usr/bin/env bash
# Installs what Skyscape needs on Debian 12 (or Ubuntu): compilers, libraries, test tools,
# Dear ImGui's sources (Debian's source package of the same version as libimgui-dev) and
# the npm packages locked in package-lock.json. Safe to run again: it skips what is there.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
deps="$root/build/deps"
mkdir -p "$deps"

# What is needed, as "probe|Debian package": a probe is a command (cmd:NAME), a pkg-config
# module (pc:NAME) or a file (file:PATH). Only what a probe misses is installed, so emsdk, a
# browser of your own (CHROMIUM=...) or locally built libraries are used as they are.
needs=(
  "cmd:cmake|cmake" "cmd:c++|g++" "cmd:make|make" "cmd:pkg-config|pkg-config"
  "cmd:em++|emscripten" "pc:glfw3|libglfw3-dev" "pc:epoxy|libepoxy-dev" "pc:libpng|libpng-dev"
  "pc:openal|libopenal-dev"
  "file:/usr/include/glm/glm.hpp|libglm-dev" "file:/usr/include/stb/stb_image_write.h|libstb-dev"
  "file:/usr/src/googletest/CMakeLists.txt|googletest" "file:/usr/include/gtest/gtest.h|libgtest-dev"
  "cmd:Xvfb|xvfb" "cmd:node|nodejs" "cmd:npm|npm"
)
# A browser for the page tests: the one named by CHROMIUM, or any Chromium or Chrome on PATH.
if [ -z "${CHROMIUM:-}" ] && ! command -v chromium >/dev/null && ! command -v chromium-browser >/dev/null \
   && ! command -v google-chrome >/dev/null; then
  needs+=("cmd:chromium|chromium")
fi
# Dear ImGui's sources are fetched for the installed libimgui-dev version (below).
[ -n "${SKYSCAPE_IMGUI_DIR:-}" ] || needs+=("dpkg:libimgui-dev|libimgui-dev")

have() {
  local probe=$1
  case "$probe" in
    cmd:*) command -v "${probe#cmd:}" >/dev/null 2>&1 ;;
    pc:*) pkg-config --exists "${probe#pc:}" 2>/dev/null ;;
    file:*) [ -e "${probe#file:}" ] ;;
    dpkg:*) dpkg-query -W -f='${Status}' "${probe#dpkg:}" 2>/dev/null | grep -q 'install ok installed' ;;
  esac
}

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

missing=()
for need in "${needs[@]}"; do
  have "${need%%|*}" || missing+=("${need##*|}")
done
if [ ${#missing[@]} -gt 0 ]; then
  if ! command -v apt-get >/dev/null; then
    # Another system: say what seems missing and go on; CMake names what is really absent.
    echo "install-deps: no apt-get here; if the build fails, install the equivalents of: ${missing[*]}" >&2
    missing=()
  fi
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Dear ImGui: its core .cpp files are not in libimgui-dev, so fetch Debian's source package of
# the installed version. A private deb-src list is derived from the machine's own apt sources.
imgui_dir="$deps/imgui"
if [ -z "${SKYSCAPE_IMGUI_DIR:-}" ] && [ ! -f "$imgui_dir/imgui.cpp" ]; then
  if ! command -v apt-get >/dev/null; then
    echo "install-deps: set SKYSCAPE_IMGUI_DIR to a Dear ImGui source tree (imgui.cpp, backends/)" >&2
    exit 1
  fi
  echo "install-deps: fetching Dear ImGui sources (Debian source package)"
  apt_dir="$deps/apt"
  rm -rf "$apt_dir"; mkdir -p "$apt_dir/sources.list.d" "$apt_dir/lists/partial" "$deps/imgui-src"
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && sed 's/^Types:.*/Types: deb-src/' "$f" >"$apt_dir/sources.list.d/$(basename "$f")"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && sed -n 's/^deb \(.*\)/deb-src \1/p' "$f" >>"$apt_dir/sources.list.d/derived.list"
  done
  apt_opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
            -o "Dir::State::Lists=$apt_dir/lists" -o "APT::Sandbox::User=root")
  "${sudo_cmd[@]}" apt-get "${apt_opts[@]}" update -q
  version=$(dpkg-query -W -f='${source:Version}' libimgui-dev)
  (cd "$deps/imgui-src" && "${sudo_cmd[@]}" apt-get "${apt_opts[@]}" source --download-only "imgui=$version")
  tarball=$(ls "$deps"/imgui-src/imgui_*.orig.tar.* | head -n 1)
  rm -rf "$imgui_dir"; mkdir -p "$imgui_dir"
  tar -xf "$tarball" -C "$imgui_dir" --strip-components=1
  [ -f "$imgui_dir/imgui.cpp" ] || { echo "install-deps: ImGui sources not found in $tarball" >&2; exit 1; }
fi

# Node 18 or newer (Debian 12's nodejs is 18) runs the tests, the server and the benchmark.
node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$node_major" -lt 18 ]; then
  echo "install-deps: Node.js $(node --version 2>/dev/null || echo '(none)') is too old; Skyscape needs Node 18 or newer" >&2
  exit 1
fi

# npm packages from the lockfile (playwright-core drives the system Chromium, no browser is
# downloaded; serve-static and finalhandler serve the page). Installed again whenever the
# lockfile differs from the one they were installed from.
stamp="$root/node_modules/.skyscape-installed-lock.json"
if ! cmp -s "$root/package-lock.json" "$stamp"; then
  echo "install-deps: npm ci"
  (cd "$root" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
  cp "$root/package-lock.json" "$stamp"
fi
