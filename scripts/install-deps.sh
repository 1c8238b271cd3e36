#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (skips apt when they are
# all present already). Runs as root, or through sudo when it is available.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  liboctomap-dev octomap-tools
  libeigen3-dev
  libpcl-dev
  libtbb-dev
  libcli11-dev
  libbz2-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
