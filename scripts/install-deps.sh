#!/usr/bin/env bash
# Installs every Debian package the build, the tests, the benchmarks and the viewer need.
# Idempotent: packages already present are left alone. Run as root (or through sudo).
#   --no-slides  leaves out pandoc and Chromium (about 600 MB), which only the slide decks and
#                their test need: the autograder's image (grading/gradescope/setup.sh) has no use
#                for them.
set -euo pipefail
with_slides=1
if [ "${1:-}" = "--no-slides" ]; then
  with_slides=0
elif [ $# -gt 0 ]; then
  echo "install-deps: unknown option '$1' (the only one is --no-slides)" >&2
  exit 2
fi

packages=(
  build-essential cmake ninja-build pkg-config git
  ccache  # the compiler cache (cmake/compiler_cache.cmake)
  libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libstb-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev
  libimgui-dev libglfw3-dev libgl-dev libegl-dev libgl1-mesa-dri libegl1-mesa-dev
  xvfb xauth
  # the fuzz preset and scripts/fuzz.sh: clang with libFuzzer and the sanitizer runtimes;
  # llvm for llvm-symbolizer (file:line in sanitizer reports)
  clang libclang-rt-14-dev llvm libomp-dev
  bubblewrap libssl-dev
)
if [ "$with_slides" -eq 1 ]; then
  # the slide decks (slides/CMakeLists.txt): pandoc writes each deck as one HTML file;
  # tests/slides opens one in headless Chromium
  packages+=(pandoc chromium)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "install-deps: these packages are missing and I am not root (and there is no sudo):" >&2
    echo "  ${missing[*]}" >&2
    echo "install-deps: run  apt-get install -y ${missing[*]}  as root, then try again" >&2
    exit 1
  fi
else
  SUDO=
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y --no-install-recommends "${missing[@]}"; then
  echo "install-deps: apt-get install failed; refreshing the package lists and trying once more" >&2
  $SUDO apt-get update
  if ! $SUDO apt-get install -y --no-install-recommends "${missing[@]}"; then
    echo "install-deps: could not install: ${missing[*]}" >&2
    echo "install-deps: check the network and the apt sources, then run this script again" >&2
    exit 1
  fi
fi
echo "install-deps: done"
