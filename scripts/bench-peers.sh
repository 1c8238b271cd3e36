#!/usr/bin/env bash
# Builds bench_peers with DUFOMap and Bonxai compiled in (from PEERS_DIR,
# default ../shared/peers) in build-peers/ and runs it: markdown tables on
# stdout, progress on stderr. Arguments go to bench_peers (see --help), e.g.
#   scripts/bench-peers.sh --quick
#   scripts/bench-peers.sh --workload raw --resolutions 0.2 --reps 5
# The peers need liblz4-dev and liblzf-dev besides the project's own
# packages; this script installs them (Debian 12) when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
missing=()
for p in liblz4-dev liblzf-dev; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
build=build-peers
peers=${PEERS_DIR:-$(pwd)/../shared/peers}
[ -d "$peers" ] || echo "bench-peers.sh: no peers at $peers: only OcTree and this library's modes are measured" >&2
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCNDT_BENCH_PEERS=ON -DCNDT_PEERS_DIR="$peers" \
  -DCNDT_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target bench_peers >&2
exec "$build/bench/bench_peers" "$@"
