#!/usr/bin/env bash
# Sets up a Debian 12 machine for rif and builds it:
#   1. installs the build dependencies from Debian packages (only those missing), Node.js when
#      there is none, and Chromium for the viewer's browser test;
#   2. installs tools/viewer's npm packages (three.js and the bundler the viewer is built with,
#      puppeteer-core, pngjs and the glTF validator its tests use) from package-lock.json;
#   3. configures a Release build in ./build (ccache when available) and builds with -j2.
# Usage: bash tools/setup.sh [--no-build]
# Environment: RIF_BUILD_DIR (default: build), RIF_JOBS (default: 2).
set -euo pipefail

cd "$(dirname "$0")/.."
build_dir=${RIF_BUILD_DIR:-build}
jobs=${RIF_JOBS:-2}

packages=(
  build-essential cmake ccache pkg-config git python3
  libboost-graph-dev libeigen3-dev libyaml-cpp-dev
  libcgal-dev libgmp-dev libmpfr-dev libopenmesh-dev
  libtbb-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpng-dev libtinygltf-dev lib3mf-dev libcpp-httplib-dev
  chromium
)
# Node.js: any recent one will do (the machine's own, or Debian's).
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The viewer's npm packages, exactly as package-lock.json pins them; again only when the lock
# file changed since the last install.
viewer=tools/viewer
if [ ! -f "$viewer/node_modules/.package-lock.json" ] || ! cmp -s "$viewer/package-lock.json" "$viewer/node_modules/.rif-lock"; then
  echo "setup: installing $viewer's npm packages"
  npm ci --prefix "$viewer" --no-audit --no-fund --loglevel=error
  cp "$viewer/package-lock.json" "$viewer/node_modules/.rif-lock"
fi

[ "${1:-}" = "--no-build" ] && exit 0

# ccache keys on paths below CCACHE_BASEDIR relatively, so clones in other folders (CI) share hits.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs"
echo "setup: built $build_dir/tools/rif/rif"
