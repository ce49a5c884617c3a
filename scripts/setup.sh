#!/usr/bin/env bash
# Installs the Debian packages relact needs (when missing), configures and builds a Release tree.
# Usage: scripts/setup.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(cmake g++ make pkg-config ccache
  libeigen3-dev libsimbody-dev liburdfdom-dev libyaml-cpp-dev
  libboost-dev libboost-filesystem-dev doctest-dev libbenchmark-dev
  clips coinor-libipopt-dev libreadline-dev pybind11-dev python3-dev cyclonedds-dev
  nlohmann-json3-dev chromium nodejs libqhull-dev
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

# The viewer's JavaScript (three.js; puppeteer-core and @mcap/core for its tests) from the
# lockfile; puppeteer-core drives Debian's chromium and never downloads a browser. Debian's
# nodejs comes without npm (a Node.js from elsewhere brings its own).
if ! command -v npm >/dev/null; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends npm || true
fi
if command -v npm >/dev/null; then
  (cd "$here/viewer" && npm ci --no-audit --no-fund --loglevel=error)
else
  echo "relact setup: npm not found: relact view has no three.js and the viewer tests skip"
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

# `relact` by name: a symlink in /usr/local/bin when this user may write there (root on a fresh
# machine) and no other relact is installed there; otherwise the one line that does it.
bin_dir="$(cd "$build" && pwd)/bin"
link=/usr/local/bin/relact
if [ -w "$(dirname "$link")" ] && { [ ! -e "$link" ] || [ -L "$link" ]; }; then
  ln -sfn "$bin_dir/relact" "$link"
  echo "relact setup: $link -> $bin_dir/relact"
else
  echo "relact setup: to run relact by name, add to your shell: export PATH=\"$bin_dir:\$PATH\""
fi
