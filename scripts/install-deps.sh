#!/usr/bin/env bash
# Installs what the project needs: Debian 12 packages (skips apt when they
# are all present already; runs as root, or through sudo when it is
# available), then three.js for the map viewer from the npm registry into
# viewer/node_modules (`npm ci`, the version viewer/package-lock.json pins)
# when it is missing or stale.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config
  liboctomap-dev octomap-tools
  libeigen3-dev
  libpcl-dev
  libtbb-dev
  libcli11-dev
  libbz2-dev zlib1g-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox
  # the viewer's browser tests: headless Chromium, driven from Python's standard library
  chromium python3
  # the cndt_octomap Python module, its tests and example
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm fetch three.js; any install will do (Debian's packages
# when there is none: a fresh Debian 12 has neither).
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

# three.js as package-lock.json pins it (name, version, integrity hash).
installed=$(node -p "try { require('./viewer/node_modules/three/package.json').version } catch (e) { '' }")
pinned=$(node -p "require('./viewer/package-lock.json').packages['node_modules/three'].version")
if [ "$installed" != "$pinned" ]; then
  echo "install-deps: installing three.js $pinned for the viewer (npm ci in viewer/)"
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error)
fi
