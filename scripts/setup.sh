#!/usr/bin/env bash
# Installs the Debian packages relact needs (when missing), configures and builds a Release tree.
# Usage: scripts/setup.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(cmake g++ make pkg-config ccache
  libeigen3-dev libsimbody-dev liburdfdom-dev libyaml-cpp-dev
  libboost-dev libboost-filesystem-dev doctest-dev libbenchmark-dev
  clips coinor-libipopt-dev libreadline-dev pybind11-dev python3-dev
  clang-14 libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "relact setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${RELACT_CMAKE_ARGS:-}
cmake --build "$build" -j"$(nproc)"

# `import relact` for the python3 on PATH (docs/scripting.md): a .pth file that names the build
# tree's lib/python, in the interpreter's site-packages, else in the user's.
pylib="$(cd "$build" && pwd)/lib/python"
site_dir="$(python3 -c 'import site; print(site.getsitepackages()[0])')"
if ! { mkdir -p "$site_dir" && echo "$pylib" > "$site_dir/relact.pth"; } 2>/dev/null; then
  site_dir="$(python3 -m site --user-site)"
  mkdir -p "$site_dir" && echo "$pylib" > "$site_dir/relact.pth"
fi
echo "relact setup: python3 imports relact from $pylib ($site_dir/relact.pth)"
